// swath's geolocation arrays: each element is where its pixel's ray meets the DEM (or the
// ellipsoid), the VRT makes GDAL's own gdalwarp -geoloc orthorectify the image with them onto
// the pixels swath computes, and bad inputs leave nothing behind.

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_dem.h>

#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>

#include "scratch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / std::numbers::pi;

fs::path freshDir(const std::string& name) {
  const fs::path dir = test::freshTestDir("geolocation_grid") / name;
  fs::create_directories(dir);
  return dir;
}

std::vector<double> band(const RasterReader& r, int b) {
  std::vector<double> v(static_cast<std::size_t>(r.width()) * r.height());
  r.read(b, RasterWindow{0, 0, r.width(), r.height()}, std::span<double>(v));
  return v;
}

struct Footprint {
  double lonDeg, latDeg;
};

Footprint centreOf(const SensorModel& model) {
  const auto c = model.imageToGroundPoint(model.lines() / 2.0, model.samples() / 2.0, 0.0);
  const EllipsoidRadii r = model.ellipsoid();
  const GeodeticPoint g = geodeticFromBody(c.xyzM[0], c.xyzM[1], c.xyzM[2], r.semiMajorM, r.semiMinorM, 1e-9);
  return {g.longitudeRad * kDeg, g.latitudeRad * kDeg};
}

/// A DEM GeoTIFF for the middle of CTX's footprint, on CTX's ellipsoid.
fs::path ctxDem(const SensorModel& model, const fs::path& dir, int size, double pixelM) {
  const Footprint f = centreOf(model);
  const EllipsoidRadii r = model.ellipsoid();
  SyntheticDemOptions o;
  o.width = o.height = size;
  o.pixelSizeM = pixelM;
  o.centreLongitudeDeg = f.lonDeg;
  o.centreLatitudeDeg = f.latDeg;
  o.srs = "+proj=eqc +lat_ts=" + std::to_string(f.latDeg) + " +lon_0=" + std::to_string(f.lonDeg) +
          " +a=" + std::to_string(r.semiMajorM) + " +b=" + std::to_string(r.semiMinorM) +
          " +units=m +no_defs";
  o.craterCount = 20;
  Executor executor({1});
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  const fs::path path = dir / "dem.tif";
  writeGridBand(path, dem.grid, dem.heightsM, "height");
  return path;
}

/// A two-band image of the ISD's size holding each pixel centre's own line and sample.
fs::path coordinateImage(const SensorModel& model, const fs::path& dir) {
  const fs::path path = dir / "image.tif";
  RasterSpec spec{model.samples(), model.lines(), GeoTransform{}, std::nullopt, {"line", "sample"},
                  BandType::float32, std::nullopt, {}};
  RasterWriter w(path, spec);
  std::vector<double> line, sample;
  for (int j = 0; j < model.lines(); ++j) {
    for (int i = 0; i < model.samples(); ++i) {
      line.push_back(j + 0.5);
      sample.push_back(i + 0.5);
    }
  }
  w.write(1, RasterWindow{0, 0, model.samples(), model.lines()}, std::span<const double>(line));
  w.write(2, RasterWindow{0, 0, model.samples(), model.lines()}, std::span<const double>(sample));
  w.commit();
  return path;
}

