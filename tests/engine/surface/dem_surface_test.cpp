// DemSurface: bilinear heights between pixel centres (exact on planes), the pixel's own height
// at its centre even beside nodata, NaN outside and across nodata, and a GeoTIFF read back with
// its nodata as NaN, read by tiles to the same values as the DEM whole in memory, from any
// number of threads; unreadable and unreferenced DEMs, and a file that goes away, are named.

#include <swath/error.h>
#include <swath/raster.h>
#include <swath/surface/dem_surface.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <cmath>
#include <functional>
#include <random>
#include <thread>
#include <utility>
#include <filesystem>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir() {
  static const fs::path dir = test::freshTestDir("dem_surface");
  return dir;
}

/// A 6 x 4 grid of 10 m pixels in the Mars equirectangular SRS, top-left corner at (1000, 2000).
DemGrid smallGrid() {
  return DemGrid{6, 4, GeoTransform{1000.0, 10.0, 0.0, 2000.0, 0.0, -10.0},
                 Srs::fromUserInput("IAU_2015:49910")};
}

/// h = 3 + 2 sample - 5 line at pixel centres (sample, line in pixels).
std::vector<float> planeHeights(const DemGrid& g) {
  std::vector<float> h;
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) h.push_back(static_cast<float>(3.0 + 2.0 * (i + 0.5) - 5.0 * (j + 0.5)));
  }
  return h;
}

TEST(DemSurface, BilinearIsExactOnAPlaneAndClampsInTheBorderHalfPixel) {
  const DemSurface dem(smallGrid(), planeHeights(smallGrid()));
  for (double line : {0.5, 0.9, 1.5, 2.25, 3.5}) {
    for (double sample : {0.5, 1.0, 2.75, 4.1, 5.5}) {
      EXPECT_NEAR(dem.heightAtPixel(line, sample), 3.0 + 2.0 * sample - 5.0 * line, 1e-12)
          << line << " " << sample;
    }
  }
  // Map coordinates: x = 1000 + 10 sample, y = 2000 - 10 line.
  EXPECT_NEAR(dem.heightAt(1027.5, 1985.0), 3.0 + 2.0 * 2.75 - 5.0 * 1.5, 1e-12);
  // Within the outer half pixel the edge centres' values hold along that axis.
  EXPECT_NEAR(dem.heightAtPixel(0.2, 2.0), 3.0 + 4.0 - 2.5, 1e-12);
  EXPECT_NEAR(dem.heightAtPixel(2.0, 5.9), 3.0 + 11.0 - 10.0, 1e-12);
  EXPECT_NEAR(dem.heightAtPixel(4.0, 6.0), 3.0 + 11.0 - 17.5, 1e-12);
  EXPECT_EQ(dem.minHeightM(), 3.0 + 1.0 - 17.5);
  EXPECT_EQ(dem.maxHeightM(), 3.0 + 11.0 - 2.5);
  // Neighbours differ by 2 across and 5 down.
  EXPECT_EQ(dem.largestNeighbourStepM(), 5.0);
}

TEST(DemSurface, OutsideTheRasterAndAcrossNodataIsNaN) {
  std::vector<float> h = planeHeights(smallGrid());
  h[1 * 6 + 2] = NAN;  // pixel (line 1, sample 2)
  const DemSurface dem(smallGrid(), h);
  EXPECT_TRUE(std::isnan(dem.heightAtPixel(-0.01, 2.0)));
  EXPECT_TRUE(std::isnan(dem.heightAtPixel(1.0, 6.01)));
  EXPECT_TRUE(std::isnan(dem.heightAtPixel(NAN, 1.0)));
  EXPECT_TRUE(std::isnan(dem.heightAt(999.0, 1990.0)));
  // Every position whose four pixels include the nodata one.
  EXPECT_TRUE(std::isnan(dem.heightAtPixel(1.2, 2.2)));
  EXPECT_TRUE(std::isnan(dem.heightAtPixel(2.0, 3.0)));
  // The neighbours' own centres keep their heights, and so do the lines between them.
  EXPECT_NEAR(dem.heightAtPixel(1.5, 3.5), 3.0 + 7.0 - 7.5, 1e-12);
  EXPECT_NEAR(dem.heightAtPixel(0.5, 2.5), 3.0 + 5.0 - 2.5, 1e-12);
  EXPECT_NEAR(dem.heightAtPixel(2.5, 2.0), 3.0 + 4.0 - 12.5, 1e-12);
}

