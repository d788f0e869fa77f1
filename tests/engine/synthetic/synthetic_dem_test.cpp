// The synthetic DEM: deterministic, Mars-like relief within +-5 km with craters lower inside
// than on their rims; its GeoTIFF reads back; shaded relief against the Lambertian closed form
// on planes and brighter on sun-facing crater walls.

#include <swath/error.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>
#include <swath/synthetic/synthetic_dem.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

SyntheticDemOptions smallScene() {
  SyntheticDemOptions o;
  o.width = 256;
  o.height = 192;
  o.pixelSizeM = 200.0;
  o.centreLongitudeDeg = 137.4;  // Gale crater's longitude, on the equator
  o.seed = 42;
  return o;
}

double heightAt(const SyntheticDem& dem, double x, double y) {
  const GeoTransform& gt = dem.grid.geoTransform;
  const int col = static_cast<int>(std::floor((x - gt.originX) / gt.pixelWidth));
  const int row = static_cast<int>(std::floor((y - gt.originY) / gt.pixelHeight));
  if (col < 0 || row < 0 || col >= dem.grid.width || row >= dem.grid.height) return NAN;
  return dem.heightsM[static_cast<std::size_t>(row) * dem.grid.width + col];
}

TEST(SyntheticDem, SameSeedSameHeightsWhateverTheThreads) {
  Executor one(ParallelOptions{.threads = 1});
  Executor two(ParallelOptions{.threads = 2});
  const SyntheticDem a = makeSyntheticDem(smallScene(), one);
  const SyntheticDem b = makeSyntheticDem(smallScene(), two);
  EXPECT_EQ(a.heightsM, b.heightsM);  // bit for bit
  ASSERT_EQ(a.craters.size(), b.craters.size());
  SyntheticDemOptions other = smallScene();
  other.seed = 43;
  const SyntheticDem c = makeSyntheticDem(other, one);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.heightsM.size(); ++i) differing += a.heightsM[i] != c.heightsM[i];
  EXPECT_GT(differing, a.heightsM.size() * 9 / 10);
}

TEST(SyntheticDem, GridIsCentredInTheEquirectangularMarsSphere) {
  Executor executor(ParallelOptions{.threads = 1});
  const SyntheticDemOptions o = smallScene();
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  EXPECT_EQ(dem.grid.width, 256);
  EXPECT_EQ(dem.grid.height, 192);
  EXPECT_EQ(dem.grid.srs.semiMajorM, 3396190.0);
  EXPECT_EQ(dem.grid.srs.kind, SrsKind::projected);
  const GeoTransform& gt = dem.grid.geoTransform;
  EXPECT_EQ(gt.pixelWidth, 200.0);
  EXPECT_EQ(gt.pixelHeight, -200.0);
  // Equirectangular on a sphere with lat_ts = 0: x = R lon, y = R lat.
  const double centreX = gt.originX + 0.5 * dem.grid.width * gt.pixelWidth;
  const double centreY = gt.originY + 0.5 * dem.grid.height * gt.pixelHeight;
  EXPECT_NEAR(centreX, 3396190.0 * 137.4 * kDeg, 1e-6);
  EXPECT_NEAR(centreY, 0.0, 1e-6);
}

