// The synthetic scene: its ISDs read back through readIsd to what was written and to the
// physics they were designed from (a circular Keplerian orbit, Mars's rotation about z, the sun
// at the asked azimuth and elevation); the models built from them round trip; the image
// centre sees the DEM centre and both footprints lie well inside the DEM; every image pixel is
// the shaded relief where its ray meets the DEM; thread counts give identical scenes and files;
// a bad output folder leaves nothing behind.

#include <swath/error.h>
#include <swath/isd_reader.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_intersection.h>
#include <swath/synthetic/synthetic_scene.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMarsRadiusM = 3396190.0;
constexpr double kMarsGm = 4.2828e13;
// IAU WGCCRE 2009 Mars prime meridian: W = 176.63 + 350.89198226 d (d days past J2000).
constexpr double kW0Deg = 176.63;
constexpr double kWDotDegPerDay = 350.89198226;

SyntheticSceneOptions smallOptions() {
  SyntheticSceneOptions o;
  o.size = 64;
  o.seed = 7;
  return o;
}

const SyntheticScene& smallScene() {
  static const SyntheticScene scene = [] {
    Executor executor(ParallelOptions{.threads = 2});
    return makeSyntheticScene(smallOptions(), executor);
  }();
  return scene;
}

Isd lineScanIsd() { return readIsd(smallScene().lineScanIsd, "linescan.json"); }
Isd frameIsd() { return readIsd(smallScene().frameIsd, "frame.json"); }

std::vector<double> flat(const json& rows, double scale = 1.0) {
  std::vector<double> out;
  for (const json& row : rows) {
    for (const json& v : row) out.push_back(v.get<double>() * scale);
  }
  return out;
}

Eigen::Quaterniond quatXyzw(const std::vector<double>& q, std::size_t i) {
  return Eigen::Quaterniond(q[4 * i + 3], q[4 * i], q[4 * i + 1], q[4 * i + 2]);
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SWATH_TEST_TMP_DIR) / "synthetic_scene" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SyntheticScene, IsdsReadBackFieldByField) {
  const SyntheticScene& scene = smallScene();
  for (const auto& [document, isd] :
       {std::pair{scene.lineScanIsd, lineScanIsd()}, std::pair{scene.frameIsd, frameIsd()}}) {
    SCOPED_TRACE(isd.modelName);
    EXPECT_EQ(isd.modelName, document.at("name_model").get<std::string>());
    EXPECT_EQ(isd.lines, 64);
    EXPECT_EQ(isd.samples, 64);
    EXPECT_EQ(isd.centerTimeS, document.at("center_ephemeris_time").get<double>());
    EXPECT_EQ(isd.focalLengthMm,
              document.at("focal_length_model").at("focal_length").get<double>());
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(isd.focal2PixelLines[k], document.at("focal2pixel_lines")[k].get<double>());
      EXPECT_EQ(isd.focal2PixelSamples[k], document.at("focal2pixel_samples")[k].get<double>());
    }
    EXPECT_EQ(isd.detectorCenterLine, document.at("detector_center").at("line").get<double>());
    EXPECT_EQ(isd.detectorCenterSample, document.at("detector_center").at("sample").get<double>());
    EXPECT_EQ(isd.lineSumming, 1.0);
    EXPECT_EQ(isd.sampleSumming, 1.0);
    EXPECT_EQ(isd.distortion, RADIAL);
    EXPECT_EQ(isd.distortionCoefficients, document.at("optical_distortion")
                                              .at("radial")
                                              .at("coefficients")
                                              .get<std::vector<double>>());
    // The Mars sphere of the DEM's SRS, exactly: km as ALE writes them, read back as metres.
    EXPECT_EQ(isd.semiMajorM, kMarsRadiusM);
    EXPECT_EQ(isd.semiMinorM, kMarsRadiusM);
    EXPECT_EQ(isd.semiMajorM, scene.dem.grid.srs.semiMajorM);
    EXPECT_LE(isd.minHeightM,
              *std::min_element(scene.dem.heightsM.begin(), scene.dem.heightsM.end()));
    EXPECT_GE(isd.maxHeightM,
              *std::max_element(scene.dem.heightsM.begin(), scene.dem.heightsM.end()));
    // Ephemerides: km and km/s in the file, metres here; quaternions w first there, last here.
    const json& position = document.at("instrument_position");
    EXPECT_EQ(isd.instrumentPosition.timesS,
              position.at("ephemeris_times").get<std::vector<double>>());
    EXPECT_EQ(isd.instrumentPosition.positionsM, flat(position.at("positions"), 1000.0));
    EXPECT_EQ(isd.instrumentPosition.velocitiesMPerS, flat(position.at("velocities"), 1000.0));
    EXPECT_EQ(isd.instrumentPosition.referenceFrame, 1);
    for (const auto* table : {&isd.instrumentPointing, &isd.bodyRotation}) {
      const json& block =
          document.at(table == &isd.bodyRotation ? "body_rotation" : "instrument_pointing");
      const std::vector<double> wxyz = flat(block.at("quaternions"));
      ASSERT_EQ(table->quatsXyzw.size(), wxyz.size());
      for (std::size_t i = 0; i < wxyz.size() / 4; ++i) {
        EXPECT_EQ(table->quatsXyzw[4 * i + 3], wxyz[4 * i]);
        EXPECT_EQ(table->quatsXyzw[4 * i + 0], wxyz[4 * i + 1]);
        EXPECT_EQ(table->quatsXyzw[4 * i + 1], wxyz[4 * i + 2]);
        EXPECT_EQ(table->quatsXyzw[4 * i + 2], wxyz[4 * i + 3]);
      }
      EXPECT_EQ(table->angularVelocitiesRadPerS, flat(block.at("angular_velocities")));
    }
    const std::vector<double> constant =
        document.at("instrument_pointing").at("constant_rotation").get<std::vector<double>>();
    EXPECT_EQ(isd.instrumentPointing.constantRotationRowMajor, constant);
    EXPECT_EQ(isd.sunPosition.positionsM,
              flat(document.at("sun_position").at("positions"), 1000.0));
  }
  const Isd ls = lineScanIsd();
  ASSERT_EQ(ls.lineScanRate.size(), 1u);
  const json& rate = scene.lineScanIsd.at("line_scan_rate")[0];
  EXPECT_EQ(ls.lineScanRate[0].startLine, rate[0].get<double>());
  EXPECT_EQ(ls.lineScanRate[0].startTimeS, rate[1].get<double>());
  EXPECT_EQ(ls.lineScanRate[0].integrationTimeS, rate[2].get<double>());
  EXPECT_EQ(ls.startingTimeS, scene.lineScanIsd.at("starting_ephemeris_time").get<double>());
}

