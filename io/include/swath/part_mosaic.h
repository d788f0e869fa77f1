#pragma once
/// `swath mosaic OUT.vrt PART...`: the parts of one raster job (`--tile I/N`) joined into one
/// VRT by GDAL's own GDALBuildVRT (gdal_utils.h), exactly what `gdalbuildvrt OUT.vrt PART...`
/// writes, once the parts are checked to fit together: every part a north-up raster of the same
/// width, origin x, pixel size, band count, band types, nodata and SRS, their rows stacked with
/// neither gap nor overlap. Parts swath wrote also say which part of how many they are and the
/// whole grid's height (metadata SWATH_PART, SWATH_PART_FIRST_ROW, SWATH_WHOLE_HEIGHT): then a
/// missing part, one given twice or parts of different splits are refused too.
///
/// The VRT is written under a temporary name and renamed into place (output_file.h); it names
/// its parts by paths relative to its own folder, as gdalbuildvrt does.

#include <filesystem>
#include <vector>

namespace swath {

struct PartMosaicSummary {
  int width = 0;
  int height = 0;
  int bands = 0;
  int parts = 0;
};

/// Throws swath::Error naming the part at fault and what does not fit (FILE_READ for a part
/// GDAL cannot open, INVALID_USE for parts that do not fit, FILE_WRITE for the VRT).
PartMosaicSummary writePartMosaic(const std::filesystem::path& vrt,
                                  const std::vector<std::filesystem::path>& parts);

}  // namespace swath