TEST(SyntheticDem, HeightsAreMarsLikeAndWithinFiveKilometres) {
  Executor executor;
  SyntheticDemOptions o = smallScene();
  o.width = 512;
  o.height = 512;
  o.pixelSizeM = 100.0;
  for (std::uint64_t seed : {1u, 2u, 3u, 99u}) {
    o.seed = seed;
    const SyntheticDem dem = makeSyntheticDem(o, executor);
    const auto [lo, hi] = std::minmax_element(dem.heightsM.begin(), dem.heightsM.end());
    EXPECT_TRUE(std::all_of(dem.heightsM.begin(), dem.heightsM.end(),
                            [](float h) { return std::isfinite(h); }));
    EXPECT_GT(*lo, -5000.0f) << "seed " << seed;
    EXPECT_LT(*hi, 5000.0f) << "seed " << seed;
    const double mean =
        std::accumulate(dem.heightsM.begin(), dem.heightsM.end(), 0.0) / dem.heightsM.size();
    double var = 0.0;
    for (float h : dem.heightsM) var += (h - mean) * (h - mean);
    const double sd = std::sqrt(var / dem.heightsM.size());
    // Real relief: hundreds of metres of standard deviation, kilometres of range.
    EXPECT_GT(sd, 100.0) << "seed " << seed;
    EXPECT_GT(*hi - *lo, 1000.0f) << "seed " << seed;
    // Neighbouring pixels differ by a slope, not by noise: median |slope| under 30 degrees.
    std::vector<double> slopes;
    for (int row = 0; row < o.height; row += 7) {
      for (int col = 0; col + 1 < o.width; col += 7) {
        const std::size_t i = static_cast<std::size_t>(row) * o.width + col;
        slopes.push_back(std::abs(dem.heightsM[i + 1] - dem.heightsM[i]) / o.pixelSizeM);
      }
    }
    std::nth_element(slopes.begin(), slopes.begin() + slopes.size() / 2, slopes.end());
    EXPECT_LT(slopes[slopes.size() / 2], std::tan(30.0 * kDeg)) << "seed " << seed;
  }
}

TEST(SyntheticDem, CratersAreBowlsWithRaisedRims) {
  Executor executor;
  SyntheticDemOptions o = smallScene();
  o.width = 512;
  o.height = 512;
  o.pixelSizeM = 100.0;
  // Craters alone: the rough terrain's tens of metres at a kilometre's wavelength are as high
  // as a small crater's rim.
  o.roughAmplitudeM = 0.0;
  o.regionalAmplitudeM = 0.0;
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  ASSERT_EQ(dem.craters.size(), 120u);
  EXPECT_TRUE(std::is_sorted(dem.craters.begin(), dem.craters.end(),
                             [](const Crater& a, const Crater& b) { return a.diameterM > b.diameterM; }));
  EXPECT_GE(dem.craters.back().diameterM, 8 * o.pixelSizeM);
  EXPECT_LE(dem.craters.front().diameterM, 0.25 * 512 * o.pixelSizeM);
  // The youngest (smallest, laid last) craters of 1.5 km or more whose rim lies inside the
  // DEM: the centre is far below the rim crest, the rim above the terrain two radii out.
  int checked = 0;
  for (auto it = dem.craters.rbegin(); it != dem.craters.rend() && checked < 5; ++it) {
    const Crater& c = *it;
    if (c.diameterM < 1500.0) continue;
    const double radius = 0.5 * c.diameterM;
    const double centre = heightAt(dem, c.centreX, c.centreY);
    double rim = 0.0, outside = 0.0;
    bool inside = std::isfinite(centre);
    for (int k = 0; k < 16 && inside; ++k) {
      const double a = k * std::numbers::pi / 8.0;
      const double r1 = heightAt(dem, c.centreX + radius * std::cos(a), c.centreY + radius * std::sin(a));
      const double r2 =
          heightAt(dem, c.centreX + 2 * radius * std::cos(a), c.centreY + 2 * radius * std::sin(a));
      inside = std::isfinite(r1) && std::isfinite(r2);
      rim += r1 / 16.0;
      outside += r2 / 16.0;
    }
    if (!inside) continue;
    ++checked;
    SCOPED_TRACE("crater of " + std::to_string(c.diameterM) + " m");
    EXPECT_LT(centre, rim - 0.5 * c.depthM);
    EXPECT_GT(rim, outside);
  }
  EXPECT_GE(checked, 3);
}

