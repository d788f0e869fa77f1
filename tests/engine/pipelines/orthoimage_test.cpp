// Orthoimages end to end on a real line-scan ISD (ctx_isd.json) with a synthetic DEM laid over
// its footprint and an image that is a known plane of image coordinates,
// f(line, sample) = 100 + line / 4 + sample / 16 (exact in Float32 at every pixel centre), so
// that bilinear and cubic resampling reproduce f exactly wherever they reach no edge and
// nearest gives f at the containing pixel's centre. Every output pixel is checked against
// the same chain computed independently, point by point: its map point -> (OGR) the DEM's map ->
// the DEM's height -> (OGR) body-fixed -> the model's scalar groundToImage -> f. Also: the
// output grid's rules, nodata outside the footprint, where the DEM or the image is nodata,
// other SRSs (geographic, polar stereographic), identical results whatever the thread count,
// and bad inputs that leave nothing behind.

#include <swath/error.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>
#include <swath/synthetic/synthetic_dem.h>

#include "reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// The image: a plane in image coordinates.
double imageFunction(double line, double sample) { return 100.0 + line / 4.0 + sample / 16.0; }

constexpr int kNodataFirstLine = 150;  // image rows [150, 170) hold the nodata value
constexpr int kNodataLastLine = 169;
constexpr float kImageNodata = -9999.0f;

fs::path tmpDir() { return fs::path(SWATH_TEST_TMP_DIR) / "orthoimage"; }

/// Files whose name contains `stem` in the test folder (temporary files included).
std::size_t filesNamed(const std::string& stem) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(tmpDir())) {
    n += e.path().filename().string().find(stem) != std::string::npos;
  }
  return n;
}

struct Scene {
  std::unique_ptr<SensorModel> model;
  std::unique_ptr<DemSurface> dem;
  fs::path image;            // 400 x 5056, the plane, rows 150..169 nodata
  fs::path imageNoNodata;    // the plane everywhere
  fs::path smallImage;       // the wrong size
  double centreLatitudeDeg = 0.0;
  double standardParallelDeg = 0.0;  // of the DEM's equirectangular SRS
  double centralMeridianDeg = 0.0;
};

void writeImage(const fs::path& path, int lines, int samples, bool withNodata) {
  RasterSpec spec;
  spec.width = samples;
  spec.height = lines;
  spec.type = BandType::float32;
  if (withNodata) spec.nodata = kImageNodata;
  RasterWriter w(path, spec);
  std::vector<float> v(static_cast<std::size_t>(lines) * samples);
  for (int i = 0; i < lines; ++i) {
    for (int j = 0; j < samples; ++j) {
      const bool hole = withNodata && i >= kNodataFirstLine && i <= kNodataLastLine;
      v[static_cast<std::size_t>(i) * samples + j] =
          hole ? kImageNodata : static_cast<float>(imageFunction(i + 0.5, j + 0.5));
    }
  }
  w.write(1, RasterWindow{0, 0, samples, lines}, std::span<const float>(v));
  w.commit();
}

