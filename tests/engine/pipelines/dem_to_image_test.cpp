// The DEM-to-image lookup table on real ISDs (CTX line scanner, MESSENGER MDIS frame camera)
// over synthetic DEMs made for their footprints. Every valid entry is checked against an
// independent computation: the pixel centre's body-fixed point through OGR (not the
// pipeline's closed form) and the model's own cold-started groundToImage, to 1e-6 px. Nodata
// where the DEM has none and where the model's pixel is outside the image; the same file for
// 1, 2 and 3 threads; the closed-form and OGR map -> body-fixed paths agree; bad inputs and a
// cancelled run leave nothing behind.

#include "reference.h"

#include <swath/error.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs_transform.h>
#include <swath/synthetic/synthetic_dem.h>

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include "scratch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr float kDemNodata = -32768.0f;

fs::path freshDir() { return test::freshTestDir("dem_to_image"); }

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

const SensorModel& ctx() {
  static const SensorModel m =
      SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  return m;
}

const SensorModel& mdis() {
  static const SensorModel m =
      SensorModel::fromIsdFile(test::sharedDir() / "isds" / "messmdis_isd.json");
  return m;
}

/// Where the model sees the ground: the image centre's longitude and latitude in `srs`'s own
/// geographic CRS (geodetic on an ellipsoid: kilometres from the geocentric latitude on Mars,
/// more than a CTX footprint) and the pixel size (m) that makes a size x size DEM `footprints`
/// times the footprint's shorter side.
struct Footprint {
  double lonDeg, latDeg, pixelM;
};

Footprint footprintOf(const SensorModel& m, int size, const std::string& srs,
                      double footprints = 1.5) {
  const auto c = m.imageToGroundPoint(0.5 * m.lines(), 0.5 * m.samples(), 0.0);
  const auto top = m.imageToGroundPoint(0.0, 0.5 * m.samples(), 0.0);
  const auto bottom = m.imageToGroundPoint(m.lines(), 0.5 * m.samples(), 0.0);
  const auto left = m.imageToGroundPoint(0.5 * m.lines(), 0.0, 0.0);
  const auto right = m.imageToGroundPoint(0.5 * m.lines(), m.samples(), 0.0);
  const auto dist = [](const auto& a, const auto& b) {
    return std::hypot(a.xyzM[0] - b.xyzM[0], a.xyzM[1] - b.xyzM[1], a.xyzM[2] - b.xyzM[2]);
  };
  const double shorter = std::min(dist(top, bottom), dist(left, right));
  const Srs map = Srs::fromUserInput(srs);
  std::vector<double> x{c.xyzM[0]}, y{c.xyzM[1]}, z{c.xyzM[2]};
  std::vector<PointStatus> status(1);
  SrsTransform(bodyFixedSrsOf(map), geographicSrsOf(map))
      .transform(XyzIn{x, y, z}, XyzOut{x, y, z}, status);
  return {x[0], y[0], footprints * shorter / size};
}

std::string radiiText(const SensorModel& m) {
  const EllipsoidRadii r = m.ellipsoid();
  return "+a=" + std::to_string(r.semiMajorM) + " +b=" + std::to_string(r.semiMinorM);
}

/// A synthetic DEM of width x height pixels in `srs` centred on the model's footprint (its
/// longer side `footprints` times the footprint's shorter one), with gentler relief than the
/// default (the footprints are a few km).
SyntheticDem demFor(const SensorModel& m, const std::string& srs, int width, int height,
                    double footprints = 1.5) {
  const Footprint f = footprintOf(m, std::max(width, height), srs, footprints);
  SyntheticDemOptions o;
  o.width = width;
  o.height = height;
  o.pixelSizeM = f.pixelM;
  o.centreLongitudeDeg = f.lonDeg;
  o.centreLatitudeDeg = f.latDeg;
  o.srs = srs;
  o.seed = 7;
  o.craterCount = 20;
  o.regionalAmplitudeM = 300.0;
  o.roughAmplitudeM = 60.0;
  Executor executor(ParallelOptions{.threads = 1});
  return makeSyntheticDem(o, executor);
}

