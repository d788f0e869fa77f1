#include <swath/surface/dem_surface.h>

#include <swath/error.h>

#include <oneapi/tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace swath {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool rotated(const GeoTransform& gt) { return gt.rowRotation != 0.0 || gt.columnRotation != 0.0; }

// The first read goes a band of rows at a time, so that a progress bar can move on a large DEM;
// a band holds at most this many pixels, so that a very wide DEM does not need a wide buffer.
constexpr int kRowsPerRead = 256;
constexpr std::size_t kPixelsPerRead = std::size_t{1} << 22;

/// Nodata and every non-finite height become NaN. GDAL compares a Float32 band's nodata after
/// conversion to the band's type; so does this.
void nodataToNaN(std::span<float> heights, std::optional<float> nodata) {
  // Branch-free, the nodata test out of the loop, so that it vectorises: |h| <= the largest
  // float is false for infinities and NaN alike, and h == NaN (no nodata) for every h.
  const float nd = nodata ? *nodata : std::numeric_limits<float>::quiet_NaN();
  constexpr float kLargest = std::numeric_limits<float>::max();
  constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
  float* const h = heights.data();
  for (std::size_t i = 0; i < heights.size(); ++i) {
    h[i] = std::abs(h[i]) <= kLargest && h[i] != nd ? h[i] : kNaNf;
  }
}

// a + f (b - a), leaving out a term whose weight is zero: at a pixel centre the height is the
// pixel's own, even when its neighbour is nodata.
double lerp(double a, double b, double f) {
  if (f == 0.0) return a;
  if (f == 1.0) return b;
  return a + f * (b - a);
}

/// The four pixel centres around a raster position and its weights between them.
struct Cell {
  int i0, j0, i1, j1;
  double fu, fv;
};

/// False outside the raster (and for NaN input, which fails both comparisons).
bool cellAt(int width, int height, double line, double sample, Cell& c) {
  if (!(line >= 0.0 && line <= height && sample >= 0.0 && sample <= width)) return false;
  // Position among pixel centres, clamped to the outermost centres within the border half pixel.
  const double u = std::clamp(sample - 0.5, 0.0, static_cast<double>(width - 1));
  const double v = std::clamp(line - 0.5, 0.0, static_cast<double>(height - 1));
  c.i0 = std::min(static_cast<int>(u), std::max(width - 2, 0));
  c.j0 = std::min(static_cast<int>(v), std::max(height - 2, 0));
  c.i1 = std::min(c.i0 + 1, width - 1);
  c.j1 = std::min(c.j0 + 1, height - 1);
  c.fu = u - c.i0;
  c.fv = v - c.j0;
  return true;
}

/// Bilinear in cell c, whose first corner (i0, j0) is at `corner`, the others `across` and
/// `down` heights from it (0 where the cell is one pixel wide or high, at the raster's edge).
double interpolate(const Cell& c, const float* corner, std::size_t across, std::size_t down) {
  const double top = lerp(corner[0], corner[across], c.fu);
  if (c.fv == 0.0) return top;
  return lerp(top, lerp(corner[down], corner[down + across], c.fu), c.fv);
}

void checkWindow(const DemGrid& grid, const RasterWindow& w, std::size_t outSize) {
  if (w.x0 < 0 || w.y0 < 0 || w.width < 1 || w.height < 1 || w.x0 > grid.width - w.width ||
      w.y0 > grid.height - w.height || outSize != w.pixelCount()) {
    throw Error(Error::INVALID_USE,
                "a window of " + std::to_string(w.width) + " x " + std::to_string(w.height) +
                    " pixels at (" + std::to_string(w.x0) + ", " + std::to_string(w.y0) +
                    ") into " + std::to_string(outSize) + " values does not fit a DEM of " +
                    std::to_string(grid.width) + " x " + std::to_string(grid.height) + " pixels",
                "DemSurface::readHeights");
  }
}

}  // namespace

/// The range of heights and the largest height difference between neighbouring pixels (across
/// or down, both finite), over the whole DEM and per block, gathered a band of rows at a time.
struct DemSurface::HeightStatistics {
  int width;
  int blocksAcross;
  int blocksDown;
  int row = 0;  // of the raster, the next to come
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -std::numeric_limits<double>::infinity();
  double largestStep = 0.0;
  // A step counts for the blocks of both its pixels; doubles while gathering, rounded up to
  // floats once at the end (rounding is monotone, so the largest rounds to the largest).
  std::vector<double> blockSteps;
  std::vector<std::uint8_t> blockHasNodata;
  std::vector<float> previousRow;