/// The CTX model, a DEM over its footprint with a margin all round (so that part of it is
/// outside the image) and a 3 x 3 block of nodata inside, and the images. Built once.
const Scene& scene() {
  static const std::unique_ptr<Scene> s = [] {
    auto sc = std::make_unique<Scene>();
    sc->model = std::make_unique<SensorModel>(
        SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json"));
    const SensorModel& m = *sc->model;
    // The footprint's centre, then the footprint at height 0 in the DEM's SRS: an
    // equirectangular projection of the Mars sphere with its standard parallel at the centre
    // (CTX's image is at 80 S: on IAU_2015:49910, true at the equator, a pixel would be 6 times
    // narrower on the ground than tall), still separable.
    const SensorModel::Ground c = m.imageToGroundPoint(m.lines() / 2.0, m.samples() / 2.0, 0.0);
    const double r = std::hypot(c.xyzM[0], c.xyzM[1], c.xyzM[2]);
    sc->centreLatitudeDeg = std::asin(c.xyzM[2] / r) * kRadToDeg;
    const double centreLonDeg = std::atan2(c.xyzM[1], c.xyzM[0]) * kRadToDeg;
    const std::string latTs = std::to_string(sc->centreLatitudeDeg);
    const std::string lon0 = std::to_string(centreLonDeg);
    sc->standardParallelDeg = std::stod(latTs);
    sc->centralMeridianDeg = std::stod(lon0);
    const std::string demSrsText =
        "+proj=eqc +lat_ts=" + latTs + " +lon_0=" + lon0 + " +R=3396190 +units=m +no_defs";
    const SrsTransform toMap = SrsTransform::mapFromBody(Srs::fromUserInput(demSrsText));
    std::vector<double> x, y, z;
    for (double l : {0.0, static_cast<double>(m.lines())}) {
      for (double smp : {0.0, static_cast<double>(m.samples())}) {
        const SensorModel::Ground g = m.imageToGroundPoint(l, smp, 0.0);
        x.push_back(g.xyzM[0]);
        y.push_back(g.xyzM[1]);
        z.push_back(g.xyzM[2]);
      }
    }
    std::vector<PointStatus> st(x.size());
    toMap.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, st);
    const auto [xLo, xHi] = std::minmax_element(x.begin(), x.end());
    const auto [yLo, yHi] = std::minmax_element(y.begin(), y.end());
    const double spanX = *xHi - *xLo, spanY = *yHi - *yLo;
    SyntheticDemOptions o;
    o.pixelSizeM = std::max(spanX, spanY) / 250.0;
    o.width = static_cast<int>(std::ceil(1.4 * spanX / o.pixelSizeM)) + 8;
    o.height = static_cast<int>(std::ceil(1.4 * spanY / o.pixelSizeM)) + 8;
    o.centreLongitudeDeg = centreLonDeg;
    o.centreLatitudeDeg = sc->centreLatitudeDeg;
    o.srs = demSrsText;
    o.craterCount = 20;
    Executor executor;
    SyntheticDem d = makeSyntheticDem(o, executor);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        d.heightsM[static_cast<std::size_t>(d.grid.height / 2 + i) * d.grid.width +
                   d.grid.width / 2 + j] = std::numeric_limits<float>::quiet_NaN();
      }
    }
    sc->dem = std::make_unique<DemSurface>(d.grid, d.heightsM);
    fs::create_directories(tmpDir());
    sc->image = tmpDir() / "image.tif";
    sc->imageNoNodata = tmpDir() / "image_plain.tif";
    sc->smallImage = tmpDir() / "image_small.tif";
    writeImage(sc->image, m.lines(), m.samples(), true);
    writeImage(sc->imageNoNodata, m.lines(), m.samples(), false);
    writeImage(sc->smallImage, m.lines(), m.samples() - 56, false);
    return sc;
  }();
  return *s;
}

struct Raster {
  int width = 0, height = 0;
  GeoTransform gt;
  std::string srsWkt;
  std::optional<double> nodata;
  std::vector<float> values;
};

Raster readBack(const fs::path& path) {
  const RasterReader r(path);
  Raster out{r.width(), r.height(), r.geoTransform(), r.hasSrs() ? r.srs().wkt : "", r.nodata(1), {}};
  out.values.resize(static_cast<std::size_t>(out.width) * out.height);
  r.read(1, RasterWindow{0, 0, out.width, out.height}, std::span<float>(out.values));
  return out;
}

/// Where each output pixel's ground point is seen, computed point by point through OGR and
/// the model's scalar face: the image (line, sample), or NaN where there is no DEM height or
/// the model's status is not ok.
struct Seen {
  std::vector<double> line, sample;
};