/// Writes `heights` on `grid`, with `nodata` declared when given.
void writeDem(const fs::path& path, const DemGrid& grid, const std::vector<float>& heights,
              std::optional<double> nodata = std::nullopt) {
  RasterSpec spec;
  spec.width = grid.width;
  spec.height = grid.height;
  spec.geoTransform = grid.geoTransform;
  spec.srs = grid.srs;
  spec.type = BandType::float32;
  spec.nodata = nodata;
  RasterWriter writer(path, spec);
  writer.write(1, {0, 0, grid.width, grid.height}, std::span<const float>(heights));
  writer.commit();
}

/// A hole of DEM nodata (a rectangle in the middle) and a column of NaN.
std::vector<float> withHoles(const SyntheticDem& dem) {
  std::vector<float> h = dem.heightsM;
  const int w = dem.grid.width;
  for (int r = dem.grid.height / 3; r < dem.grid.height / 3 + 20; ++r) {
    for (int c = w / 2; c < w / 2 + 30; ++c) h[static_cast<std::size_t>(r) * w + c] = kDemNodata;
  }
  for (int r = 0; r < dem.grid.height; ++r) h[static_cast<std::size_t>(r) * w + 7] = NAN;
  return h;
}

struct Lut {
  int width = 0, height = 0;
  std::vector<double> line, sample;
};

Lut readLut(const fs::path& path) {
  const RasterReader r(path);
  Lut lut;
  lut.width = r.width();
  lut.height = r.height();
  const RasterWindow all{0, 0, r.width(), r.height()};
  lut.line.resize(all.pixelCount());
  lut.sample.resize(all.pixelCount());
  r.read(1, all, lut.line);
  r.read(2, all, lut.sample);
  return lut;
}

/// What checkAgainstModel found.
struct Check {
  std::size_t valid = 0, demNodata = 0, outside = 0;
  double maxErrorPx = 0.0;
};

/// Every LUT entry against the independent computation (see the file's comment).
Check checkAgainstModel(const SensorModel& m, const fs::path& demPath, const Lut& lut) {
  const RasterReader dem(demPath, SrsRequirement::required);
  const RasterWindow all{0, 0, dem.width(), dem.height()};
  std::vector<double> heights(all.pixelCount());
  dem.read(1, all, heights);
  const std::optional<double> nodata = dem.nodata(1);
  std::vector<double> x(all.pixelCount()), y(x.size()), z(x.size());
  for (int r = 0; r < dem.height(); ++r) {
    for (int c = 0; c < dem.width(); ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * dem.width() + c;
      mapFromPixel(dem.geoTransform(), r + 0.5, c + 0.5, x[i], y[i]);
      z[i] = heights[i];
    }
  }
  std::vector<PointStatus> status(x.size());
  SrsTransform::bodyFromMap(dem.srs()).transform(XyzIn{x, y, z}, XyzOut{x, y, z}, status);
  Check out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool missing = std::isnan(heights[i]) || (nodata && heights[i] == *nodata);
    if (missing) {
      ++out.demNodata;
      EXPECT_TRUE(std::isnan(lut.line[i]) && std::isnan(lut.sample[i])) << "pixel " << i;
      continue;
    }
    const SensorModel::Pixel p = m.groundToImagePoint(x[i], y[i], z[i]);
    const bool seen = p.status == PointStatus::ok && p.line >= 0.0 && p.line <= m.lines() &&
                      p.sample >= 0.0 && p.sample <= m.samples();
    if (std::isnan(lut.line[i])) {
      ++out.outside;
      EXPECT_TRUE(std::isnan(lut.sample[i]));
      // A point right on the image's edge may fall either side within the tolerance.
      if (seen) {
        EXPECT_TRUE(p.line < 1e-6 || p.line > m.lines() - 1e-6 || p.sample < 1e-6 ||
                    p.sample > m.samples() - 1e-6)
            << "pixel " << i << " is seen at " << p.line << ", " << p.sample;
      }
      continue;
    }
    ++out.valid;
    EXPECT_EQ(p.status, PointStatus::ok) << "pixel " << i;
    const double e = std::max(std::abs(lut.line[i] - p.line), std::abs(lut.sample[i] - p.sample));
    out.maxErrorPx = std::max(out.maxErrorPx, e);
    EXPECT_LE(e, 1e-6) << "pixel " << i << ": LUT " << lut.line[i] << ", " << lut.sample[i]
                       << ", model " << p.line << ", " << p.sample;
    EXPECT_TRUE(lut.line[i] >= 0.0 && lut.line[i] <= m.lines());
    EXPECT_TRUE(lut.sample[i] >= 0.0 && lut.sample[i] <= m.samples());
  }
  return out;
}

