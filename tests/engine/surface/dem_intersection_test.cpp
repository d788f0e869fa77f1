// DemIntersector on real ISDs over synthetic DEMs made for their footprints: every hit lies on
// its pixel's ray (groundToImage gives the pixel back) and on the DEM (height above the DEM's
// ellipsoid equals the DEM's there), no part of the ray before it is below the terrain (the
// first crossing), a flat DEM gives imageToGround at that height, rays off the DEM have no
// hit, and thread counts give identical results.

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_intersection.h>
#include <swath/synthetic/synthetic_dem.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Scene {
  SensorModel model;
  DemSurface dem;
};

/// A synthetic DEM of `size` pixels of `pixelM` metres centred on the footprint centre, in an
/// equirectangular SRS on the ISD's own ellipsoid (or on the sphere of its equatorial radius).
Scene sceneFor(const std::string& isd, int size, double pixelM, double reliefScale = 1.0,
               bool onSphere = false) {
  SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / isd);
  const auto centre = model.imageToGroundPoint(model.lines() / 2.0, model.samples() / 2.0, 0.0);
  EllipsoidRadii r = model.ellipsoid();
  if (onSphere) r.semiMinorM = r.semiMajorM;
  const GeodeticPoint g = geodeticFromBody(centre.xyzM[0], centre.xyzM[1], centre.xyzM[2],
                                           r.semiMajorM, r.semiMinorM, 1e-9);
  SyntheticDemOptions o;
  o.width = o.height = size;
  o.pixelSizeM = pixelM;
  o.centreLongitudeDeg = g.longitudeRad * kDeg;
  o.centreLatitudeDeg = g.latitudeRad * kDeg;
  o.srs = "+proj=eqc +lat_ts=" + std::to_string(o.centreLatitudeDeg) +
          " +lon_0=" + std::to_string(o.centreLongitudeDeg) + " +a=" + std::to_string(r.semiMajorM) +
          " +b=" + std::to_string(r.semiMinorM) + " +units=m +no_defs";
  o.regionalAmplitudeM *= reliefScale;
  o.roughAmplitudeM *= reliefScale;
  o.craterCount = 30;
  Executor executor({1});
  SyntheticDem dem = makeSyntheticDem(o, executor);
  return Scene{std::move(model), DemSurface(dem.grid, std::move(dem.heightsM))};
}

struct Pixels {
  std::vector<double> line, sample;
};

Pixels gridOfPixels(const SensorModel& m, int across) {
  Pixels p;
  for (int j = 0; j < across; ++j) {
    for (int i = 0; i < across; ++i) {
      p.line.push_back((j + 0.5) * m.lines() / across);
      p.sample.push_back((i + 0.5) * m.samples() / across);
    }
  }
  return p;
}

/// Every pixel of a window `rows` x `columns` about the image's centre: rays side by side, as
/// ortho-grid's rows give them.
Pixels windowOfPixels(const SensorModel& m, int rows, int columns) {
  Pixels p;
  const double line0 = std::floor(m.lines() / 2.0 - rows / 2.0);
  const double sample0 = std::floor(m.samples() / 2.0 - columns / 2.0);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      p.line.push_back(line0 + j + 0.5);
      p.sample.push_back(sample0 + i + 0.5);
    }
  }
  return p;
}

struct Hits {
  std::vector<double> x, y, z, mx, my, h;
  std::vector<PointStatus> status;
  explicit Hits(std::size_t n) : x(n), y(n), z(n), mx(n), my(n), h(n), status(n) {}
  DemHitsOut out() { return DemHitsOut{XyzOut{x, y, z}, mx, my, h}; }
};

