# Sourced by the cli scripts that compare a run's outputs with a reference run's.
#
# same A B: the same output. A VRT byte for byte but for the paths to its own folder
# (ortho-grid's names its arrays' file); a GeoTIFF, whatever its name, by what gdalinfo says
# of it (size, SRS, geotransform, metadata, nodata, each band's checksum), since the writer
# thread writes its blocks out in the order the tiles finish and two runs' files hold the
# same values at other offsets; anything else byte for byte.
same() {
  if [[ "$1" == *.vrt ]]; then
    cmp -s <(sed "s|$(dirname "$1")|FOLDER|g" "$1") <(sed "s|$(dirname "$2")|FOLDER|g" "$2")
  elif [[ "$1" == *.tif ]]; then
    cmp -s <(gdalinfo -checksum "$1" | sed "s|$1|FILE|g; s|$(dirname "$1")|FOLDER|g") \
           <(gdalinfo -checksum "$2" | sed "s|$2|FILE|g; s|$(dirname "$2")|FOLDER|g")
  else
    cmp -s "$1" "$2"
  fi
}