TEST(DemSurface, ReadsAGeoTiffWithItsNodataAsNaN) {
  const DemGrid grid = smallGrid();
  const std::vector<float> plane = planeHeights(grid);
  std::vector<double> h(plane.begin(), plane.end());
  h[7] = -32768.0;
  const fs::path path = scratchDir() / "plane.tif";
  {
    RasterSpec spec{grid.width, grid.height, grid.geoTransform, grid.srs, {"height"}, BandType::float32, -32768.0, {}};
    RasterWriter w(path, spec);
    w.write(1, RasterWindow{0, 0, grid.width, grid.height}, std::span<const double>(h));
    w.commit();
  }
  const DemSurface dem = DemSurface::fromFile(path);
  EXPECT_EQ(dem.source(), path);
  EXPECT_EQ(dem.grid().width, 6);
  EXPECT_EQ(dem.grid().geoTransform.originY, 2000.0);
  EXPECT_FALSE(dem.inMemory());
  std::vector<float> back(grid.pixelCount());
  dem.readHeights(RasterWindow{0, 0, grid.width, grid.height}, back);
  EXPECT_TRUE(std::isnan(back[7]));
  EXPECT_EQ(back[8], static_cast<float>(h[8]));
  EXPECT_NEAR(dem.heightAtPixel(3.0, 4.0), 3.0 + 8.0 - 15.0, 1e-5);
}

/// A DEM several tiles across and down, of heights that change at every pixel, with a few
/// nodata pixels and one at a tile's corner: written as a GeoTIFF, and the same in memory.
struct TiledDem {
  DemGrid grid;
  std::vector<float> heights;
  fs::path path;
};

TiledDem writeTiledDem(const std::string& name, int width, int height) {
  TiledDem d{DemGrid{width, height, GeoTransform{-5000.0, 20.0, 0.0, 8000.0, 0.0, -20.0},
                     Srs::fromUserInput("IAU_2015:49910")},
             {}, scratchDir() / name};
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-3.0f, 3.0f);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      d.heights.push_back(100.0f * std::sin(0.05f * static_cast<float>(i)) + 0.7f * j + noise(random));
    }
  }
  const int t = DemSurface::kTileSize;
  for (const auto& [j, i] : {std::pair{3, 5}, {t, t}, {t - 1, 2 * t}, {height - 1, width - 1}}) {
    d.heights[static_cast<std::size_t>(j) * width + i] = -32768.0f;
  }
  RasterSpec spec{width, height, d.grid.geoTransform, d.grid.srs, {"height"}, BandType::float32,
                  -32768.0, {"TILED=YES", "BLOCKXSIZE=128", "BLOCKYSIZE=64"}};
  RasterWriter w(d.path, spec);
  w.write(1, RasterWindow{0, 0, width, height}, std::span<const float>(d.heights));
  w.commit();
  for (float& h : d.heights) {
    if (h == -32768.0f) h = NAN;
  }
  return d;
}

/// Positions on tile edges (where a cell's pixels belong to two tiles) and at random.
std::vector<std::pair<double, double>> probePositions(const DemGrid& g) {
  std::vector<std::pair<double, double>> at;
  const double t = DemSurface::kTileSize;
  for (double edge : {t - 0.5, t, t + 0.25, t + 0.5, t + 0.75, 2 * t + 0.5}) {
    for (double other : {0.0, 0.3, 17.5, 300.2, g.width - 0.2}) {
      if (edge <= g.height) at.emplace_back(edge, std::min(other, 1.0 * g.width));
      if (edge <= g.width) at.emplace_back(std::min(other, 1.0 * g.height), edge);
    }
  }
  std::mt19937 random(11);
  std::uniform_real_distribution<double> line(0.0, g.height), sample(0.0, g.width);
  for (int k = 0; k < 20000; ++k) at.emplace_back(line(random), sample(random));
  at.emplace_back(g.height, g.width);
  return at;
}

void expectSameHeight(double fromFile, double inMemory, double line, double sample) {
  if (std::isnan(inMemory)) {
    EXPECT_TRUE(std::isnan(fromFile)) << line << " " << sample;
  } else {
    EXPECT_EQ(fromFile, inMemory) << line << " " << sample;
  }
}

