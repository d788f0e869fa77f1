#pragma once
/// Cutting a raster into tiles and running a kernel on each under the Executor. Tiles follow the
/// raster's block size when there is one (GDAL reads and writes whole blocks), and each worker
/// thread keeps one scratch object of SoA buffers that it reuses from tile to tile.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>

#include <cstddef>
#include <oneapi/tbb/enumerable_thread_specific.h>

namespace swath {

struct Tile {
  std::size_t index = 0;  ///< row-major among the grid's tiles
  int x0 = 0;             ///< first column (sample) of the tile
  int y0 = 0;             ///< first row (line) of the tile
  int width = 0;
  int height = 0;

  std::size_t pixelCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
};

class TileGrid {
 public:
  /// A raster of `width` x `height` pixels cut into tiles of `tileWidth` x `tileHeight`; the
  /// last column and row of tiles are cut short. Throws swath::Error on a non-positive size.
  TileGrid(int width, int height, int tileWidth, int tileHeight);

  int width() const { return width_; }
  int height() const { return height_; }
  int tileWidth() const { return tileWidth_; }
  int tileHeight() const { return tileHeight_; }
  int tilesAcross() const { return tilesAcross_; }
  int tilesDown() const { return tilesDown_; }
  std::size_t tileCount() const {
    return static_cast<std::size_t>(tilesAcross_) * static_cast<std::size_t>(tilesDown_);
  }
  Tile tile(std::size_t index) const;

 private:
  int width_, height_, tileWidth_, tileHeight_, tilesAcross_, tilesDown_;
};

/// Runs `body(const Tile&, Scratch&) -> BatchSummary` on every tile, in parallel, each thread
/// with its own Scratch (default-constructed once per thread, then reused). The summary's
/// indices are the body's business (e.g. line * width + sample of the whole raster).
template <class Scratch, class Body>
BatchSummary forEachTile(Executor& executor, const TileGrid& grid, Body&& body) {
  tbb::enumerable_thread_specific<Scratch> scratch;
  // A tile is already thousands of points: hand out the tile list one tile at a time.
  return executor.summarise(grid.tileCount(), 1, [&](std::size_t begin, std::size_t end) {
    Scratch& mine = scratch.local();
    BatchSummary s;
    for (std::size_t t = begin; t < end; ++t) s.merge(body(grid.tile(t), mine));
    return s;
  });
}

}  // namespace swath
