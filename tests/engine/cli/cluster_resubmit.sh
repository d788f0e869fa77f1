#!/usr/bin/env bash
# A scheduler's time limit, then a resubmission: 8 parts of a dem2image job run under
# `parallel -j 2`; three of them are sent SIGTERM while they write (as Slurm does at a time
# limit), and must exit 143 leaving neither a temporary file nor anything under their final
# name. The whole array is then run again with --skip-existing: the five complete parts are
# skipped with one line each and left untouched (same inode and mtime), the three missing
# ones computed, and the mosaic equals the single run.
#
# usage: cluster_resubmit.sh SWATH WORKDIR REPO
set -euo pipefail
swath=$1
work=$2
repo=$3
rm -rf "$work"
mkdir -p "$work/out"
# shellcheck source=cluster_common.sh
source "$(dirname "$0")/cluster_common.sh"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (scripts/setup installs it)"; exit 77; }
"$swath" synth "$work/scene" --size 512 --seed 11 --quiet
# Large enough that a part on one thread writes for a while (2048 x 4096, 8 rows of 512 each).
gdal_translate -q -outsize 400% 800% -r bilinear -co TILED=YES "$work/scene/dem.tif" "$work/dem.tif"
co="BLOCKXSIZE=2048 BLOCKYSIZE=32"
"$swath" dem2image "$work/scene/linescan.json" "$work/dem.tif" "$work/lut.tif" -co BLOCKXSIZE=2048 \
  -co BLOCKYSIZE=32 --threads 2 -q
printf 'command,isd,dem,image,out,tiles,threads,co\ndem2image,scene/linescan.json,dem.tif,,out/lut.tif,8,1,%s\n' "$co" >"$work/jobs.csv"
"$swath" plan "$work/jobs.csv" >"$work/parts.txt"
"$swath" plan "$work/jobs.csv" --mosaics >"$work/mosaics.txt"

# Parts 0, 3 and 6 are interrupted once their temporary file exists.
for part in 0 3 6; do
  line=$(sed -n "$((part + 1))p" "$work/parts.txt")
  out=$(printf '%s/out/lut.part-%d-of-8.tif' "$work" "$part")
  eval "exec $line" 2>"$work/term$part.err" &
  pid=$!
  deadline=$(($(date +%s) + 60))
  until compgen -G "$work/out/.lut.part-$part-of-8.tif.*.tmp" >/dev/null; do
    kill -0 "$pid" 2>/dev/null || break
    [ "$(date +%s)" -lt "$deadline" ] || break
    sleep 0.01
  done
  kill -TERM "$pid" 2>/dev/null || true
  set +e
  wait "$pid"
  status=$?
  set -e
  [ "$status" -eq 143 ] || fail "part $part after SIGTERM exited $status, not 143 ($(tail -1 "$work/term$part.err"))"
  grep -q "interrupted by SIGTERM; not written: $out" "$work/term$part.err" || fail "part $part: no interruption line ($(tail -1 "$work/term$part.err"))"
  [ -e "$out" ] && fail "part $part left $out after SIGTERM"
  compgen -G "$work/out/.*.tmp" >/dev/null && fail "part $part left a temporary file: $(ls -a "$work/out")"
done
# The others complete, run by parallel as a first submission would.
sed -n '2,3p;5,6p;8p' "$work/parts.txt" >"$work/first.txt"
parallel -j 2 <"$work/first.txt" 2>"$work/first.err" || fail "the first submission failed: $(tail -2 "$work/first.err")"
[ "$(ls "$work/out" | wc -l)" -eq 5 ] || fail "after the first submission: $(ls "$work/out")"
stamps() { stat -c '%n %i %Y.%y' "$work"/out/lut.part-*.tif; }
before=$(stamps)

# The resubmission: every line again.
"$repo/scripts/cluster/swath-parallel.sh" "$work/parts.txt" 2 >"$work/resubmit.log" 2>&1 || fail "resubmission failed: $(tail -3 "$work/resubmit.log")"
skipped=$(grep -c "it exists and is complete" "$work/resubmit.log" || true)
[ "$skipped" -eq 5 ] || fail "$skipped parts said they were skipped, not 5"
for part in 1 2 4 5 7; do
  grep -q "skipped $work/out/lut.part-$part-of-8.tif (part $part/8): it exists and is complete" "$work/resubmit.log" || fail "no skip line for part $part"
done
[ "$(grep -c "^dem2image: " "$work/resubmit.log" || true)" -eq 3 ] || fail "not exactly 3 parts computed on resubmission"
after=$(stamps)
for part in 1 2 4 5 7; do
  a=$(grep "part-$part-of" <<<"$before")
  b=$(grep "part-$part-of" <<<"$after")
  [ "$a" = "$b" ] || fail "skipped part $part was rewritten ($a -> $b)"
done
# A skipped part says so and exits 0 on its own too.
line=$(sed -n 2p "$work/parts.txt")
eval "$line" 2>"$work/single.err" || fail "a skipped part exited non-zero"

parallel <"$work/mosaics.txt" || fail "mosaic failed"
check_mosaic "dem2image resubmitted" "$work/lut.tif" "$work/out/lut.vrt" "$work"/out/lut.part-*.tif
compgen -G "$work/out/.*.tmp" >/dev/null && fail "temporary files left"

[ "$failures" -eq 0 ] && echo "PASS" || { echo "$failures failure(s)"; exit 1; }