  HeightStatistics(int w, int h)
      : width(w),
        blocksAcross((w + kStepBlockSize - 1) / kStepBlockSize),
        blocksDown((h + kStepBlockSize - 1) / kStepBlockSize),
        blockSteps(static_cast<std::size_t>(blocksAcross) * static_cast<std::size_t>(blocksDown),
                   0.0),
        blockHasNodata(blockSteps.size(), 0) {}

  /// The larger of m and d, a NaN d counting for nothing (a step with a nodata pixel): one
  /// maxsd, so that the loops below vectorise.
  static double maxOf(double m, double d) { return d > m ? d : m; }

  /// Block by block along each row: the largest step across (pairs within the block, and the
  /// pair over its left edge, which counts for both blocks) and down (for the block and the one
  /// above), then one update of each block's figure.
  void add(std::span<const float> rows) {
    const auto w = static_cast<std::size_t>(width);
    const auto across = static_cast<std::size_t>(blocksAcross);
    for (std::size_t start = 0; start < rows.size(); start += w, ++row) {
      const float* here = rows.data() + start;
      const bool down = !previousRow.empty();
      const std::size_t blockRow = static_cast<std::size_t>(row / kStepBlockSize) * across;
      const std::size_t blockRowAbove =
          down ? static_cast<std::size_t>((row - 1) / kStepBlockSize) * across : blockRow;
      for (std::size_t b0 = 0, k = 0; b0 < w; b0 += kStepBlockSize, ++k) {
        const std::size_t b1 = std::min(w, b0 + kStepBlockSize);
        double acrossMax = 0.0, downMax = 0.0, low = lowest, high = highest;
        bool hole = false;
        for (std::size_t i = std::max<std::size_t>(b0, 1); i < b1; ++i) {
          acrossMax = maxOf(acrossMax, std::abs(static_cast<double>(here[i]) - here[i - 1]));
        }
        if (down) {
          for (std::size_t i = b0; i < b1; ++i) {
            downMax = maxOf(downMax, std::abs(static_cast<double>(here[i]) - previousRow[i]));
          }
        }
        for (std::size_t i = b0; i < b1; ++i) {
          const double h = here[i];
          hole |= std::isnan(h);
          low = h < low ? h : low;
          high = h > high ? h : high;
        }
        lowest = low;
        highest = high;
        if (hole) blockHasNodata[blockRow + k] = 1;
        double& steps = blockSteps[blockRow + k];
        steps = maxOf(maxOf(steps, acrossMax), downMax);
        if (down) blockSteps[blockRowAbove + k] = maxOf(blockSteps[blockRowAbove + k], downMax);
        largestStep = maxOf(maxOf(largestStep, acrossMax), downMax);
        if (b0 > 0) {
          const double edge = std::abs(static_cast<double>(here[b0]) - here[b0 - 1]);
          blockSteps[blockRow + k - 1] = maxOf(blockSteps[blockRow + k - 1], edge);
        }
      }
      previousRow.assign(here, here + w);
    }
  }
  bool any() const { return lowest <= highest; }

  /// Each block's figure becomes the largest of its own and its eight neighbours'.
  template <class T>
  std::vector<T> dilated(const std::vector<T>& perBlock) const {
    std::vector<T> out(perBlock.size(), T{0});
    for (int by = 0; by < blocksDown; ++by) {
      for (int bx = 0; bx < blocksAcross; ++bx) {
        T m{0};
        for (int y = std::max(0, by - 1); y <= std::min(blocksDown - 1, by + 1); ++y) {
          for (int x = std::max(0, bx - 1); x <= std::min(blocksAcross - 1, bx + 1); ++x) {
            m = std::max(m, perBlock[static_cast<std::size_t>(y) * blocksAcross + x]);
          }
        }
        out[static_cast<std::size_t>(by) * blocksAcross + bx] = m;
      }
    }
    return out;
  }
};

/// One thread's tiles of a file-backed DEM, and its own handle on the file.
struct DemSurface::TileCache {
  struct Slot {
    long key = -1;
    int x0 = 0;
    int y0 = 0;
    int width = 0;
    std::vector<float> values;
    std::uint64_t lastUse = 0;
  };
  std::optional<RasterReader> reader;
  std::array<Slot, kTilesPerThread> slots;
  /// The slot holding each tile of the DEM (by key), -1 where none: a look-up costs no scan
  /// of the slots. Made at the first miss; 4 bytes a tile.
  std::vector<int> slotOfTile;
  int current = -1;  // the slot used last: consecutive points mostly fall in one tile
  std::uint64_t clock = 0;
};

