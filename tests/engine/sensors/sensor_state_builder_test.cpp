// The state built from an ISD against the reference's own model_state, for every frame and
// line-scan ISD in ../shared/reference/sensors, and against a circular orbit built here.
#include <swath/error.h>
#include <swath/isd_reader.h>
#include <swath/sensors/ale_interpolation.h>
#include <swath/sensors/sensor_state_builder.h>

#include <reference.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace swath {
namespace {

using test::num;
using test::nums;

constexpr const char* kFrameModel = "USGS_ASTRO_FRAME_SENSOR_MODEL";
constexpr const char* kLineScanModel = "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";

/// The ISDs whose own model the reference built, with that model's model_state.
struct ReferenceCase {
  std::string file;
  std::string model;
};

std::vector<ReferenceCase> referenceCases(const std::string& model) {
  std::vector<ReferenceCase> out;
  const std::filesystem::path dir = test::sharedDir() / "reference" / "sensors";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.front() == '_') continue;
    const nlohmann::json& ref = test::reference("sensors/" + name);
    if (!ref.contains("results") || !ref["results"].contains(model)) continue;
    if (ref.value("isd_name_model", "") != model) continue;
    if (!ref["results"][model].contains("model_state")) continue;
    out.push_back({name, model});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return out;
}

Isd readShared(const std::string& file) { return readIsd(test::sharedDir() / "isds" / file); }

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(SensorStateBuilderReference, EveryFrameIsdReproducesTheReferenceState) {
  SWATH_REQUIRE_SHARED();
  const auto cases = referenceCases(kFrameModel);
  ASSERT_GE(cases.size(), 10u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const nlohmann::json& ms =
        test::reference("sensors/" + c.file)["results"][c.model]["model_state"];
    const FrameState s = buildFrameState(readShared(c.file));
    const std::vector<double> cpv = nums(ms["m_currentParameterValue"]);
    const std::vector<double> vel = nums(ms["m_spacecraftVelocity"]);
    std::vector<double> sun = nums(ms["m_sunPosition"]);
    // Deviation: the reference reads sun_position as km whatever its `unit` says (ALE's
    // convention); swath's reader honours the unit (jitterFramer, orbitalFramer give "m").
    const nlohmann::json raw = test::loadJsonFile(test::sharedDir() / "isds" / c.file);
    if (raw["sun_position"].value("unit", "km") == "m") {
      for (double& v : sun) v /= 1000.0;
    }
    ASSERT_EQ(cpv.size(), 7u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.positionM[k], cpv[k], 1e-6) << "position " << k;
      EXPECT_NEAR(s.velocityMPerS[k], vel[k], 1e-9) << "velocity " << k;
      EXPECT_NEAR(s.sunPositionM[k], sun[k], 1e-12 * std::abs(sun[k]) + 1e-6) << "sun " << k;
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(s.sensorToBodyXyzw[k], cpv[3 + k], 1e-12) << "quaternion " << k;
    }
    EXPECT_EQ(s.ephemerisTimeS, num(ms["m_ephemerisTime"]));
    EXPECT_EQ(s.interior.focalLengthMm, num(ms["m_focalLength"]));
    EXPECT_EQ(s.ellipsoid.semiMajorM, num(ms["m_majorAxis"]));
    EXPECT_EQ(s.ellipsoid.semiMinorM, num(ms["m_minorAxis"]));
    EXPECT_EQ(s.interior.detector.lineOrigin, num(ms["m_ccdCenter"][0]));
    EXPECT_EQ(s.interior.detector.sampleOrigin, num(ms["m_ccdCenter"][1]));
    EXPECT_EQ(s.jitter.lineTimesS, nums(ms["m_lineTimes"]));
    EXPECT_EQ(s.jitter.lineCoefficients, nums(ms["m_lineJitter"]));
  }
}

