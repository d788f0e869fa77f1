#pragma once
/// The grid of a DEM: its size, geotransform and SRS, shared by everything laid on the same
/// pixels (lookup tables, shaded relief, orthoimages on the DEM's grid), and the one-band
/// GeoTIFF of such a grid.

#include <swath/geo_transform.h>
#include <swath/progress.h>
#include <swath/raster.h>
#include <swath/srs.h>

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace swath {

/// The grid of a DEM (or of anything on the same pixels).
struct DemGrid {
  int width = 0;
  int height = 0;
  GeoTransform geoTransform;
  Srs srs;

  std::size_t pixelCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
};

/// The RasterSpec of one Float32 band on `grid` (size, geotransform, SRS), described as
/// `description`, with `creationOptions` over the tiled/DEFLATE defaults.
RasterSpec gridBandSpec(const DemGrid& grid, const std::string& description,
                        const std::vector<std::string>& creationOptions = {});

/// Writes one Float32 band on `grid` as a GeoTIFF through RasterWriter (temporary name, then
/// renamed): band description `description`, `creationOptions` over the
/// tiled/DEFLATE defaults.
void writeGridBand(const std::filesystem::path& path, const DemGrid& grid,
                   std::span<const float> values, const std::string& description,
                   const std::vector<std::string>& creationOptions = {},
                   const Progress& progress = Progress::quiet());

}  // namespace swath