DemToImageSummary run(const SensorModel& m, const fs::path& dem, const fs::path& out,
                      int threads, DemToImageOptions options = {}) {
  Executor executor(ParallelOptions{.threads = threads});
  return demToImage(m, dem, out, options, executor);
}

std::string ctxEllipsoidEqc() { return "+proj=eqc " + radiiText(ctx()) + " +units=m +no_defs"; }

/// Mercury is a sphere in MDIS's ISD: an SRS on its radius.
std::string mdisSphereEqc() {
  return "+proj=eqc +R=" + std::to_string(mdis().ellipsoid().semiMajorM) + " +units=m +no_defs";
}

/// A real ISD with an equirectangular SRS of its body.
struct IsdCase {
  const SensorModel* model;
  std::string srs;
  const char* name;
};

/// CTX (a line scanner) and MESSENGER MDIS (a frame camera).
std::vector<IsdCase> ctxAndMdis() {
  return {{&ctx(), ctxEllipsoidEqc(), "ctx"}, {&mdis(), mdisSphereEqc(), "mdis"}};
}

TEST(DemToImage, LineScannerLutProjectsBackWithinAMicropixel) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  // Not a multiple of the 256 x 256 block: partial tiles on the right and at the bottom.
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 300, 280);
  writeDem(dir / "dem.tif", dem.grid, withHoles(dem), kDemNodata);
  DemToImageOptions o;
  o.isdName = "ctx_isd.json";
  const DemToImageSummary s = run(ctx(), dir / "dem.tif", dir / "lut.tif", 2, o);

  EXPECT_TRUE(s.separableGrid);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();  // the DEM has the ISD's radii
  EXPECT_EQ(s.pixels, 300u * 280u);
  EXPECT_EQ(s.valid + s.demNodata + s.outsideImage + s.modelFailed, s.pixels);
  EXPECT_EQ(s.demNodata, 20u * 30u + 280u);
  const Check c = checkAgainstModel(ctx(), dir / "dem.tif", readLut(dir / "lut.tif"));
  EXPECT_EQ(c.valid, s.valid);
  EXPECT_EQ(c.demNodata, s.demNodata);
  EXPECT_EQ(c.outside, s.outsideImage + s.modelFailed);
  // The DEM is 1.5 times the footprint along the track: about a third of it is not seen.
  EXPECT_GT(s.valid, s.pixels / 2);
  EXPECT_GT(s.outsideImage, s.pixels / 10);
  // The warm start does what it is for: about two residuals a point, few cold starts.
  EXPECT_LT(s.residualEvaluations, 3 * (s.pixels - s.demNodata));
  EXPECT_LT(s.coldStarts, s.pixels / 20);
  // The fast projector (engine/src/sensors/line_scan_projector.h) is the model's groundToImage to the
  // rounding of the model's own arithmetic, far inside the micropixel the LUT promises, and
  // never needs the exact search on this DEM.
  EXPECT_LE(c.maxErrorPx, 1e-8);
  EXPECT_EQ(s.coldStarts, 0u);
  std::printf("ctx: %zu valid, max error %.2e px, %.2f residuals a point, %zu cold starts\n",
              s.valid, c.maxErrorPx,
              static_cast<double>(s.residualEvaluations) / (s.pixels - s.demNodata), s.coldStarts);
}

