// The synthetic scene's orbit and attitudes: a circular Keplerian orbit over the target, the
// line scanner held in the local orbital frame, the frame camera pointed at the target.

#include <swath/error.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "synthetic_scene_parts.h"

namespace swath::synthetic {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSecondsPerDay = 86400.0;

/// 300 km: MRO's periapsis is 255 km, its apoapsis 320 km (Zurek & Smrekar 2007, JGR 112).
constexpr double kAltitudeM = 300.0e3;
/// Near-polar, as MRO's (93 deg).
constexpr double kInclinationDeg = 93.0;
/// Both cameras: 20 m a pixel at nadir from 300 km.
constexpr double kGsdM = 20.0;
/// ET of the line scanner's centre line (2022-10-25).
constexpr double kCentreTimeS = 7.2e8;
/// The frame camera is exposed this long after the line scanner's centre line, looking back
/// (about 19 km of ground track, 3.6 deg off nadir: a small stereo angle between the two).
constexpr double kFrameDelayS = 6.0;
/// The line scanner's spacecraft attitude in the local orbital frame.
constexpr double kLineScanRollDeg = 1.5;
constexpr double kLineScanYawDeg = 0.4;
/// Mounting misalignments, rotation vectors (rad): a few arcminutes, as real instrument
/// alignments (CTX's constant rotation is about 1e-3 rad off the identity).
const Eigen::Vector3d kLineScanMount{3.0e-4, -2.0e-4, 6.0e-4};
const Eigen::Vector3d kFrameMount{-2.0e-4, 4.0e-4, -5.0e-4};
/// RADIAL k1 r^2 at the detector's edge (line scanner) or corner (frame): 0.2 %, about a
/// pixel at 1024 x 1024; k2 takes a fifth of it back.
constexpr double kEdgeRadial = 2.0e-3;
/// The sun: Mars's semi-major axis, 1.5237 AU (IAU 2012 au = 149597870700 m), and its mean
/// orbital speed, 24.07 km/s, as the sun's motion seen from Mars.
constexpr double kSunDistanceM = 1.5237 * 149597870700.0;
constexpr double kSunSpeedMPerS = 24.07e3;
/// Ephemeris nodes of the line scanner: one every 16 lines, at least the 25 that the reference
/// resamples to anyway.
constexpr int kLinesPerNode = 16;
constexpr int kMinNodes = 25;
/// Fictitious NAIF codes of the spacecraft's frame and instruments.
constexpr int kLineScanCode = -990100;
constexpr int kFrameCode = -990200;

Eigen::Matrix3d fromRotationVector(const Eigen::Vector3d& v) {
  return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
}

/// Where the ray from `origin` along unit `direction` first meets the sphere of `radius`.
Eigen::Vector3d sphereHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          double radius) {
  const double b = origin.dot(direction);
  const double c = origin.squaredNorm() - radius * radius;
  const double discriminant = b * b - c;
  if (!(discriminant >= 0.0)) {
    throw Error(Error::ALGORITHM, "the synthetic scene's boresight misses the body",
                "swath::designScene");
  }
  return origin + (-b - std::sqrt(discriminant)) * direction;
}

/// A `size` x `size` camera with pixels of `pitchMm`, its focal length giving kGsdM at nadir
/// from kAltitudeM, its RADIAL distortion kEdgeRadial at `edgeRadiusMm` from the centre.
CameraDesign camera(std::string name, int code, int size, double pitchMm, double edgeRadiusMm,
                    const Eigen::Vector3d& mount) {
  CameraDesign c;
  c.sensorName = std::move(name);
  c.naifCode = code;
  c.lines = size;
  c.samples = size;
  c.pixelPitchMm = pitchMm;
  c.focalLengthMm = pitchMm * kAltitudeM / kGsdM;
  const double k1 = kEdgeRadial / (edgeRadiusMm * edgeRadiusMm);
  c.radialCoefficients = {0.0, k1, -0.2 * k1 / (edgeRadiusMm * edgeRadiusMm)};
  c.cameraToSpacecraft = fromRotationVector(mount);
  return c;
}

}  // namespace

double BodyRotation::rateRadPerS() const { return rateDegPerDay * kDeg / kSecondsPerDay; }

double BodyRotation::angleRad(double timeS) const {
  // Reduced in degrees first: W grows by 350.9 deg a day, a few million degrees since J2000.
  const double degrees =
      std::fmod(primeMeridianAtJ2000Deg + rateDegPerDay * (timeS / kSecondsPerDay), 360.0);
  return (degrees < 0.0 ? degrees + 360.0 : degrees) * kDeg;
}