TEST(SensorStateBuilderReference, EveryLineScanIsdReproducesTheReferenceState) {
  SWATH_REQUIRE_SHARED();
  const auto cases = referenceCases(kLineScanModel);
  ASSERT_GE(cases.size(), 10u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const nlohmann::json& ms =
        test::reference("sensors/" + c.file)["results"][c.model]["model_state"];
    const LineScanState s = buildLineScanState(readShared(c.file));
    // Node times: exactly the reference's.
    EXPECT_EQ(s.t0EphemS, num(ms["m_t0Ephem"]));
    EXPECT_EQ(s.dtEphemS, num(ms["m_dtEphem"]));
    EXPECT_EQ(s.t0QuatS, num(ms["m_t0Quat"]));
    EXPECT_EQ(s.dtQuatS, num(ms["m_dtQuat"]));
    EXPECT_EQ(s.centerTimeS, num(ms["m_centerEphemerisTime"]));

    const std::vector<double> positions = nums(ms["m_positions"]);
    const std::vector<double> velocities = nums(ms["m_velocities"]);
    const std::vector<double> quats = nums(ms["m_quaternions"]);
    const std::vector<double> sun = nums(ms["m_sunPosition"]);
    ASSERT_EQ(s.positionsM.size(), positions.size());
    ASSERT_EQ(s.velocitiesMPerS.size(), velocities.size());
    ASSERT_EQ(s.quatsXyzw.size(), quats.size());
    ASSERT_EQ(s.sunPositionsM.size(), sun.size());
    EXPECT_LE(maxAbsDiff(s.positionsM, positions), 1e-6);
    // Velocities come out of a Hermite derivative that cancels metres over a fraction of a
    // second: swath works in metres, ALE in km, so their roundings differ by ~1e-12 relative.
    EXPECT_LE(maxAbsDiff(s.velocitiesMPerS, velocities), 1e-8);
    // No sign canonicalisation: the quaternions agree component by component.
    EXPECT_LE(maxAbsDiff(s.quatsXyzw, quats), 1e-12);
    double sunScale = 0.0;
    for (double v : sun) sunScale = std::max(sunScale, std::abs(v));
    EXPECT_LE(maxAbsDiff(s.sunPositionsM, sun), 1e-12 * sunScale);

    const std::vector<double> lines = nums(ms["m_intTimeLines"]);
    const std::vector<double> starts = nums(ms["m_intTimeStartTimes"]);
    const std::vector<double> dts = nums(ms["m_intTimes"]);
    ASSERT_EQ(s.lineScanRate.size(), lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      EXPECT_EQ(s.lineScanRate[i].startLine, lines[i]);
      EXPECT_EQ(s.lineScanRate[i].startTimeS, starts[i]);
      EXPECT_EQ(s.lineScanRate[i].integrationTimeS, dts[i]);
    }
    EXPECT_EQ(s.zDirection, num(ms["m_zDirection"]));
    EXPECT_EQ(s.interior.detector.iTransL[1], num(ms["m_iTransL"][1]));
    EXPECT_EQ(s.interior.detector.startingSample, num(ms["m_startingDetectorSample"]));
  }
}

TEST(SensorStateBuilderReference, RefusesAnIsdOfTheOtherModelNamingItsSource) {
  SWATH_REQUIRE_SHARED();
  const Isd frame = readShared("messmdis_isd.json");
  try {
    buildLineScanState(frame);
    FAIL() << "a frame ISD built a line scanner";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE);
    EXPECT_NE(std::string(e.what()).find("messmdis_isd"), std::string::npos) << e.what();
  }
  EXPECT_THROW(buildFrameState(readShared("ctx_isd.json")), Error);
}

// ---------------------------------------------------------------------------------------------
// A synthetic ISD: a spacecraft on a circular equatorial orbit of radius r around a body that
// spins about z at rate w, looking at the centre. In J2000 the position is
// r (cos nt, sin nt, 0), velocity r n (-sin nt, cos nt, 0); the body rotation J2000 -> body is
// a rotation by -w t about z. So in the body-fixed frame the position is r (cos (n-w)t,
// sin (n-w)t, 0) and the velocity r (n-w) (-sin (n-w)t, cos (n-w)t, 0) exactly.