TEST(DemToImage, OutputIsOnTheDemGridWithItsConventionInTheMetadata) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 64, 48);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  DemToImageOptions o;
  o.isdName = "ctx_isd.json";
  o.nodata = -1.0;
  run(ctx(), dir / "dem.tif", dir / "lut.tif", 1, o);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"dem.tif", "lut.tif"}));

  const RasterReader lut(dir / "lut.tif", SrsRequirement::required);
  EXPECT_EQ(lut.width(), 64);
  EXPECT_EQ(lut.height(), 48);
  EXPECT_EQ(lut.bandCount(), 2);
  EXPECT_EQ(lut.bandDescription(1), "line");
  EXPECT_EQ(lut.bandDescription(2), "sample");
  EXPECT_EQ(lut.bandTypeName(1), "Float64");
  EXPECT_EQ(lut.nodata(1), -1.0);
  EXPECT_EQ(lut.nodata(2), -1.0);
  const GeoTransform& a = lut.geoTransform();
  const GeoTransform& b = dem.grid.geoTransform;
  EXPECT_EQ(a.originX, b.originX);
  EXPECT_EQ(a.originY, b.originY);
  EXPECT_EQ(a.pixelWidth, b.pixelWidth);
  EXPECT_EQ(a.pixelHeight, b.pixelHeight);
  EXPECT_DOUBLE_EQ(lut.srs().semiMajorM, ctx().ellipsoid().semiMajorM);
  EXPECT_DOUBLE_EQ(lut.srs().semiMinorM, ctx().ellipsoid().semiMinorM);
  GDALDataset& ds = lut.dataset();
  EXPECT_STREQ(ds.GetMetadataItem(kImageCoordinatesKey), kImageCoordinatesValue);
  EXPECT_STREQ(ds.GetMetadataItem("SWATH_ISD"), "ctx_isd.json");
  EXPECT_STREQ(ds.GetMetadataItem("SWATH_IMAGE_LINES"), "400");
  EXPECT_STREQ(ds.GetMetadataItem("SWATH_IMAGE_SAMPLES"), "5056");
  EXPECT_STREQ(ds.GetMetadataItem("SWATH_SENSOR_MODEL"), "line scanner");
  // The nodata value is the one asked for.
  const Lut values = readLut(dir / "lut.tif");
  const auto unseen = std::count(values.line.begin(), values.line.end(), -1.0);
  EXPECT_GT(unseen, 0);
  EXPECT_EQ(std::count(values.line.begin(), values.line.end(), -1.0),
            std::count(values.sample.begin(), values.sample.end(), -1.0));
}

TEST(DemToImage, IdenticalFilesForOneTwoAndThreeThreads) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 300, 280);
  writeDem(dir / "dem.tif", dem.grid, withHoles(dem), kDemNodata);
  run(ctx(), dir / "dem.tif", dir / "one.tif", 1);
  run(ctx(), dir / "dem.tif", dir / "two.tif", 2);
  run(ctx(), dir / "dem.tif", dir / "three.tif", 3);
  const Lut one = readLut(dir / "one.tif");
  for (const char* name : {"two.tif", "three.tif"}) {
    const Lut other = readLut(dir / name);
    ASSERT_EQ(other.line.size(), one.line.size());
    // Bit for bit, NaN included.
    EXPECT_EQ(std::memcmp(one.line.data(), other.line.data(), one.line.size() * sizeof(double)), 0)
        << name;
    EXPECT_EQ(
        std::memcmp(one.sample.data(), other.sample.data(), one.sample.size() * sizeof(double)), 0)
        << name;
  }
}

TEST(DemToImage, GeographicAndObliqueStereographicDems) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const Footprint f = footprintOf(ctx(), 200, ctxEllipsoidEqc());
  // The same relief on a geographic grid of the ISD's ellipsoid (separable: closed form)...
  const SyntheticDem projected = demFor(ctx(), ctxEllipsoidEqc(), 200, 200);
  DemGrid geographic = projected.grid;
  geographic.srs = Srs::fromUserInput("+proj=longlat " + radiiText(ctx()) + " +no_defs");
  const double degPerM = kDeg / ctx().ellipsoid().semiMajorM;
  const double stepDeg = f.pixelM * degPerM;
  geographic.geoTransform = {f.lonDeg - 100 * stepDeg, stepDeg, 0.0,
                             f.latDeg + 100 * stepDeg, 0.0, -stepDeg};
  writeDem(dir / "geographic.tif", geographic, projected.heightsM);
  const DemToImageSummary g = run(ctx(), dir / "geographic.tif", dir / "geographic_lut.tif", 2);
  EXPECT_TRUE(g.separableGrid);
  const Check cg = checkAgainstModel(ctx(), dir / "geographic.tif", readLut(dir / "geographic_lut.tif"));
  EXPECT_EQ(cg.valid, g.valid);
  EXPECT_GT(g.valid, g.pixels / 2);

  // ... and an oblique stereographic one centred on the footprint (not separable: OGR).
  const std::string stere = "+proj=stere +lat_0=" + std::to_string(f.latDeg) +
                            " +lon_0=" + std::to_string(f.lonDeg) + " +k=1 " +
                            radiiText(ctx()) + " +units=m +no_defs";
  const SyntheticDem s = demFor(ctx(), stere, 200, 200);
  writeDem(dir / "stere.tif", s.grid, s.heightsM);
  const DemToImageSummary st = run(ctx(), dir / "stere.tif", dir / "stere_lut.tif", 2);
  EXPECT_FALSE(st.separableGrid);
  const Check cs = checkAgainstModel(ctx(), dir / "stere.tif", readLut(dir / "stere_lut.tif"));
  EXPECT_EQ(cs.valid, st.valid);
  EXPECT_GT(st.valid, st.pixels / 2);
}

