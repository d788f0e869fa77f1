// DemSurface: bilinear heights between pixel centres (exact on planes), the pixel's own height
// at its centre even beside nodata, NaN outside and across nodata, and a GeoTIFF read back with
// its nodata as NaN; unreadable and unreferenced DEMs are refused by name.

#include <swath/error.h>
#include <swath/raster.h>
#include <swath/surface/dem_surface.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <cmath>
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
  EXPECT_TRUE(std::isnan(dem.heights()[7]));
  EXPECT_EQ(dem.heights()[8], static_cast<float>(h[8]));
  EXPECT_NEAR(dem.heightAtPixel(3.0, 4.0), 3.0 + 8.0 - 15.0, 1e-5);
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