/// Checks every hit against the ray and the DEM; returns the number of hits.
int checkHits(const Scene& s, const Pixels& p, const Hits& hits) {
  const SrsTransform toMap = SrsTransform::mapFromBody(s.dem.grid().srs);
  int ok = 0;
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (hits.status[k] != PointStatus::ok) {
      EXPECT_TRUE(std::isnan(hits.x[k])) << k;
      continue;
    }
    ++ok;
    const auto back = s.model.groundToImagePoint(hits.x[k], hits.y[k], hits.z[k]);
    EXPECT_NEAR(back.line, p.line[k], 1e-6) << k;
    EXPECT_NEAR(back.sample, p.sample[k], 1e-6) << k;
    EXPECT_NEAR(hits.h[k], s.dem.heightAt(hits.mx[k], hits.my[k]), 1e-6) << k;
    // The ray above the hit, sampled between it and the point 3 km higher, is above the DEM.
    const EllipsoidRadii r = s.model.ellipsoid();
    const double isdHeight = geodeticHeight(hits.x[k], hits.y[k], hits.z[k], r.semiMajorM,
                                            r.semiMinorM, 1e-9).heightM;
    const auto above = s.model.imageToGroundPoint(p.line[k], p.sample[k], isdHeight + 3000.0);
    std::vector<double> x, y, z;
    for (int t = 1; t <= 200; ++t) {
      const double f = t / 200.0;
      x.push_back(hits.x[k] + f * (above.xyzM[0] - hits.x[k]));
      y.push_back(hits.y[k] + f * (above.xyzM[1] - hits.y[k]));
      z.push_back(hits.z[k] + f * (above.xyzM[2] - hits.z[k]));
    }
    std::vector<PointStatus> st(x.size());
    toMap.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, st);
    for (std::size_t t = 0; t < x.size(); ++t) {
      const double dem = s.dem.heightAt(x[t], y[t]);
      if (!std::isnan(dem)) {
        EXPECT_GT(z[t], dem - 1e-6) << "pixel " << k << " step " << t;
      }
    }
  }
  return ok;
}

TEST(DemIntersector, LineScannerHitsLieOnTheirRaysAndOnTheDem) {
  SWATH_REQUIRE_SHARED();
  // CTX: 6 m pixels, a 30 km swath; the DEM (20 m pixels, 7.7 km) covers its middle only.
  const Scene s = sceneFor("ctx_isd.json", 384, 20.0);
  const Pixels p = gridOfPixels(s.model, 24);
  Hits hits(p.line.size());
  const DemIntersector intersector(s.model, s.dem);
  const BatchSummary summary = intersector.intersect({p.line, p.sample}, hits.out(), hits.status);
  const int ok = checkHits(s, p, hits);
  EXPECT_EQ(static_cast<std::size_t>(ok), summary.count(PointStatus::ok));
  EXPECT_GT(ok, 100);
  // Samples far from the middle look beyond the DEM.
  EXPECT_GT(summary.count(PointStatus::noIntersection), 200u);
  EXPECT_EQ(summary.count(PointStatus::noIntersection) + summary.count(PointStatus::ok), p.line.size());
}

TEST(DemIntersector, FrameCameraHitsLieOnTheirRaysAndOnTheDem) {
  SWATH_REQUIRE_SHARED();
  const Scene s = sceneFor("messmdis_isd.json", 256, 400.0, 1.5);
  const Pixels p = gridOfPixels(s.model, 20);
  Hits hits(p.line.size());
  const DemIntersector intersector(s.model, s.dem);
  intersector.intersect({p.line, p.sample}, hits.out(), hits.status);
  EXPECT_GT(checkHits(s, p, hits), 100);
}

TEST(DemIntersector, DemOnAnotherEllipsoidStillMeetsItsOwnHeights) {
  SWATH_REQUIRE_SHARED();
  // The Mars sphere under CTX's oblate ISD, at 80 S: the two ellipsoids' heights there differ
  // by 19 km.
  const Scene sphere = sceneFor("ctx_isd.json", 256, 20.0, 1.0, true);
  const Pixels p = gridOfPixels(sphere.model, 16);
  Hits hits(p.line.size());
  DemIntersector(sphere.model, sphere.dem).intersect({p.line, p.sample}, hits.out(), hits.status);
  EXPECT_GT(checkHits(sphere, p, hits), 30);
}