Seen expectedImagePoints(const DemGrid& grid, const Scene& sc) {
  const std::size_t n = grid.pixelCount();
  std::vector<double> x(n), y(n), h(n);
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * grid.width + c;
      mapFromPixel(grid.geoTransform, r + 0.5, c + 0.5, x[i], y[i]);
    }
  }
  const Srs& demSrs = sc.dem->grid().srs;
  std::vector<PointStatus> st(n);
  if (grid.srs.wkt != demSrs.wkt) {
    const SrsTransform toDem(grid.srs, demSrs);
    for (std::size_t i = 0; i < n; ++i) {
      toDem.transform(XyIn{std::span(&x[i], 1), std::span(&y[i], 1)},
                      XyOut{std::span(&x[i], 1), std::span(&y[i], 1)}, std::span(&st[i], 1));
    }
  }
  const DemGrid& demGrid = sc.dem->grid();
  const bool onDemGrid = grid.srs.wkt == demSrs.wkt && grid.width == demGrid.width &&
                         grid.height == demGrid.height &&
                         grid.geoTransform.originX == demGrid.geoTransform.originX &&
                         grid.geoTransform.originY == demGrid.geoTransform.originY &&
                         grid.geoTransform.pixelWidth == demGrid.geoTransform.pixelWidth;
  for (std::size_t i = 0; i < n; ++i) {
    // On the DEM's own grid, the DEM pixel's height (heightAt at a centre that went through
    // the geotransform and back may give a nodata neighbour a weight of 1e-16).
    h[i] = onDemGrid ? sc.dem->heights()[i] : sc.dem->heightAt(x[i], y[i]);
  }
  const SrsTransform toBody = SrsTransform::bodyFromMap(demSrs);
  Seen seen{std::vector<double>(n, kNaN), std::vector<double>(n, kNaN)};
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(h[i])) continue;
    double gx = x[i], gy = y[i], gz = h[i];
    PointStatus s;
    toBody.transform(XyzIn{std::span(&gx, 1), std::span(&gy, 1), std::span(&gz, 1)},
                     XyzOut{std::span(&gx, 1), std::span(&gy, 1), std::span(&gz, 1)},
                     std::span(&s, 1));
    const SensorModel::Pixel p = sc.model->groundToImagePoint(gx, gy, gz);
    if (p.status != PointStatus::ok) continue;
    seen.line[i] = p.line;
    seen.sample[i] = p.sample;
  }
  return seen;
}

/// Compares the orthoimage at `path` with f at the expected image points for `method`.
/// Points within `edgeMarginPx` of an edge where the answer changes (the image's border,
/// the nodata rows, a pixel boundary for nearest) are skipped, as the two chains may round to
/// either side there. Returns the number of valid pixels checked.
std::size_t checkAgainstFunction(const fs::path& path, const DemGrid& grid, ResampleMethod method,
                                 bool imageHasNodataRows) {
  const Scene& sc = scene();
  const Raster out = readBack(path);
  EXPECT_EQ(out.width, grid.width);
  EXPECT_EQ(out.height, grid.height);
  const Seen seen = expectedImagePoints(grid, sc);
  const double lines = sc.model->lines(), samples = sc.model->samples();
  constexpr double kMargin = 1e-6;
  std::size_t checked = 0, nodataSeen = 0, mismatches = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    const double l = seen.line[i], s = seen.sample[i];
    const float v = out.values[i];
    const bool inside = l >= 0.0 && l <= lines && s >= 0.0 && s <= samples;
    const bool nearBorder = std::abs(l) < kMargin || std::abs(l - lines) < kMargin ||
                            std::abs(s) < kMargin || std::abs(s - samples) < kMargin;
    if (nearBorder) continue;
    if (!inside) {
      // No DEM height, not ok, or outside the image: nodata.
      if (!std::isnan(v) && mismatches++ < 3) {
        ADD_FAILURE() << "pixel " << i << " has " << v << ", not nodata (image point " << l
                      << ", " << s << ")";
      }
      ++nodataSeen;
      continue;
    }
    if (imageHasNodataRows) {
      // Definitely in the nodata rows' reach / definitely clear of it, whatever the method.
      const double reach = method == ResampleMethod::cubic ? 2.0 : 1.0;
      if (l >= kNodataFirstLine + 0.5 && l <= kNodataLastLine + 0.5) {
        if (!std::isnan(v) && mismatches++ < 3) {
          ADD_FAILURE() << "pixel " << i << " has " << v << " from the image's nodata rows";
        }
        continue;
      }
      if (l > kNodataFirstLine - reach - 0.5 && l < kNodataLastLine + reach + 1.5) continue;
    }
    double expected = kNaN;
    switch (method) {
      case ResampleMethod::nearest: {
        if (std::abs(l - std::round(l)) < kMargin || std::abs(s - std::round(s)) < kMargin) continue;
        const double li = std::min(std::floor(l), lines - 1.0), si = std::min(std::floor(s), samples - 1.0);
        expected = imageFunction(li + 0.5, si + 0.5);
        break;
      }
      case ResampleMethod::bilinear:
        expected = imageFunction(std::clamp(l, 0.5, lines - 0.5), std::clamp(s, 0.5, samples - 0.5));
        break;
      case ResampleMethod::cubic:
        // Keys reproduces the plane only where its four taps exist.
        if (l < 1.5 || l > lines - 1.5 || s < 1.5 || s > samples - 1.5) continue;
        expected = imageFunction(l, s);
        break;
    }
    ++checked;
    if (std::isnan(v)) {
      if (mismatches++ < 3) {
        ADD_FAILURE() << "pixel " << i << " is nodata, not f(" << l << ", " << s << ")";
      }
      continue;
    }
    worst = std::max(worst, std::abs(v - expected));
  }
  EXPECT_EQ(mismatches, 0u) << path;
  // Float32 output of values up to ~520: half an ulp is 3e-5.
  EXPECT_LT(worst, 1e-4) << path;
  EXPECT_GT(nodataSeen, 0u) << "the DEM reaches beyond the footprint: " << path;
  return checked;
}