/// What a file-backed DEM keeps instead of its heights.
struct DemSurface::Tiles {
  std::filesystem::path path;
  std::optional<float> nodata;
  int width = 0;
  int height = 0;
  long tilesAcross = 0;
  long tileCount = 0;
  tbb::enumerable_thread_specific<TileCache> caches;

  RasterReader& readerOf(TileCache& cache) const {
    if (!cache.reader) {
      RasterReader reader(path);
      if (reader.width() != width || reader.height() != height) {
        throw Error(Error::FILE_READ,
                    "DEM " + path.string() + " changed while it was being read: it is now " +
                        std::to_string(reader.width()) + " x " + std::to_string(reader.height()) +
                        " pixels, not " + std::to_string(width) + " x " + std::to_string(height),
                    "DemSurface");
      }
      cache.reader.emplace(std::move(reader));
    }
    return *cache.reader;
  }

  void read(TileCache& cache, const RasterWindow& window, std::span<float> out) const {
    readerOf(cache).read(1, window, out);
    nodataToNaN(out, nodata);
  }

  const TileCache::Slot& tile(TileCache& cache, int tileX, int tileY) const {
    const long key = static_cast<long>(tileY) * tilesAcross + tileX;
    ++cache.clock;
    if (cache.current >= 0 && cache.slots[cache.current].key == key) {
      cache.slots[cache.current].lastUse = cache.clock;
      return cache.slots[cache.current];
    }
    return otherTile(cache, key, tileX, tileY);
  }

  /// tile() for a tile other than the last one used: out of line, so that the common case
  /// stays a few instructions.
  [[gnu::noinline]] const TileCache::Slot& otherTile(TileCache& cache, long key, int tileX,
                                                     int tileY) const {
    if (cache.slotOfTile.empty()) cache.slotOfTile.assign(static_cast<std::size_t>(tileCount), -1);
    const int held = cache.slotOfTile[static_cast<std::size_t>(key)];
    if (held >= 0) {
      cache.slots[held].lastUse = cache.clock;
      cache.current = held;
      return cache.slots[held];
    }
    int oldest = 0;
    for (int k = 1; k < kTilesPerThread; ++k) {
      if (cache.slots[k].lastUse < cache.slots[oldest].lastUse) oldest = k;
    }
    TileCache::Slot& slot = cache.slots[oldest];
    if (slot.key >= 0) cache.slotOfTile[static_cast<std::size_t>(slot.key)] = -1;
    slot.key = -1;  // until the read succeeds
    slot.x0 = tileX * kTileSize;
    slot.y0 = tileY * kTileSize;
    slot.width = std::min(kTileSize + 1, width - slot.x0);
    const int rows = std::min(kTileSize + 1, height - slot.y0);
    slot.values.resize(static_cast<std::size_t>(slot.width) * static_cast<std::size_t>(rows));
    read(cache, RasterWindow{slot.x0, slot.y0, slot.width, rows}, slot.values);
    slot.key = key;
    cache.slotOfTile[static_cast<std::size_t>(key)] = oldest;
    slot.lastUse = cache.clock;
    cache.current = oldest;
    return slot;
  }
};