TEST(SyntheticScene, DesignFiguresAreWhatTheIsdsSay) {
  const SceneFacts& f = smallScene().facts;
  const Isd ls = lineScanIsd();
  const Isd fr = frameIsd();
  EXPECT_EQ(ls.focalLengthMm, f.lineScanFocalLengthMm);
  EXPECT_EQ(fr.focalLengthMm, f.frameFocalLengthMm);
  // Focal length = pitch x altitude / GSD, and focal2pixel is one over the pitch.
  EXPECT_NEAR(f.lineScanFocalLengthMm, f.lineScanPixelPitchMm * f.altitudeM / f.designGsdM, 1e-9);
  EXPECT_NEAR(std::abs(ls.focal2PixelSamples[2]) * f.lineScanPixelPitchMm, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(fr.focal2PixelLines[1]) * f.framePixelPitchMm, 1.0, 1e-12);
  EXPECT_EQ(ls.lineScanRate[0].integrationTimeS, f.lineTimeS);
  EXPECT_EQ(ls.centerTimeS, f.lineScanCentreTimeS);
  EXPECT_EQ(fr.centerTimeS, f.frameTimeS);
  // The centre line (64 / 2) is exposed at the centre time: T0 + dt (L - 0.5 + 0.5) = 0.
  EXPECT_NEAR(ls.lineScanRate[0].startTimeS + ls.lineScanRate[0].integrationTimeS * 32.0, 0.0,
              1e-15);
  EXPECT_EQ(f.orbitRadiusM, kMarsRadiusM + f.altitudeM);
  EXPECT_NEAR(f.orbitalSpeedMPerS, std::sqrt(kMarsGm / f.orbitRadiusM), 1e-9);
  EXPECT_NEAR(f.orbitalPeriodS,
              2.0 * std::numbers::pi * std::sqrt(std::pow(f.orbitRadiusM, 3) / kMarsGm), 1e-6);
}