class Orthoimage : public ::testing::Test {
 protected:
  void SetUp() override { SWATH_REQUIRE_SHARED(); }
};

TEST_F(Orthoimage, OnTheDemGridReproducesTheImageFunction) {
  const Scene& sc = scene();
  const fs::path out = tmpDir() / "dem_grid.tif";
  Executor executor({2});
  const OrthoSummary sum = writeOrthoimage(*sc.model, sc.image, *sc.dem, out, {}, executor);
  const DemGrid& demGrid = sc.dem->grid();
  const Raster r = readBack(out);
  // The DEM's grid, NaN nodata.
  EXPECT_EQ(r.width, demGrid.width);
  EXPECT_EQ(r.height, demGrid.height);
  EXPECT_EQ(r.gt.originX, demGrid.geoTransform.originX);
  EXPECT_EQ(r.gt.originY, demGrid.geoTransform.originY);
  EXPECT_EQ(r.gt.pixelWidth, demGrid.geoTransform.pixelWidth);
  EXPECT_EQ(r.gt.pixelHeight, demGrid.geoTransform.pixelHeight);
  ASSERT_TRUE(r.nodata.has_value());
  EXPECT_TRUE(std::isnan(*r.nodata));
  const std::size_t checked = checkAgainstFunction(out, demGrid, ResampleMethod::bilinear, true);
  EXPECT_GT(checked, demGrid.pixelCount() / 20);
  // The summary counts what the file holds.
  std::size_t valid = 0;
  for (float v : r.values) valid += !std::isnan(v);
  EXPECT_EQ(sum.valid, valid);
  EXPECT_EQ(sum.pixels, demGrid.pixelCount());
  EXPECT_EQ(sum.demNodata, 9u);
  EXPECT_EQ(sum.groundToImage.total(), demGrid.pixelCount() - 9);
  // The nodata block of the DEM is nodata in the orthoimage.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(std::isnan(r.values[static_cast<std::size_t>(demGrid.height / 2 + i) * demGrid.width +
                                      demGrid.width / 2 + j]));
    }
  }
}

TEST_F(Orthoimage, NearestAndCubicReproduceTheirValues) {
  const Scene& sc = scene();
  Executor executor({2});
  for (ResampleMethod m : {ResampleMethod::nearest, ResampleMethod::cubic}) {
    const fs::path out = tmpDir() / (std::string("method_") + resampleMethodName(m) + ".tif");
    OrthoOptions o;
    o.method = m;
    writeOrthoimage(*sc.model, sc.image, *sc.dem, out, o, executor);
    EXPECT_GT(checkAgainstFunction(out, sc.dem->grid(), m, true), sc.dem->grid().pixelCount() / 20);
  }
}