DemSurface DemSurface::fromFile(const std::filesystem::path& path, const Progress& progress,
                                DemOpening opening) {
  constexpr const char* kFunction = "DemSurface::fromFile";
  RasterReader reader(path, SrsRequirement::required);
  const std::string name = path.string();
  if (!reader.hasGeoTransform()) {
    throw Error(Error::FILE_READ, "DEM " + name + " has no geotransform", kFunction);
  }
  if (rotated(reader.geoTransform())) {
    throw Error(Error::FILE_READ, "DEM " + name + " has a rotated geotransform, which swath does not support", kFunction);
  }
  const SrsKind kind = reader.srs().kind;
  if (kind != SrsKind::geographic && kind != SrsKind::projected) {
    throw Error(Error::FILE_READ,
                "DEM " + name + " has an SRS that is neither geographic nor projected (" +
                    reader.srs().name + ")",
                kFunction);
  }
  DemGrid grid{reader.width(), reader.height(), reader.geoTransform(), reader.srs()};
  auto tiles = std::make_unique<Tiles>();
  tiles->path = path;
  if (const std::optional<double> nodata = reader.nodata(1)) {
    tiles->nodata = static_cast<float>(*nodata);
  }
  tiles->width = grid.width;
  tiles->height = grid.height;
  tiles->tilesAcross = (grid.width + kTileSize - 1) / kTileSize;
  tiles->tileCount = tiles->tilesAcross * ((grid.height + kTileSize - 1) / kTileSize);

  if (opening == DemOpening::heightsOnly) {
    return DemSurface(std::move(grid), path, std::move(tiles));
  }
  // The range of heights and the steepest step, which the ray-DEM intersection brackets and
  // paces its rays with.
  const int rowsPerRead = static_cast<int>(std::clamp<std::size_t>(
      kPixelsPerRead / static_cast<std::size_t>(grid.width), 1, kRowsPerRead));
  std::vector<float> rows;
  HeightStatistics statistics(grid.width, grid.height);
  for (int y0 = 0; y0 < grid.height; y0 += rowsPerRead) {
    const RasterWindow window{0, y0, grid.width, std::min(rowsPerRead, grid.height - y0)};
    rows.resize(window.pixelCount());
    reader.read(1, window, std::span<float>(rows));
    nodataToNaN(rows, tiles->nodata);
    statistics.add(rows);
    if (!progress(static_cast<double>(window.y0 + window.height) / grid.height, "reading DEM")) {
      throw Error(Error::FILE_READ, "reading DEM " + name + " was cancelled", kFunction);
    }
  }
  DemSurface dem(std::move(grid), path, std::move(tiles));
  dem.takeStatistics(statistics);
  return dem;
}

DemSurface::DemSurface(DemGrid grid, std::filesystem::path source, std::unique_ptr<Tiles> tiles)
    : grid_(std::move(grid)),
      source_(std::move(source)),
      tiles_(std::move(tiles)),
      inverse_(invertGeoTransform(grid_.geoTransform)) {}

void DemSurface::takeStatistics(HeightStatistics& statistics) {
  const bool any = statistics.any();
  minHeightM_ = any ? statistics.lowest : kNaN;
  maxHeightM_ = any ? statistics.highest : kNaN;
  largestNeighbourStepM_ = statistics.largestStep;
  const std::vector<double> near = statistics.dilated(statistics.blockSteps);
  nearSteps_.resize(near.size());
  // Rounded up to floats, so that a block's figure is never below its steps (a block with
  // none keeps 0).
  std::transform(near.begin(), near.end(), nearSteps_.begin(), [](double d) {
    return d > 0.0 ? std::nextafter(static_cast<float>(d), std::numeric_limits<float>::infinity())
                   : 0.0f;
  });
  nodataNear_ = statistics.dilated(statistics.blockHasNodata);
  stepBlocksAcross_ = statistics.blocksAcross;
  stepBlocksDown_ = statistics.blocksDown;
  hasStatistics_ = true;
}

void DemSurface::throwNoStatistics() const {
  throw Error(Error::INVALID_USE,
              "DEM " + source_.string() +
                  " was opened for its heights only: its range of heights and slopes were not "
                  "read",
              "DemSurface");
}

double DemSurface::neighbourStepNearM(double line, double sample) const {
  if (!hasStatistics_) throwNoStatistics();
  if (!(line >= 0.0 && line < grid_.height && sample >= 0.0 && sample < grid_.width)) {
    return largestNeighbourStepM_;
  }
  const auto bx = static_cast<std::size_t>(sample) / kStepBlockSize;
  const auto by = static_cast<std::size_t>(line) / kStepBlockSize;
  // The float rounded up may pass the double figure by an ulp.
  return std::min(largestNeighbourStepM_,
                  static_cast<double>(nearSteps_[by * static_cast<std::size_t>(stepBlocksAcross_) + bx]));
}

bool DemSurface::nodataNear(double line, double sample) const {
  if (!hasStatistics_) throwNoStatistics();
  if (!(line >= 0.0 && line < grid_.height && sample >= 0.0 && sample < grid_.width)) {
    return true;
  }
  const auto bx = static_cast<std::size_t>(sample) / kStepBlockSize;
  const auto by = static_cast<std::size_t>(line) / kStepBlockSize;
  return nodataNear_[by * static_cast<std::size_t>(stepBlocksAcross_) + bx] != 0;
}

