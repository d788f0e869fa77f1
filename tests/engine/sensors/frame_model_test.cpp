// The frame camera against the reference's 210-pixel grids (../shared/reference/sensors) for
// every frame ISD, its own round trip over the whole image, batch against scalar and threads,
// and a synthetic camera built here that always runs.
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/frame_model.h>
#include <swath/sensors/sensor_state_builder.h>

#include <Eigen/Geometry>
#include <bitwise.h>
#include <reference.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace swath {
namespace {

using test::nums;
using test::sameBits;

constexpr const char* kFrameModel = "USGS_ASTRO_FRAME_SENSOR_MODEL";

std::vector<std::string> frameIsds() {
  std::vector<std::string> out;
  for (const auto& entry :
       std::filesystem::directory_iterator(test::sharedDir() / "reference" / "sensors")) {
    const std::string name = entry.path().filename().string();
    if (name.front() == '_') continue;
    const nlohmann::json& ref = test::reference("sensors/" + name);
    if (ref.value("isd_name_model", "") != kFrameModel) continue;
    if (!ref["results"].contains(kFrameModel)) continue;
    out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

FrameModel sharedModel(const std::string& file) {
  return FrameModel::fromIsd(readIsd(test::sharedDir() / "isds" / file));
}

double distance(const GroundPoint& p, const std::vector<double>& q) {
  return std::hypot(p.x - q[0], p.y - q[1], p.z - q[2]);
}

/// What the reference data say about one ISD's grid.
struct ReferenceGrid {
  std::vector<std::vector<double>> pixels;
  std::vector<double> heights;
  std::vector<std::vector<std::vector<double>>> xyz;  // [height][point]
  std::vector<std::vector<bool>> clean;               // no warning at that point
  /// max |reference groundToImage(h = 0 point) - grid pixel|: the reference's own round trip.
  double referenceRoundTripPx = 0.0;
};

ReferenceGrid grid(const std::string& file) {
  const nlohmann::json& r = test::reference("sensors/" + file)["results"][kFrameModel];
  ReferenceGrid g;
  for (const auto& p : r["image_points"]) g.pixels.push_back(nums(p));
  for (const auto& h : r["heights"]) {
    g.heights.push_back(test::num(h["height"]));
    std::vector<std::vector<double>> pts;
    std::vector<bool> clean;
    for (std::size_t k = 0; k < g.pixels.size(); ++k) {
      pts.push_back(nums(h["imageToGround_xyz"][k]));
      const auto& w = h["imageToGround_warnings"];
      bool ok = true;
      if (w.is_array()) {
        for (const auto& entry : w) {
          // {"index": k, "warnings": [...]}: "Image ray does not intersect ellipsoid".
          if (entry.value("index", -1) == static_cast<int>(k)) ok = false;
        }
      }
      clean.push_back(ok && std::isfinite(pts.back()[0]));
    }
    g.xyz.push_back(pts);
    g.clean.push_back(clean);
    if (test::num(h["height"]) == 0.0) {
      for (std::size_t k = 0; k < g.pixels.size(); ++k) {
        const std::vector<double> ls = nums(h["groundToImage_line_sample"][k]);
        g.referenceRoundTripPx =
            std::max({g.referenceRoundTripPx, std::abs(ls[0] - g.pixels[k][0]),
                      std::abs(ls[1] - g.pixels[k][1])});
      }
    }
  }
  return g;
}

/// True when the reference's h = 0 points lie behind the camera (v_z <= 0 in camera
/// coordinates): it always takes the smaller root (QUIRKS S7), swath the first one in front.
bool referenceLooksBehind(const FrameModel& model, const ReferenceGrid& g) {
  const FrameState& s = model.state();
  const Eigen::Quaterniond q(s.sensorToBodyXyzw[3], s.sensorToBodyXyzw[0], s.sensorToBodyXyzw[1],
                             s.sensorToBodyXyzw[2]);
  const Eigen::Vector3d c(s.positionM[0], s.positionM[1], s.positionM[2]);
  const std::size_t zeroIndex =
      std::find(g.heights.begin(), g.heights.end(), 0.0) - g.heights.begin();
  for (std::size_t k = 0; k < g.pixels.size(); ++k) {
    const std::vector<double>& p = g.xyz[zeroIndex][k];
    const Eigen::Vector3d v = q.conjugate() * (Eigen::Vector3d(p[0], p[1], p[2]) - c);
    if (v.z() <= 0.0) return true;
  }
  return false;
}

// Issue 6 §3. Every frame ISD whose reference round trip is within 1e-3 px is compared; the
// exceptions are detected from the data, not listed: QUIRKS S7 (the reference's points lie
// behind the camera: msl, whose sensor is inside the ellipsoid, and lohighcamera, whose +z
// boresight points away from the Moon; swath's own geometry only), S6 (DAWNFC: 1e-4 px and
// 0.1 m), and D8 (simpleFramerISD, whose own reference round trip fails).
TEST(FrameModelReference, EveryFrameIsdAgreesWithTheReferenceGrid) {
  SWATH_REQUIRE_SHARED();
  const auto files = frameIsds();
  ASSERT_GE(files.size(), 10u);
  int compared = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const FrameModel model = sharedModel(file);
    const ReferenceGrid g = grid(file);
    const FrameState& s = model.state();
    if (g.referenceRoundTripPx > 1e-3 || referenceLooksBehind(model, g)) continue;
    ++compared;
    const bool dawn = s.interior.distortion == DAWNFC;
    const double groundTol = dawn ? 0.1 : 1e-3;
    const double pixelTol = dawn ? 1e-4 : 1e-6;
    int misses = 0;
    for (std::size_t hi = 0; hi < g.heights.size(); ++hi) {
      const double h = g.heights[hi];
      for (std::size_t k = 0; k < g.pixels.size(); ++k) {
        if (!g.clean[hi][k]) continue;
        const std::vector<double>& ref = g.xyz[hi][k];
        const GroundPoint p = model.imageToGround(g.pixels[k][0], g.pixels[k][1], h);
        EXPECT_GE(p.achievedPrecisionM, 0.0);
        if (h == 0.0) {
          ASSERT_EQ(p.status, PointStatus::ok) << k;
          EXPECT_LE(distance(p, ref), groundTol) << "point " << k;
          // Swath's groundToImage of the reference's point: the grid pixel itself.
          const ImagePoint q = model.groundToImage(ref[0], ref[1], ref[2]);
          ASSERT_EQ(q.status, PointStatus::ok) << k;
          EXPECT_NEAR(q.line, g.pixels[k][0], pixelTol) << "point " << k;
          EXPECT_NEAR(q.sample, g.pixels[k][1], pixelTol) << "point " << k;
          EXPECT_GE(q.achievedPrecisionPx, 0.0);
          EXPECT_LE(q.achievedPrecisionPx, 1e-6);
          continue;
        }
        // QUIRKS S1: on the reference's ray, at true geodetic height h.
        if (p.status == PointStatus::noIntersection) {
          // Only where the ray runs below the inflated surface: h < 0 on a flattened body.
          EXPECT_LT(h, 0.0) << k;
          EXPECT_NE(s.ellipsoid.semiMajorM, s.ellipsoid.semiMinorM) << k;
          ++misses;
          continue;
        }
        ASSERT_EQ(p.status, PointStatus::ok) << k << " h " << h;
        const Eigen::Vector3d c(s.positionM[0], s.positionM[1], s.positionM[2]);
        const Eigen::Vector3d u = (Eigen::Vector3d(ref[0], ref[1], ref[2]) - c).normalized();
        const Eigen::Vector3d v = Eigen::Vector3d(p.x, p.y, p.z) - c;
        EXPECT_LE((v - v.dot(u) * u).norm(), groundTol) << "off the reference ray, point " << k;
        const double height =
            geodeticHeight(p.x, p.y, p.z, s.ellipsoid.semiMajorM, s.ellipsoid.semiMinorM, 1e-9)
                .heightM;
        EXPECT_NEAR(height, h, 1e-3) << "point " << k;
        EXPECT_LE(p.achievedPrecisionM, 1e-3);
      }
    }
    EXPECT_LE(misses, 10);
  }
  EXPECT_GE(compared, 8);
}

// Issue 6 §3: image -> ground -> image within 1e-8 px over the whole image, msl included
// (swath's own geometry, S7); simpleFramerISD excluded (its distortion is singular, D8).
// lohighcamera's boresight points away from the Moon: in front of the camera there is no
// ground at all (the reference's points are behind it, S7), which the test checks instead.
TEST(FrameModelReference, RoundTripOverTheWholeImageOfEveryFrameIsd) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& file : frameIsds()) {
    if (file == "simpleFramerISD.json") continue;
    SCOPED_TRACE(file);
    const FrameModel model = sharedModel(file);
    const int lines = model.state().lines;
    const int samples = model.state().samples;
    double worst = 0.0;
    int points = 0;
    for (int a = 0; a <= 40; ++a) {
      for (int b = 0; b <= 40; ++b) {
        const double line = lines * a / 40.0;
        const double sample = samples * b / 40.0;
        for (double h : {0.0, 1500.0}) {
          const GroundPoint p = model.imageToGround(line, sample, h);
          if (p.status == PointStatus::noIntersection) continue;  // past the limb
          ASSERT_EQ(p.status, PointStatus::ok) << line << " " << sample;
          const ImagePoint q = model.groundToImage(p.x, p.y, p.z);
          ASSERT_EQ(q.status, PointStatus::ok) << line << " " << sample;
          worst = std::max({worst, std::abs(q.line - line), std::abs(q.sample - sample)});
          ++points;
        }
      }
    }
    if (file == "lohighcamera_isd.json") {
      EXPECT_EQ(points, 0);
      continue;
    }
    EXPECT_GT(points, 400);  // galileossi: the corners look past the limb
    EXPECT_LE(worst, 1e-8);
  }
}