TEST_F(Orthoimage, GridRules) {
  const Scene& sc = scene();
  const DemGrid& demGrid = sc.dem->grid();
  const GeoTransform& gt = demGrid.geoTransform;
  // Default: the DEM's grid itself.
  const DemGrid same = orthoGrid(*sc.dem, {});
  EXPECT_EQ(same.width, demGrid.width);
  EXPECT_EQ(same.geoTransform.originX, gt.originX);
  // --tr alone: the DEM's extent in its own SRS, snapped outwards to multiples of it.
  const double res = 250.0;
  const DemGrid coarse = orthoGrid(*sc.dem, {std::nullopt, res});
  EXPECT_EQ(coarse.srs.wkt, demGrid.srs.wkt);
  EXPECT_EQ(coarse.geoTransform.pixelWidth, res);
  EXPECT_EQ(coarse.geoTransform.pixelHeight, -res);
  EXPECT_EQ(std::fmod(coarse.geoTransform.originX, res), 0.0);
  EXPECT_EQ(std::fmod(coarse.geoTransform.originY, res), 0.0);
  const double demX1 = gt.originX + demGrid.width * gt.pixelWidth;
  const double demY1 = gt.originY + demGrid.height * gt.pixelHeight;
  EXPECT_LE(coarse.geoTransform.originX, gt.originX);
  EXPECT_GT(coarse.geoTransform.originX, gt.originX - res);
  EXPECT_GE(coarse.geoTransform.originY, gt.originY);
  EXPECT_LT(coarse.geoTransform.originY, gt.originY + res);
  const double x1 = coarse.geoTransform.originX + coarse.width * res;
  const double y1 = coarse.geoTransform.originY - coarse.height * res;
  EXPECT_GE(x1, demX1);
  EXPECT_LT(x1, demX1 + res);
  EXPECT_LE(y1, demY1);
  EXPECT_GT(y1, demY1 - res);
  // A geographic target: equirectangular on the same sphere is x = R cos(lat_ts) (lon - lon_0),
  // y = R lat, so the DEM's pixel p carried over is the side of a p / (R cos(lat_ts)) by p / R
  // (radians) rectangle's square, and the extent that of the DEM's corners.
  const Srs geographic = Srs::fromUserInput("IAU_2015:49900");
  const DemGrid geo = orthoGrid(*sc.dem, {geographic, std::nullopt});
  const double r = demGrid.srs.semiMajorM;
  const double k = std::cos(sc.standardParallelDeg / kRadToDeg);
  const double resDeg = gt.pixelWidth / (r * std::sqrt(k)) * kRadToDeg;
  EXPECT_NEAR(geo.geoTransform.pixelWidth, resDeg, 1e-9 * resDeg);
  EXPECT_EQ(geo.geoTransform.pixelHeight, -geo.geoTransform.pixelWidth);
  const auto lonOf = [&](double x) { return sc.centralMeridianDeg + x / (r * k) * kRadToDeg; };
  const double lon0 = lonOf(gt.originX), lat0 = gt.originY / r * kRadToDeg;
  const double lon1 = lonOf(demX1), lat1 = demY1 / r * kRadToDeg;
  const double g = geo.geoTransform.pixelWidth;
  EXPECT_LE(geo.geoTransform.originX, lon0 + 1e-9);
  EXPECT_GT(geo.geoTransform.originX, lon0 - g);
  EXPECT_GE(geo.geoTransform.originY, lat0 - 1e-9);
  EXPECT_LT(geo.geoTransform.originY, lat0 + g);
  EXPECT_GE(geo.geoTransform.originX + geo.width * g, lon1 - 1e-9);
  EXPECT_LT(geo.geoTransform.originX + geo.width * g, lon1 + g);
  EXPECT_LE(geo.geoTransform.originY - geo.height * g, lat1 + 1e-9);
  EXPECT_GT(geo.geoTransform.originY - geo.height * g, lat1 - g);
  // Bad resolutions and another body.
  EXPECT_THROW(orthoGrid(*sc.dem, {std::nullopt, 0.0}), Error);
  EXPECT_THROW(orthoGrid(*sc.dem, {std::nullopt, -1.0}), Error);
  EXPECT_THROW(orthoGrid(*sc.dem, {std::nullopt, kNaN}), Error);
  try {
    orthoGrid(*sc.dem, {Srs::fromUserInput("IAU_2015:30100"), std::nullopt});
    ADD_FAILURE() << "a Moon SRS for a Mars DEM was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::INVALID_USE);
    EXPECT_NE(e.getMessage().find("no transformation"), std::string::npos) << e.getMessage();
  }
}