TEST(SyntheticScene, OrbitIsCircularAndKeplerian) {
  const Isd ls = lineScanIsd();
  const StateTable& p = ls.instrumentPosition;
  const std::size_t n = p.timesS.size();
  ASSERT_GE(n, 25u);
  const double r = kMarsRadiusM + smallScene().facts.altitudeM;
  const double v = std::sqrt(kMarsGm / r);
  const double meanMotion = v / r;
  const Eigen::Vector3d p0(&p.positionsM[0]), v0(&p.velocitiesMPerS[0]);
  const Eigen::Vector3d normal = p0.cross(v0).normalized();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d pos(&p.positionsM[3 * i]), vel(&p.velocitiesMPerS[3 * i]);
    EXPECT_NEAR(pos.norm(), r, 1e-6);
    EXPECT_NEAR(vel.norm(), v, 1e-9);
    EXPECT_NEAR(pos.dot(vel) / (r * v), 0.0, 1e-12);
    EXPECT_NEAR(pos.dot(normal), 0.0, 1e-6);  // one plane
    // The position turns about the normal by n (t - t0): Kepler's third law for a circle.
    const Eigen::Vector3d expected =
        Eigen::AngleAxisd(meanMotion * (p.timesS[i] - p.timesS[0]), normal) * p0;
    EXPECT_LT((pos - expected).norm(), 1e-6) << "node " << i;
  }
  // Near-polar (93 deg, the rigid turn that puts the rolled boresight on the target tilts it a
  // little) and descending (southwards) over the target.
  EXPECT_NEAR(std::acos(normal.z()) / kDeg, smallScene().facts.inclinationDeg, 1e-9);
  EXPECT_NEAR(smallScene().facts.inclinationDeg, 93.0, 0.1);
  EXPECT_LT(v0.z(), 0.0);
  // The frame camera flies the same orbit 6 s later.
  const Isd fr = frameIsd();
  const Eigen::Vector3d pf(&fr.instrumentPosition.positionsM[0]);
  const Eigen::Vector3d expected =
      Eigen::AngleAxisd(meanMotion * (fr.instrumentPosition.timesS[0] - p.timesS[0]), normal) * p0;
  EXPECT_LT((pf - expected).norm(), 1e-6);
}

TEST(SyntheticScene, BodyRotatesAsMarsAboutZ) {
  for (const Isd& isd : {lineScanIsd(), frameIsd()}) {
    const OrientationTable& body = isd.bodyRotation;
    ASSERT_FALSE(body.timesS.empty());
    for (std::size_t i = 0; i < body.timesS.size(); ++i) {
      const double w = (kW0Deg + kWDotDegPerDay * body.timesS[i] / 86400.0) * kDeg;
      // J2000 -> body-fixed: a point fixed on the body at longitude 0 is at right ascension W.
      const Eigen::Vector3d primeMeridianJ2000(std::cos(w), std::sin(w), 0.0);
      const Eigen::Vector3d inBody = quatXyzw(body.quatsXyzw, i).normalized() * primeMeridianJ2000;
      EXPECT_NEAR(inBody.x(), 1.0, 1e-12);
      EXPECT_NEAR(inBody.y(), 0.0, 1e-9);
      EXPECT_NEAR(inBody.z(), 0.0, 1e-15);
      EXPECT_NEAR(body.angularVelocitiesRadPerS[3 * i + 2], kWDotDegPerDay * kDeg / 86400.0, 1e-20);
      EXPECT_EQ(body.angularVelocitiesRadPerS[3 * i], 0.0);
      EXPECT_EQ(body.angularVelocitiesRadPerS[3 * i + 1], 0.0);
    }
  }
}