struct Batch {
  std::vector<double> line, sample, height, x, y, z, precision;
  std::vector<PointStatus> status;
  explicit Batch(std::size_t n)
      : line(n), sample(n), height(n), x(n), y(n), z(n), precision(n), status(n) {}
};

void expectBatchEqualsScalarAndThreads(const FrameModel& model) {
  const std::size_t n = 40000;
  Batch in(n);
  in.line = test::uniform(n, -5.0, model.state().lines + 5.0, 11);
  in.sample = test::uniform(n, -5.0, model.state().samples + 5.0, 12);
  in.height = test::uniform(n, -1000.0, 2000.0, 13);
  in.line[7] = std::nan("");
  for (int threads : {1, 2}) {
    Executor executor(ParallelOptions{threads, 4096, Partitioner::simple});
    Batch out(n);
    model.imageToGround(executor, LineSampleIn{in.line, in.sample}, in.height,
                        XyzOut{out.x, out.y, out.z}, out.precision, out.status);
    Batch back(n);
    model.groundToImage(executor, XyzIn{out.x, out.y, out.z}, LineSampleOut{back.line, back.sample},
                        back.precision, back.status);
    // Without a precision output: the one-pass projection (frame_projection_batch.h) where
    // there is no jitter, the same pixels and statuses.
    Batch bare(n);
    model.groundToImage(executor, XyzIn{out.x, out.y, out.z}, LineSampleOut{bare.line, bare.sample},
                        {}, bare.status);
    for (std::size_t i = 0; i < n; i += (threads == 1 ? 1 : 7)) {
      const GroundPoint p = model.imageToGround(in.line[i], in.sample[i], in.height[i]);
      ASSERT_TRUE(sameBits(p.x, out.x[i])) << i;
      ASSERT_TRUE(sameBits(p.y, out.y[i])) << i;
      ASSERT_TRUE(sameBits(p.z, out.z[i])) << i;
      ASSERT_TRUE(sameBits(p.achievedPrecisionM, out.precision[i])) << i;
      ASSERT_EQ(p.status, out.status[i]) << i;
      const ImagePoint q = model.groundToImage(out.x[i], out.y[i], out.z[i]);
      ASSERT_TRUE(sameBits(q.line, back.line[i])) << i;
      ASSERT_TRUE(sameBits(q.sample, back.sample[i])) << i;
      ASSERT_TRUE(sameBits(q.achievedPrecisionPx, back.precision[i])) << i;
      ASSERT_EQ(q.status, back.status[i]) << i;
      ASSERT_TRUE(sameBits(q.line, bare.line[i])) << i;
      ASSERT_TRUE(sameBits(q.sample, bare.sample[i])) << i;
      ASSERT_EQ(q.status, bare.status[i]) << i;
    }
    EXPECT_EQ(out.status[7], PointStatus::invalidInput);
  }
}