TEST(DemToImage, ClosedFormAndOgrBodyFixedPointsAgree) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 120, 100);
  writeDem(dir / "dem.tif", dem.grid, withHoles(dem), kDemNodata);
  DemGrid geographic = dem.grid;
  geographic.srs = Srs::fromUserInput("IAU_2015:49900");  // the Mars sphere, longitude-latitude
  geographic.geoTransform = {137.1, 1e-3, 0.0, -4.5, 0.0, -1e-3};
  writeDem(dir / "geographic.tif", geographic, withHoles(dem), kDemNodata);
  for (const char* name : {"dem.tif", "geographic.tif"}) {
    const RasterReader r(dir / name, SrsRequirement::required);
    const RasterWindow w{3, 5, 100, 90};
    const DemBodyPoints closed = demBodyPoints(r, w);
    const DemBodyPoints ogr = demBodyPoints(r, w, MapToBodyPath::ogr);
    EXPECT_TRUE(closed.separable) << name;
    EXPECT_FALSE(ogr.separable) << name;
    double worst = 0.0;
    std::size_t missing = 0;
    for (std::size_t i = 0; i < closed.x.size(); ++i) {
      if (std::isnan(closed.x[i])) {
        ++missing;
        EXPECT_TRUE(std::isnan(ogr.x[i]));
        continue;
      }
      worst = std::max(worst, std::hypot(closed.x[i] - ogr.x[i], closed.y[i] - ogr.y[i],
                                         closed.z[i] - ogr.z[i]));
    }
    EXPECT_LE(worst, 1e-6) << name;
    EXPECT_GT(missing, 0u);  // the hole and the NaN column are in the window
    std::printf("%s: closed form vs OGR, largest difference %.2e m\n", name, worst);
  }
}

TEST(DemToImage, ForcedOgrPathGivesTheSameLut) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 160, 120);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  run(ctx(), dir / "dem.tif", dir / "closed.tif", 2);
  DemToImageOptions o;
  o.mapToBody = MapToBodyPath::ogr;
  const DemToImageSummary s = run(ctx(), dir / "dem.tif", dir / "ogr.tif", 2, o);
  EXPECT_FALSE(s.separableGrid);
  const Lut a = readLut(dir / "closed.tif");
  const Lut b = readLut(dir / "ogr.tif");
  double worst = 0.0;
  for (std::size_t i = 0; i < a.line.size(); ++i) {
    ASSERT_EQ(std::isnan(a.line[i]), std::isnan(b.line[i])) << "pixel " << i;
    if (std::isnan(a.line[i])) continue;
    worst = std::max({worst, std::abs(a.line[i] - b.line[i]), std::abs(a.sample[i] - b.sample[i])});
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(DemToImage, Float32OutputRoundsTheFloat64One) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 100, 90);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  run(ctx(), dir / "dem.tif", dir / "f64.tif", 1);
  DemToImageOptions o;
  o.type = BandType::float32;
  run(ctx(), dir / "dem.tif", dir / "f32.tif", 1, o);
  EXPECT_EQ(RasterReader(dir / "f32.tif").bandTypeName(1), "Float32");
  const Lut a = readLut(dir / "f64.tif");
  const Lut b = readLut(dir / "f32.tif");
  for (std::size_t i = 0; i < a.line.size(); ++i) {
    if (std::isnan(a.line[i])) {
      EXPECT_TRUE(std::isnan(b.line[i]));
      continue;
    }
    EXPECT_EQ(b.line[i], static_cast<double>(static_cast<float>(a.line[i])));
    EXPECT_EQ(b.sample[i], static_cast<double>(static_cast<float>(a.sample[i])));
  }
}