TEST_F(Orthoimage, GeographicAndPolarStereographicTargets) {
  const Scene& sc = scene();
  Executor executor({2});
  const char* polar = sc.centreLatitudeDeg >= 0.0 ? "IAU_2015:49930" : "IAU_2015:49935";
  for (const char* target : {"IAU_2015:49900", polar}) {
    OrthoOptions o;
    o.grid.targetSrs = Srs::fromUserInput(target);
    const fs::path out = tmpDir() / (std::string("target_") + (target + 9) + ".tif");
    const OrthoSummary sum = writeOrthoimage(*sc.model, sc.imageNoNodata, *sc.dem, out, o, executor);
    // The SRS as GeoTIFF keeps it (its keys do not carry every WKT2 detail).
    const Srs written = Srs::fromUserInput(readBack(out).srsWkt);
    EXPECT_EQ(written.kind, o.grid.targetSrs->kind) << target;
    EXPECT_EQ(written.semiMajorM, o.grid.targetSrs->semiMajorM) << target;
    // The grid is the DEM's extent: about as many pixels as the DEM, more for the box
    // around a turned or curved outline.
    EXPECT_GT(sum.pixels, sc.dem->grid().pixelCount() * 9 / 10) << target;
    EXPECT_LT(sum.pixels, sc.dem->grid().pixelCount() * 3) << target;
    const std::size_t checked = checkAgainstFunction(out, sum.grid, ResampleMethod::bilinear, false);
    // A polar stereographic box around the DEM's turned outline is mostly off the footprint.
    EXPECT_GT(checked, sum.pixels / 20) << target;
  }
}

TEST_F(Orthoimage, IdenticalWhateverTheThreadCount) {
  const Scene& sc = scene();
  for (const bool otherSrs : {false, true}) {
    OrthoOptions o;
    o.method = ResampleMethod::cubic;
    // Small blocks: many tiles, so that the threads share them out.
    o.creationOptions = {"BLOCKXSIZE=32", "BLOCKYSIZE=16"};
    if (otherSrs) o.grid.targetSrs = Srs::fromUserInput("IAU_2015:49900");
    std::vector<Raster> results;
    for (int threads : {1, 2}) {
      Executor executor({threads});
      const fs::path out = tmpDir() / ("threads_" + std::to_string(threads) + ".tif");
      writeOrthoimage(*sc.model, sc.image, *sc.dem, out, o, executor);
      results.push_back(readBack(out));
    }
    for (std::size_t k = 1; k < results.size(); ++k) {
      ASSERT_EQ(results[k].values.size(), results[0].values.size());
      EXPECT_EQ(std::memcmp(results[k].values.data(), results[0].values.data(),
                            results[0].values.size() * sizeof(float)),
                0)
          << "threads differ, other SRS: " << otherSrs;
    }
  }
}

// Blocks of output pixels no image pixel sees are written as nodata without solving them
// (outside_tile.h): on the DEM's grid and on a polar stereographic box mostly off the
// footprint, the same nodata mask, statuses and values as with every pixel solved.
TEST_F(Orthoimage, PixelsNoImagePixelSeesAreSkippedWithTheSameOutput) {
  const Scene& sc = scene();
  const char* polar = sc.centreLatitudeDeg >= 0.0 ? "IAU_2015:49930" : "IAU_2015:49935";
  for (const char* target : {"", polar}) {
    SCOPED_TRACE(target);
    OrthoOptions o;
    o.creationOptions = {"BLOCKXSIZE=64", "BLOCKYSIZE=64"};
    if (*target != '\0') o.grid.targetSrs = Srs::fromUserInput(target);
    Executor executor({2});
    const fs::path skippingPath = tmpDir() / "skipping.tif", solvingPath = tmpDir() / "solving.tif";
    const OrthoSummary skipping =
        writeOrthoimage(*sc.model, sc.image, *sc.dem, skippingPath, o, executor);
    o.skipTilesOutsideImage = false;
    const OrthoSummary solving =
        writeOrthoimage(*sc.model, sc.image, *sc.dem, solvingPath, o, executor);
    EXPECT_GT(skipping.outsideSkipped, skipping.pixels / 10);
    EXPECT_EQ(solving.outsideSkipped, 0u);
    EXPECT_EQ(skipping.valid, solving.valid);
    EXPECT_EQ(skipping.demNodata, solving.demNodata);
    EXPECT_EQ(skipping.groundToImage.counts, solving.groundToImage.counts);
    const Raster a = readBack(skippingPath), b = readBack(solvingPath);
    ASSERT_EQ(a.values.size(), b.values.size());
    std::size_t maskDiffers = 0;
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      if (std::isnan(a.values[i]) != std::isnan(b.values[i])) {
        ++maskDiffers;
      } else if (!std::isnan(a.values[i])) {
        worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
      }
    }
    EXPECT_EQ(maskDiffers, 0u);
    EXPECT_LT(worst, 1e-4f);  // Float32 values of up to ~520 from points 1e-9 px apart
    checkAgainstFunction(skippingPath, skipping.grid, ResampleMethod::bilinear, true);
    std::printf("%s: %zu of %zu pixels skipped, %zu valid\n", *target ? target : "DEM grid",
                skipping.outsideSkipped, skipping.pixels, skipping.valid);
  }
}

