// The three raster pipelines end to end on the synthetic scene swath makes itself (issue 7,
// section 4): every DEM pixel's lookup-table entry sees that pixel's ground point within
// 1e-6 px, for both cameras; the orthoimages of the rendered images reproduce the shaded
// relief they were rendered from; thread counts give identical files.

#include <swath/isd_reader.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_dem.h>
#include <swath/synthetic/synthetic_scene.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

/// One scene for the whole suite: 256^2 pixels, written once.
class Pipelines : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Each test is a process of its own under ctest: a folder per process.
    dir_ = new fs::path(test::freshTestDir("pipelines"));
    SyntheticSceneOptions o;
    o.size = 256;
    o.seed = 7;
    Executor executor({2});
    scene_ = new SyntheticScene(makeSyntheticScene(o, executor));
    writeSyntheticScene(*dir_ / "scene", *scene_);
  }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(*dir_, ignored);
    delete scene_;
    delete dir_;
  }

  static SyntheticScenePaths paths() { return syntheticScenePaths(*dir_ / "scene"); }
  static const fs::path& dir() { return *dir_; }
  static const SyntheticScene& scene() { return *scene_; }

 private:
  static fs::path* dir_;
  static SyntheticScene* scene_;
};

fs::path* Pipelines::dir_ = nullptr;
SyntheticScene* Pipelines::scene_ = nullptr;

std::vector<double> band(const RasterReader& r, int b) {
  std::vector<double> v(static_cast<std::size_t>(r.width()) * r.height());
  r.read(b, RasterWindow{0, 0, r.width(), r.height()}, std::span<double>(v));
  return v;
}

/// Every band of two rasters, compared bit for bit (NaN equal to NaN).
void expectIdenticalRasters(const fs::path& a, const fs::path& b) {
  const RasterReader ra(a), rb(b);
  ASSERT_EQ(ra.bandCount(), rb.bandCount());
  for (int k = 1; k <= ra.bandCount(); ++k) {
    const std::vector<double> va = band(ra, k), vb = band(rb, k);
    ASSERT_EQ(va.size(), vb.size());
    for (std::size_t i = 0; i < va.size(); ++i) {
      if (std::isnan(va[i]) && std::isnan(vb[i])) continue;
      ASSERT_EQ(va[i], vb[i]) << a << " band " << k << " pixel " << i;
    }
  }
}

void checkLookupTable(const fs::path& isd, const fs::path& dem, const fs::path& lut) {
  const SensorModel model = SensorModel::fromIsdFile(isd);
  Executor executor({2});
  DemToImageOptions options;
  const DemToImageSummary s = demToImage(model, dem, lut, options, executor);
  // The footprint is most of the DEM; the rest is outside the image.
  EXPECT_GT(s.valid, s.pixels / 3) << isd;
  EXPECT_EQ(s.valid + s.outsideImage + s.demNodata + s.modelFailed, s.pixels);
  const RasterReader demReader(dem);
  const DemBodyPoints body =
      demBodyPoints(demReader, RasterWindow{0, 0, demReader.width(), demReader.height()},
                    MapToBodyPath::ogr);
  const RasterReader out(lut);
  const std::vector<double> line = band(out, 1), sample = band(out, 2);
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (std::isnan(line[i])) continue;
    // An independent, cold-started solve on points converted by OGR.
    const auto exact = model.groundToImagePoint(body.x[i], body.y[i], body.z[i]);
    ASSERT_EQ(exact.status, PointStatus::ok) << i;
    worst = std::max({worst, std::abs(line[i] - exact.line), std::abs(sample[i] - exact.sample)});
    ++checked;
  }
  std::printf("%s: %zu LUT entries, worst %.2g px from a cold groundToImage\n",
              isd.filename().c_str(), checked, worst);
  EXPECT_EQ(checked, s.valid);
  EXPECT_LT(worst, 1e-6);
}

TEST_F(Pipelines, LookupTablesSeeEveryDemPixelWithinAMicropixel) {
  checkLookupTable(paths().lineScanIsd, paths().dem, dir() / "lut_linescan.tif");
  checkLookupTable(paths().frameIsd, paths().dem, dir() / "lut_frame.tif");
}

