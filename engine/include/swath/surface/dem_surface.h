#pragma once
/// A DEM for random access: the height at any map point, by bilinear interpolation between
/// pixel centres. The pipelines that need heights off the DEM's own pixel centres (ray-DEM
/// intersection, orthoimages, rendering the synthetic scene) read them here; dem2image, which
/// visits the DEM's pixel centres themselves, reads the DEM by blocks instead.
///
/// Two kinds. A DEM built from heights in memory holds them whole. A DEM read from a file
/// holds only its description and (unless opened DemOpening::heightsOnly) its range of heights
/// and slopes: each thread that asks for heights keeps the last few tiles it needed (kTileSize
/// pixels square, with one pixel of overlap so that a bilinear cell never straddles two), read
/// through its own GDAL dataset and so through GDAL's block cache. Memory is a few megabytes a
/// thread plus that cache, whatever the DEM's size.
///
/// Heights are metres above the DEM SRS's own ellipsoid or sphere. Nodata pixels, and any
/// non-finite height, are NaN: a height that needs one of them is NaN.
///
/// Threads: const member functions may be called from any number of threads at once. A
/// Sampler belongs to the thread that made it.

#include <swath/progress.h>
#include <swath/raster.h>
#include <swath/surface/dem_grid.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace swath {

/// What DemSurface::fromFile reads at open, besides the DEM's description.
enum class DemOpening {
  /// One pass over every height for the range of heights and the slopes (minHeightM to
  /// nodataNear), which a ray-DEM intersection bounds its search with; it also proves every
  /// block readable before any output is made.
  statistics,
  /// Nothing more: heights are read only as they are asked for, and the statistics' accessors
  /// throw swath::Error (INVALID_USE). For a reader of heights that needs no bounds (ortho):
  /// the DEM is then decoded once, not twice.
  heightsOnly,
};

class DemSurface {
 public:
  /// Side of the tiles a file-backed DEM is read in, pixels (each tile holds one more row and
  /// column, its neighbours' first).
  static constexpr int kTileSize = 256;
  /// Tiles each thread keeps of a file-backed DEM (264 KB each, 17 MB a thread): enough for
  /// the tiles that a DEM intersection's chunk of rays steps through together, a strip of the
  /// DEM across the image's width (with 16 a CTX image's chunks evicted tiles at every step).
  static constexpr int kTilesPerThread = 64;
  /// Side of the blocks whose steepest neighbour step is kept (neighbourStepNearM), pixels.
  static constexpr int kStepBlockSize = 64;

  /// Opens band 1 of the raster at `path` and, with DemOpening::statistics, reads it through
  /// once, by bands of rows, for its range of heights (which also proves every block
  /// readable); heights are then read again, by tiles, as they are asked for. Throws
  /// swath::Error (FILE_READ) naming the file when it cannot be read, has no SRS or no
  /// geotransform, has a rotated geotransform, or an SRS that is neither geographic nor
  /// projected; later reads that fail (the file changed or went away) throw the same, from
  /// whichever call needed them.
  static DemSurface fromFile(const std::filesystem::path& path,
                             const Progress& progress = Progress::quiet(),
                             DemOpening opening = DemOpening::statistics);

  /// A DEM already in memory (row-major, top row first). Throws swath::Error (INVALID_USE)
  /// when the sizes disagree or the geotransform is rotated or singular.
  DemSurface(DemGrid grid, std::vector<float> heightsM, std::filesystem::path source = {});
  ~DemSurface();
  DemSurface(DemSurface&&) noexcept;
  DemSurface& operator=(DemSurface&&) noexcept;

  const DemGrid& grid() const { return grid_; }
  /// The file it was read from ("" when built in memory), for messages.
  const std::filesystem::path& source() const { return source_; }
  /// Whether every height is held (built in memory) rather than read by tiles (from a file).
  bool inMemory() const { return tiles_ == nullptr; }
  /// Every height, row-major: only a DEM built in memory has them all at hand; a file-backed
  /// one throws swath::Error (INVALID_USE). readHeights serves both.
  std::span<const float> heights() const;
  /// The heights of `window` (which must lie inside the raster) into `out` (row-major,
  /// window.pixelCount() values), nodata as NaN. Throws swath::Error (INVALID_USE) on a window
  /// outside the raster or a wrong size, (FILE_READ) when the file cannot be read.
  void readHeights(const RasterWindow& window, std::span<float> out) const;