/// The heights of `window` read from the file and from memory: the same, NaN where nodata.
void expectSameWindow(const DemSurface& file, const DemSurface& memory,
                      const RasterWindow& window) {
  std::vector<float> a(window.pixelCount()), b(window.pixelCount());
  file.readHeights(window, a);
  memory.readHeights(window, b);
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(b[k])) {
      EXPECT_TRUE(std::isnan(a[k])) << k;
    } else {
      EXPECT_EQ(a[k], b[k]) << k;
    }
  }
}

TEST(DemSurface, AFileReadByTilesGivesTheHeightsOfTheWholeDemInMemory) {
  const TiledDem d = writeTiledDem("tiled.tif", 3 * DemSurface::kTileSize + 37, 2 * DemSurface::kTileSize + 5);
  const DemSurface file = DemSurface::fromFile(d.path);
  const DemSurface memory(d.grid, d.heights);
  EXPECT_FALSE(file.inMemory());
  EXPECT_TRUE(memory.inMemory());
  EXPECT_EQ(file.minHeightM(), memory.minHeightM());
  EXPECT_EQ(file.maxHeightM(), memory.maxHeightM());
  EXPECT_EQ(file.largestNeighbourStepM(), memory.largestNeighbourStepM());
  EXPECT_GT(memory.largestNeighbourStepM(), 5.0);
  DemSurface::Sampler heights = file.sampler();
  for (const auto& [line, sample] : probePositions(d.grid)) {
    const double expected = memory.heightAtPixel(line, sample);
    expectSameHeight(heights.heightAtPixel(line, sample), expected, line, sample);
    expectSameHeight(file.heightAtPixel(line, sample), expected, line, sample);
  }
  double x = 0.0, y = 0.0;
  mapFromPixel(d.grid.geoTransform, 300.25, 511.5, x, y);
  EXPECT_EQ(file.heightAt(x, y), memory.heightAt(x, y));

  // A window across tiles, read both ways.
  const RasterWindow window{250, 200, 300, 120};
  expectSameWindow(file, memory, window);
  std::vector<float> a(window.pixelCount());
  EXPECT_THROW(file.readHeights(RasterWindow{d.grid.width - 10, 0, 11, 1}, std::span(a).first(11)), Error);
  EXPECT_THROW(file.readHeights(window, std::span(a).first(10)), Error);
  try {
    (void)file.heights();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("tiled.tif"), std::string::npos) << e.getMessage();
  }
}

TEST(DemSurface, AFileOpenedForHeightsOnlyGivesTheSameHeightsAndNoStatistics) {
  const TiledDem d = writeTiledDem("heights_only.tif", 2 * DemSurface::kTileSize + 9,
                                   DemSurface::kTileSize + 70);
  const DemSurface file = DemSurface::fromFile(d.path, Progress::quiet(), DemOpening::heightsOnly);
  const DemSurface memory(d.grid, d.heights);
  EXPECT_FALSE(file.inMemory());
  EXPECT_FALSE(file.hasStatistics());
  EXPECT_TRUE(memory.hasStatistics());
  EXPECT_TRUE(DemSurface::fromFile(d.path).hasStatistics());
  DemSurface::Sampler heights = file.sampler();
  for (const auto& [line, sample] : probePositions(d.grid)) {
    expectSameHeight(heights.heightAtPixel(line, sample), memory.heightAtPixel(line, sample),
                     line, sample);
  }
  expectSameWindow(file, memory, RasterWindow{100, 30, 300, 250});
  // The statistics were never read: asking for them is the caller's mistake, named.
  for (const auto& ask : std::vector<std::function<double()>>{
           [&] { return file.minHeightM(); }, [&] { return file.maxHeightM(); },
           [&] { return file.largestNeighbourStepM(); },
           [&] { return file.neighbourStepNearM(10.0, 10.0); },
           [&] { return file.nodataNear(10.0, 10.0) ? 1.0 : 0.0; }}) {
    try {
      (void)ask();
      ADD_FAILURE() << "no throw";
    } catch (const Error& e) {
      EXPECT_EQ(e.getError(), Error::INVALID_USE);
      EXPECT_NE(e.getMessage().find("heights_only.tif"), std::string::npos) << e.getMessage();
    }
  }
}

