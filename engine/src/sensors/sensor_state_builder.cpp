#include <swath/error.h>
#include <swath/sensors/ale_interpolation.h>
#include <swath/sensors/sensor_state_builder.h>

#include <algorithm>
#include <string>

namespace swath {
namespace {

constexpr const char* kFrameFunction = "swath::buildFrameState";
constexpr const char* kLineScanFunction = "swath::buildLineScanState";
constexpr const char* kPushFrameFunction = "swath::buildPushFrameState";
constexpr const char* kSarFunction = "swath::buildSarState";

/// The reference's line scanner resamples its ephemeris at no fewer nodes than this.
constexpr std::size_t kMinLineScanNodes = 25;

[[noreturn]] void refuse(const Isd& isd, const std::string& why, const char* function) {
  throw Error(Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE, isd.source + ": " + why, function);
}

/// The sensor-to-body-fixed rotation: body_rotation (J2000 to body) after the inverse of
/// instrument_pointing (J2000 to sensor), at the union of their node times.
ale::Orientations sensorToBody(const Isd& isd) {
  const ale::Orientations body = ale::Orientations::fromTable(isd.bodyRotation);
  const ale::Orientations pointing = ale::Orientations::fromTable(isd.instrumentPointing);
  return body * pointing.inverse();
}

/// A unit quaternion as x, y, z, w (the state's order).
std::array<double, 4> xyzw(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond u = q.normalized();
  return {u.x(), u.y(), u.z(), u.w()};
}

template <class Array>
void put(std::vector<double>& out, const Array& v) {
  for (int k = 0; k < 3; ++k) out.push_back(v[k]);
}

}  // namespace

CameraInterior cameraInteriorFromIsd(const Isd& isd) {
  CameraInterior c;
  c.detector.sampleOrigin = isd.detectorCenterSample;
  c.detector.lineOrigin = isd.detectorCenterLine;
  c.detector.sampleSumming = isd.sampleSumming;
  c.detector.lineSumming = isd.lineSumming;
  c.detector.startingSample = isd.startingDetectorSample;
  c.detector.startingLine = isd.startingDetectorLine;
  c.detector.iTransS = isd.focal2PixelSamples;
  c.detector.iTransL = isd.focal2PixelLines;
  c.focalLengthMm = isd.focalLengthMm;
  c.distortion = isd.distortion;
  c.distortionCoefficients = isd.distortionCoefficients;
  return c;
}

FrameState buildFrameState(const Isd& isd) {
  if (isd.kind != SensorModelKind::frame) {
    refuse(isd, "not a frame camera ISD (name_model " + isd.modelName + ")", kFrameFunction);
  }
  const ale::States position = ale::States::fromTable(isd.instrumentPosition);
  if (position.times().size() != 1) {
    // The reference: "Sensor position does not have 3 values".
    refuse(isd,
           "a frame camera needs exactly one instrument_position node, the ISD has " +
               std::to_string(position.times().size()),
           kFrameFunction);
  }
  const ale::Orientations body = ale::Orientations::fromTable(isd.bodyRotation);
  const ale::Orientations toBody = sensorToBody(isd);
  if (toBody.times().size() != 1) {
    // The reference: "Sensor quaternion does not have 4 values".
    refuse(isd,
           "a frame camera needs one orientation time; instrument_pointing and body_rotation "
           "give " +
               std::to_string(toBody.times().size()),
           kFrameFunction);
  }

  FrameState s;
  s.imageId = isd.imageId;
  s.lines = isd.lines;
  s.samples = isd.samples;
  s.interior = cameraInteriorFromIsd(isd);
  s.ellipsoid = {isd.semiMajorM, isd.semiMinorM};
  s.minHeightM = isd.minHeightM;
  s.maxHeightM = isd.maxHeightM;
  s.ephemerisTimeS = isd.centerTimeS;

  // At the node's own time, not the centre time (the reference does not interpolate).
  const double t = position.times()[0];
  const ale::StateVector sensor = body.rotateState(t, position.node(0));
  for (int k = 0; k < 3; ++k) {
    s.positionM[k] = sensor.position[k];
    s.velocityMPerS[k] = sensor.velocity[k];
  }
  s.sensorToBodyXyzw = xyzw(toBody.at(toBody.times()[0]));

  const ale::States sun = ale::States::fromTable(isd.sunPosition);
  // One sun node (every frame ISD): rotated at its own time, as the reference. Several: swath
  // takes the sun at the exposure (the reference keeps them all; only one is ever used).
  const double sunTime = sun.times().size() == 1 ? sun.times()[0] : t;
  const ale::StateVector sunState =
      body.rotateState(sunTime, sun.times().size() == 1 ? sun.node(0) : sun.at(t));
  for (int k = 0; k < 3; ++k) s.sunPositionM[k] = sunState.position[k];

  s.jitter = isd.jitter;
  return s;
}

namespace {

/// The trajectory and attitude of a line scanner or push frame, as the reference's line
/// scanner keeps them: positions at no fewer than 25 equally spaced nodes over the ISD's
/// ephemeris, quaternions at the orientation times, all relative to the centre time.
LineScanState trajectoryState(const Isd& isd, const char* function) {
  const ale::States position = ale::States::fromTable(isd.instrumentPosition);
  const ale::States sun = ale::States::fromTable(isd.sunPosition);
  const ale::Orientations body = ale::Orientations::fromTable(isd.bodyRotation);
  const ale::Orientations toBody = sensorToBody(isd);
  const std::vector<double>& times = position.times();
  if (times.size() < 2 || !position.hasVelocity()) {
    refuse(isd, "this sensor needs at least two instrument_position nodes with velocities",
           function);
  }
  if (toBody.times().size() < 2) {
    refuse(isd, "this sensor needs at least two orientation times", function);
  }

  LineScanState s;
  s.imageId = isd.imageId;
  s.lines = isd.lines;
  s.samples = isd.samples;
  s.interior = cameraInteriorFromIsd(isd);
  s.ellipsoid = {isd.semiMajorM, isd.semiMinorM};
  s.minHeightM = isd.minHeightM;
  s.maxHeightM = isd.maxHeightM;
  s.centerTimeS = isd.centerTimeS;
  s.zDirection = 1.0;

  const std::size_t nodes = std::max(kMinLineScanNodes, times.size());
  const double start = times.front();
  s.dtEphemS = (times.back() - start) / static_cast<double>(nodes - 1);
  s.t0EphemS = start - isd.centerTimeS;
  s.positionsM.reserve(3 * nodes);
  s.velocitiesMPerS.reserve(3 * nodes);
  s.sunPositionsM.reserve(3 * nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    // Absolute time, formed as the reference forms it.
    const double t = start + static_cast<double>(k) * s.dtEphemS;
    const ale::StateVector sensor = body.rotateState(t, position.at(t));
    put(s.positionsM, sensor.position);
    put(s.velocitiesMPerS, sensor.velocity);
    put(s.sunPositionsM, body.rotateState(t, sun.at(t)).position);
  }

  const std::vector<double>& quatTimes = toBody.times();
  const std::size_t quats = quatTimes.size();
  s.dtQuatS = (quatTimes.back() - quatTimes.front()) / static_cast<double>(quats - 1);
  s.t0QuatS = quatTimes.front() - isd.centerTimeS;
  s.quatsXyzw.reserve(4 * quats);
  for (std::size_t k = 0; k < quats; ++k) {
    const std::array<double, 4> q =
        xyzw(toBody.at(quatTimes.front() + static_cast<double>(k) * s.dtQuatS));
    s.quatsXyzw.insert(s.quatsXyzw.end(), q.begin(), q.end());
  }
  return s;
}

}  // namespace

LineScanState buildLineScanState(const Isd& isd) {
  if (isd.kind != SensorModelKind::lineScan) {
    refuse(isd, "not a line scanner ISD (name_model " + isd.modelName + ")", kLineScanFunction);
  }
  LineScanState s = trajectoryState(isd, kLineScanFunction);
  s.lineScanRate = isd.lineScanRate;
  return s;
}

PushFrameState buildPushFrameState(const Isd& isd) {
  if (isd.kind != SensorModelKind::pushFrame) {
    refuse(isd, "not a push-frame ISD (name_model " + isd.modelName + ")", kPushFrameFunction);
  }
  PushFrameState s;
  s.camera = trajectoryState(isd, kPushFrameFunction);
  s.timing = isd.pushFrame;
  s.startingTimeS = isd.startingTimeS;
  // The camera's rate table: the framelets' mid-exposure times spread evenly over their lines,
  // which is what the line scanner's look-up tables need to follow the trajectory; the
  // push-frame geometry itself uses the framelet times.
  const PushFrameLayout layout = pushFrameLayout(s);
  const double first = (isd.startingTimeS + 0.5 * s.timing.exposureDurationS) - isd.centerTimeS;
  const double perLine = s.timing.interframeDelayS / layout.summedFrameletHeight;
  if (s.timing.frameletOrderReversed) {
    s.camera.lineScanRate = {
        {0.0, first + (layout.framelets - 1) * s.timing.interframeDelayS + perLine, -perLine}};
  } else {
    s.camera.lineScanRate = {{0.0, first, perLine}};
  }
  return s;
}

ProjectedState buildProjectedState(const Isd& isd) {
  if (isd.kind != SensorModelKind::lineScan || !isd.projected.present) {
    refuse(isd, "not a projected image (a line-scan ISD with geotransform and projection)",
           "swath::buildProjectedState");
  }
  ProjectedState s;
  s.camera = buildLineScanState(isd);
  s.geoTransform = GeoTransform::fromGdal(isd.projected.geoTransform);
  s.projection = isd.projected.projection;
  return s;
}

SarState buildSarState(const Isd& isd) {
  if (isd.kind != SensorModelKind::sar) {
    refuse(isd, "not a SAR ISD (name_model " + isd.modelName + ")", kSarFunction);
  }
  const ale::States position = ale::States::fromTable(isd.instrumentPosition);
  const ale::Orientations body = ale::Orientations::fromTable(isd.bodyRotation);
  const std::vector<double>& times = position.times();
  if (times.size() < 2 || !position.hasVelocity()) {
    refuse(isd, "a SAR needs at least two instrument_position nodes with velocities",
           kSarFunction);
  }
  const double start = isd.startingTimeS;
  SarState s;
  s.imageId = isd.imageId;
  s.lines = isd.lines;
  s.samples = isd.samples;
  s.ellipsoid = {isd.semiMajorM, isd.semiMinorM};
  s.minHeightM = isd.minHeightM;
  s.maxHeightM = isd.maxHeightM;
  s.startingTimeS = start;
  s.centerTimeS = isd.centerTimeS;
  s.endingTimeS = isd.sar.endingTimeS - start;
  s.exposureDurationS = isd.sar.exposureDurationS;
  s.scaledPixelWidthM = isd.sar.scaledPixelWidthM;
  s.wavelengthM = isd.sar.wavelengthM;
  s.lookLeft = isd.sar.lookLeft;

  // The reference keeps the ISD's node count and moves the nodes onto a uniform grid.
  const std::size_t nodes = times.size();
  const double first = times.front();
  const double step = (times.back() - first) / static_cast<double>(nodes - 1);
  s.dtEphemS = step;
  s.t0EphemS = first - start;
  s.positionsM.reserve(3 * nodes);
  s.velocitiesMPerS.reserve(3 * nodes);
  for (std::size_t k = 0; k < nodes; ++k) {
    const double t = first + static_cast<double>(k) * step;
    const ale::StateVector sensor = body.rotateState(t, position.at(t));
    put(s.positionsM, sensor.position);
    put(s.velocitiesMPerS, sensor.velocity);
  }
  s.rangeCoefficients = isd.sar.rangeCoefficients;
  s.rangeTimesS.reserve(isd.sar.rangeTimesS.size());
  for (const double t : isd.sar.rangeTimesS) s.rangeTimesS.push_back(t - start);
  return s;
}

}  // namespace swath
