# Shared by the cluster tests (sourced): the synthetic scene at test size, the comparison of a
# mosaic with the single run, and failure counting.

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# make_scene SWATH DIR: the synthetic scene, with its DEM at 1024^2 so that outputs on the
# DEM's grid have 16 rows of 1024 x 64 blocks (64 Ki pixels, one tile each).
make_scene() {
  "$1" synth "$2/scene" --size 512 --seed 11 --quiet
  gdal_translate -q -outsize 200% 200% -r bilinear -co TILED=YES "$2/scene/dem.tif" "$2/dem.tif"
}
blocks=(-co BLOCKXSIZE=1024 -co BLOCKYSIZE=64)

# Every band's checksum, one line.
checksums() { gdalinfo -checksum "$1" | awk -F= '/Checksum=/ {printf "%s ", $2}'; }

# same_values A B: identical pixel values, NaN for NaN, bit for bit (numpy over GDAL).
same_values() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys
from osgeo import gdal
a, b = (gdal.Open(p) for p in sys.argv[1:3])
if (a.RasterXSize, a.RasterYSize, a.RasterCount) != (b.RasterXSize, b.RasterYSize, b.RasterCount):
    sys.exit("sizes differ")
for k in range(1, a.RasterCount + 1):
    x, y = a.GetRasterBand(k).ReadAsArray(), b.GetRasterBand(k).ReadAsArray()
    if x.dtype != y.dtype or x.tobytes() != y.tobytes():
        sys.exit(f"band {k} differs")
PY
}

# check_mosaic NAME WHOLE VRT PARTS...: the mosaic's gdal_translate has the single run's band
# checksums and values; gdalbuildvrt of the parts gives the same VRT; every part has the
# whole's block size, nodata, SRS and compression.
check_mosaic() {
  local name=$1 whole=$2 vrt=$3
  shift 3
  local translated=${vrt%.vrt}.translated.tif
  gdal_translate -q "$vrt" "$translated" || { fail "$name: gdal_translate of $vrt"; return; }
  local want got
  want=$(checksums "$whole")
  got=$(checksums "$translated")
  [ -n "$want" ] && [ "$want" = "$got" ] || fail "$name: checksums $got, single run $want"
  same_values "$whole" "$translated" || fail "$name: values differ from the single run"
  gdalbuildvrt -q "${vrt%.vrt}.gdal.vrt" "$@"
  # The same sources, in the same places: the VRTs differ at most in their own file name.
  diff <(sed 's/\.gdal\.vrt//' "${vrt%.vrt}.gdal.vrt") "$vrt" >/dev/null ||
    fail "$name: gdalbuildvrt wrote another VRT than swath mosaic"
  [ "$(checksums "${vrt%.vrt}.gdal.vrt")" = "$want" ] || fail "$name: gdalbuildvrt's checksums differ"
  local traits
  traits() { gdalinfo "$1" | grep -E 'Block=|NoData|COMPRESSION=|PREDICTOR|^ *ID\[|Size is' | sed 's/Size is [0-9]*, [0-9]*//'; }
  for part in "$@"; do
    diff <(traits "$whole") <(traits "$part") >/dev/null || fail "$name: $part has not the whole's blocks, nodata, SRS or compression"
  done
  echo "ok: $name: $# parts, checksums $got"
}