TEST(SyntheticDem, WrittenGeoTiffReadsBack) {
  const fs::path dir = fs::path(SWATH_TEST_TMP_DIR) / "synthetic_dem";
  fs::create_directories(dir);
  const fs::path path = dir / "dem.tif";
  fs::remove(path);
  Executor executor;
  const SyntheticDem dem = makeSyntheticDem(smallScene(), executor);
  writeGridBand(path, dem.grid, dem.heightsM, "height");
  const RasterReader reader(path, SrsRequirement::required);
  EXPECT_EQ(reader.width(), dem.grid.width);
  EXPECT_EQ(reader.height(), dem.grid.height);
  EXPECT_EQ(reader.bandDescription(1), "height");
  EXPECT_EQ(reader.bandTypeName(1), "Float32");
  EXPECT_EQ(reader.geoTransform().originX, dem.grid.geoTransform.originX);
  EXPECT_EQ(reader.geoTransform().originY, dem.grid.geoTransform.originY);
  EXPECT_EQ(reader.srs().semiMajorM, 3396190.0);
  EXPECT_NE(reader.srs().name.find("Mars"), std::string::npos) << reader.srs().name;
  std::vector<float> back(dem.grid.pixelCount());
  reader.read(1, RasterWindow{0, 0, dem.grid.width, dem.grid.height}, back);
  EXPECT_EQ(back, dem.heightsM);
}

TEST(SyntheticDem, BadOptionsAreRefused) {
  Executor executor(ParallelOptions{.threads = 1});
  SyntheticDemOptions o = smallScene();
  o.width = 0;
  EXPECT_THROW(makeSyntheticDem(o, executor), Error);
  o = smallScene();
  o.srs = "IAU_2015:49900";  // geographic, not in metres
  EXPECT_THROW(makeSyntheticDem(o, executor), Error);
}

DemGrid planeGrid(int w, int h, double pixel) {
  DemGrid g;
  g.width = w;
  g.height = h;
  g.geoTransform = GeoTransform{0.0, pixel, 0.0, 0.0, 0.0, -pixel};
  return g;
}

/// z = slopeEast * x + slopeNorth * y at pixel centres.
std::vector<float> plane(const DemGrid& g, double slopeEast, double slopeNorth) {
  std::vector<float> z(g.pixelCount());
  for (int row = 0; row < g.height; ++row) {
    for (int col = 0; col < g.width; ++col) {
      const double x = (col + 0.5) * g.geoTransform.pixelWidth;
      const double y = (row + 0.5) * g.geoTransform.pixelHeight;
      z[static_cast<std::size_t>(row) * g.width + col] = static_cast<float>(slopeEast * x + slopeNorth * y);
    }
  }
  return z;
}

TEST(ShadedRelief, FlatGroundIsSinOfTheElevation) {
  Executor executor(ParallelOptions{.threads = 1});
  const DemGrid g = planeGrid(16, 12, 50.0);
  const std::vector<float> shade =
      shadedRelief(g, std::vector<float>(g.pixelCount(), 1234.0f), SunDirection{200.0, 30.0}, executor);
  for (float s : shade) EXPECT_NEAR(s, 0.5, 1e-7);
}

TEST(ShadedRelief, PlanesMatchTheLambertianClosedForm) {
  Executor executor(ParallelOptions{.threads = 1});
  const DemGrid g = planeGrid(20, 20, 25.0);
  struct Case {
    double east, north, azimuth, elevation;
  };
  for (const Case& c : {Case{0.3, 0.0, 90.0, 40.0}, Case{0.3, 0.0, 270.0, 40.0},
                        Case{0.0, -0.2, 180.0, 25.0}, Case{0.1, 0.25, 315.0, 45.0}}) {
    SCOPED_TRACE(testing::Message() << "slope (" << c.east << ", " << c.north << "), sun "
                                    << c.azimuth << "/" << c.elevation);
    const std::vector<float> shade =
        shadedRelief(g, plane(g, c.east, c.north), SunDirection{c.azimuth, c.elevation}, executor);
    const double sx = std::sin(c.azimuth * kDeg) * std::cos(c.elevation * kDeg);
    const double sy = std::cos(c.azimuth * kDeg) * std::cos(c.elevation * kDeg);
    const double sz = std::sin(c.elevation * kDeg);
    const double expected = std::max(
        0.0, (-c.east * sx - c.north * sy + sz) / std::sqrt(1.0 + c.east * c.east + c.north * c.north));
    // Central and one-sided differences are exact on a plane (up to Float32 heights).
    for (float s : shade) ASSERT_NEAR(s, expected, 2e-5);
  }
}