TEST(GeolocationGrid, ElementsAreWhereTheirPixelsMeetTheDem) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir("elements");
  const SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  const fs::path demPath = ctxDem(model, dir, 256, 24.0);
  GeolocationGridOptions o;
  o.step = 16;
  o.dem = demPath;
  Executor executor({2});
  const GeolocationGridResult r = writeGeolocationGrid(model, dir / "grid.tif", o, executor);
  EXPECT_EQ(r.columns, (5056 + 15) / 16);
  EXPECT_EQ(r.rows, 25);
  EXPECT_TRUE(r.warnings.empty());
  const RasterReader grid(dir / "grid.tif");
  ASSERT_EQ(grid.bandCount(), 3);
  EXPECT_EQ(grid.bandDescription(1), "longitude");
  const std::vector<double> lon = band(grid, 1), lat = band(grid, 2), h = band(grid, 3);
  const DemSurface dem = DemSurface::fromFile(demPath);
  const SrsTransform toMap(geographicSrsOf(dem.grid().srs), dem.grid().srs);
  const SrsTransform toBody = SrsTransform::bodyFromMap(dem.grid().srs);
  int valid = 0, off = 0;
  for (int j = 0; j < r.rows; ++j) {
    for (int i = 0; i < r.columns; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * r.columns + i;
      if (lon[k] == kGeolocationNodata) {
        ++off;
        EXPECT_EQ(lat[k], kGeolocationNodata);
        continue;
      }
      ++valid;
      std::vector<double> x{lon[k]}, y{lat[k]}, z{h[k]};
      std::vector<PointStatus> st(1);
      toMap.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, st);
      EXPECT_NEAR(h[k], dem.heightAt(x[0], y[0]), 1e-5);
      toBody.transform(XyzIn{x, y, z}, XyzOut{x, y, z}, st);
      const auto back = model.groundToImagePoint(x[0], y[0], z[0]);
      EXPECT_NEAR(back.line, (j + 0.5) * 16, 1e-5);
      EXPECT_NEAR(back.sample, (i + 0.5) * 16, 1e-5);
    }
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(off, 500);  // the DEM covers the middle of the swath only
}

// The bounded-error mode against the exact arrays, whole raster: the same nodata mask, and
// every point's ground point seen from within the threshold of its own pixel (projected back
// through the model, independently of the mode's own check).
TEST(GeolocationGrid, BoundedErrorModeStaysWithinItsThreshold) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir("approx");
  const SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  const fs::path demPath = ctxDem(model, dir, 256, 24.0);
  GeolocationGridOptions o;
  o.step = 2;
  o.dem = demPath;
  Executor executor({2});
  writeGeolocationGrid(model, dir / "exact.tif", o, executor);
  const RasterReader exact(dir / "exact.tif");
  const std::vector<double> exactLon = band(exact, 1);
  const DemSurface dem = DemSurface::fromFile(demPath);
  const SrsTransform toMap(geographicSrsOf(dem.grid().srs), dem.grid().srs);
  const SrsTransform toBody = SrsTransform::bodyFromMap(dem.grid().srs);
  for (const double threshold : {0.1, 0.5}) {
    SCOPED_TRACE(threshold);
    o.errorThresholdPx = threshold;
    const GeolocationGridResult r = writeGeolocationGrid(model, dir / "approx.tif", o, executor);
    EXPECT_EQ(r.errorThresholdPx, threshold);
    EXPECT_LE(r.largestCheckedErrorPx, 0.5 * threshold);
    const RasterReader grid(dir / "approx.tif");
    std::vector<double> x = band(grid, 1), y = band(grid, 2), z = band(grid, 3);
    std::size_t maskDiffers = 0, valid = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      maskDiffers += (x[k] == kGeolocationNodata) != (exactLon[k] == kGeolocationNodata);
      valid += x[k] != kGeolocationNodata;
    }
    EXPECT_EQ(maskDiffers, 0u);
    // Most valid points interpolated, or the test would not test the interpolation.
    EXPECT_GT(r.interpolated, valid / 2);
    // The valid points only, with the pixels they stand for.
    std::vector<double> gx, gy, gz, line, sample;
    for (int j = 0; j < r.rows; ++j) {
      for (int i = 0; i < r.columns; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * r.columns + i;
        if (x[k] == kGeolocationNodata) continue;
        gx.push_back(x[k]);
        gy.push_back(y[k]);
        gz.push_back(z[k]);
        line.push_back((j + 0.5) * o.step);
        sample.push_back((i + 0.5) * o.step);
      }
    }
    std::vector<PointStatus> st(gx.size());
    toMap.transform(XyzIn{gx, gy, gz}, XyzOut{gx, gy, gz}, st);
    toBody.transform(XyzIn{gx, gy, gz}, XyzOut{gx, gy, gz}, st);
    double worst = 0.0;
    for (std::size_t k = 0; k < gx.size(); ++k) {
      const auto back = model.groundToImagePoint(gx[k], gy[k], gz[k]);
      ASSERT_EQ(back.status, PointStatus::ok) << k;
      worst = std::max({worst, std::abs(back.line - line[k]), std::abs(back.sample - sample[k])});
    }
    EXPECT_LE(worst, threshold);
    std::printf("at %.2f px: %zu of %zu valid points interpolated, largest checked %.2e px, "
                "largest over the arrays %.2e px\n",
                threshold, r.interpolated, valid, r.largestCheckedErrorPx, worst);
  }
  o.errorThresholdPx = -1.0;
  EXPECT_THROW(writeGeolocationGrid(model, dir / "negative.tif", o, executor), Error);
  EXPECT_FALSE(fs::exists(dir / "negative.tif"));
}