TEST(SyntheticScene, SunStandsWhereAsked) {
  const SyntheticScene& scene = smallScene();
  const Isd isd = frameIsd();
  const double w = (kW0Deg + kWDotDegPerDay * isd.centerTimeS / 86400.0) * kDeg;
  const Eigen::Vector3d sunJ2000(&isd.sunPosition.positionsM[0]);
  const Eigen::Vector3d sun = Eigen::AngleAxisd(-w, Eigen::Vector3d::UnitZ()) * sunJ2000;
  EXPECT_NEAR(sun.norm() / 149597870700.0, 1.5237, 1e-3);
  const double lon = scene.options.centreLongitudeDeg * kDeg;
  const double lat = scene.options.centreLatitudeDeg * kDeg;
  const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                           std::sin(lat));
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north = up.cross(east);
  const Eigen::Vector3d s = (sun - kMarsRadiusM * up).normalized();
  // The frame is exposed 6 s after the centre time: the sky has turned by 6 s of Mars's day.
  const double turnedDeg = 6.0 * kWDotDegPerDay / 86400.0;
  EXPECT_NEAR(std::asin(s.dot(up)) / kDeg, scene.options.sun.elevationDeg, 1.01 * turnedDeg);
  EXPECT_NEAR(std::atan2(s.dot(east), s.dot(north)) / kDeg + 360.0, scene.options.sun.azimuthDeg,
              2.0 * turnedDeg);
}

TEST(SyntheticScene, ModelsBuildAndRoundTrip) {
  const SyntheticScene& scene = smallScene();
  const auto [lowest, highest] =
      std::minmax_element(scene.dem.heightsM.begin(), scene.dem.heightsM.end());
  for (const Isd& isd : {lineScanIsd(), frameIsd()}) {
    const SensorModel model = SensorModel::fromIsd(isd);
    SCOPED_TRACE(model.kindName());
    for (double h : {static_cast<double>(*lowest), 0.0, static_cast<double>(*highest)}) {
      for (double l = 0.0; l <= 64.0; l += 8.0) {
        for (double s = 0.0; s <= 64.0; s += 8.0) {
          const SensorModel::Ground g = model.imageToGroundPoint(l, s, h);
          ASSERT_EQ(g.status, PointStatus::ok);
          EXPECT_NEAR(std::hypot(g.xyzM[0], g.xyzM[1], g.xyzM[2]), kMarsRadiusM + h, 1e-6);
          const SensorModel::Pixel p = model.groundToImagePoint(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
          ASSERT_EQ(p.status, PointStatus::ok);
          EXPECT_NEAR(p.line, l, 1e-6);
          EXPECT_NEAR(p.sample, s, 1e-6);
        }
      }
    }
  }
}

TEST(SyntheticScene, ImagesAreNorthUpEastRight) {
  for (const Isd& isd : {lineScanIsd(), frameIsd()}) {
    const SensorModel model = SensorModel::fromIsd(isd);
    const auto at = [&](double l, double s) {
      const SensorModel::Ground g = model.imageToGroundPoint(l, s, 0.0);
      return Eigen::Vector3d(g.xyzM.data());
    };
    const Eigen::Vector3d c = at(32, 32);
    const Eigen::Vector3d up = c.normalized();
    const Eigen::Vector3d east = Eigen::Vector3d::UnitZ().cross(up).normalized();
    const Eigen::Vector3d north = up.cross(east);
    // Down the lines is south, along the samples east, each within 10 degrees.
    EXPECT_GT((at(40, 32) - c).normalized().dot(-north), std::cos(10 * kDeg));
    EXPECT_GT((at(32, 40) - c).normalized().dot(east), std::cos(10 * kDeg));
  }
}

TEST(SyntheticScene, ImageCentreSeesTheDemCentre) {
  const SyntheticScene& scene = smallScene();
  const DemSurface dem(scene.dem.grid, scene.dem.heightsM);
  const double pixel = scene.facts.demPixelM;
  for (const Isd& isd : {lineScanIsd(), frameIsd()}) {
    const SensorModel model = SensorModel::fromIsd(isd);
    const DemIntersector intersector(model, dem);
    std::vector<double> l{32.0}, s{32.0}, x(1), y(1), z(1), mx(1), my(1), h(1);
    std::vector<PointStatus> status(1);
    intersector.intersect({l, s}, {{x, y, z}, mx, my, h}, status);
    ASSERT_EQ(status[0], PointStatus::ok);
    // By design both boresights meet the DEM's centre; "within a DEM pixel" holds with room.
    EXPECT_LT(std::abs(mx[0] - scene.facts.centreX), 1e-3 * pixel);
    EXPECT_LT(std::abs(my[0] - scene.facts.centreY), 1e-3 * pixel);
    EXPECT_NEAR(h[0], dem.heightAt(scene.facts.centreX, scene.facts.centreY), 1e-3);
  }
  // The centre's longitude and latitude, back through the DEM's own SRS.
  for (const SceneFootprint* f : {&scene.facts.lineScan, &scene.facts.frame}) {
    EXPECT_NEAR(f->centreLongitudeDeg, scene.options.centreLongitudeDeg,
                1e-3 * pixel / kMarsRadiusM / kDeg);
    EXPECT_NEAR(f->centreLatitudeDeg, scene.options.centreLatitudeDeg,
                1e-3 * pixel / kMarsRadiusM / kDeg);
  }
}

TEST(SyntheticScene, FootprintsLieInsideTheDemAtAboutEightyPercent) {
  const SyntheticScene& scene = smallScene();
  const DemSurface dem(scene.dem.grid, scene.dem.heightsM);
  const GeoTransform& gt = scene.dem.grid.geoTransform;
  const double minX = gt.originX, maxX = gt.originX + scene.dem.grid.width * gt.pixelWidth;
  const double maxY = gt.originY, minY = gt.originY + scene.dem.grid.height * gt.pixelHeight;
  const double extent = maxX - minX;
  for (const Isd& isd : {lineScanIsd(), frameIsd()}) {
    const SensorModel model = SensorModel::fromIsd(isd);
    const DemIntersector intersector(model, dem);
    // Every pixel corner of the border.
    std::vector<double> l, s;
    for (int i = 0; i <= 64; ++i) {
      l.insert(l.end(), {0.0, 64.0, double(i), double(i)});
      s.insert(s.end(), {double(i), double(i), 0.0, 64.0});
    }
    const std::size_t n = l.size();
    std::vector<double> x(n), y(n), z(n), mx(n), my(n), h(n);
    std::vector<PointStatus> status(n);
    intersector.intersect({l, s}, {{x, y, z}, mx, my, h}, status);
    double loX = INFINITY, hiX = -INFINITY, loY = INFINITY, hiY = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(status[i], PointStatus::ok) << l[i] << ", " << s[i];
      loX = std::min(loX, mx[i]);
      hiX = std::max(hiX, mx[i]);
      loY = std::min(loY, my[i]);
      hiY = std::max(hiY, my[i]);
    }
    // Inside with a margin of at least 5 % of the extent on every side. The DEM is sized for
    // the footprints over +-5 km of relief (their parallax) to take 80 % of it: on this small
    // scene the parallax is a large part of that, so the footprints take about half.
    EXPECT_GT(loX - minX, 0.05 * extent);
    EXPECT_GT(maxX - hiX, 0.05 * extent);
    EXPECT_GT(loY - minY, 0.05 * extent);
    EXPECT_GT(maxY - hiY, 0.05 * extent);
    EXPECT_GT(std::max(hiX - loX, hiY - loY), 0.45 * extent);
    EXPECT_LT(std::max(hiX - loX, hiY - loY), 0.8 * extent);
  }
  EXPECT_EQ(scene.facts.lineScan.pixelsWithoutGround, 0u);
  EXPECT_EQ(scene.facts.frame.pixelsWithoutGround, 0u);
}