TEST(DemSurface, TheStepNearAPositionBoundsEveryStepWithinABlockOfIt) {
  // Gentle heights with NaN pixels and one cliff of 900 m: near the cliff the bound is the
  // cliff's; farther than two blocks it is the gentle slope's, from the file as in memory.
  const TiledDem d = writeTiledDem("steps.tif", 2 * DemSurface::kTileSize + 9,
                                   DemSurface::kTileSize + 2);
  std::vector<float> heights = d.heights;
  const int cliffLine = 70, cliffSample = 200;
  heights[static_cast<std::size_t>(cliffLine) * d.grid.width + cliffSample] += 900.0f;
  const DemSurface dem(d.grid, heights);
  const auto at = [&](int j, int i) {
    return static_cast<double>(heights[static_cast<std::size_t>(j) * d.grid.width + i]);
  };
  // Every step of a pair with a pixel within kStepBlockSize pixels of (line, sample).
  const auto bruteForce = [&](double line, double sample) {
    const int b = DemSurface::kStepBlockSize;
    const int j0 = std::max(0, static_cast<int>(line) - b), j1 = std::min(d.grid.height - 1, static_cast<int>(line) + b);
    const int i0 = std::max(0, static_cast<int>(sample) - b), i1 = std::min(d.grid.width - 1, static_cast<int>(sample) + b);
    double largest = 0.0;
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        for (const auto& [nj, ni] : {std::pair{j, i - 1}, {j, i + 1}, {j - 1, i}, {j + 1, i}}) {
          if (nj < 0 || ni < 0 || nj >= d.grid.height || ni >= d.grid.width) continue;
          const double step = std::abs(at(j, i) - at(nj, ni));
          if (std::isfinite(step)) largest = std::max(largest, step);
        }
      }
    }
    return largest;
  };
  EXPECT_GT(dem.largestNeighbourStepM(), 890.0);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> line(0.0, d.grid.height), sample(0.0, d.grid.width);
  int far = 0;
  for (int k = 0; k < 400; ++k) {
    const double l = line(random), s = sample(random);
    const double near = dem.neighbourStepNearM(l, s);
    EXPECT_GE(near, bruteForce(l, s)) << l << " " << s;
    EXPECT_LE(near, dem.largestNeighbourStepM());
    if (std::abs(l - cliffLine) > 2.5 * DemSurface::kStepBlockSize ||
        std::abs(s - cliffSample) > 2.5 * DemSurface::kStepBlockSize) {
      ++far;
      EXPECT_LT(near, 50.0) << l << " " << s;
    }
  }
  EXPECT_GT(far, 100);
  EXPECT_GE(dem.neighbourStepNearM(cliffLine + 0.5, cliffSample + 0.5), 900.0 - 60.0);
  // Off the raster and for NaN: the whole DEM's figure.
  for (const auto& [l, s] : {std::pair{-1.0, 10.0}, {10.0, 1e9}, {NAN, 3.0}}) {
    EXPECT_EQ(dem.neighbourStepNearM(l, s), dem.largestNeighbourStepM());
  }
  // The file read by tiles gathers the same figures in its first pass.
  const DemSurface file = DemSurface::fromFile(d.path);
  const DemSurface memory(d.grid, d.heights);
  for (int k = 0; k < 200; ++k) {
    const double l = line(random), s = sample(random);
    EXPECT_EQ(file.neighbourStepNearM(l, s), memory.neighbourStepNearM(l, s)) << l << " " << s;
  }
}