TEST(GeolocationGrid, EllipsoidHeightWithoutDem) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir("ellipsoid");
  const SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  GeolocationGridOptions o;
  o.step = 100;
  o.heightM = -2500.0;
  Executor executor({1});
  const GeolocationGridResult r = writeGeolocationGrid(model, dir / "grid.tif", o, executor);
  EXPECT_EQ(r.points.count(PointStatus::ok), static_cast<std::size_t>(r.columns) * r.rows);
  const RasterReader grid(dir / "grid.tif");
  const std::vector<double> lon = band(grid, 1), lat = band(grid, 2), h = band(grid, 3);
  const EllipsoidRadii radii = model.ellipsoid();
  for (int j = 0; j < r.rows; ++j) {
    for (int i = 0; i < r.columns; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * r.columns + i;
      EXPECT_NEAR(h[k], -2500.0, 1e-6);
      const EcefVector p = bodyFromGeodetic(lat[k] / kDeg, lon[k] / kDeg, h[k], radii.semiMajorM,
                                            radii.semiMinorM);
      const auto back = model.groundToImagePoint(p.x, p.y, p.z);
      EXPECT_NEAR(back.line, (j + 0.5) * 100, 1e-6);
      EXPECT_NEAR(back.sample, (i + 0.5) * 100, 1e-6);
    }
  }
}

