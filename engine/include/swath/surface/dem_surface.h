#pragma once
/// A DEM held in memory for random access: the height at any map point, by bilinear
/// interpolation between pixel centres. The pipelines that need heights off the DEM's own pixel
/// centres (ray-DEM intersection, orthoimages on another grid, rendering the synthetic scene)
/// read them here; dem2image, which visits the DEM's pixel centres themselves, reads the DEM by
/// blocks instead.
///
/// Heights are metres above the DEM SRS's own ellipsoid or sphere. Nodata pixels, and any
/// non-finite height, are NaN: a height that needs one of them is NaN.
///
/// Threads: const member functions may be called from any number of threads at once.

#include <swath/progress.h>
#include <swath/surface/dem_grid.h>

#include <filesystem>
#include <span>
#include <vector>

namespace swath {

class DemSurface {
 public:
  /// Reads band 1 of the raster at `path` whole, as Float32. Throws swath::Error (FILE_READ)
  /// naming the file when it cannot be read, has no SRS or no geotransform, has a rotated
  /// geotransform, or an SRS that is neither geographic nor projected.
  static DemSurface fromFile(const std::filesystem::path& path,
                             const Progress& progress = Progress::quiet());

  /// A DEM already in memory (row-major, top row first). Throws swath::Error (INVALID_USE)
  /// when the sizes disagree or the geotransform is rotated or singular.
  DemSurface(DemGrid grid, std::vector<float> heightsM, std::filesystem::path source = {});

  const DemGrid& grid() const { return grid_; }
  std::span<const float> heights() const { return heights_; }
  /// The file it was read from ("" when built in memory), for messages.
  const std::filesystem::path& source() const { return source_; }

  /// Height at map point (x, y): bilinear between the four surrounding pixel centres, the
  /// nearest edge pixels' within the outer half pixel of the raster; NaN outside the raster or
  /// where a pixel needed is nodata.
  double heightAt(double x, double y) const;
  /// The same at raster position (line, sample), in pixels from the top-left corner (the
  /// centre of the top-left pixel is (0.5, 0.5)).
  double heightAtPixel(double line, double sample) const;

  /// Lowest and highest finite heights; both NaN when the DEM has none.
  double minHeightM() const { return minHeightM_; }
  double maxHeightM() const { return maxHeightM_; }

 private:
  DemGrid grid_;
  std::vector<float> heights_;
  std::filesystem::path source_;
  GeoTransformInverse inverse_;
  double minHeightM_;
  double maxHeightM_;
};

}  // namespace swath
