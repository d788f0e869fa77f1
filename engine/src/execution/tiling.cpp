#include <swath/error.h>
#include <swath/execution/tiling.h>

#include <algorithm>
#include <string>

namespace swath {

TileGrid::TileGrid(int width, int height, int tileWidth, int tileHeight)
    : width_(width), height_(height), tileWidth_(tileWidth), tileHeight_(tileHeight) {
  if (width <= 0 || height <= 0 || tileWidth <= 0 || tileHeight <= 0) {
    throw Error(Error::INVALID_USE,
                "raster and tile sizes must be positive, got raster " + std::to_string(width) +
                    " x " + std::to_string(height) + " and tile " + std::to_string(tileWidth) +
                    " x " + std::to_string(tileHeight) + ".",
                "TileGrid");
  }
  tilesAcross_ = (width + tileWidth - 1) / tileWidth;
  tilesDown_ = (height + tileHeight - 1) / tileHeight;
}

Tile TileGrid::tile(std::size_t index) const {
  const int row = static_cast<int>(index / static_cast<std::size_t>(tilesAcross_));
  const int col = static_cast<int>(index % static_cast<std::size_t>(tilesAcross_));
  Tile t;
  t.index = index;
  t.x0 = col * tileWidth_;
  t.y0 = row * tileHeight_;
  t.width = std::min(tileWidth_, width_ - t.x0);
  t.height = std::min(tileHeight_, height_ - t.y0);
  return t;
}

}  // namespace swath