TEST(DemToImage, FrameCameraLutProjectsBackWithinAMicropixel) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(mdis(), mdisSphereEqc(), 256, 256);
  writeDem(dir / "dem.tif", dem.grid, withHoles(dem), kDemNodata);
  const DemToImageSummary s = run(mdis(), dir / "dem.tif", dir / "lut.tif", 2);
  EXPECT_TRUE(s.separableGrid);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.valid + s.demNodata + s.outsideImage + s.modelFailed, s.pixels);
  const Check c = checkAgainstModel(mdis(), dir / "dem.tif", readLut(dir / "lut.tif"));
  EXPECT_EQ(c.valid, s.valid);
  EXPECT_GT(s.valid, s.pixels / 4);
  EXPECT_GT(s.outsideImage, s.pixels / 4);
  std::printf("mdis: %zu valid, max error %.2e px\n", s.valid, c.maxErrorPx);
}

/// The bounded-error mode against the exact LUT of the same DEM, whole raster: the same
/// nodata mask, every valid pixel within the threshold; returns the largest difference.
double expectWithinThreshold(const Lut& exact, const Lut& approx, double thresholdPx) {
  EXPECT_EQ(exact.line.size(), approx.line.size());
  double worst = 0.0;
  std::size_t maskDiffers = 0, beyond = 0;
  for (std::size_t i = 0; i < exact.line.size(); ++i) {
    if (std::isnan(exact.line[i]) != std::isnan(approx.line[i]) ||
        std::isnan(exact.sample[i]) != std::isnan(approx.sample[i])) {
      ++maskDiffers;
      continue;
    }
    if (std::isnan(exact.line[i])) continue;
    const double e = std::max(std::abs(exact.line[i] - approx.line[i]),
                              std::abs(exact.sample[i] - approx.sample[i]));
    worst = std::max(worst, e);
    beyond += e > thresholdPx ? 1 : 0;
  }
  EXPECT_EQ(maskDiffers, 0u);
  EXPECT_EQ(beyond, 0u) << "largest difference " << worst << " px";
  return worst;
}

// A DEM six times the footprint, in tiles of 128^2: most blocks of pixels are seen by no
// image pixel, and the boundary test (outside_tile.h) finds them without solving their
// pixels. The same nodata mask and counts as with every pixel solved, the same values to the
// solver's precision (a line scanner's warm-start chains run past the skipped pixels), and
// every pixel checked against the model.
TEST(DemToImage, PixelsNoImagePixelSeesAreSkippedWithTheSameOutput) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  for (const IsdCase& c : ctxAndMdis()) {
    SCOPED_TRACE(c.name);
    const SyntheticDem dem = demFor(*c.model, c.srs, 640, 640, 6.0);
    const fs::path demPath = dir / (std::string(c.name) + "_dem.tif");
    writeDem(demPath, dem.grid, withHoles(dem), kDemNodata);
    DemToImageOptions options;
    options.creationOptions = {"BLOCKXSIZE=128", "BLOCKYSIZE=128"};
    const DemToImageSummary skipping = run(*c.model, demPath, dir / "skipping.tif", 2, options);
    options.skipTilesOutsideImage = false;
    const DemToImageSummary solving = run(*c.model, demPath, dir / "solving.tif", 2, options);
    // Most of the pixels outside skipped, not all: the blocks along the footprint's edge.
    EXPECT_GT(skipping.outsideSkipped, skipping.outsideImage / 2);
    EXPECT_LT(skipping.outsideSkipped, skipping.outsideImage);
    EXPECT_EQ(solving.outsideSkipped, 0u);
    EXPECT_EQ(skipping.valid, solving.valid);
    EXPECT_EQ(skipping.outsideImage, solving.outsideImage);
    EXPECT_EQ(skipping.demNodata, solving.demNodata);
    EXPECT_EQ(skipping.modelFailed, solving.modelFailed);
    const Lut a = readLut(dir / "skipping.tif"), b = readLut(dir / "solving.tif");
    EXPECT_EQ(expectWithinThreshold(b, a, 1e-9) <= 1e-9, true);
    const Check check = checkAgainstModel(*c.model, demPath, a);
    EXPECT_EQ(check.valid, skipping.valid);
    EXPECT_GT(skipping.valid, 0u);
    std::printf("%s: %zu of %zu pixels outside the image skipped, %zu valid\n", c.name,
                skipping.outsideSkipped, skipping.outsideImage, skipping.valid);
  }
}

