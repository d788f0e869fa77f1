#!/usr/bin/env bash
# The cost of splitting one raster job into parts (--tile I/N), on this machine:
#   1. N parts on N processes at once (one thread each) against one run with N threads: the
#      overhead of splitting (each part opens the ISD and the DEM, builds its projector, writes
#      its own file);
#   2. each part alone on one thread against 1/N of the whole run on one thread: a part does
#      only its own work.
# Every timing is the best of REPEATS wall-clock runs; the load average before and after is
# printed with the table (markdown on stdout).
#
# usage: bench/scale_out/run.sh SWATH [N] [REPEATS] [SCALE]   (SCALE: DEM size = 512 * SCALE)
set -euo pipefail
swath=$1
n=${2:-2}
repeats=${3:-3}
scale=${4:-4}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$swath" synth "$work/scene" --size 512 --seed 5 --quiet
size=$((512 * scale))
gdal_translate -q -outsize "$size" "$size" -r bilinear -co TILED=YES "$work/scene/dem.tif" "$work/dem.tif"
isd=$work/scene/linescan.json
image=$work/scene/linescan_image.tif
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

now() { date +%s.%N; }
# best CMD...: the least wall time of $repeats runs of CMD, in seconds.
best() {
  local b=1e9 t0 t
  for _ in $(seq "$repeats"); do
    t0=$(now)
    "$@" >/dev/null 2>&1
    t=$(echo "$(now) $t0" | awk '{printf "%.3f", $1 - $2}')
    b=$(echo "$b $t" | awk '{print ($2 + 0 < $1 + 0) ? $2 : $1}')
  done
  echo "$b"
}
parts_at_once() {
  local command=$1
  shift
  local pids=()
  for i in $(seq 0 $((n - 1))); do
    "$swath" "$command" "$@" "$work/part$i.tif" --tile "$i/$n" --threads 1 -q &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
}

echo "| command | whole, $n threads (s) | $n parts on $n processes (s) | overhead | whole, 1 thread (s) | slowest part alone, 1 thread (s) | part / (whole / $n) |"
echo "|---|---|---|---|---|---|---|"
for command in dem2image ortho; do
  if [ "$command" = dem2image ]; then args=("$isd" "$work/dem.tif"); else args=("$isd" "$image" "$work/dem.tif"); fi
  # The output argument goes last for both commands here.
  wn=$(best "$swath" "$command" "${args[@]}" "$work/whole.tif" --threads "$n" -q)
  pn=$(best parts_at_once "$command" "${args[@]}")
  w1=$(best "$swath" "$command" "${args[@]}" "$work/whole.tif" --threads 1 -q)
  slowest=0
  for i in $(seq 0 $((n - 1))); do
    t=$(best "$swath" "$command" "${args[@]}" "$work/part$i.tif" --tile "$i/$n" --threads 1 -q)
    slowest=$(echo "$slowest $t" | awk '{print ($2 > $1) ? $2 : $1}')
  done
  echo "$command $wn $pn $w1 $slowest $n" | awk '{printf "| %s | %.2f | %.2f | %+.0f %% | %.2f | %.2f | %.2f |\n", $1, $2, $3, 100 * ($3 / $2 - 1), $4, $5, $5 / ($4 / $6)}'
done
echo
echo "DEM ${size} x ${size} (the synthetic scene's, resampled), line-scan ISD, default blocks; $(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')); load average $load_before before, $(cut -d' ' -f1-3 /proc/loadavg) after; best of $repeats."