TEST(SyntheticScene, GsdIsDesignedAndFinerThanTheDemPixel) {
  const SceneFacts& f = smallScene().facts;
  for (const SceneFootprint* fp : {&f.lineScan, &f.frame}) {
    EXPECT_NEAR(fp->gsdM, f.designGsdM, 0.02 * f.designGsdM);
    // Finer than a DEM pixel (about 0.7 of one at the default size, 0.5 on this small scene).
    EXPECT_LT(fp->gsdM, 0.85 * f.demPixelM);
    EXPECT_GT(fp->gsdM, 0.4 * f.demPixelM);
  }
}

/// The shaded relief at map (x, y), bilinear between pixel centres, computed here by hand.
double shadeAt(const SyntheticScene& scene, double x, double y) {
  const GeoTransform& gt = scene.dem.grid.geoTransform;
  const double u = (x - gt.originX) / gt.pixelWidth - 0.5;
  const double v = (y - gt.originY) / gt.pixelHeight - 0.5;
  const int c = static_cast<int>(std::floor(u));
  const int r = static_cast<int>(std::floor(v));
  const double fu = u - c, fv = v - r;
  const auto at = [&](int row, int col) {
    return static_cast<double>(
        scene.shadedRelief[static_cast<std::size_t>(row) * scene.dem.grid.width + col]);
  };
  return (1 - fv) * ((1 - fu) * at(r, c) + fu * at(r, c + 1)) +
         fv * ((1 - fu) * at(r + 1, c) + fu * at(r + 1, c + 1));
}