TEST(DemIntersector, ClosedFormOnAnEquirectangularDemMeetsTheSamePointsAsOgr) {
  SWATH_REQUIRE_SHARED();
  const Scene s = sceneFor("ctx_isd.json", 384, 20.0);
  const Pixels p = gridOfPixels(s.model, 32);
  Hits closed(p.line.size()), ogr(p.line.size());
  DemIntersectionOptions viaOgr;
  viaOgr.closedForm = false;
  DemIntersector(s.model, s.dem).intersect({p.line, p.sample}, closed.out(), closed.status);
  DemIntersector(s.model, s.dem, viaOgr).intersect({p.line, p.sample}, ogr.out(), ogr.status);
  EXPECT_EQ(closed.status, ogr.status);
  int ok = 0;
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (closed.status[k] != PointStatus::ok) continue;
    ++ok;
    // Both stop within the 1e-6 m tolerance of the DEM, from brackets that may differ in the
    // last bits: the points agree to a few tolerances along the ray.
    EXPECT_NEAR(closed.x[k], ogr.x[k], 1e-5) << k;
    EXPECT_NEAR(closed.y[k], ogr.y[k], 1e-5) << k;
    EXPECT_NEAR(closed.z[k], ogr.z[k], 1e-5) << k;
    EXPECT_NEAR(closed.mx[k], ogr.mx[k], 1e-5) << k;
    EXPECT_NEAR(closed.my[k], ogr.my[k], 1e-5) << k;
    EXPECT_NEAR(closed.h[k], ogr.h[k], 1e-5) << k;
  }
  EXPECT_GT(ok, 200);
}

/// The adaptive march's hits beside the fixed half-pixel march's: the same statuses, and the
/// same points (1e-5 m) where both hit. Returns the adaptive hits; `ok` counts both hitting.
Hits expectTheFixedMarchsCrossings(const Scene& s, const Pixels& p, const std::string& what,
                                   int& ok) {
  Hits adaptive(p.line.size()), fixed(p.line.size());
  DemIntersectionOptions everyHalfPixel;
  everyHalfPixel.adaptiveSteps = false;
  DemIntersector(s.model, s.dem).intersect({p.line, p.sample}, adaptive.out(), adaptive.status);
  DemIntersector(s.model, s.dem, everyHalfPixel)
      .intersect({p.line, p.sample}, fixed.out(), fixed.status);
  EXPECT_EQ(adaptive.status, fixed.status) << what;
  ok = 0;
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (adaptive.status[k] != PointStatus::ok || fixed.status[k] != PointStatus::ok) continue;
    ++ok;
    EXPECT_NEAR(adaptive.x[k], fixed.x[k], 1e-5) << what << " " << k;
    EXPECT_NEAR(adaptive.y[k], fixed.y[k], 1e-5) << what << " " << k;
    EXPECT_NEAR(adaptive.z[k], fixed.z[k], 1e-5) << what << " " << k;
  }
  return adaptive;
}

TEST(DemIntersector, AdaptiveStepsMeetTheSameCrossingsAsTheFixedMarch) {
  SWATH_REQUIRE_SHARED();
  // Rough relief, twice the synthetic DEM's usual, under a line scanner and a frame camera.
  for (const auto& [isd, pixelM] : {std::pair{"ctx_isd.json", 20.0}, {"messmdis_isd.json", 400.0}}) {
    const Scene s = sceneFor(isd, 256, pixelM, 2.0);
    const Pixels p = gridOfPixels(s.model, 40);
    int ok = 0;
    const Hits adaptive = expectTheFixedMarchsCrossings(s, p, isd, ok);
    EXPECT_GT(ok, 300) << isd;
    EXPECT_GT(checkHits(s, p, adaptive), 300) << isd;
  }
}

