// dem2image, ortho-grid and ortho on the sensor models that have no synthetic scene of their
// own — a push-frame camera (THEMIS VIS: flipped framelets), a SAR (LRO Mini-RF) and a
// projected image (marsLineScanProj: a 16 km sinusoidal map of Mars) — each over a synthetic
// DEM made for the middle of its footprint. Each output is checked by an independent path: the
// LUT's pixels through imageToGround land on their DEM points; each geolocation element is
// where its pixel sees it (for the SAR, on its pixel's range-Doppler circle: the search follows
// the circle, not the chord between two heights; where THEMIS framelets overlap, either
// framelet sees it); the orthoimage of an image holding a plane of its own coordinates
// reproduces the plane at each ground point's pixel.
#include <swath/ellipsoid.h>
#include <swath/execution/executor.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>
#include <swath/surface/dem_surface.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "footprint_scene.h"
#include "reference.h"
#include "scratch.h"

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / std::numbers::pi;
using test::band;
using test::DemPoints;
using test::demPoints;
using test::planeOf;

struct FootprintCase {
  const char* name;
  const char* isd;
  int demSize;        // pixels a side
  double demPixelM;
  double lutWorstM;   // 1e-6 px of the image's ground pixel
  int gridStep;       // ortho-grid's --step
  int leastElements;  // ortho-grid elements on the DEM
};

std::ostream& operator<<(std::ostream& os, const FootprintCase& c) { return os << c.name; }

const FootprintCase kCases[] = {
    // 160 x 160 DEM of 40 m: a third of the 18 km swath; 1e-6 px of an 18 m pixel.
    {"themis", "themisvis_isd.json", 160, 40.0, 2e-5, 16, 100},
    // 160 x 160 DEM of 20 m: most of the 5.3 km image's length, a fifth of its 18 km range
    // swath; 1e-6 px of a 7.5 m pixel.
    {"minirf", "lrominirf_isd.json", 160, 20.0, 1e-5, 16, 100},
    // 100 x 100 DEM of 100 m: 10 km of the 16 km map; 1e-6 px of a 1 km pixel.
    {"projected", "marsLineScanProj.json", 100, 100.0, 1e-3, 1, 20},
};

class FootprintPipelines : public ::testing::TestWithParam<FootprintCase> {
 protected:
  struct Scene {
    SensorModel model;
    fs::path dir, dem;
  };

  /// The case's model and DEM, made once per case.
  static const Scene& scene() {
    static std::map<std::string, Scene> scenes;
    const FootprintCase& c = GetParam();
    auto it = scenes.find(c.name);
    if (it == scenes.end()) {
      SensorModel m = SensorModel::fromIsdFile(test::sharedDir() / "isds" / c.isd);
      const fs::path dir = test::freshTestDir(std::string("footprint_pipelines_") + c.name);
      const fs::path dem = test::writeFootprintDem(m, dir, c.demSize, c.demPixelM);
      it = scenes.emplace(c.name, Scene{std::move(m), dir, dem}).first;
    }
    return it->second;
  }
};

TEST_P(FootprintPipelines, Dem2ImageLutSeesEachDemPointThroughImageToGround) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = sc.model;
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
  EXPECT_LE(worst, GetParam().lutWorstM) << "worst " << worst << " m";
  std::printf("%s dem2image: %zu valid of %zu, worst %.2e m\n", GetParam().name, s.valid,
              s.pixels, worst);
}

TEST_P(FootprintPipelines, OrthoGridElementsProjectBackToTheirPixels) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = sc.model;
  const int step = GetParam().gridStep;
  GeolocationGridOptions o;
  o.step = step;
  o.dem = sc.dem;
  Executor executor({2});
  const GeolocationGridResult r = writeGeolocationGrid(m, sc.dir / "geoloc.tif", o, executor);
  EXPECT_EQ(r.columns, (m.samples() + step - 1) / step);
  EXPECT_EQ(r.rows, (m.lines() + step - 1) / step);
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
      const auto seen = m.imageToGroundPoint((j + 0.5) * step, (i + 0.5) * step, h[k]);
      ASSERT_EQ(seen.status, PointStatus::ok);
      worst = std::max(worst, std::hypot(seen.xyzM[0] - b.x, seen.xyzM[1] - b.y,
                                         seen.xyzM[2] - b.z));
    }
  }
  EXPECT_GT(valid, GetParam().leastElements);
  // Metres: the elements are Float64 degrees and metres.
  EXPECT_LE(worst, 1e-4) << "worst " << worst << " m";
  std::printf("%s ortho-grid: %d elements on the DEM, worst %.2e m off their pixels\n",
              GetParam().name, valid, worst);
}

TEST_P(FootprintPipelines, OrthoReproducesAPlaneOfImageCoordinates) {
  SWATH_REQUIRE_SHARED();
  const Scene& sc = scene();
  const SensorModel& m = sc.model;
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
  // Bilinear reproduces a plane; Float32 output of values up to a few hundred.
  EXPECT_LE(worst, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Models, FootprintPipelines, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace swath