TEST(SyntheticScene, PixelsAreTheShadedReliefWhereTheirRaysMeetTheDem) {
  const SyntheticScene& scene = smallScene();
  const DemSurface dem(scene.dem.grid, scene.dem.heightsM);
  for (const auto& [isd, image] :
       {std::pair{lineScanIsd(), &scene.lineScanImage}, std::pair{frameIsd(), &scene.frameImage}}) {
    const SensorModel model = SensorModel::fromIsd(isd);
    ASSERT_EQ(image->size(), 64u * 64u);
    // An independent intersection (the default march) at spot pixels.
    const DemIntersector intersector(model, dem);
    std::vector<double> l, s;
    for (int i = 0; i < 64; i += 7) {
      for (int j = 3; j < 64; j += 9) {
        l.push_back(i + 0.5);
        s.push_back(j + 0.5);
      }
    }
    const std::size_t n = l.size();
    std::vector<double> x(n), y(n), z(n), mx(n), my(n), h(n);
    std::vector<PointStatus> status(n);
    intersector.intersect({l, s}, {{x, y, z}, mx, my, h}, status);
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(status[k], PointStatus::ok);
      const float value =
          (*image)[static_cast<std::size_t>(l[k]) * 64 + static_cast<std::size_t>(s[k])];
      EXPECT_NEAR(value, shadeAt(scene, mx[k], my[k]), 2e-6) << l[k] << ", " << s[k];
    }
    // A picture, not a constant: Lambertian values in [0, 1] with contrast.
    double sum = 0.0, squares = 0.0;
    for (float v : *image) {
      ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
      sum += v;
      squares += double(v) * v;
    }
    const double mean = sum / image->size();
    EXPECT_GT(std::sqrt(squares / image->size() - mean * mean), 0.02);
  }
}

TEST(SyntheticScene, SupersamplingAveragesTheSubPixelRays) {
  SyntheticSceneOptions o = smallOptions();
  o.size = 32;
  o.raysPerPixelSide = 2;
  Executor executor(ParallelOptions{.threads = 1});
  const SyntheticScene scene = makeSyntheticScene(o, executor);
  const DemSurface dem(scene.dem.grid, scene.dem.heightsM);
  const SensorModel model = SensorModel::fromIsd(readIsd(scene.frameIsd, "frame.json"));
  const DemIntersector intersector(model, dem);
  // Pixel (10, 20): rays at its quarter points.
  std::vector<double> l{10.25, 10.25, 10.75, 10.75}, s{20.25, 20.75, 20.25, 20.75};
  std::vector<double> x(4), y(4), z(4), mx(4), my(4), h(4);
  std::vector<PointStatus> status(4);
  intersector.intersect({l, s}, {{x, y, z}, mx, my, h}, status);
  double mean = 0.0;
  for (int k = 0; k < 4; ++k) mean += 0.25 * shadeAt(scene, mx[k], my[k]);
  EXPECT_NEAR(scene.frameImage[10 * 32 + 20], mean, 2e-6);
}

TEST(SyntheticScene, SameSceneWhateverTheThreadCount) {
  SyntheticSceneOptions o = smallOptions();
  o.size = 48;
  Executor one(ParallelOptions{.threads = 1});
  Executor two(ParallelOptions{.threads = 2, .grainSize = 64});
  const SyntheticScene a = makeSyntheticScene(o, one);
  const SyntheticScene b = makeSyntheticScene(o, two);
  EXPECT_EQ(a.dem.heightsM, b.dem.heightsM);
  EXPECT_EQ(a.shadedRelief, b.shadedRelief);
  EXPECT_EQ(a.lineScanIsd.dump(), b.lineScanIsd.dump());
  EXPECT_EQ(a.frameIsd.dump(), b.frameIsd.dump());
  EXPECT_EQ(a.lineScanImage, b.lineScanImage);
  EXPECT_EQ(a.frameImage, b.frameImage);

  const fs::path da = freshDir("threads_one"), db = freshDir("threads_two");
  writeSyntheticScene(da, a);
  writeSyntheticScene(db, b);
  const SyntheticScenePaths pa = syntheticScenePaths(da), pb = syntheticScenePaths(db);
  for (std::size_t i = 0; i < pa.all().size(); ++i) {
    EXPECT_EQ(bytesOf(pa.all()[i]), bytesOf(pb.all()[i])) << pa.all()[i].filename();
  }
  // Another seed is another scene.
  o.seed += 1;
  EXPECT_NE(makeSyntheticScene(o, one).lineScanImage, a.lineScanImage);
}