TEST(GeolocationGrid, GdalwarpGeolocOrthorectifiesOntoSwathsPixels) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir("gdalwarp");
  const SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  const fs::path demPath = ctxDem(model, dir, 192, 24.0);
  GeolocationGridOptions o;
  o.step = 2;  // GDAL interpolates between the elements
  o.dem = demPath;
  o.image = coordinateImage(model, dir);
  Executor executor({2});
  const GeolocationGridResult r = writeGeolocationGrid(model, dir / "grid.tif", o, executor);
  ASSERT_EQ(r.vrt, dir / "grid.vrt");

  // gdalwarp -geoloc onto the DEM's own grid, through GDAL's library entry point.
  const DemSurface dem = DemSurface::fromFile(demPath);
  const GeoTransform& gt = dem.grid().geoTransform;
  const std::vector<std::string> args = {
      "-geoloc", "-t_srs", dem.grid().srs.wkt, "-te", std::to_string(gt.originX),
      std::to_string(gt.originY + gt.pixelHeight * dem.grid().height),
      std::to_string(gt.originX + gt.pixelWidth * dem.grid().width), std::to_string(gt.originY),
      "-ts", std::to_string(dem.grid().width), std::to_string(dem.grid().height), "-r", "bilinear",
      "-dstnodata", "-9999", "-ot", "Float64"};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  GDALWarpAppOptions* warpOptions = GDALWarpAppOptionsNew(argv.data(), nullptr);
  ASSERT_NE(warpOptions, nullptr);
  GDALDatasetH source = GDALOpen(r.vrt.c_str(), GA_ReadOnly);
  ASSERT_NE(source, nullptr);
  int usageError = 0;
  const fs::path warped = dir / "warped.tif";
  GDALDatasetH out = GDALWarp(warped.c_str(), nullptr, 1, &source, warpOptions, &usageError);
  GDALWarpAppOptionsFree(warpOptions);
  ASSERT_NE(out, nullptr);
  GDALClose(out);
  GDALClose(source);

  // Each warped pixel holds the image position gdalwarp found for that map pixel; swath's
  // groundToImage of the pixel's ground point (DEM height) is the exact answer.
  const RasterReader w(warped);
  const std::vector<double> line = band(w, 1), sample = band(w, 2);
  const SrsTransform toBody = SrsTransform::bodyFromMap(dem.grid().srs);
  std::vector<double> errors;
  for (int j = 0; j < dem.grid().height; j += 3) {
    for (int i = 0; i < dem.grid().width; i += 3) {
      const std::size_t k = static_cast<std::size_t>(j) * dem.grid().width + i;
      if (line[k] == -9999.0) continue;
      double x = 0, y = 0;
      mapFromPixel(gt, j + 0.5, i + 0.5, x, y);
      std::vector<double> X{x}, Y{y}, Z{dem.heightAtPixel(j + 0.5, i + 0.5)};
      std::vector<PointStatus> st(1);
      toBody.transform(XyzIn{X, Y, Z}, XyzOut{X, Y, Z}, st);
      const auto exact = model.groundToImagePoint(X[0], Y[0], Z[0]);
      // Well inside the image only: gdalwarp's inverse is unreliable at the swath's edges.
      if (exact.line < 3 || exact.line > model.lines() - 3) continue;
      errors.push_back(std::hypot(line[k] - exact.line, sample[k] - exact.sample));
    }
  }
  ASSERT_GT(errors.size(), 1000u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  const double p95 = errors[errors.size() * 95 / 100];
  std::printf("gdalwarp -geoloc vs swath: %zu pixels, median %.3g px, 95%% %.3g px\n",
              errors.size(), median, p95);
  EXPECT_LT(median, 0.1);
  EXPECT_LT(p95, 0.5);
}

TEST(GeolocationGrid, BadInputsAreNamedAndLeaveNothing) {
  SWATH_REQUIRE_SHARED();
  const fs::path dir = freshDir("bad");
  const SensorModel model = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "ctx_isd.json");
  Executor executor({1});
  const auto messageOf = [&](const GeolocationGridOptions& o) {
    try {
      writeGeolocationGrid(model, dir / "grid.tif", o, executor);
    } catch (const Error& e) {
      return e.getMessage();
    }
    return std::string("no error");
  };
  GeolocationGridOptions missingDem;
  missingDem.dem = dir / "nodem.tif";
  EXPECT_NE(messageOf(missingDem).find("nodem.tif"), std::string::npos);
  GeolocationGridOptions badStep;
  badStep.step = 0;
  EXPECT_NE(messageOf(badStep).find("--step"), std::string::npos);
  // An image of another size.
  const fs::path small = dir / "small.tif";
  {
    RasterSpec spec{10, 10, GeoTransform{}, std::nullopt, {"v"}, BandType::float32, std::nullopt, {}};
    RasterWriter w(small, spec);
    std::vector<float> v(100, 1.0f);
    w.write(1, RasterWindow{0, 0, 10, 10}, std::span<const float>(v));
    w.commit();
  }
  GeolocationGridOptions wrongSize;
  wrongSize.image = small;
  wrongSize.step = 50;
  const std::string m = messageOf(wrongSize);
  EXPECT_NE(m.find("small.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("10 lines x 10 samples, but the ISD describes 400 lines x 5056 samples"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir / "grid.tif"));
  EXPECT_FALSE(fs::exists(dir / "grid.vrt"));
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".grid.tif"), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace swath