TEST(DemIntersector, AWallInTheDemKeepsTheFirstCrossingsOfTheFixedMarch) {
  SWATH_REQUIRE_SHARED();
  // A wall 1.5 km high and two pixels thick across the middle of the DEM (10 km square, under
  // part of the footprint): the march paced by the slope near each ray (not the wall's
  // everywhere) still meets the first crossings of the fixed half-pixel march, the wall's face
  // among them.
  Scene s = sceneFor("ctx_isd.json", 512, 20.0);
  const DemGrid grid = s.dem.grid();
  std::vector<float> heights(grid.pixelCount());
  s.dem.readHeights(RasterWindow{0, 0, grid.width, grid.height}, heights);
  for (int j = 0; j < grid.height; ++j) {
    for (int i = grid.width / 2; i < grid.width / 2 + 2; ++i) {
      heights[static_cast<std::size_t>(j) * grid.width + i] += 1500.0f;
    }
  }
  const Scene w{std::move(s.model), DemSurface(grid, std::move(heights))};
  EXPECT_GT(w.dem.largestNeighbourStepM(), 1000.0);
  const Pixels p = gridOfPixels(w.model, 60);
  // (Before the march halved its steps back from the DEM's edge, one ray here, crossing the
  // terrain within a pixel of the edge, had a hit in one march and none in the other.)
  int ok = 0;
  const Hits adaptive = expectTheFixedMarchsCrossings(w, p, "walled", ok);
  int onWall = 0;
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (adaptive.status[k] == PointStatus::ok && adaptive.h[k] > w.dem.minHeightM() + 1000.0) {
      ++onWall;
    }
  }
  EXPECT_GT(ok, 1200);
  EXPECT_GT(onWall, 10);
  EXPECT_GT(checkHits(w, p, adaptive), 1200);
}

TEST(DemIntersector, WarmStartedRaysMeetTheCrossingsOfTheirOwnMarch) {
  SWATH_REQUIRE_SHARED();
  // Rays side by side over rough relief, under a line scanner and a frame camera: most start
  // from their neighbours' crossings, in fewer DEM samples, and meet the crossings that
  // marching each from the top meets.
  for (const auto& [isd, pixelM] : {std::pair{"ctx_isd.json", 20.0}, {"messmdis_isd.json", 400.0}}) {
    const Scene s = sceneFor(isd, 384, pixelM, 2.0);
    const Pixels p = windowOfPixels(s.model, 24, 160);
    Hits warm(p.line.size()), cold(p.line.size());
    DemIntersectionOptions fromTheTop;
    fromTheTop.warmStart = false;
    const DemIntersector warmIntersector(s.model, s.dem);
    const DemIntersector coldIntersector(s.model, s.dem, fromTheTop);
    warmIntersector.intersect({p.line, p.sample}, warm.out(), warm.status);
    coldIntersector.intersect({p.line, p.sample}, cold.out(), cold.status);
    EXPECT_EQ(warm.status, cold.status) << isd;
    int ok = 0;
    for (std::size_t k = 0; k < p.line.size(); ++k) {
      if (warm.status[k] != PointStatus::ok) continue;
      ++ok;
      EXPECT_NEAR(warm.x[k], cold.x[k], 1e-5) << isd << " " << k;
      EXPECT_NEAR(warm.y[k], cold.y[k], 1e-5) << isd << " " << k;
      EXPECT_NEAR(warm.z[k], cold.z[k], 1e-5) << isd << " " << k;
    }
    EXPECT_GT(ok, 3000) << isd;
    const DemSearchCounts w = warmIntersector.counts(), c = coldIntersector.counts();
    EXPECT_EQ(w.rays, c.rays) << isd;
    EXPECT_EQ(c.warmStarted, 0) << isd;
    EXPECT_GT(w.warmStarted, w.rays / 2) << isd;
    EXPECT_LT(static_cast<double>(w.evaluations), 0.8 * static_cast<double>(c.evaluations)) << isd;
    EXPECT_GT(checkHits(s, p, warm), 3000) << isd;
  }
}