TEST(DemToImage, BoundedErrorModeStaysWithinItsThresholdOnRealIsds) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  for (const IsdCase& c : ctxAndMdis()) {
    SCOPED_TRACE(c.name);
    const SyntheticDem dem = demFor(*c.model, c.srs, 300, 280);
    const fs::path demPath = dir / (std::string(c.name) + "_dem.tif");
    writeDem(demPath, dem.grid, withHoles(dem), kDemNodata);
    run(*c.model, demPath, dir / "exact.tif", 2);
    const Lut exact = readLut(dir / "exact.tif");
    for (const double threshold : {0.01, 0.25}) {
      DemToImageOptions options;
      options.errorThresholdPx = threshold;
      const DemToImageSummary s = run(*c.model, demPath, dir / "approx.tif", 2, options);
      EXPECT_EQ(s.errorThresholdPx, threshold);
      // Most pixels interpolated, or the test would not test the interpolation.
      EXPECT_GT(s.interpolated, s.valid / 2) << threshold;
      EXPECT_LE(s.largestCheckedErrorPx, 0.5 * threshold);
      const double worst = expectWithinThreshold(exact, readLut(dir / "approx.tif"), threshold);
      std::printf("%s at %.2f px: %zu of %zu valid pixels interpolated, largest checked %.2e, "
                  "largest over the raster %.2e px\n",
                  c.name, threshold, s.interpolated, s.valid, s.largestCheckedErrorPx, worst);
    }
  }
}

TEST(DemToImage, BoundedErrorModeIsThreadCountIndependent) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 300, 280);
  writeDem(dir / "dem.tif", dem.grid, withHoles(dem), kDemNodata);
  DemToImageOptions options;
  options.errorThresholdPx = 0.05;
  run(ctx(), dir / "dem.tif", dir / "one.tif", 1, options);
  run(ctx(), dir / "dem.tif", dir / "three.tif", 3, options);
  const Lut one = readLut(dir / "one.tif"), three = readLut(dir / "three.tif");
  EXPECT_EQ(std::memcmp(one.line.data(), three.line.data(), one.line.size() * sizeof(double)), 0);
  EXPECT_EQ(
      std::memcmp(one.sample.data(), three.sample.data(), one.sample.size() * sizeof(double)), 0);
}

// A DEM hole costs the smallest cell around it (4 x 4 pixels solved one by one), not the
// whole cell the lattice starts from: cells with nodata are split before they are given up.
TEST(DemToImage, BoundedErrorModeSolvesOnlyTheSmallestCellAroundAHoleExactly) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 300, 280);
  std::vector<float> holed = dem.heightsM;
  const std::size_t hole = 150 * static_cast<std::size_t>(dem.grid.width) + 141;
  holed[hole] = kDemNodata;
  writeDem(dir / "whole.tif", dem.grid, dem.heightsM, kDemNodata);
  writeDem(dir / "holed.tif", dem.grid, holed, kDemNodata);
  DemToImageOptions options;
  options.errorThresholdPx = 0.05;
  const DemToImageSummary whole = run(ctx(), dir / "whole.tif", dir / "whole_lut.tif", 1, options);
  const DemToImageSummary withHole =
      run(ctx(), dir / "holed.tif", dir / "holed_lut.tif", 1, options);
  EXPECT_EQ(withHole.demNodata, 1u);
  EXPECT_EQ(withHole.valid + 1, whole.valid);
  EXPECT_GT(whole.interpolated, whole.valid / 2);
  EXPECT_GT(whole.interpolated, withHole.interpolated);
  EXPECT_LE(whole.interpolated - withHole.interpolated, 16u);
  const Lut lut = readLut(dir / "holed_lut.tif");
  EXPECT_TRUE(std::isnan(lut.line[hole]));
}