Eigen::Quaterniond BodyRotation::j2000ToBody(double timeS) const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(-angleRad(timeS), Eigen::Vector3d::UnitZ()));
}

Eigen::Vector3d BodyRotation::angularVelocity() const { return {0.0, 0.0, rateRadPerS()}; }

Eigen::Vector3d CircularOrbit::positionM(double timeS) const {
  const double u = latitudeAtEpochRad + meanMotionRadPerS * (timeS - epochS);
  return planeToJ2000 * Eigen::Vector3d(radiusM * std::cos(u), radiusM * std::sin(u), 0.0);
}

Eigen::Vector3d CircularOrbit::velocityMPerS(double timeS) const {
  const double u = latitudeAtEpochRad + meanMotionRadPerS * (timeS - epochS);
  return planeToJ2000 *
         Eigen::Vector3d(-speedMPerS() * std::sin(u), speedMPerS() * std::cos(u), 0.0);
}

Eigen::Matrix3d CircularOrbit::localFrameToJ2000(double timeS) const {
  const Eigen::Vector3d z = -positionM(timeS).normalized();
  const Eigen::Vector3d v = velocityMPerS(timeS);
  const Eigen::Vector3d x = -(v - v.dot(z) * z).normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = z.cross(x);
  m.col(2) = z;
  return m;
}

Eigen::Matrix3d SceneDesign::lineScanSpacecraftToJ2000(double timeS) const {
  return orbit.localFrameToJ2000(timeS) * lineScanSteering;
}

Eigen::Matrix3d SceneDesign::frameSpacecraftToJ2000() const {
  return frameCameraToJ2000 * frame.cameraToSpacecraft.transpose();
}