TEST(FrameModelReference, BatchEqualsScalarAndThreadCountsBitForBit) {
  SWATH_REQUIRE_SHARED();
  for (const char* file : {"messmdis_isd.json", "cassiniiss_isd.json", "jitterFramer.json",
                           "dawnfc_isd.json"}) {
    SCOPED_TRACE(file);
    expectBatchEqualsScalarAndThreads(sharedModel(file));
  }
}

// ---------------------------------------------------------------------------------------------
// A synthetic camera: 1000 x 1000 pixels of 0.01 mm, f = 100 mm, no distortion (the identity
// transverse), 400 km above the equator of a flattened body (a = 1000 km, b = 900 km) at
// longitude 0, looking straight down (z -> -x) with the camera's x along body +y, so its y is
// along body -z (right-handed).

FrameState syntheticState(double altitudeM, double semiMinorM = 900e3) {
  FrameState s;
  s.imageId = "synthetic frame";
  s.lines = 1000;
  s.samples = 1000;
  s.interior.detector.lineOrigin = 500.0;
  s.interior.detector.sampleOrigin = 500.0;
  s.interior.detector.iTransL = {0.0, 0.0, 100.0};    // line along y
  s.interior.detector.iTransS = {0.0, 100.0, 0.0};    // sample along x
  s.interior.focalLengthMm = 100.0;
  s.interior.distortion = TRANSVERSE;
  s.interior.distortionCoefficients = std::vector<double>(20, 0.0);
  s.interior.distortionCoefficients[1] = 1.0;
  s.interior.distortionCoefficients[12] = 1.0;
  s.ellipsoid = {1000e3, semiMinorM};
  s.positionM = {1000e3 + altitudeM, 0.0, 0.0};
  Eigen::Matrix3d m;  // columns: the camera axes in the body frame
  m.col(0) = Eigen::Vector3d::UnitY();
  m.col(1) = -Eigen::Vector3d::UnitZ();
  m.col(2) = -Eigen::Vector3d::UnitX();
  const Eigen::Quaterniond q(m);
  s.sensorToBodyXyzw = {q.x(), q.y(), q.z(), q.w()};
  return s;
}