TEST(SyntheticScene, FilesReadBack) {
  const SyntheticScene& scene = smallScene();
  const fs::path dir = freshDir("files") / "nested";
  writeSyntheticScene(dir, scene);
  const SyntheticScenePaths paths = syntheticScenePaths(dir);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 6u);  // the six files, no temporaries

  const SensorModel lineScan = SensorModel::fromIsdFile(paths.lineScanIsd);
  const SensorModel frame = SensorModel::fromIsdFile(paths.frameIsd);
  EXPECT_EQ(lineScan.kindName(), "line scanner");
  EXPECT_EQ(frame.kindName(), "frame camera");
  EXPECT_EQ(readIsd(paths.lineScanIsd).instrumentPosition.positionsM,
            lineScanIsd().instrumentPosition.positionsM);

  const RasterReader dem(paths.dem, SrsRequirement::required);
  EXPECT_EQ(dem.width(), 64);
  EXPECT_EQ(dem.srs().semiMajorM, kMarsRadiusM);
  EXPECT_EQ(dem.geoTransform().pixelWidth, scene.dem.grid.geoTransform.pixelWidth);
  std::vector<float> heights(64 * 64);
  dem.read(1, {0, 0, 64, 64}, heights);
  EXPECT_EQ(heights, scene.dem.heightsM);
  const RasterReader shade(paths.shadedRelief, SrsRequirement::required);
  std::vector<float> shading(64 * 64);
  shade.read(1, {0, 0, 64, 64}, shading);
  EXPECT_EQ(shading, scene.shadedRelief);
  for (const auto& [path, pixels] : {std::pair{paths.lineScanImage, &scene.lineScanImage},
                                     std::pair{paths.frameImage, &scene.frameImage}}) {
    const RasterReader image(path);
    EXPECT_EQ(image.width(), 64);
    EXPECT_EQ(image.height(), 64);
    EXPECT_EQ(image.bandTypeName(1), "Float32");
    EXPECT_FALSE(image.hasSrs());
    // No georeferencing at all: GDAL reports its default transform (0, 1, 0, 0, 0, 1).
    EXPECT_FALSE(image.hasGeoTransform());
    const GeoTransform& gt = image.geoTransform();
    EXPECT_EQ(gt.originX, 0.0);
    EXPECT_EQ(gt.originY, 0.0);
    EXPECT_EQ(gt.pixelWidth, 1.0);
    EXPECT_EQ(gt.pixelHeight, 1.0);
    std::vector<float> values(64 * 64);
    image.read(1, {0, 0, 64, 64}, values);
    EXPECT_EQ(values, *pixels);
  }
}

TEST(SyntheticScene, BadOutputFolderLeavesNothing) {
  const SyntheticScene& scene = smallScene();
  const fs::path base = freshDir("bad");
  fs::create_directories(base);
  // A file where the folder should be: refused, the file untouched.
  const fs::path file = base / "a_file";
  std::ofstream(file) << "keep me";
  EXPECT_THROW(
      {
        try {
          writeSyntheticScene(file, scene);
        } catch (const Error& e) {
          EXPECT_EQ(e.getError(), Error::FILE_WRITE);
          EXPECT_NE(e.getMessage().find("a_file"), std::string::npos) << e.getMessage();
          throw;
        }
      },
      Error);
  EXPECT_EQ(bytesOf(file), "keep me");
  // A folder under that file cannot be made.
  EXPECT_THROW(writeSyntheticScene(file / "scene", scene), Error);
  // A creation option GDAL refuses, in a folder this call makes: neither the folder nor any
  // file is left.
  const fs::path made = base / "made";
  EXPECT_THROW(writeSyntheticScene(made, scene, {"COMPRESS=NO_SUCH_CODEC"}), Error);
  EXPECT_FALSE(fs::exists(made));
  // The same in a folder that was there: the folder stays, empty.
  const fs::path existing = base / "existing";
  fs::create_directories(existing);
  EXPECT_THROW(writeSyntheticScene(existing, scene, {"COMPRESS=NO_SUCH_CODEC"}), Error);
  EXPECT_TRUE(fs::is_empty(existing));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(base)) ++entries;
  EXPECT_EQ(entries, 2u);  // a_file and existing
}