TEST(DemToImage, BoundedErrorModeRefusesANegativeThreshold) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 64, 64);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  DemToImageOptions options;
  options.errorThresholdPx = -1.0;
  EXPECT_THROW(run(ctx(), dir / "dem.tif", dir / "lut.tif", 1, options), Error);
  EXPECT_FALSE(fs::exists(dir / "lut.tif"));
}

TEST(DemToImage, WarnsWhenTheDemsRadiiAreNotTheIsds) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  // The Mars sphere (3396190 m) against CTX's ellipsoid (3396190, 3376200 m).
  const SyntheticDem dem = demFor(ctx(), "IAU_2015:49910", 64, 64);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  const DemToImageSummary s = run(ctx(), dir / "dem.tif", dir / "lut.tif", 1);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("radii"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("3376200"), std::string::npos) << s.warnings[0];
  // Heights are above the DEM's sphere: the check uses the DEM's own SRS.
  const Check c = checkAgainstModel(ctx(), dir / "dem.tif", readLut(dir / "lut.tif"));
  EXPECT_EQ(c.valid, s.valid);
}

/// Runs demToImage expecting swath::Error of `type` whose message names `named`; the folder
/// must then hold only `before`.
void expectFailure(const SensorModel& m, const fs::path& dem, const fs::path& out,
                   Error::ErrorType type, const std::string& named,
                   const Progress& progress = Progress::quiet()) {
  const fs::path dir = out.parent_path();
  const auto before = fs::exists(dir) ? listing(dir) : std::vector<std::string>{};
  Executor executor(ParallelOptions{.threads = 2});
  try {
    demToImage(m, dem, out, {}, executor, progress);
    ADD_FAILURE() << "no error for " << dem;
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), type) << e.getMessage();
    EXPECT_NE(e.getMessage().find(named), std::string::npos) << e.getMessage();
  }
  EXPECT_FALSE(fs::exists(out));
  if (fs::exists(dir)) {
    EXPECT_EQ(listing(dir), before);
  }
}

TEST(DemToImage, BadInputsLeaveNothingBehind) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  // A DEM without an SRS.
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 64, 64);
  {
    RasterSpec spec;
    spec.width = 64;
    spec.height = 64;
    spec.geoTransform = dem.grid.geoTransform;
    spec.type = BandType::float32;
    RasterWriter w(dir / "no_srs.tif", spec);
    w.write(1, {0, 0, 64, 64}, std::span<const float>(dem.heightsM));
    w.commit();
  }
  expectFailure(ctx(), dir / "no_srs.tif", dir / "lut.tif", Error::FILE_READ, "no_srs.tif");
  expectFailure(ctx(), dir / "missing.tif", dir / "lut.tif", Error::FILE_READ, "missing.tif");
  std::ofstream(dir / "garbage.tif") << "not a raster\n";
  expectFailure(ctx(), dir / "garbage.tif", dir / "lut.tif", Error::FILE_READ, "garbage.tif");
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  expectFailure(ctx(), dir / "dem.tif", dir / "no" / "such" / "lut.tif", Error::FILE_WRITE,
                "lut.tif");
}

TEST(DemToImage, CancelledRunLeavesNothingBehind) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir();
  const SyntheticDem dem = demFor(ctx(), ctxEllipsoidEqc(), 600, 300);
  writeDem(dir / "dem.tif", dem.grid, dem.heightsM);
  // Cancels once a tenth is done: several tiles remain.
  GDALProgressFunc cancelEarly = [](double fraction, const char*, void*) -> int {
    return fraction < 0.1 ? TRUE : FALSE;
  };
  expectFailure(ctx(), dir / "dem.tif", dir / "lut.tif", Error::FILE_WRITE, "cancelled",
                Progress::fromGdal(cancelEarly, nullptr));
}

}  // namespace
}  // namespace swath