TEST(FrameModelSynthetic, CentrePixelSeesTheSubSensorPointAtEveryHeight) {
  const FrameModel model(syntheticState(400e3));
  for (double h : {-1000.0, 0.0, 2000.0}) {
    const GroundPoint p = model.imageToGround(500.0, 500.0, h);
    ASSERT_EQ(p.status, PointStatus::ok);
    EXPECT_NEAR(p.x, 1000e3 + h, 1e-8) << h;
    EXPECT_NEAR(p.y, 0.0, 1e-8);
    EXPECT_NEAR(p.z, 0.0, 1e-8);
    EXPECT_GE(p.achievedPrecisionM, 0.0);
  }
  // One pixel to the right (sample + 1) is x = +0.01 mm: 0.01 / 100 rad towards body +y.
  const GroundPoint p = model.imageToGround(500.0, 501.0, 0.0);
  EXPECT_NEAR(std::atan2(p.y, 400e3 + 1000e3 - p.x), 1e-4, 1e-12);
  EXPECT_GT(p.y, 0.0);
  // One line down (line + 1) is y = +0.01 mm: towards body -z.
  EXPECT_LT(model.imageToGround(501.0, 500.0, 0.0).z, 0.0);
}

TEST(FrameModelSynthetic, OffNadirPointsLieAtTrueGeodeticHeightNotOnTheInflatedEllipsoid) {
  const FrameModel model(syntheticState(400e3));
  for (double line : {0.0, 150.0, 1000.0}) {
    for (double h : {-1000.0, 2000.0}) {
      const GroundPoint p = model.imageToGround(line, 300.0, h);
      ASSERT_EQ(p.status, PointStatus::ok);
      const EllipsoidHeight eh = geodeticHeight(p.x, p.y, p.z, 1000e3, 900e3, 1e-10);
      EXPECT_NEAR(eh.heightM, h, 1e-6) << line << " " << h;
      // The inflated ellipsoid would put it elsewhere (QUIRKS S1): not at (a + h, b + h).
      const double inflated = (p.x * p.x + p.y * p.y) / ((1000e3 + h) * (1000e3 + h)) +
                              p.z * p.z / ((900e3 + h) * (900e3 + h));
      EXPECT_GT(std::abs(inflated - 1.0), 1e-9) << line;
      const ImagePoint q = model.groundToImage(p.x, p.y, p.z);
      ASSERT_EQ(q.status, PointStatus::ok);
      EXPECT_NEAR(q.line, line, 1e-9);
      EXPECT_NEAR(q.sample, 300.0, 1e-9);
    }
  }
}

TEST(FrameModelSynthetic, RaysPastTheLimbMissAndPointsBehindTheCameraAreOutOfDomain) {
  // 5000 km up, a 1 mrad per pixel camera (f = 10 mm) sees the whole body: corners miss.
  FrameState s = syntheticState(5000e3);
  s.interior.focalLengthMm = 10.0;
  const FrameModel model(s);
  const GroundPoint corner = model.imageToGround(0.0, 0.0, 0.0);
  EXPECT_EQ(corner.status, PointStatus::noIntersection);
  EXPECT_TRUE(std::isnan(corner.x));
  EXPECT_TRUE(std::isinf(corner.achievedPrecisionM));
  EXPECT_EQ(model.imageToGround(500.0, 500.0, 0.0).status, PointStatus::ok);
  // The far side of the body is behind nothing, but a point behind the camera is seen by no
  // pixel.
  const ImagePoint behind = model.groundToImage(7000e3, 0.0, 0.0);
  EXPECT_EQ(behind.status, PointStatus::outOfDomain);
  EXPECT_TRUE(std::isnan(behind.line));
  EXPECT_EQ(model.groundToImage(std::nan(""), 0.0, 0.0).status, PointStatus::invalidInput);
}