TEST(DemSurface, NodataNearAPositionIsSeenWithinABlockOfIt) {
  // One nodata pixel in a DEM held in memory: every position within kStepBlockSize pixels of
  // it is told, positions three blocks away are not, and off the raster counts as nodata; the
  // file's first pass finds its own nodata pixels likewise.
  const int b = DemSurface::kStepBlockSize;
  const TiledDem d = writeTiledDem("nodata_near.tif", 2 * DemSurface::kTileSize + 9, 5 * b);
  std::vector<float> heights = d.heights;
  for (float& h : heights) {
    if (std::isnan(h)) h = 1.0f;
  }
  const int holeLine = 2 * b + 10, holeSample = 3 * b + 50;
  heights[static_cast<std::size_t>(holeLine) * d.grid.width + holeSample] = NAN;
  const DemSurface dem(d.grid, heights);
  for (const auto& [dl, ds] : {std::pair{0, 0}, {b - 1, 0}, {0, -b + 1}, {-b + 1, b - 1}}) {
    const double l = holeLine + 0.5 + dl, s = holeSample + 0.5 + ds;
    if (l < 0.0 || s < 0.0 || l >= d.grid.height || s >= d.grid.width) continue;
    EXPECT_TRUE(dem.nodataNear(l, s)) << dl << " " << ds;
  }
  EXPECT_FALSE(dem.nodataNear(holeLine + 0.5, holeSample - 3.0 * b));
  EXPECT_FALSE(dem.nodataNear(0.5, 0.5));
  for (const auto& [l, s] : {std::pair{-1.0, 10.0}, {10.0, 1e9}, {NAN, 3.0}}) {
    EXPECT_TRUE(dem.nodataNear(l, s)) << l << " " << s;
  }
  // The file holds nodata at the pixels writeTiledDem gave it (one is (3, 5)).
  const DemSurface file = DemSurface::fromFile(d.path);
  EXPECT_TRUE(file.nodataNear(3.5, 5.5 + b));
  EXPECT_FALSE(file.nodataNear(3.5, 5.5 + 3.0 * b));
}

TEST(DemSurface, ThreadsReadingAFileAtOnceSeeTheSameHeights) {
  const TiledDem d = writeTiledDem("threads.tif", 2 * DemSurface::kTileSize + 9, 5 * DemSurface::kTileSize);
  const DemSurface file = DemSurface::fromFile(d.path);
  const DemSurface memory(d.grid, d.heights);
  const std::vector<std::pair<double, double>> at = probePositions(d.grid);
  std::vector<double> expected(at.size()), got(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) expected[k] = memory.heightAtPixel(at[k].first, at[k].second);
  // Every thread visits the positions in its own order, so that tiles come and go.
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      DemSurface::Sampler heights = file.sampler();
      for (std::size_t n = 0; n < at.size(); ++n) {
        const std::size_t k = (n * (2 * t + 1) + 97 * t) % at.size();
        const double h = heights.heightAtPixel(at[k].first, at[k].second);
        const bool same = std::isnan(expected[k]) ? std::isnan(h) : h == expected[k];
        mismatches[t] += same ? 0 : 1;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(DemSurface, AFileThatGoesAwayOrChangesIsNamedWhenItsHeightsAreNeeded) {
  TiledDem d = writeTiledDem("vanishing.tif", 300, 300);
  const DemSurface gone = DemSurface::fromFile(d.path);
  fs::remove(d.path);
  try {
    (void)gone.heightAtPixel(10.0, 10.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("vanishing.tif"), std::string::npos) << e.getMessage();
  }
  d = writeTiledDem("changing.tif", 300, 300);
  const DemSurface changed = DemSurface::fromFile(d.path);
  writeTiledDem("changing.tif", 200, 300);
  try {
    (void)changed.heightAtPixel(10.0, 10.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("changing.tif"), std::string::npos) << e.getMessage();
    EXPECT_NE(e.getMessage().find("changed"), std::string::npos) << e.getMessage();
  }
}

TEST(DemSurface, RefusesMissingAndUnreferencedDemsByName) {
  try {
    DemSurface::fromFile(scratchDir() / "nowhere.tif");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("nowhere.tif"), std::string::npos) << e.getMessage();
  }
  const fs::path bare = scratchDir() / "bare.tif";
  {
    RasterSpec spec{4, 4, GeoTransform{}, std::nullopt, {"h"}, BandType::float32, std::nullopt, {}};
    RasterWriter w(bare, spec);
    std::vector<float> v(16, 1.0f);
    w.write(1, RasterWindow{0, 0, 4, 4}, std::span<const float>(v));
    w.commit();
  }
  try {
    DemSurface::fromFile(bare);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("bare.tif"), std::string::npos) << e.getMessage();
    EXPECT_NE(e.getMessage().find("spatial reference"), std::string::npos) << e.getMessage();
  }
  EXPECT_THROW(DemSurface(smallGrid(), std::vector<float>(5, 0.0f)), Error);
}

}  // namespace
}  // namespace swath