TEST(ShadedRelief, SunFacingSlopesAreBrighter) {
  Executor executor(ParallelOptions{.threads = 1});
  const DemGrid g = planeGrid(10, 10, 30.0);
  const SunDirection eastSun{90.0, 35.0};
  // Rising to the west faces east (towards the sun); rising to the east faces away.
  const float facing = shadedRelief(g, plane(g, -0.4, 0.0), eastSun, executor)[55];
  const float flat = shadedRelief(g, plane(g, 0.0, 0.0), eastSun, executor)[55];
  const float away = shadedRelief(g, plane(g, 0.4, 0.0), eastSun, executor)[55];
  EXPECT_GT(facing, flat);
  EXPECT_GT(flat, away);
}

TEST(ShadedRelief, OnTheSyntheticDemInUnitRangeAndCraterWallsLitFromTheSun) {
  Executor executor;
  SyntheticDemOptions o = smallScene();
  o.width = 512;
  o.height = 512;
  o.pixelSizeM = 100.0;
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  const SunDirection eastSun{90.0, 30.0};
  const std::vector<float> shade = shadedRelief(dem.grid, dem.heightsM, eastSun, executor);
  for (float s : shade) ASSERT_TRUE(s >= 0.0f && s <= 1.0f) << s;
  const auto [lo, hi] = std::minmax_element(shade.begin(), shade.end());
  EXPECT_LT(*lo, 0.3f);
  EXPECT_GT(*hi, 0.8f);
  // Inside a crater the west wall faces east, towards the sun: brighter than the east wall.
  int checked = 0;
  for (const Crater& c : dem.craters) {
    const double radius = 0.5 * c.diameterM;
    const GeoTransform& gt = dem.grid.geoTransform;
    const auto shadeAt = [&](double x, double y) {
      const int col = static_cast<int>(std::floor((x - gt.originX) / gt.pixelWidth));
      const int row = static_cast<int>(std::floor((y - gt.originY) / gt.pixelHeight));
      if (col < 0 || row < 0 || col >= dem.grid.width || row >= dem.grid.height) return -1.0;
      return static_cast<double>(shade[static_cast<std::size_t>(row) * dem.grid.width + col]);
    };
    const double west = shadeAt(c.centreX - 0.7 * radius, c.centreY);
    const double east = shadeAt(c.centreX + 0.7 * radius, c.centreY);
    if (west < 0.0 || east < 0.0 || radius < 1000.0) continue;
    ++checked;
    EXPECT_GT(west, east) << "crater of " << c.diameterM << " m";
  }
  EXPECT_GE(checked, 5);
}

TEST(ShadedRelief, NaNHeightsShadeNaNAndSizesAreChecked) {
  Executor executor(ParallelOptions{.threads = 1});
  const DemGrid g = planeGrid(5, 5, 10.0);
  std::vector<float> z(g.pixelCount(), 0.0f);
  z[12] = NAN;
  const std::vector<float> shade = shadedRelief(g, z, SunDirection{}, executor);
  EXPECT_TRUE(std::isnan(shade[7]));   // above: its central difference uses the NaN
  EXPECT_FALSE(std::isnan(shade[0]));
  EXPECT_THROW(shadedRelief(g, std::vector<float>(3), SunDirection{}, executor), Error);
  DemGrid rotated = g;
  rotated.geoTransform.rowRotation = 1.0;
  EXPECT_THROW(shadedRelief(rotated, z, SunDirection{}, executor), Error);
}

}  // namespace
}  // namespace swath