constexpr double kRadiusM = 3.0e6;
constexpr double kOrbitRate = 1.0e-3;  // rad/s
constexpr double kSpinRate = 7.0e-5;   // rad/s
constexpr double kCenterTime = 1000.0;

Eigen::Quaterniond aboutZ(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

void pushQuat(std::vector<double>& out, const Eigen::Quaterniond& q) {
  out.insert(out.end(), {q.x(), q.y(), q.z(), q.w()});
}

/// J2000 -> sensor: the sensor's +z looks at the body centre, x along the velocity.
Eigen::Quaterniond pointingAt(double t) {
  const double a = kOrbitRate * t;
  Eigen::Matrix3d sensorToJ2000;
  sensorToJ2000.col(0) = Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0);  // along track
  sensorToJ2000.col(2) = -Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);  // to the centre
  sensorToJ2000.col(1) = sensorToJ2000.col(2).cross(sensorToJ2000.col(0));
  return Eigen::Quaterniond(sensorToJ2000).conjugate();
}

Isd circularOrbitIsd(SensorModelKind kind, const std::vector<double>& positionTimes,
                     const std::vector<double>& bodyTimes,
                     const std::vector<double>& pointingTimes) {
  Isd isd;
  isd.source = "synthetic circular orbit";
  isd.kind = kind;
  isd.modelName = kind == SensorModelKind::frame ? kFrameModel : kLineScanModel;
  isd.imageId = "circular";
  isd.lines = 100;
  isd.samples = 100;
  isd.centerTimeS = kCenterTime;
  if (kind == SensorModelKind::lineScan) isd.lineScanRate = {{0.5, -5.0, 0.1}};
  isd.focalLengthMm = 100.0;
  isd.focal2PixelLines = {0.0, 0.0, 100.0};
  isd.focal2PixelSamples = {0.0, 100.0, 0.0};
  isd.detectorCenterLine = 50.0;
  isd.detectorCenterSample = 50.0;
  isd.distortion = RADIAL;
  isd.distortionCoefficients = {0.0, 0.0, 0.0};
  isd.semiMajorM = 1.0e6;
  isd.semiMinorM = 1.0e6;
  for (double t : positionTimes) {
    const double a = kOrbitRate * t;
    isd.instrumentPosition.timesS.push_back(t);
    isd.instrumentPosition.positionsM.insert(isd.instrumentPosition.positionsM.end(),
                                             {kRadiusM * std::cos(a), kRadiusM * std::sin(a), 0.0});
    isd.instrumentPosition.velocitiesMPerS.insert(
        isd.instrumentPosition.velocitiesMPerS.end(),
        {-kRadiusM * kOrbitRate * std::sin(a), kRadiusM * kOrbitRate * std::cos(a), 0.0});
  }
  // One sun node, fixed in J2000 (no velocity), at the first position time.
  isd.sunPosition.timesS = {positionTimes.front()};
  isd.sunPosition.positionsM = {1.0e11, 0.0, 0.0};
  for (double t : bodyTimes) {
    isd.bodyRotation.timesS.push_back(t);
    pushQuat(isd.bodyRotation.quatsXyzw, aboutZ(-kSpinRate * t));
    isd.bodyRotation.angularVelocitiesRadPerS.insert(
        isd.bodyRotation.angularVelocitiesRadPerS.end(), {0.0, 0.0, kSpinRate});
  }
  for (double t : pointingTimes) {
    isd.instrumentPointing.timesS.push_back(t);
    pushQuat(isd.instrumentPointing.quatsXyzw, pointingAt(t));
  }
  return isd;
}

/// Sensor to body-fixed at time t, exactly.
Eigen::Quaterniond exactSensorToBody(double t) {
  return aboutZ(-kSpinRate * t) * pointingAt(t).conjugate();
}

