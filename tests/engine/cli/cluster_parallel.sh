#!/usr/bin/env bash
# GNU parallel runs the parts of swath plan's jobs: dem2image, ortho-grid and ortho each split
# into 8 parts (and 3, which does not divide their 16 rows of blocks), run with
# `parallel -j 2` through scripts/cluster/swath-parallel.sh, mosaicked by the plan's mosaic
# lines; each mosaic, through gdal_translate, must equal the single run band checksum for band
# checksum and value for value, and gdalbuildvrt must give the same VRT. Bad tables are
# refused with the line and column and nothing on stdout.
#
# usage: cluster_parallel.sh SWATH WORKDIR REPO
set -euo pipefail
swath=$1
work=$2
repo=$3
rm -rf "$work"
mkdir -p "$work/out"
# shellcheck source=cluster_common.sh
source "$(dirname "$0")/cluster_common.sh"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (scripts/setup installs it)"; exit 77; }
make_scene "$swath" "$work"
s=$work/scene

# The single runs.
"$swath" dem2image "$s/linescan.json" "$work/dem.tif" "$work/lut.tif" "${blocks[@]}" --threads 2 -q
"$swath" ortho-grid "$s/frame.json" "$work/geoloc.tif" --dem "$work/dem.tif" -co BLOCKXSIZE=512 \
  -co BLOCKYSIZE=32 --threads 2 -q
"$swath" ortho "$s/linescan.json" "$s/linescan_image.tif" "$work/dem.tif" "$work/ortho.tif" \
  "${blocks[@]}" -r cubic --threads 2 -q

{
  echo "command,isd,dem,image,out,tiles,co,resampling"
  for n in 8 3; do
    echo "dem2image,scene/linescan.json,dem.tif,,out/lut$n.tif,$n,BLOCKXSIZE=1024 BLOCKYSIZE=64,"
    echo "ortho-grid,scene/frame.json,dem.tif,,out/geoloc$n.tif,$n,BLOCKXSIZE=512 BLOCKYSIZE=32,"
    echo "ortho,scene/linescan.json,dem.tif,scene/linescan_image.tif,out/ortho$n.tif,$n,BLOCKXSIZE=1024 BLOCKYSIZE=64,cubic"
  done
} >"$work/jobs.csv"
"$swath" plan "$work/jobs.csv" >"$work/parts.txt"
"$swath" plan "$work/jobs.csv" --mosaics >"$work/mosaics.txt"
[ "$(wc -l <"$work/parts.txt")" -eq 33 ] || fail "plan gave $(wc -l <"$work/parts.txt") lines, not 3 x (8 + 3)"
[ "$(wc -l <"$work/mosaics.txt")" -eq 6 ] || fail "plan gave $(wc -l <"$work/mosaics.txt") mosaic lines, not 6"

start=$(date +%s.%N)
"$repo/scripts/cluster/swath-parallel.sh" "$work/parts.txt" 2 >"$work/parallel.log" 2>&1 ||
  fail "parallel -j 2 over the parts: $(tail -3 "$work/parallel.log")"
parallel -j 2 <"$work/mosaics.txt" >>"$work/parallel.log" 2>&1 || fail "the mosaic lines failed"
echo "33 parts and 6 mosaics in $(echo "$(date +%s.%N) $start" | awk '{printf "%.1f", $1 - $2}') s"
[ "$(awk 'NR > 1 && $7 != 0' "$work/parts.txt.joblog" | wc -l)" -eq 0 ] || fail "parts failed: see $work/parts.txt.joblog"

for n in 8 3; do
  check_mosaic "dem2image in $n" "$work/lut.tif" "$work/out/lut$n.vrt" "$work"/out/lut$n.part-*.tif
  check_mosaic "ortho-grid in $n" "$work/geoloc.tif" "$work/out/geoloc$n.vrt" "$work"/out/geoloc$n.part-*.tif
  check_mosaic "ortho in $n" "$work/ortho.tif" "$work/out/ortho$n.vrt" "$work"/out/ortho$n.part-*.tif
done
# A part is about 1/N of the whole: 8 parts of 16 block rows, 2 rows each.
[ "$(gdalinfo "$work/out/lut8.part-3-of-8.tif" | grep -c 'Size is 1024, 128')" -eq 1 ] || fail "part 3 of 8 is not 128 rows"
compgen -G "$work/out/.*.tmp" >/dev/null && fail "temporary files left: $(ls -a "$work/out" | grep tmp)"

# Tables that are wrong: every problem named, nothing on stdout, exit 1.
printf 'command,isd,dem,image,out,tiles\ndem2image,scene/linescan.json,nodem.tif,,out/x.tif,2\northo,scene/linescan.json,dem.tif,,out/y.tif,two\n' >"$work/bad.csv"
set +e
"$swath" plan "$work/bad.csv" >"$work/bad.out" 2>"$work/bad.err"
status=$?
set -e
[ "$status" -eq 1 ] || fail "plan of a bad table exited $status"
[ -s "$work/bad.out" ] && fail "plan of a bad table printed lines"
grep -q "bad.csv line 2, column dem: .*nodem.tif does not exist" "$work/bad.err" || fail "no line-2 message: $(cat "$work/bad.err")"
grep -q "bad.csv line 3, column image: ortho needs it" "$work/bad.err" || fail "no line-3 image message"
grep -q "bad.csv line 3, column tiles: 'two' is not a whole number" "$work/bad.err" || fail "no line-3 tiles message"

# More parts than rows of blocks: one line, naming --tile.
set +e
msg=$("$swath" dem2image "$s/linescan.json" "$work/dem.tif" "$work/x.tif" "${blocks[@]}" --tile 3/17 2>&1)
status=$?
set -e
[ "$status" -ne 0 ] && [[ $msg == *"--tile 3/17: the output has only 16 rows of tiles"* ]] || fail "17 parts of 16 rows: '$msg'"
[ -e "$work/x.tif" ] && fail "a refused part left x.tif"

[ "$failures" -eq 0 ] && echo "PASS" || { echo "$failures failure(s)"; exit 1; }
