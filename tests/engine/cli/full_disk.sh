#!/usr/bin/env bash
# Writing to a full disk (ENOSPC) and to a read-only file system, on small tmpfs mounts this
# test makes itself (it needs root: without the right to mount it skips, exit 77). Every run
# must fail with one line naming the output and the cause, exit non-zero and leave nothing in
# the target folder.
#
# usage: full_disk.sh SWATH WORKDIR
set -euo pipefail
swath=$1
work=$2
full=$work/full
readonly_dir=$work/readonly
cleanup() {
  umount "$full" 2>/dev/null || true
  umount "$readonly_dir" 2>/dev/null || true
}
trap cleanup EXIT
cleanup
rm -rf "$work"
mkdir -p "$full" "$readonly_dir"
if ! mount -t tmpfs -o size=64k tmpfs "$full" 2>/dev/null ||
   ! mount -t tmpfs -o ro,size=256k tmpfs "$readonly_dir" 2>/dev/null; then
  echo "skipped: mounting a tmpfs is not permitted here (the test needs root)"
  exit 77
fi

"$swath" synth "$work/scene" --size 256 --seed 2 --quiet
isd=$work/scene/linescan.json
dem=$work/scene/dem.tif
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect NAME REGEX FOLDER -- COMMAND...: fails, its last line matches, FOLDER is left empty.
expect() {
  local name=$1 regex=$2 folder=$3
  shift 4
  local status=0
  "$@" >"$work/$name.out" 2>"$work/$name.err" || status=$?
  local last
  last=$(tail -n 1 "$work/$name.err")
  echo "$name: exit $status: $last"
  [ "$status" -ne 0 ] || fail "$name: exit 0"
  [ "$(wc -l <"$work/$name.err")" -eq 1 ] || fail "$name: more than one line on stderr"
  [[ "$last" =~ $regex ]] || fail "$name: the line does not match '$regex'"
  [ -z "$(ls -A "$folder")" ] || fail "$name: left $(ls -A "$folder")"
}

# 64 kB holds none of these outputs, compressed or not.
expect dem2image_full "swath: error: .*$full/lut.tif.*(No space left on device|disk space)" "$full" -- \
  "$swath" dem2image "$isd" "$dem" "$full/lut.tif" --quiet
expect dem2image_full_uncompressed "swath: error: .*$full/lut.tif.*(No space left on device|disk space)" "$full" -- \
  "$swath" dem2image "$isd" "$dem" "$full/lut.tif" --quiet -co COMPRESS=NONE
expect ortho_full "swath: error: .*$full/ortho.tif.*(No space left on device|disk space)" "$full" -- \
  "$swath" ortho "$isd" "$work/scene/linescan_image.tif" "$dem" "$full/ortho.tif" --quiet
expect synth_full "swath: error: .*$full/scene.*(No space left on device|disk space)" "$full" -- \
  "$swath" synth "$full/scene" --size 256 --quiet
expect dem2image_readonly "swath: error: .*$readonly_dir/lut.tif.*read-only file system" "$readonly_dir" -- \
  "$swath" dem2image "$isd" "$dem" "$readonly_dir/lut.tif" --quiet
expect ortho_grid_readonly "swath: error: .*$readonly_dir/geoloc.tif.*read-only file system" "$readonly_dir" -- \
  "$swath" ortho-grid "$isd" "$readonly_dir/geoloc.tif" --dem "$dem" --quiet

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "every run on a full or read-only disk failed cleanly"
