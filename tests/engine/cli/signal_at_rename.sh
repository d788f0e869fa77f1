#!/usr/bin/env bash
# Signals at the rename moment: real swath runs signalled exactly while one of their outputs is
# being moved into place. The signal is sent from inside rename(2) by a test-only LD_PRELOAD
# library (tests/preload/signal_at_rename.cpp), either just before the rename or just after
# it, once swath's signal thread has taken it: no sleep decides the moment.
# After every run: the exit status is 128 + the signal; the output being renamed is complete
# (identical to a reference run's) under its final name, as the line's "written:" says; the
# outputs that would have come after it are absent, as its "not written:" says; no temporary
# file (or a temporary's .aux.xml) remains.
#
# usage: signal_at_rename.sh SWATH PRELOAD_LIBRARY WORKDIR
set -euo pipefail
swath=$1
preload=$2
work=$3
rm -rf "$work"
mkdir -p "$work/reference"
"$swath" synth "$work/scene" --size 128 --seed 5 --quiet
scene=$work/scene
printf 'line,sample,height\n0.5,0.5,0\n64,64,10\n127.5,127.5,-5\n' >"$work/pixels.csv"

# Case c writing into folder $2: its arguments, one a line.
arguments() {
  local c=$1 dir=$2
  case $c in
    dem2image) printf '%s\n' dem2image "$scene/linescan.json" "$scene/dem.tif" "$dir/lut.tif" \
                 --preview "$dir/lut.png" ;;
    ortho-grid) printf '%s\n' ortho-grid "$scene/linescan.json" "$dir/geoloc.tif" \
                  --dem "$scene/dem.tif" --image "$scene/linescan_image.tif" --step 4 ;;
    ortho) printf '%s\n' ortho "$scene/frame.json" "$scene/frame_image.tif" "$scene/dem.tif" \
             "$dir/ortho.tif" -r cubic ;;
    image2ground) printf '%s\n' image2ground "$scene/frame.json" --in "$work/pixels.csv" \
                    --out "$dir/ground.csv" ;;
    synth) printf '%s\n' synth "$dir/scene" --size 32 --seed 2 ;;
  esac
}
for c in dem2image ortho-grid ortho image2ground synth; do
  mkdir -p "$work/reference/$c"
  mapfile -t args < <(arguments "$c" "$work/reference/$c")
  "$swath" "${args[@]}" >/dev/null 2>&1
done

# same A B (a GeoTIFF by its values and description, not its bytes).
source "$(dirname "${BASH_SOURCE[0]}")/same_output.sh"

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

declare -A number=([INT]=2 [TERM]=15 [HUP]=1)
# case | the output renamed when the signal comes | the outputs written after it (absent) |
# what becomes of the renamed one: kept (complete under its name), or withdrawn with the rest of
# a set that appears whole or not at all (a geolocation VRT and its arrays, a synthetic scene).
cases=(
  "dem2image|lut.tif|lut.png|kept"
  "dem2image|lut.png||kept"
  "ortho-grid|geoloc.vrt|geoloc.tif|withdrawn"
  "ortho-grid|geoloc.tif||kept"
  "ortho|ortho.tif||kept"
  "image2ground|ground.csv||kept"
  "synth|scene/dem.tif|scene/shaded_relief.tif scene/linescan.json|withdrawn"
  "synth|scene/frame.json||kept"
)
signals=(TERM INT HUP)
runs=0
for entry in "${cases[@]}"; do
  IFS='|' read -r c target later fate <<<"$entry"
  for when in before after; do
    {
      sig=${signals[runs % 3]}
      runs=$((runs + 1))
      label="$c, SIG$sig $when the rename of $target"
      dir=$work/runs/$runs
      mkdir -p "$dir"
      mapfile -t args < <(arguments "$c" "$dir")
      status=0
      env LD_PRELOAD="$preload" ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0" \
        SWATH_TEST_SIGNAL_AT_RENAME="$sig:$(basename "$target"):$when" \
        "$swath" "${args[@]}" >"$dir.out" 2>"$dir.err" || status=$?
      last=$(tail -n 1 "$dir.err")
      echo "$label: exit $status: $last"
      grep -q "^signal_at_rename: SIG$sig $when the rename to .*$(basename "$target")\$" "$dir.err" ||
        fail "$label: the signal was never sent (no rename to $target?)"
      [ "$status" -eq $((128 + number[$sig])) ] ||
        fail "$label: exit $status, expected $((128 + number[$sig]))"
      [[ "$last" =~ ^swath:\ $c\ interrupted\ by\ SIG$sig ]] || fail "$label: last line '$last'"
      if [ "$fate" = withdrawn ]; then
        [ ! -e "$dir/$target" ] || fail "$label: $target is there, without the rest of its set"
        [[ "$last" == *"not written: "*"$target"* ]] || fail "$label: the line does not name $target"
        [ -z "$(find "$dir" -type f)" ] || fail "$label: left $(find "$dir" -type f)"
      elif [ ! -e "$dir/$target" ]; then
        fail "$label: $target is absent, though its rename had begun"
      elif ! same "$dir/$target" "$work/reference/$c/$target"; then
        fail "$label: $target differs from the reference run's"
      elif [[ "$last" != *"written: "*"$target"* || "$last" == *"not written: "*"$target"* ]]; then
        fail "$label: the line does not say $target was written"
      fi
      for file in $later; do
        [ ! -e "$dir/$file" ] || fail "$label: $file was written after the signal"
        [[ "$last" == *"not written: "*"$file"* ]] || fail "$label: the line does not name $file"
      done
      # Everything there is complete: identical to the reference run's file of that name.
      while read -r file; do
        same "$dir/$file" "$work/reference/$c/$file" || fail "$label: $file differs"
      done < <(cd "$dir" && find . -type f ! -name '.*' | sed 's|^\./||')
      left=$(find "$dir" -name '.*.tmp*')
      [ -z "$left" ] || fail "$label: left $left"
    }
  done
done
if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s) in $runs runs"
  exit 1
fi
echo "$runs runs signalled at a rename: each output complete or absent, nothing left behind"
