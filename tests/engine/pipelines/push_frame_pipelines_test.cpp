// dem2image, ortho-grid and ortho on a push-frame camera (THEMIS VIS: flipped framelets) over a
// synthetic DEM made for the middle of its footprint. Each output is checked by an independent
// path: the LUT's pixels through imageToGround land on their DEM points; each geolocation
// element is where its pixel sees it; the orthoimage of an image holding a plane of its own
// coordinates reproduces the plane at each ground point's pixel.
#include <swath/ellipsoid.h>
#include <swath/execution/executor.h>
#include <swath/geo_transform.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_dem.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "reference.h"
#include "footprint_scene.h"
#include "scratch.h"

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / std::numbers::pi;

const SensorModel& themis() {
  static const SensorModel m =
      SensorModel::fromIsdFile(test::sharedDir() / "isds" / "themisvis_isd.json");
  return m;
}

struct Scene {
  fs::path dir, dem;
};

/// A 160 x 160 DEM of 40 m pixels (a third of the 18 km swath's width) at the footprint's
/// centre, on the ISD's ellipsoid, written once.
const Scene& scene() {
  static const Scene s = [] {
    Scene sc;
    sc.dir = test::freshTestDir("push_frame_pipelines");
    const SensorModel& m = themis();
    sc.dem = test::writeFootprintDem(m, sc.dir, 160, 40.0);
    return sc;
  }();
  return s;
}

using test::band;
using test::demPoints;
using test::DemPoints;
using test::planeOf;

TEST(PushFramePipelines, Dem2ImageLutSeesEachDemPointThroughImageToGround) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = themis();
  Executor executor({2});
  const DemToImageSummary s = demToImage(m, sc.dem, sc.dir / "lut.tif", {}, executor);
  EXPECT_EQ(s.valid + s.demNodata + s.outsideImage + s.modelFailed, s.pixels);
  EXPECT_GT(s.valid, s.pixels / 2);
  const RasterReader lut(sc.dir / "lut.tif");
  const std::vector<double> line = band(lut, 1), sample = band(lut, 2);
  const DemPoints p = demPoints(sc.dem);
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (std::isnan(line[i])) continue;
    const auto g = m.imageToGroundPoint(line[i], sample[i], p.h[i]);
    ASSERT_EQ(g.status, PointStatus::ok) << i;
    worst = std::max(worst, std::hypot(g.xyzM[0] - p.x[i], g.xyzM[1] - p.y[i],
                                       g.xyzM[2] - p.z[i]));
    ++checked;
  }
  EXPECT_EQ(checked, s.valid);
  // 1e-6 px of an 18 m pixel.
  EXPECT_LE(worst, 2e-5) << "worst " << worst << " m";
  std::printf("themis dem2image: %zu valid of %zu, worst %.2e m\n", s.valid, s.pixels, worst);
}

TEST(PushFramePipelines, OrthoGridElementsProjectBackToTheirPixels) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = themis();
  GeolocationGridOptions o;
  o.step = 16;
  o.dem = sc.dem;
  Executor executor({2});
  const GeolocationGridResult r = writeGeolocationGrid(m, sc.dir / "geoloc.tif", o, executor);
  EXPECT_EQ(r.columns, 1024 / 16);
  EXPECT_EQ(r.rows, 3648 / 16);
  const RasterReader grid(sc.dir / "geoloc.tif");
  const std::vector<double> lon = band(grid, 1), lat = band(grid, 2), h = band(grid, 3);
  const EllipsoidRadii radii = m.ellipsoid();
  int valid = 0;
  double worst = 0.0;
  for (int j = 0; j < r.rows; ++j) {
    for (int i = 0; i < r.columns; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * r.columns + i;
      if (lon[k] == kGeolocationNodata) continue;
      ++valid;
      const EcefVector b = bodyFromGeodetic(lat[k] / kDeg, lon[k] / kDeg, h[k],
                                            radii.semiMajorM, radii.semiMinorM);
      // The element's pixel sees it at its height (where framelets overlap, groundToImage
      // may answer with the other framelet, which sees it too).
      const auto seen = m.imageToGroundPoint((j + 0.5) * 16, (i + 0.5) * 16, h[k]);
      ASSERT_EQ(seen.status, PointStatus::ok);
      worst = std::max(worst, std::hypot(seen.xyzM[0] - b.x, seen.xyzM[1] - b.y,
                                         seen.xyzM[2] - b.z));
    }
  }
  EXPECT_GT(valid, 100);
  // Metres: the elements are Float64 degrees and metres.
  EXPECT_LE(worst, 1e-4) << "worst " << worst << " m";
}

TEST(PushFramePipelines, OrthoReproducesAPlaneOfImageCoordinates) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = themis();
  const fs::path image = sc.dir / "image.tif";
  {
    RasterSpec spec;
    spec.width = m.samples();
    spec.height = m.lines();
    spec.type = BandType::float32;
    RasterWriter w(image, spec);
    std::vector<float> v(static_cast<std::size_t>(m.lines()) * m.samples());
    for (int l = 0; l < m.lines(); ++l) {
      for (int s = 0; s < m.samples(); ++s) {
        v[static_cast<std::size_t>(l) * m.samples() + s] =
            static_cast<float>(planeOf(l + 0.5, s + 0.5));
      }
    }
    w.write(1, RasterWindow{0, 0, m.samples(), m.lines()}, std::span<const float>(v));
    w.commit();
  }
  const DemSurface dem = DemSurface::fromFile(sc.dem);
  Executor executor({2});
  const OrthoSummary s = writeOrthoimage(m, image, dem, sc.dir / "ortho.tif", {}, executor);
  EXPECT_GT(s.valid, s.pixels / 2);
  const RasterReader ortho(sc.dir / "ortho.tif");
  const std::vector<double> value = band(ortho, 1);
  const DemPoints p = demPoints(sc.dem);
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const auto px = m.groundToImagePoint(p.x[i], p.y[i], p.z[i]);
    const bool inside = px.status == PointStatus::ok && px.line > 1.0 &&
                        px.line < m.lines() - 1.0 && px.sample > 1.0 &&
                        px.sample < m.samples() - 1.0;
    if (!inside) continue;
    ASSERT_FALSE(std::isnan(value[i])) << i;
    worst = std::max(worst, std::abs(value[i] - planeOf(px.line, px.sample)));
    ++checked;
  }
  EXPECT_GT(checked, value.size() / 2);
  // Bilinear reproduces a plane; Float32 output of values up to ~280.
  EXPECT_LE(worst, 1e-4);
}

}  // namespace
}  // namespace swath