TEST(DemIntersector, RaysNearNodataKeepTheFirstCrossingsOfTheFixedMarch) {
  SWATH_REQUIRE_SHARED();
  // Holes of nodata under rays side by side: a ray that could pass over one and meet terrain
  // beyond is not warm-started, so every ray keeps the fixed half-pixel march's crossing.
  Scene s = sceneFor("ctx_isd.json", 384, 20.0, 2.0);
  const DemGrid grid = s.dem.grid();
  std::vector<float> heights(grid.pixelCount());
  s.dem.readHeights(RasterWindow{0, 0, grid.width, grid.height}, heights);
  for (int j = 150; j < 230; ++j) {
    for (int i = 100; i < 300; i += 40) {
      for (int k = i; k < i + 12; ++k) heights[static_cast<std::size_t>(j) * grid.width + k] = NAN;
    }
  }
  const Scene holed{std::move(s.model), DemSurface(grid, std::move(heights))};
  const Pixels p = windowOfPixels(holed.model, 16, 240);
  int ok = 0;
  const Hits hits = expectTheFixedMarchsCrossings(holed, p, "holed", ok);
  EXPECT_GT(ok, 2000);
  EXPECT_GT(std::count(hits.status.begin(), hits.status.end(), PointStatus::noIntersection), 10);
}

TEST(DemIntersector, EquirectangularMapPointsTurnGeographicInClosedForm) {
  SWATH_REQUIRE_SHARED();
  const Scene s = sceneFor("ctx_isd.json", 256, 20.0);
  const Pixels p = gridOfPixels(s.model, 24);
  Hits hits(p.line.size());
  const DemIntersector intersector(s.model, s.dem);
  intersector.intersect({p.line, p.sample}, hits.out(), hits.status);
  std::vector<double> lon = hits.mx, lat = hits.my;
  ASSERT_TRUE(intersector.geographicFromMap(lon, lat));
  std::vector<double> ogrLon = hits.mx, ogrLat = hits.my;
  std::vector<PointStatus> st(ogrLon.size());
  SrsTransform(s.dem.grid().srs, geographicSrsOf(s.dem.grid().srs))
      .transform(XyIn{ogrLon, ogrLat}, XyOut{ogrLon, ogrLat}, st);
  int ok = 0;
  for (std::size_t k = 0; k < lon.size(); ++k) {
    if (hits.status[k] != PointStatus::ok) {
      EXPECT_TRUE(std::isnan(lon[k]) && std::isnan(lat[k])) << k;
      continue;
    }
    ++ok;
    EXPECT_NEAR(lon[k], ogrLon[k], 1e-11) << k;
    EXPECT_NEAR(lat[k], ogrLat[k], 1e-11) << k;
  }
  EXPECT_GT(ok, 100);
  std::vector<double> x{1.0}, y{2.0};
  EXPECT_THROW(intersector.geographicFromMap(x, std::span<double>{}), Error);
}

TEST(DemIntersector, PolarStereographicDemTakesOgrAndStillMeetsItsHeights) {
  SWATH_REQUIRE_SHARED();
  // The same heights on a polar stereographic grid over the same ground: not affine in
  // longitude and latitude, so every step goes through OGR.
  const Scene eqc = sceneFor("ctx_isd.json", 256, 20.0);
  const EllipsoidRadii r = eqc.model.ellipsoid();
  const Srs polar = Srs::fromUserInput("+proj=stere +lat_0=-90 +lon_0=0 +k=1 +a=" +
                                       std::to_string(r.semiMajorM) + " +b=" +
                                       std::to_string(r.semiMinorM) + " +units=m +no_defs");
  const DemGrid& g = eqc.dem.grid();
  double cx = 0.0, cy = 0.0;
  mapFromPixel(g.geoTransform, g.height / 2.0, g.width / 2.0, cx, cy);
  std::vector<double> x{cx}, y{cy}, z{0.0};
  std::vector<PointStatus> st(1);
  SrsTransform(g.srs, polar).transform(XyzIn{x, y, z}, XyzOut{x, y, z}, st);
  ASSERT_EQ(st[0], PointStatus::ok);
  DemGrid polarGrid{g.width, g.height,
                    GeoTransform{x[0] - 10.0 * g.width, 20.0, 0.0, y[0] + 10.0 * g.height, 0.0, -20.0},
                    polar};
  std::vector<float> heights(eqc.dem.heights().begin(), eqc.dem.heights().end());
  const Scene s{SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json"),
                DemSurface(polarGrid, std::move(heights))};
  const Pixels p = gridOfPixels(s.model, 24);
  Hits hits(p.line.size());
  const DemIntersector intersector(s.model, s.dem);
  intersector.intersect({p.line, p.sample}, hits.out(), hits.status);
  EXPECT_GT(checkHits(s, p, hits), 50);
  std::vector<double> mapX = hits.mx, mapY = hits.my;
  EXPECT_FALSE(intersector.geographicFromMap(mapX, mapY));
  for (std::size_t k = 0; k < mapX.size(); ++k) {
    EXPECT_TRUE(std::isnan(hits.mx[k]) ? std::isnan(mapX[k]) : mapX[k] == hits.mx[k]) << k;
  }
}