DemSurface::DemSurface(DemGrid grid, std::vector<float> heightsM, std::filesystem::path source)
    : grid_(std::move(grid)),
      heights_(std::move(heightsM)),
      source_(std::move(source)) {
  constexpr const char* kFunction = "DemSurface::DemSurface";
  if (grid_.width < 1 || grid_.height < 1 || heights_.size() != grid_.pixelCount()) {
    throw Error(Error::INVALID_USE,
                "a DEM of " + std::to_string(grid_.width) + " x " + std::to_string(grid_.height) +
                    " pixels needs as many heights, not " + std::to_string(heights_.size()),
                kFunction);
  }
  if (rotated(grid_.geoTransform)) {
    throw Error(Error::INVALID_USE, "a DEM with a rotated geotransform is not supported", kFunction);
  }
  inverse_ = invertGeoTransform(grid_.geoTransform);
  nodataToNaN(heights_, std::nullopt);
  HeightStatistics statistics(grid_.width, grid_.height);
  statistics.add(heights_);
  takeStatistics(statistics);
}

DemSurface::~DemSurface() = default;
DemSurface::DemSurface(DemSurface&&) noexcept = default;
DemSurface& DemSurface::operator=(DemSurface&&) noexcept = default;

std::span<const float> DemSurface::heights() const {
  if (tiles_) {
    throw Error(Error::INVALID_USE,
                "DEM " + source_.string() +
                    " is read by tiles, not held whole: read its heights with readHeights",
                "DemSurface::heights");
  }
  return heights_;
}

void DemSurface::readHeights(const RasterWindow& window, std::span<float> out) const {
  checkWindow(grid_, window, out.size());
  if (tiles_) {
    tiles_->read(tiles_->caches.local(), window, out);
    return;
  }
  const auto width = static_cast<std::size_t>(grid_.width);
  for (int r = 0; r < window.height; ++r) {
    const auto from = heights_.begin() + static_cast<std::ptrdiff_t>(
                                             (window.y0 + r) * width + window.x0);
    std::copy(from, from + window.width,
              out.begin() + static_cast<std::ptrdiff_t>(r) * window.width);
  }
}

DemSurface::Sampler DemSurface::sampler() const {
  return Sampler(*this, tiles_ ? &tiles_->caches.local() : nullptr);
}

double DemSurface::heightAt(double x, double y) const { return sampler().heightAt(x, y); }

double DemSurface::heightAtPixel(double line, double sample) const {
  return sampler().heightAtPixel(line, sample);
}

double DemSurface::Sampler::heightAt(double x, double y) {
  double line = 0.0;
  double sample = 0.0;
  pixelFromMap(dem_->inverse_, x, y, line, sample);
  return heightAtPixel(line, sample);
}

double DemSurface::Sampler::heightAtPixel(double line, double sample) {
  Cell c;
  const double u = sample - 0.5;
  const double v = line - 0.5;
  if (u >= 0.0 && v >= 0.0 && u < dem_->grid_.width - 1 && v < dem_->grid_.height - 1) {
    // Between pixel centres, as nearly every sample of a search is: cellAt's cell, without
    // its clamps.
    c.i0 = static_cast<int>(u);
    c.j0 = static_cast<int>(v);
    c.i1 = c.i0 + 1;
    c.j1 = c.j0 + 1;
    c.fu = u - c.i0;
    c.fv = v - c.j0;
  } else if (!cellAt(dem_->grid_.width, dem_->grid_.height, line, sample, c)) {
    return kNaN;
  }
  // The cell's first corner: one address computed, not four.
  const float* corner;
  std::size_t rowStep;
  if (!cache_) {
    rowStep = static_cast<std::size_t>(dem_->grid_.width);
    corner = dem_->heights_.data() + static_cast<std::size_t>(c.j0) * rowStep +
             static_cast<std::size_t>(c.i0);
  } else {
    // i1 <= i0 + 1 and j1 <= j0 + 1: the tile of (i0, j0), with its extra row and column,
    // holds all four. The indices are not negative: unsigned division is a shift.
    const auto tileOf = [](int i) {
      return static_cast<int>(static_cast<unsigned>(i) / kTileSize);
    };
    const TileCache::Slot& t = dem_->tiles_->tile(*cache_, tileOf(c.i0), tileOf(c.j0));
    rowStep = static_cast<std::size_t>(t.width);
    corner = t.values.data() + static_cast<std::size_t>(c.j0 - t.y0) * rowStep +
             static_cast<std::size_t>(c.i0 - t.x0);
  }
  return interpolate(c, corner, static_cast<std::size_t>(c.i1 - c.i0),
                     static_cast<std::size_t>(c.j1 - c.j0) * rowStep);
}

}  // namespace swath
