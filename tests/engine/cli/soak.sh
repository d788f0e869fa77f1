#!/usr/bin/env bash
# A bounded soak of the swath program: for SECONDS (90 by default), random commands with random
# options and thread counts, some left to finish and some interrupted (SIGINT, SIGTERM or SIGHUP
# after a random delay), over a small synthetic scene. After every run: the exit status is 0 or
# 128 + the signal; every output is complete and the same (same_output.sh) as the reference
# run's of the same command, or absent; no temporary file remains; the inputs are unchanged;
# and the peak memory of a command never grows from one run of it to the next.
#
# usage: soak.sh SWATH WORKDIR [SECONDS]
set -euo pipefail
swath=$1
work=$2
budget=${3:-90}
rm -rf "$work"
mkdir -p "$work/reference" "$work/runs"
RANDOM=${SWATH_SOAK_SEED:-15}

"$swath" synth "$work/scene" --size 200 --seed 11 --quiet
scene=$work/scene
inputs_sum() { cat "$scene"/* | cksum; }
inputs_before=$(inputs_sum)

# Command k writing into folder $2: its arguments, one a line.
arguments() {
  local k=$1 dir=$2
  case $k in
    0) printf '%s\n' dem2image "$scene/linescan.json" "$scene/dem.tif" "$dir/lut.tif" ;;
    1) printf '%s\n' dem2image "$scene/frame.json" "$scene/dem.tif" "$dir/lut.tif" --type Float32 \
         --nodata -1 --preview "$dir/lut.png" ;;
    2) printf '%s\n' ortho-grid "$scene/linescan.json" "$dir/geoloc.tif" --dem "$scene/dem.tif" \
         --image "$scene/linescan_image.tif" --step 2 ;;
    3) printf '%s\n' ortho "$scene/frame.json" "$scene/frame_image.tif" "$scene/dem.tif" \
         "$dir/ortho.tif" -r cubic ;;
    4) printf '%s\n' ortho "$scene/linescan.json" "$scene/linescan_image.tif" "$scene/dem.tif" \
         "$dir/ortho.tif" -r near -co COMPRESS=LZW ;;
    5) printf '%s\n' synth "$dir/scene" --size 96 --seed 4 ;;
  esac
}
commands=6

# The files command k's reference run wrote (relative to its folder), one a line.
outputs_of() { (cd "$work/reference/$1" && find . -type f | sort); }

for ((k = 0; k < commands; k++)); do
  mkdir -p "$work/reference/$k"
  mapfile -t args < <(arguments "$k" "$work/reference/$k")
  "$swath" "${args[@]}" --threads 1 --quiet
done

# same A B (a GeoTIFF by its values and description, not its bytes).
source "$(dirname "${BASH_SOURCE[0]}")/same_output.sh"

# The process swath runs in under /usr/bin/time (time passes no signal on).
child_of() { cat "/proc/$1/task/$1/children" 2>/dev/null | awk '{print $1}'; }

failures=0
runs=0
interrupted=0
fail() {
  echo "FAIL (run $runs): $*"
  failures=$((failures + 1))
}
declare -A firstPeak
declare -A number=([INT]=2 [TERM]=15 [HUP]=1)
signals=(INT TERM HUP)
end=$(($(date +%s) + budget))
while [ "$(date +%s)" -lt "$end" ]; do
  runs=$((runs + 1))
  k=$((RANDOM % commands))
  threads=$((1 + RANDOM % 2))
  dir=$work/runs/$runs
  mkdir -p "$dir"
  mapfile -t args < <(arguments "$k" "$dir")
  sig=""
  if ((RANDOM % 2)); then sig=${signals[RANDOM % 3]}; fi
  /usr/bin/time -f %M -o "$dir.peak" "$swath" "${args[@]}" --threads "$threads" --quiet \
    >"$dir.out" 2>"$dir.err" &
  timer=$!
  if [ -n "$sig" ]; then
    sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
    pid=$(child_of "$timer" || true)
    if [ -n "$pid" ]; then
      kill -s "$sig" "$pid" 2>/dev/null || true
    fi
  fi
  status=0
  wait "$timer" || status=$?
  expected=0
  if [ "$status" -ne 0 ]; then
    [ -n "$sig" ] && expected=$((128 + number[$sig]))
    interrupted=$((interrupted + 1))
  fi
  label="${args[0]} #$k, $threads thread(s)${sig:+, SIG$sig}"
  if [ "$status" -ne "$expected" ]; then
    fail "$label: exit $status: $(tail -n 1 "$dir.err")"
  fi
  while read -r file; do
    if [ -e "$dir/$file" ]; then
      same "$dir/$file" "$work/reference/$k/$file" || fail "$label: $file differs from the reference"
    elif [ "$status" -eq 0 ]; then
      fail "$label: $file missing after exit 0"
    fi
  done < <(outputs_of "$k")
  left=$(find "$dir" -name '*.tmp*')
  [ -z "$left" ] || fail "$label: left $left"
  if [ "$status" -eq 0 ]; then
    peak=$(tail -n 1 "$dir.peak")
    key="$k.$threads"
    if [ -z "${firstPeak[$key]:-}" ]; then
      firstPeak[$key]=$peak
    elif [ "$peak" -gt $((firstPeak[$key] * 5 / 4 + 8192)) ]; then
      fail "$label: peak memory $peak kB, the first run of it took ${firstPeak[$key]} kB"
    fi
  fi
  rm -rf "$dir" "$dir.out" "$dir.err" "$dir.peak"
done
[ "$(inputs_sum)" = "$inputs_before" ] || fail "the scene's files changed"
echo "soak: $runs runs in $budget s, $interrupted interrupted, $failures failure(s)"
for key in "${!firstPeak[@]}"; do echo "  command.threads $key: first peak ${firstPeak[$key]} kB"; done
[ "$failures" -eq 0 ]