SceneDesign designScene(const SyntheticSceneOptions& options, double aimHeightM, double minHeightM,
                        double maxHeightM) {
  SceneDesign d;
  d.altitudeM = kAltitudeM;
  d.inclinationDeg = kInclinationDeg;
  d.designGsdM = kGsdM;
  d.minHeightM = minHeightM;
  d.maxHeightM = maxHeightM;
  const int n = options.size;

  // Line scanner: like CTX, lines along focal-plane x, samples along y, detector line 0.
  constexpr double kLinePitchMm = 0.007;
  d.lineScan = camera("SYNTHETIC PUSHBROOM CAMERA", kLineScanCode, n, kLinePitchMm,
                      0.5 * n * kLinePitchMm, kLineScanMount);
  d.lineScan.focal2PixelLines = {0.0, 1.0 / kLinePitchMm, 0.0};
  d.lineScan.focal2PixelSamples = {0.0, 0.0, 1.0 / kLinePitchMm};
  d.lineScan.detectorCenterLine = 0.0;
  d.lineScan.detectorCenterSample = 0.5 * n;
  // Frame: lines run against focal-plane x (which points backwards along the track), so that
  // line numbers grow along the track as the line scanner's do: both images are north-up.
  constexpr double kFramePitchMm = 0.010;
  d.frame = camera("SYNTHETIC FRAMING CAMERA", kFrameCode, n, kFramePitchMm,
                   std::sqrt(0.5) * n * kFramePitchMm, kFrameMount);
  d.frame.focal2PixelLines = {0.0, -1.0 / kFramePitchMm, 0.0};
  d.frame.focal2PixelSamples = {0.0, 0.0, 1.0 / kFramePitchMm};
  d.frame.detectorCenterLine = 0.5 * n;
  d.frame.detectorCenterSample = 0.5 * n;

  const double lon = options.centreLongitudeDeg * kDeg;
  const double lat = options.centreLatitudeDeg * kDeg;
  const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                           std::sin(lat));
  const double targetRadius = kMarsRadiusM + aimHeightM;
  d.targetBodyM = targetRadius * up;
  d.centreTimeS = kCentreTimeS;
  const Eigen::Quaterniond bodyToJ2000 = d.body.j2000ToBody(d.centreTimeS).conjugate();
  const Eigen::Vector3d target = bodyToJ2000 * d.targetBodyM;

  // A descending pass over the target at the centre time: argument of latitude u with
  // sin u = sin(dec) / sin(i), cos u < 0, and the node where the right ascension comes out.
  const double inclination = kInclinationDeg * kDeg;
  const double dec = std::asin(target.z() / target.norm());
  const double ra = std::atan2(target.y(), target.x());
  const double u = std::numbers::pi - std::asin(std::sin(dec) / std::sin(inclination));
  const double node = ra - std::atan2(std::sin(u) * std::cos(inclination), std::cos(u));
  CircularOrbit& orbit = d.orbit;
  orbit.radiusM = kMarsRadiusM + kAltitudeM;
  orbit.meanMotionRadPerS =
      std::sqrt(kMarsGmM3PerS2 / (orbit.radiusM * orbit.radiusM * orbit.radiusM));
  orbit.epochS = d.centreTimeS;
  orbit.latitudeAtEpochRad = u;
  orbit.planeToJ2000 = (Eigen::AngleAxisd(node, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(inclination, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();

  d.lineScanSteering = (Eigen::AngleAxisd(kLineScanYawDeg * kDeg, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(kLineScanRollDeg * kDeg, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  // The roll and yaw move the boresight off the target; turning the whole orbit (a rigid
  // rotation keeps it a Keplerian orbit, and keeps the sphere) by the rotation that takes the
  // boresight's ground point onto the target puts it back exactly.
  const auto boresight = [&](double t) {
    return (d.lineScanSpacecraftToJ2000(t) * d.lineScan.cameraToSpacecraft).col(2).eval();
  };
  const Eigen::Vector3d hit =
      sphereHit(orbit.positionM(d.centreTimeS), boresight(d.centreTimeS), targetRadius);
  orbit.planeToJ2000 =
      Eigen::Quaterniond::FromTwoVectors(hit, target).toRotationMatrix() * orbit.planeToJ2000;

  // Square ground pixels at the centre: the integration time is a GSD of the boresight's
  // ground point's travel over the turning body.
  const auto groundPoint = [&](double t) {
    return (d.body.j2000ToBody(t) * sphereHit(orbit.positionM(t), boresight(t), targetRadius))
        .eval();
  };
  const double groundSpeed =
      (groundPoint(d.centreTimeS + 0.5) - groundPoint(d.centreTimeS - 0.5)).norm();
  d.lineTimeS = kGsdM / groundSpeed;
  d.firstLineOffsetS = -(d.lineTimeS * (0.5 * n));
  const double start = d.centreTimeS + d.firstLineOffsetS;
  const double end = start + d.lineTimeS * n;
  const int nodes = std::max(kMinNodes, n / kLinesPerNode + 1);
  const double step = (end - start) / (nodes - 1);
  d.lineScanNodeTimesS.resize(static_cast<std::size_t>(nodes));
  for (int k = 0; k < nodes; ++k)
    d.lineScanNodeTimesS[static_cast<std::size_t>(k)] = start + k * step;

  // The frame camera: boresight on the target where the body has turned it by then, focal-plane
  // x backwards along the track (as the line scanner's), y = z x x.
  d.frameTimeS = d.centreTimeS + kFrameDelayS;
  const Eigen::Vector3d frameTarget = d.body.j2000ToBody(d.frameTimeS).conjugate() * d.targetBodyM;
  const Eigen::Vector3d position = orbit.positionM(d.frameTimeS);
  const Eigen::Vector3d velocity = orbit.velocityMPerS(d.frameTimeS);
  const Eigen::Vector3d z = (frameTarget - position).normalized();
  const Eigen::Vector3d x = -(velocity - velocity.dot(z) * z).normalized();
  d.frameCameraToJ2000.col(0) = x;
  d.frameCameraToJ2000.col(1) = z.cross(x);
  d.frameCameraToJ2000.col(2) = z;

  // The sun at the options' azimuth (clockwise from north) and elevation over the target.
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north = up.cross(east);
  const double az = options.sun.azimuthDeg * kDeg;
  const double el = options.sun.elevationDeg * kDeg;
  const Eigen::Vector3d towardsSun =
      std::cos(el) * (std::sin(az) * east + std::cos(az) * north) + std::sin(el) * up;
  d.sunAtCentreTimeM = bodyToJ2000 * (d.targetBodyM + kSunDistanceM * towardsSun);
  // Prograde, perpendicular to the line of sight (any direction would do over seconds).
  Eigen::Vector3d along = Eigen::Vector3d::UnitZ().cross(d.sunAtCentreTimeM);
  if (along.norm() < 1e-6 * d.sunAtCentreTimeM.norm()) along = Eigen::Vector3d::UnitX();
  d.sunVelocityMPerS = kSunSpeedMPerS * along.normalized();
  return d;
}

}  // namespace swath::synthetic