TEST_F(Orthoimage, NodataValueAndStripedOutput) {
  const Scene& sc = scene();
  Executor executor({2});
  OrthoOptions o;
  o.nodata = -32768.0;
  o.creationOptions = {"TILED=NO"};
  const fs::path out = tmpDir() / "nodata_value.tif";
  const OrthoSummary sum = writeOrthoimage(*sc.model, sc.image, *sc.dem, out, o, executor);
  const Raster r = readBack(out);
  ASSERT_TRUE(r.nodata.has_value());
  EXPECT_EQ(*r.nodata, -32768.0);
  std::size_t valid = 0, nodata = 0;
  for (float v : r.values) {
    EXPECT_FALSE(std::isnan(v));
    valid += v != -32768.0f;
    nodata += v == -32768.0f;
  }
  EXPECT_EQ(valid, sum.valid);
  EXPECT_GT(nodata, 0u);
  // The same values as with NaN nodata.
  const Raster plain = readBack(tmpDir() / "dem_grid.tif");
  if (plain.values.size() == r.values.size()) {
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      if (std::isnan(plain.values[i])) {
        EXPECT_EQ(r.values[i], -32768.0f);
      } else {
        EXPECT_EQ(r.values[i], plain.values[i]);
      }
    }
  }
}

TEST_F(Orthoimage, BadInputsLeaveNothing) {
  const Scene& sc = scene();
  Executor executor({2});
  const auto expectFailure = [&](const fs::path& image, const OrthoOptions& o, const std::string& stem,
                                 const std::string& words, const Progress& progress) {
    const fs::path out = tmpDir() / (stem + ".tif");
    try {
      writeOrthoimage(*sc.model, image, *sc.dem, out, o, executor, progress);
      ADD_FAILURE() << stem << ": no error";
    } catch (const Error& e) {
      EXPECT_NE(e.getMessage().find(words), std::string::npos) << stem << ": " << e.getMessage();
      EXPECT_EQ(e.getMessage().find('\n'), std::string::npos) << "one line: " << e.getMessage();
    }
    EXPECT_EQ(filesNamed(stem), 0u) << stem;
  };
  OrthoOptions o;
  o.modelLabel = "ctx_isd.json";
  expectFailure(sc.smallImage, o, "bad_size",
                "it is 400 lines x 5000 samples, ctx_isd.json describes 400 lines x 5056 samples",
                Progress::quiet());
  expectFailure(tmpDir() / "no_such_image.tif", o, "bad_image", "no_such_image.tif", Progress::quiet());
  OrthoOptions moon = o;
  moon.grid.targetSrs = Srs::fromUserInput("IAU_2015:30100");
  expectFailure(sc.image, moon, "bad_srs", "no transformation", Progress::quiet());
  // Cancelled half way through by the progress callback.
  int calls = 0;
  const auto cancelAfterSome = [](double fraction, const char*, void* data) -> int {
    ++*static_cast<int*>(data);
    return fraction < 0.3 ? TRUE : FALSE;
  };
  OrthoOptions small = o;
  small.creationOptions = {"BLOCKXSIZE=16", "BLOCKYSIZE=16"};
  Executor one({1});
  const fs::path out = tmpDir() / "cancelled.tif";
  EXPECT_THROW(writeOrthoimage(*sc.model, sc.image, *sc.dem, out, small, one,
                               Progress::fromGdal(cancelAfterSome, &calls)),
               Error);
  EXPECT_GT(calls, 1);
  EXPECT_EQ(filesNamed("cancelled"), 0u);
}

}  // namespace
}  // namespace swath