TEST(SensorStateBuilderSynthetic, FrameOnACircularOrbitIsTheExactBodyFixedState) {
  const double t = 1003.0;
  const FrameState s = buildFrameState(circularOrbitIsd(SensorModelKind::frame, {t}, {t}, {t}));
  const double a = (kOrbitRate - kSpinRate) * t;
  EXPECT_NEAR(s.positionM[0], kRadiusM * std::cos(a), 1e-8);
  EXPECT_NEAR(s.positionM[1], kRadiusM * std::sin(a), 1e-8);
  EXPECT_NEAR(s.positionM[2], 0.0, 1e-8);
  const double speed = kRadiusM * (kOrbitRate - kSpinRate);
  EXPECT_NEAR(s.velocityMPerS[0], -speed * std::sin(a), 1e-10);
  EXPECT_NEAR(s.velocityMPerS[1], speed * std::cos(a), 1e-10);
  EXPECT_EQ(s.ephemerisTimeS, kCenterTime);
  // The boresight (+z) points from the sensor to the body centre.
  const Eigen::Quaterniond q(s.sensorToBodyXyzw[3], s.sensorToBodyXyzw[0],
                             s.sensorToBodyXyzw[1], s.sensorToBodyXyzw[2]);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  const Eigen::Vector3d boresight = q * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(boresight.x(), -std::cos(a), 1e-14);
  EXPECT_NEAR(boresight.y(), -std::sin(a), 1e-14);
  EXPECT_NEAR(q.angularDistance(exactSensorToBody(t)), 0.0, 1e-14);
  // The sun node rotated at its own time.
  EXPECT_NEAR(s.sunPositionM[0], 1.0e11 * std::cos(kSpinRate * t), 1e-2);
  EXPECT_NEAR(s.sunPositionM[1], -1.0e11 * std::sin(kSpinRate * t), 1e-2);
}