TEST(SyntheticScene, SmallestAndOddSizesSeeGroundEverywhere) {
  Executor executor(ParallelOptions{.threads = 2});
  for (int size : {16, 17}) {
    SyntheticSceneOptions o = smallOptions();
    o.size = size;
    const SyntheticScene scene = makeSyntheticScene(o, executor);
    SCOPED_TRACE(size);
    EXPECT_EQ(scene.facts.lineScan.pixelsWithoutGround, 0u);
    EXPECT_EQ(scene.facts.frame.pixelsWithoutGround, 0u);
    EXPECT_NEAR(scene.facts.frame.centreLatitudeDeg, o.centreLatitudeDeg, 1e-7);
    EXPECT_NEAR(scene.facts.lineScan.centreLongitudeDeg, o.centreLongitudeDeg, 1e-7);
  }
}

TEST(SyntheticScene, RefusesOptionsItCannotMake) {
  Executor executor(ParallelOptions{.threads = 1});
  for (const auto& change : std::vector<void (*)(SyntheticSceneOptions&)>{
           [](SyntheticSceneOptions& o) { o.size = 8; },
           [](SyntheticSceneOptions& o) { o.centreLatitudeDeg = 45.0; },
           [](SyntheticSceneOptions& o) { o.sun.elevationDeg = -5.0; },
           [](SyntheticSceneOptions& o) { o.raysPerPixelSide = 0; }}) {
    SyntheticSceneOptions o = smallOptions();
    change(o);
    EXPECT_THROW(
        {
          try {
            makeSyntheticScene(o, executor);
          } catch (const Error& e) {
            EXPECT_EQ(e.getError(), Error::INVALID_USE);
            throw;
          }
        },
        Error);
  }
}

}  // namespace
}  // namespace swath

namespace swath {
namespace {

TEST(SyntheticScene, DemAtAnotherSizeCoversTheSameGroundWithTheSameRelief) {
  const SyntheticScene& scene = smallScene();
  Executor executor({2});
  const SyntheticDem same = sceneDemAtSize(scene, scene.dem.grid.width, executor);
  EXPECT_EQ(same.heightsM, scene.dem.heightsM);  // the scene's own DEM, bit for bit
  const SyntheticDem fine = sceneDemAtSize(scene, 2 * scene.dem.grid.width, executor);
  const GeoTransform& a = scene.dem.grid.geoTransform;
  const GeoTransform& b = fine.grid.geoTransform;
  EXPECT_NEAR(b.originX, a.originX, 1e-6);
  EXPECT_NEAR(b.originY, a.originY, 1e-6);
  EXPECT_NEAR(b.pixelWidth * fine.grid.width, a.pixelWidth * scene.dem.grid.width, 1e-6);
  // The same terrain: the fine DEM at the coarse pixels' centres differs from the coarse one
  // by the fine octaves only, a small part of the relief.
  const DemSurface fineSurface(fine.grid, fine.heightsM);
  double sumDifference = 0.0, sumRelief = 0.0, mean = 0.0;
  for (float h : scene.dem.heightsM) mean += h;
  mean /= static_cast<double>(scene.dem.heightsM.size());
  for (int j = 0; j < scene.dem.grid.height; ++j) {
    for (int i = 0; i < scene.dem.grid.width; ++i) {
      double x = 0, y = 0;
      mapFromPixel(a, j + 0.5, i + 0.5, x, y);
      const double h = scene.dem.heightsM[static_cast<std::size_t>(j) * scene.dem.grid.width + i];
      sumDifference += std::abs(fineSurface.heightAt(x, y) - h);
      sumRelief += std::abs(h - mean);
    }
  }
  EXPECT_LT(sumDifference, 0.2 * sumRelief);
  EXPECT_THROW(sceneDemAtSize(scene, 1, executor), Error);
}

}  // namespace
}  // namespace swath