/// Median |ortho - relief| over the pixels where both exist, with the relief shifted by
/// (dx, dy) DEM pixels.
double medianDifference(const std::vector<double>& ortho, const std::vector<float>& relief,
                        int width, int height, int dx, int dy) {
  std::vector<double> d;
  for (int j = 1; j + 1 < height; ++j) {
    for (int i = 1; i + 1 < width; ++i) {
      const double a = ortho[static_cast<std::size_t>(j) * width + i];
      const double b = relief[static_cast<std::size_t>(j + dy) * width + i + dx];
      if (!std::isnan(a) && !std::isnan(b)) d.push_back(std::abs(a - b));
    }
  }
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

/// The orthoimage of a rendered image against the shaded relief it was rendered from.
void checkOrthoAgainstShadedRelief(const fs::path& isd, const fs::path& image,
                                   const SyntheticScene& scene, const fs::path& out) {
  const SensorModel model = SensorModel::fromIsdFile(isd);
  const DemSurface dem = DemSurface::fromFile(syntheticScenePaths(out.parent_path() / "scene").dem);
  Executor executor({2});
  const OrthoSummary s = writeOrthoimage(model, image, dem, out, OrthoOptions{}, executor);
  EXPECT_GT(s.valid, s.pixels / 3);
  const RasterReader r(out);
  const std::vector<double> ortho = band(r, 1);
  ASSERT_EQ(ortho.size(), scene.shadedRelief.size());
  std::vector<double> differences;
  double sumA = 0, sumB = 0, sumAA = 0, sumBB = 0, sumAB = 0;
  for (std::size_t i = 0; i < ortho.size(); ++i) {
    const double relief = scene.shadedRelief[i];
    if (std::isnan(ortho[i]) || std::isnan(relief)) continue;
    differences.push_back(std::abs(ortho[i] - relief));
    sumA += ortho[i];
    sumB += relief;
    sumAA += ortho[i] * ortho[i];
    sumBB += relief * relief;
    sumAB += ortho[i] * relief;
  }
  const double n = static_cast<double>(differences.size());
  ASSERT_GT(n, 1000.0);
  const double correlation = (sumAB - sumA * sumB / n) /
                             std::sqrt((sumAA - sumA * sumA / n) * (sumBB - sumB * sumB / n));
  std::sort(differences.begin(), differences.end());
  const double median = differences[differences.size() / 2];
  const double p99 = differences[differences.size() * 99 / 100];
  // Registration: the relief one DEM pixel away in any direction matches clearly worse.
  const int w = r.width(), h = r.height();
  double nearestShift = 1e300;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx != 0 || dy != 0) {
        nearestShift = std::min(nearestShift, medianDifference(ortho, scene.shadedRelief, w, h, dx, dy));
      }
    }
  }
  std::printf("%s: %.0f pixels, correlation %.5f with the shaded relief, |difference| median "
              "%.2g (%.2g shifted by a DEM pixel), 99%% %.2g (relief in [0, 1])\n",
              isd.filename().c_str(), n, correlation, median, nearestShift, p99);
  // The image samples the relief at its own pixels' ground points (GSD 0.7 DEM pixel) and the
  // ortho resamples it bilinearly: a smoothing of a fraction of a pixel, no shift.
  EXPECT_GT(correlation, 0.98);
  EXPECT_LT(median, 0.03);
  EXPECT_LT(p99, 0.15);
  EXPECT_LT(median, 0.5 * nearestShift);
}

TEST_F(Pipelines, OrthoimagesReproduceTheShadedRelief) {
  checkOrthoAgainstShadedRelief(paths().lineScanIsd, paths().lineScanImage, scene(),
                                dir() / "ortho_linescan.tif");
  checkOrthoAgainstShadedRelief(paths().frameIsd, paths().frameImage, scene(),
                                dir() / "ortho_frame.tif");
}