TEST(DemIntersector, FlatDemGivesImageToGroundAtItsHeight) {
  SWATH_REQUIRE_SHARED();
  Scene s = sceneFor("ctx_isd.json", 128, 100.0);
  std::vector<float> flat(s.dem.heights().size(), -1234.5f);
  const DemSurface dem(s.dem.grid(), flat);
  const Pixels p = gridOfPixels(s.model, 16);
  Hits hits(p.line.size());
  DemIntersector(s.model, dem).intersect({p.line, p.sample}, hits.out(), hits.status);
  int ok = 0;
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (hits.status[k] != PointStatus::ok) continue;
    ++ok;
    const auto expected = s.model.imageToGroundPoint(p.line[k], p.sample[k], -1234.5);
    EXPECT_NEAR(hits.x[k], expected.xyzM[0], 1e-5);
    EXPECT_NEAR(hits.y[k], expected.xyzM[1], 1e-5);
    EXPECT_NEAR(hits.z[k], expected.xyzM[2], 1e-5);
    EXPECT_NEAR(hits.h[k], -1234.5, 1e-6);
  }
  EXPECT_GT(ok, 40);
}

TEST(DemIntersector, NodataDemHasNoHitsAndThreadsGiveIdenticalResults) {
  SWATH_REQUIRE_SHARED();
  Scene s = sceneFor("ctx_isd.json", 256, 20.0);
  // Rays side by side (warm-started) in more than two of the serial call's chunks of rays, on
  // slices of any size.
  const Pixels p = windowOfPixels(s.model, 80, 128);
  Hits serial(p.line.size()), one(p.line.size()), two(p.line.size());
  const DemIntersector intersector(s.model, s.dem);
  Executor e1({1}), e2({2, 256, Partitioner::automatic});
  intersector.intersect({p.line, p.sample}, serial.out(), serial.status);
  intersector.intersect(e1, {p.line, p.sample}, one.out(), one.status);
  intersector.intersect(e2, {p.line, p.sample}, two.out(), two.status);
  EXPECT_EQ(one.status, two.status);
  EXPECT_EQ(serial.status, two.status);
  // Three calls of p.line.size() rays each: most of them warm-started.
  EXPECT_GT(intersector.counts().warmStarted, 3 * static_cast<long>(p.line.size()) / 2);
  for (std::size_t k = 0; k < p.line.size(); ++k) {
    if (one.status[k] != PointStatus::ok) continue;
    EXPECT_EQ(one.x[k], two.x[k]);
    EXPECT_EQ(one.z[k], two.z[k]);
    EXPECT_EQ(one.h[k], two.h[k]);
    EXPECT_EQ(serial.x[k], two.x[k]);
  }
  const DemSurface empty(s.dem.grid(), std::vector<float>(s.dem.heights().size(), NAN));
  Hits none(p.line.size());
  const BatchSummary summary =
      DemIntersector(s.model, empty).intersect({p.line, p.sample}, none.out(), none.status);
  EXPECT_EQ(summary.count(PointStatus::noIntersection), p.line.size());
  std::vector<double> shortSpan(3);
  EXPECT_THROW(intersector.intersect({p.line, shortSpan}, one.out(), one.status), Error);
}

}  // namespace
}  // namespace swath