  /// Height at map point (x, y): bilinear between the four surrounding pixel centres, the
  /// nearest edge pixels' within the outer half pixel of the raster; NaN outside the raster or
  /// where a pixel needed is nodata.
  double heightAt(double x, double y) const;
  /// The same at raster position (line, sample), in pixels from the top-left corner (the
  /// centre of the top-left pixel is (0.5, 0.5)).
  double heightAtPixel(double line, double sample) const;

  /// Whether the statistics below are at hand: false only for a DEM opened
  /// DemOpening::heightsOnly, whose statistics' accessors throw swath::Error (INVALID_USE).
  bool hasStatistics() const { return hasStatistics_; }
  /// Lowest and highest finite heights; both NaN when the DEM has none.
  double minHeightM() const { return requireStatistics(minHeightM_); }
  double maxHeightM() const { return requireStatistics(maxHeightM_); }
  /// The largest height difference between two finite neighbouring pixels, across or down
  /// (metres; 0 for a flat DEM): with the pixel size, a bound on the bilinear surface's slope.
  double largestNeighbourStepM() const { return requireStatistics(largestNeighbourStepM_); }
  /// The same bound near raster position (line, sample): the largest step between finite
  /// neighbours of which one lies within kStepBlockSize pixels of it (across or down), never
  /// more than largestNeighbourStepM. That figure itself off the raster or for NaN. One cliff
  /// in a DEM then slows only the rays that pass near it.
  double neighbourStepNearM(double line, double sample) const;
  /// Whether a pixel within kStepBlockSize pixels of raster position (line, sample), on the
  /// raster, is nodata; true off the raster. The neighbourhood's part beyond the raster's edge
  /// is not looked at: whether it is reached is the caller's to check.
  bool nodataNear(double line, double sample) const;

  class Sampler;
  /// The calling thread's handle on the heights, for loops over many points: the same values
  /// as heightAt, without finding the thread's tiles again at every call.
  Sampler sampler() const;

 private:
  struct Tiles;
  struct TileCache;
  DemSurface(DemGrid grid, std::filesystem::path source, std::unique_ptr<Tiles> tiles);
  struct HeightStatistics;
  void takeStatistics(HeightStatistics& statistics);
  double requireStatistics(double value) const {
    if (!hasStatistics_) throwNoStatistics();
    return value;
  }
  [[noreturn]] void throwNoStatistics() const;

  DemGrid grid_;
  std::vector<float> heights_;  // in memory only
  std::filesystem::path source_;
  std::unique_ptr<Tiles> tiles_;  // file-backed only
  GeoTransformInverse inverse_;
  double minHeightM_ = std::numeric_limits<double>::quiet_NaN();
  double maxHeightM_ = std::numeric_limits<double>::quiet_NaN();
  double largestNeighbourStepM_ = 0.0;
  bool hasStatistics_ = false;
  // Per block of kStepBlockSize pixels, row-major: the largest step of any pair with a pixel
  // in the block or in one of its eight neighbours.
  std::vector<float> nearSteps_;
  // Per block, the same neighbourhood: 1 where one of its pixels is nodata.
  std::vector<std::uint8_t> nodataNear_;
  int stepBlocksAcross_ = 0;
  int stepBlocksDown_ = 0;
};

class DemSurface::Sampler {
 public:
  double heightAt(double x, double y);
  double heightAtPixel(double line, double sample);

 private:
  friend class DemSurface;
  Sampler(const DemSurface& dem, TileCache* cache) : dem_(&dem), cache_(cache) {}
  const DemSurface* dem_;
  TileCache* cache_;  // nullptr for a DEM in memory
};

}  // namespace swath