TEST_F(Pipelines, ThreadCountsGiveIdenticalFiles) {
  const SensorModel lineScan = SensorModel::fromIsdFile(paths().lineScanIsd);
  const DemSurface dem = DemSurface::fromFile(paths().dem);
  for (int threads : {1, 2, 3}) {
    Executor executor({threads});
    const std::string t = std::to_string(threads);
    demToImage(lineScan, paths().dem, dir() / ("lut_" + t + ".tif"), DemToImageOptions{}, executor);
    writeOrthoimage(lineScan, paths().lineScanImage, dem, dir() / ("ortho_" + t + ".tif"),
                    OrthoOptions{}, executor);
    GeolocationGridOptions g;
    g.dem = paths().dem;
    g.step = 3;
    writeGeolocationGrid(lineScan, dir() / ("geoloc_" + t + ".tif"), g, executor);
  }
  for (const char* kind : {"lut_", "ortho_", "geoloc_"}) {
    for (const char* t : {"2", "3"}) {
      expectIdenticalRasters(dir() / (std::string(kind) + "1.tif"),
                             dir() / (std::string(kind) + t + ".tif"));
    }
  }
}

TEST_F(Pipelines, BoundedErrorLookupTablesMatchTheExactOnesWithinTheThreshold) {
  // On a DEM four times as fine as the scene's (more relief between lattice nodes), with the
  // scene's own DEM pixels' holes: a NaN square and a NaN column.
  Executor executor({2});
  SyntheticDem dem = sceneDemAtSize(scene(), 512, executor);
  for (int r = 200; r < 240; ++r) {
    for (int c = 260; c < 300; ++c) dem.heightsM[static_cast<std::size_t>(r) * 512 + c] = NAN;
  }
  for (int r = 0; r < 512; ++r) dem.heightsM[static_cast<std::size_t>(r) * 512 + 101] = NAN;
  const fs::path demPath = dir() / "dem_512_holes.tif";
  writeGridBand(demPath, dem.grid, dem.heightsM, "height");
  for (const fs::path& isd : {paths().lineScanIsd, paths().frameIsd}) {
    SCOPED_TRACE(isd.filename().string());
    const SensorModel model = SensorModel::fromIsdFile(isd);
    demToImage(model, demPath, dir() / "exact.tif", DemToImageOptions{}, executor);
    const RasterReader exact(dir() / "exact.tif");
    const std::vector<double> el = band(exact, 1), es = band(exact, 2);
    for (const double threshold : {0.01, 0.1}) {
      DemToImageOptions options;
      options.errorThresholdPx = threshold;
      const DemToImageSummary s = demToImage(model, demPath, dir() / "approx.tif", options, executor);
      EXPECT_GT(s.interpolated, s.valid / 2);
      const RasterReader approx(dir() / "approx.tif");
      const std::vector<double> al = band(approx, 1), as = band(approx, 2);
      std::size_t maskDiffers = 0, beyond = 0;
      double worst = 0.0;
      for (std::size_t i = 0; i < el.size(); ++i) {
        if (std::isnan(el[i]) != std::isnan(al[i]) || std::isnan(es[i]) != std::isnan(as[i])) {
          ++maskDiffers;
          continue;
        }
        if (std::isnan(el[i])) continue;
        const double e = std::max(std::abs(el[i] - al[i]), std::abs(es[i] - as[i]));
        worst = std::max(worst, e);
        beyond += e > threshold ? 1 : 0;
      }
      EXPECT_EQ(maskDiffers, 0u);
      EXPECT_EQ(beyond, 0u) << "largest " << worst;
      std::printf("%s at %.2f px: %zu of %zu valid interpolated, largest checked %.2e, over the "
                  "raster %.2e px\n",
                  isd.filename().c_str(), threshold, s.interpolated, s.valid,
                  s.largestCheckedErrorPx, worst);
    }
  }
}

/// The largest difference between neighbouring values of a size x size image (NaN skipped):
/// bilinear resampling moves by at most that per pixel of shift along each axis.
double largestStep(const std::vector<float>& image, int size) {
  double worst = 0.0;
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const double v = image[static_cast<std::size_t>(r) * size + c];
      if (c + 1 < size) {
        const double d = std::abs(image[static_cast<std::size_t>(r) * size + c + 1] - v);
        if (!std::isnan(d)) worst = std::max(worst, d);
      }
      if (r + 1 < size) {
        const double d = std::abs(image[static_cast<std::size_t>(r + 1) * size + c] - v);
        if (!std::isnan(d)) worst = std::max(worst, d);
      }
    }
  }
  return worst;
}

