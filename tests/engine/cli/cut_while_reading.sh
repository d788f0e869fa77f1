#!/usr/bin/env bash
# Inputs that are truncated, or disappear, while swath reads them: the ISD, the DEM and the
# image of ortho, the ISD and the DEM of dem2image, the DEM of ortho-grid. The cut is made
# from inside the reads by a test-only LD_PRELOAD library (tests/preload/cut_while_reading.cpp),
# at the first read past half of the file: deterministic, no second process racing the reads.
# After every run: exit status 1 (an error, not a crash or a signal), stderr is one line,
# "swath: error: ..." naming the file and saying it changed or was removed while it was read,
# and the output folder holds nothing.
#
# usage: cut_while_reading.sh SWATH PRELOAD_LIBRARY WORKDIR
set -euo pipefail
swath=$1
preload=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
"$swath" synth "$work/scene" --size 128 --seed 5 --quiet

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# Command c reading the scene in folder $2 and writing into folder $3: its arguments.
arguments() {
  local c=$1 in=$2 out=$3
  case $c in
    dem2image) printf '%s\n' dem2image "$in/linescan.json" "$in/dem.tif" "$out/lut.tif" ;;
    ortho) printf '%s\n' ortho "$in/linescan.json" "$in/linescan_image.tif" "$in/dem.tif" \
             "$out/ortho.tif" --threads 2 ;;
    ortho-grid) printf '%s\n' ortho-grid "$in/linescan.json" "$out/geoloc.tif" \
                  --dem "$in/dem.tif" ;;
  esac
}

# command | the input cut while it is read
cases=(
  "dem2image|linescan.json"
  "dem2image|dem.tif"
  "ortho|linescan.json"
  "ortho|dem.tif"
  "ortho|linescan_image.tif"
  "ortho-grid|dem.tif"
)
runs=0
for entry in "${cases[@]}"; do
  IFS='|' read -r c input <<<"$entry"
  for how in truncate vanish; do
    runs=$((runs + 1))
    label="$c, $input cut ($how) while read"
    in=$work/runs/$runs/in
    out=$work/runs/$runs/out
    mkdir -p "$in" "$out"
    cp "$work/scene"/* "$in"
    mapfile -t args < <(arguments "$c" "$in" "$out")
    status=0
    env LD_PRELOAD="$preload" ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0" \
      SWATH_TEST_CUT_WHILE_READING="$input:$how" \
      "$swath" "${args[@]}" --quiet >"$out/../stdout" 2>"$out/../stderr" || status=$?
    cuts=$(grep -c '^cut_while_reading: ' "$out/../stderr" || true)
    lines=$(grep -v '^cut_while_reading: ' "$out/../stderr" || true)
    echo "$label: exit $status: $lines"
    [ "$cuts" -eq 1 ] || fail "$label: the input was never cut (no read past half of $input?)"
    [ "$status" -eq 1 ] || fail "$label: exit $status, expected 1"
    [ "$(printf '%s\n' "$lines" | wc -l)" -eq 1 ] || fail "$label: more than one line on stderr"
    [[ "$lines" =~ ^swath:\ error:\ .*$input ]] || fail "$label: the line does not name $input"
    # What happened, in the user's terms: removed, or changed (an ISD unlinked at once after
    # it was emptied reads as a shorter file, since it was opened before).
    why="changed while it was read"
    [[ "$how" == vanish && "$input" == *.tif ]] && why="removed while it was read"
    [[ "$lines" == *"$why"* ]] || fail "$label: the line does not say the file was $why"
    [ -z "$(ls -A "$out")" ] || fail "$label: left $(ls -A "$out")"
  done
done
if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s) in $runs runs"
  exit 1
fi
echo "$runs runs with an input cut while read: each one line naming it, exit 1, nothing left"