TEST(FrameModelSynthetic, ARayThatMeetsTheInflatedEllipsoidButNeverReachesTrueHeightMisses) {
  // QUIRKS S1: at h < 0 on a flattened body, a ray grazing the inflated ellipsoid (a+h, b+h)
  // near the poles can stay above true height h. Find the last pixel row (towards -z) that
  // still meets the true surface at h = -5000 m and check the next one is a miss, and that
  // the hits are at height h.
  FrameState s = syntheticState(5000e3, 500e3);
  s.interior.focalLengthMm = 10.0;
  const FrameModel model(s);
  int lastHit = -1;
  for (int line = 500; line <= 1000; ++line) {
    const GroundPoint p = model.imageToGround(line, 500.0, -5000.0);
    if (p.status != PointStatus::ok) {
      EXPECT_EQ(p.status, PointStatus::noIntersection);
      break;
    }
    const EllipsoidHeight eh = geodeticHeight(p.x, p.y, p.z, 1000e3, 500e3, 1e-10);
    EXPECT_NEAR(eh.heightM, -5000.0, 1e-6) << line;
    lastHit = line;
  }
  ASSERT_GT(lastHit, 500);
  ASSERT_LT(lastHit, 1000);
  for (int line = lastHit + 1; line <= 1000; line += 37) {
    EXPECT_EQ(model.imageToGround(line, 500.0, -5000.0).status, PointStatus::noIntersection);
  }
}

TEST(FrameModelSynthetic, ACameraInsideTheEllipsoidTakesTheIntersectionInFrontOfIt) {
  // QUIRKS S7: a rover camera 2 m below the surface looking out horizontally along +y.
  FrameState s = syntheticState(0.0);
  s.positionM = {1000e3 - 2.0, 0.0, 0.0};
  Eigen::Matrix3d m;
  m.col(0) = Eigen::Vector3d::UnitX();
  m.col(1) = Eigen::Vector3d::UnitZ();
  m.col(2) = Eigen::Vector3d::UnitY();
  m.col(1) = m.col(2).cross(m.col(0));
  const Eigen::Quaterniond q(m);
  s.sensorToBodyXyzw = {q.x(), q.y(), q.z(), q.w()};
  const FrameModel model(s);
  for (double h : {0.0, 1.0}) {
    const GroundPoint p = model.imageToGround(500.0, 500.0, h);
    ASSERT_EQ(p.status, PointStatus::ok) << h;
    EXPECT_GT(p.y, 0.0) << "in front of the camera";
    const EllipsoidHeight eh = geodeticHeight(p.x, p.y, p.z, 1000e3, 900e3, 1e-10);
    EXPECT_NEAR(eh.heightM, h, 1e-6);
    const ImagePoint back = model.groundToImage(p.x, p.y, p.z);
    EXPECT_NEAR(back.line, 500.0, 1e-8);
    EXPECT_NEAR(back.sample, 500.0, 1e-8);
  }
}

TEST(FrameModelSynthetic, BatchEqualsScalarAndThreadCountsBitForBit) {
  expectBatchEqualsScalarAndThreads(FrameModel(syntheticState(400e3)));
}

TEST(FrameModelSynthetic, ImpossibleStatesAreRefusedAtConstruction) {
  FrameState s = syntheticState(400e3);
  s.ellipsoid.semiMinorM = 0.0;
  EXPECT_THROW(FrameModel{s}, Error);
  s = syntheticState(400e3);
  s.interior.detector.sampleSumming = 0.0;
  EXPECT_THROW(FrameModel{s}, Error);
  s = syntheticState(400e3);
  s.sensorToBodyXyzw = {0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(FrameModel{s}, Error);
  s = syntheticState(400e3);
  s.interior.distortionCoefficients.resize(3);
  EXPECT_THROW(FrameModel{s}, Error);
  const FrameModel model(syntheticState(400e3));
  std::vector<double> a(3), b(2);
  std::vector<PointStatus> st(3);
  EXPECT_THROW(model.imageToGround(LineSampleIn{a, a}, b, XyzOut{a, a, a}, {}, st), Error);
}

}  // namespace
}  // namespace swath