TEST(SensorStateBuilderSynthetic, FrameWithTwoPositionNodesIsRefusedNamingTheSource) {
  const Isd isd = circularOrbitIsd(SensorModelKind::frame, {1000.0, 1001.0}, {1000.0}, {1000.0});
  try {
    buildFrameState(isd);
    FAIL() << "two position nodes were accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE);
    EXPECT_NE(std::string(e.what()).find("synthetic circular orbit"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("instrument_position"), std::string::npos);
  }
}

TEST(SensorStateBuilderSynthetic, LineScanResamplesTheOrbitOnTwentyFiveNodes) {
  // 9 position nodes 1.25 s apart: 25 position nodes over [990, 1000]. Body rotation at
  // 989.5 and 1000.5, pointing every 0.5 s over [990, 1000]: quaternions over the union of the
  // node times, 23 times 0.5 s apart.
  std::vector<double> positionTimes;
  for (int k = 0; k < 9; ++k) positionTimes.push_back(990.0 + 1.25 * k);
  std::vector<double> pointingTimes;
  for (int k = 0; k < 21; ++k) pointingTimes.push_back(990.0 + 0.5 * k);
  const LineScanState s = buildLineScanState(circularOrbitIsd(
      SensorModelKind::lineScan, positionTimes, {989.5, 1000.5}, pointingTimes));
  ASSERT_EQ(s.positionsM.size(), 3u * 25u);
  EXPECT_EQ(s.t0EphemS, 990.0 - kCenterTime);
  EXPECT_EQ(s.dtEphemS, 10.0 / 24.0);
  ASSERT_EQ(s.quatsXyzw.size(), 4u * 23u);
  EXPECT_EQ(s.t0QuatS, 989.5 - kCenterTime);
  EXPECT_EQ(s.dtQuatS, 0.5);
  for (std::size_t k = 0; k < 25; ++k) {
    const double t = kCenterTime + s.t0EphemS + static_cast<double>(k) * s.dtEphemS;
    const double a = (kOrbitRate - kSpinRate) * t;
    // The Hermite cubic of a circle between nodes 1.25 s (1.25 mrad) apart: position error
    // ~ r θ^4 / 384 (1e-14 m), its derivative's ~ r n θ^2 / 100 (3e-8 m/s).
    EXPECT_NEAR(s.positionsM[3 * k], kRadiusM * std::cos(a), 1e-6) << k;
    EXPECT_NEAR(s.positionsM[3 * k + 1], kRadiusM * std::sin(a), 1e-6) << k;
    const double speed = kRadiusM * (kOrbitRate - kSpinRate);
    EXPECT_NEAR(s.velocitiesMPerS[3 * k], -speed * std::sin(a), 1e-7) << k;
    EXPECT_NEAR(s.velocitiesMPerS[3 * k + 1], speed * std::cos(a), 1e-7) << k;
  }
  // The first and last grid times are ISD node times: returned verbatim, rotated exactly.
  EXPECT_NEAR(s.positionsM[0], kRadiusM * std::cos((kOrbitRate - kSpinRate) * 990.0), 1e-8);
  for (std::size_t k = 0; k < 23; ++k) {
    const double t = kCenterTime + s.t0QuatS + static_cast<double>(k) * s.dtQuatS;
    const Eigen::Quaterniond q(s.quatsXyzw[4 * k + 3], s.quatsXyzw[4 * k], s.quatsXyzw[4 * k + 1],
                               s.quatsXyzw[4 * k + 2]);
    // Both rotations are uniform about fixed axes, which SLERP reproduces between nodes, and
    // the pointing's end intervals extrapolate its uniform turn (0.5 s beyond each end).
    EXPECT_NEAR(q.angularDistance(exactSensorToBody(t)), 0.0, 1e-12) << k;
  }
}

TEST(AleInterpolation, HermiteReturnsNodesVerbatimAndIsExactForCubics) {
  // p(t) = t^3 - 2 t, v = 3 t^2 - 2 per coordinate: a cubic Hermite reproduces it exactly.
  std::vector<double> times = {0.0, 0.5, 1.5, 3.0};
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3d> v;
  for (double t : times) {
    p.emplace_back(t * t * t - 2.0 * t, 1.0, -t);
    v.emplace_back(3.0 * t * t - 2.0, 0.0, -1.0);
  }
  const ale::States states(times, p, v);
  EXPECT_EQ(states.at(1.5).position, p[2]);
  for (double t : {0.1, 0.75, 2.2, 3.5, -0.5}) {
    const ale::StateVector s = states.at(t);
    if (t >= 0.0 && t <= 3.0) {
      EXPECT_NEAR(s.position.x(), t * t * t - 2.0 * t, 1e-13) << t;
      EXPECT_NEAR(s.velocity.x(), 3.0 * t * t - 2.0, 1e-12) << t;
    }
    EXPECT_NEAR(s.position.z(), -t, 1e-13) << t;
  }
  // One node: linear along the velocity.
  const ale::States one({2.0}, {Eigen::Vector3d(1.0, 2.0, 3.0)}, {Eigen::Vector3d(0.5, 0.0, -1.0)});
  EXPECT_EQ(one.at(4.0).position, Eigen::Vector3d(2.0, 2.0, 1.0));
}

TEST(AleInterpolation, RotateStateAddsTheRotatingFrameTerm) {
  // Body spinning at w about z; a point fixed in J2000 at (1, 0, 0) moves at -w x p in the
  // body frame: at t = 0, (0, -w, 0).
  const double w = 0.25;
  const ale::Orientations body({0.0, 1.0}, {aboutZ(0.0), aboutZ(-w)},
                               {Eigen::Vector3d(0, 0, w), Eigen::Vector3d(0, 0, w)});
  const ale::StateVector s =
      body.rotateState(0.0, {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 0), true});
  EXPECT_NEAR(s.velocity.x(), 0.0, 1e-16);
  EXPECT_NEAR(s.velocity.y(), -w, 1e-16);
  // Half way, SLERP: a rotation by -w/2.
  const Eigen::Quaterniond half = body.at(0.5);
  EXPECT_NEAR(half.angularDistance(aboutZ(-0.5 * w)), 0.0, 1e-15);
  // The composition at the union of node times, constant part on the left.
  const ale::Orientations other({0.25}, {aboutZ(0.1)}, {});
  const ale::Orientations product = body * other.inverse();
  ASSERT_EQ(product.times(), (std::vector<double>{0.0, 0.25, 1.0}));
  EXPECT_NEAR(product.at(0.25).angularDistance(aboutZ(-0.25 * w - 0.1)), 0.0, 1e-15);
}

}  // namespace
}  // namespace swath