TEST_F(Pipelines, BoundedErrorOrthoimagesMatchTheExactOnes) {
  const DemSurface dem = DemSurface::fromFile(paths().dem);
  Executor executor({2});
  const int size = scene().options.size;
  for (const bool lineScan : {true, false}) {
    const fs::path isd = lineScan ? paths().lineScanIsd : paths().frameIsd;
    const fs::path image = lineScan ? paths().lineScanImage : paths().frameImage;
    SCOPED_TRACE(isd.filename().string());
    const SensorModel model = SensorModel::fromIsdFile(isd);
    writeOrthoimage(model, image, dem, dir() / "ortho_exact.tif", OrthoOptions{}, executor);
    const double threshold = 0.02;
    OrthoOptions options;
    options.errorThresholdPx = threshold;
    const OrthoSummary s =
        writeOrthoimage(model, image, dem, dir() / "ortho_approx.tif", options, executor);
    EXPECT_GT(s.interpolated, s.valid / 2);
    EXPECT_LE(s.largestCheckedErrorPx, 0.5 * threshold);
    const std::vector<double> exact = band(RasterReader(dir() / "ortho_exact.tif"), 1);
    const std::vector<double> approx = band(RasterReader(dir() / "ortho_approx.tif"), 1);
    // Image points within the threshold in line and in sample move a bilinear value by at most
    // twice the threshold times the image's largest step between neighbours.
    const double bound =
        2.0 * threshold * largestStep(lineScan ? scene().lineScanImage : scene().frameImage, size);
    std::size_t maskDiffers = 0, beyond = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      if (std::isnan(exact[i]) != std::isnan(approx[i])) {
        ++maskDiffers;
        continue;
      }
      if (std::isnan(exact[i])) continue;
      worst = std::max(worst, std::abs(exact[i] - approx[i]));
      beyond += std::abs(exact[i] - approx[i]) > bound ? 1 : 0;
    }
    EXPECT_EQ(maskDiffers, 0u);
    EXPECT_EQ(beyond, 0u) << "largest " << worst << ", bound " << bound;
    std::printf("%s ortho at %.2f px: %zu of %zu valid pixels interpolated, largest value "
                "difference %.2e (bound %.2e)\n",
                isd.filename().c_str(), threshold, s.interpolated, s.valid, worst, bound);
  }
}

TEST_F(Pipelines, GeolocationAgreesWithTheLookupTable) {
  // ortho-grid goes image -> ground (through the DEM), dem2image ground -> image: at the
  // geolocation of a pixel, the LUT (interpolated) gives that pixel back.
  const SensorModel model = SensorModel::fromIsdFile(paths().lineScanIsd);
  Executor executor({2});
  GeolocationGridOptions g;
  g.dem = paths().dem;
  g.step = 8;
  const GeolocationGridResult r = writeGeolocationGrid(model, dir() / "geoloc.tif", g, executor);
  demToImage(model, paths().dem, dir() / "lut.tif", DemToImageOptions{}, executor);
  const RasterReader grid(dir() / "geoloc.tif");
  const std::vector<double> lon = band(grid, 1), lat = band(grid, 2);
  const RasterReader lut(dir() / "lut.tif");
  const std::vector<float> lutLine = [&] {
    std::vector<float> v(static_cast<std::size_t>(lut.width()) * lut.height());
    lut.read(1, RasterWindow{0, 0, lut.width(), lut.height()}, std::span<float>(v));
    return v;
  }();
  const DemSurface lines(DemGrid{lut.width(), lut.height(), lut.geoTransform(), lut.srs()},
                         lutLine);
  const SrsTransform toMap(r.srs, lut.srs());
  int compared = 0;
  for (int j = 0; j < r.rows; ++j) {
    for (int i = 0; i < r.columns; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * r.columns + i;
      if (lon[k] == kGeolocationNodata) continue;
      std::vector<double> x{lon[k]}, y{lat[k]};
      std::vector<PointStatus> st(1);
      toMap.transform(XyIn{x, y}, XyOut{x, y}, st);
      const double line = lines.heightAt(x[0], y[0]);  // bilinear in the LUT's line band
      if (std::isnan(line)) continue;
      // The LUT is interpolated between DEM pixels 0.7 image pixels apart over rough terrain:
      // agreement to a fraction of a pixel, not to the LUT's own precision.
      EXPECT_NEAR(line, (j + 0.5) * 8, 0.5) << i << " " << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

}  // namespace
}  // namespace swath
