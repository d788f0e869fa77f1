#pragma once
/// The state a sensor model is built from: what the reference implementation computes from an
/// ISD at construction (positions and rotations in the body-fixed frame, at the times it keeps
/// them), in swath's units. buildFrameState / buildLineScanState (sensor_state_builder.h) make
/// it from a swath::Isd with ALE's conventions; the models (frame_model.h, line_scan_model.h)
/// only read it. Tests can also fill it from the reference's own `model_state`, so that each
/// half can be checked by itself.

#include <swath/focal_plane.h>
#include <swath/geo_transform.h>
#include <swath/isd_reader.h>

#include <array>
#include <string>
#include <vector>

namespace swath {

/// The camera's interior geometry, shared by both models.
struct CameraInterior {
  DetectorParams detector;  ///< origins = ISD detector_center, iTrans = focal2pixel_*
  double focalLengthMm = 0.0;
  DistortionType distortion = TRANSVERSE;
  std::vector<double> distortionCoefficients;
};

struct EllipsoidRadii {
  double semiMajorM = 0.0;
  double semiMinorM = 0.0;
};

/// A frame camera: one exposure, one position and one attitude.
struct FrameState {
  std::string imageId;
  int lines = 0;
  int samples = 0;
  CameraInterior interior;
  EllipsoidRadii ellipsoid;
  double minHeightM = 0.0;
  double maxHeightM = 0.0;

  double ephemerisTimeS = 0.0;                ///< the image's centre time (ET)
  std::array<double, 3> positionM{};          ///< sensor, body-fixed
  std::array<double, 3> velocityMPerS{};      ///< sensor, body-fixed
  std::array<double, 4> sensorToBodyXyzw{};   ///< unit quaternion, sensor to body-fixed
  std::array<double, 3> sunPositionM{};       ///< body-fixed
  FrameJitter jitter;                         ///< rolling shutter; empty when none
};

/// A line scanner: positions and attitudes at equally spaced times, interpolated per line.
struct LineScanState {
  std::string imageId;
  int lines = 0;
  int samples = 0;
  CameraInterior interior;
  EllipsoidRadii ellipsoid;
  double minHeightM = 0.0;
  double maxHeightM = 0.0;

  double centerTimeS = 0.0;  ///< ET; every other time below is relative to it
  std::vector<LineScanRate> lineScanRate;

  double t0EphemS = 0.0;  ///< time of the first position node
  double dtEphemS = 0.0;  ///< spacing of the position nodes
  std::vector<double> positionsM;       ///< x, y, z per node, body-fixed
  std::vector<double> velocitiesMPerS;  ///< x, y, z per node, body-fixed

  double t0QuatS = 0.0;  ///< time of the first attitude node
  double dtQuatS = 0.0;  ///< spacing of the attitude nodes
  std::vector<double> quatsXyzw;  ///< sensor to body-fixed, x, y, z, w per node (not normalised)

  std::vector<double> sunPositionsM;  ///< x, y, z per position node, body-fixed
  double zDirection = 1.0;            ///< boresight sign, as the reference (always 1 from ISDs)
};

/// A push-frame camera (USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL): the line scanner's trajectory and
/// attitude, with framelets for lines. Each framelet is a frame exposure at its own time.
struct PushFrameState {
  /// Image, interior, ellipsoid, positions and attitudes, as a line scanner keeps them. Its
  /// rate table spreads the framelet times evenly over the lines (for the look-up tables
  /// only; the geometry uses the framelet times).
  LineScanState camera;
  PushFrameTiming timing;
  double startingTimeS = 0.0;  ///< ET of the first exposure's start
};

/// The reference's framelet arithmetic (UsgsAstroPushFrameSensorModel, integer divisions
/// included): framelets of `summedFrameletHeight` image lines once the overlap is removed.
struct PushFrameLayout {
  int reducedFrameletHeight = 0;  ///< framelet_height - num_lines_overlap
  int summedFrameletHeight = 0;   ///< reducedFrameletHeight / line summing, truncated
  int reducedLines = 0;           ///< (image_lines / framelet_height) * reducedFrameletHeight
  int framelets = 0;              ///< reducedLines / summedFrameletHeight
};

inline PushFrameLayout pushFrameLayout(const PushFrameState& s) {
  PushFrameLayout l;
  l.reducedFrameletHeight = s.timing.frameletHeight - s.timing.numLinesOverlap;
  l.summedFrameletHeight =
      static_cast<int>(l.reducedFrameletHeight / s.camera.interior.detector.lineSumming);
  l.reducedLines = (s.camera.lines / s.timing.frameletHeight) * l.reducedFrameletHeight;
  l.framelets = l.summedFrameletHeight > 0 ? l.reducedLines / l.summedFrameletHeight : 0;
  return l;
}

/// A synthetic-aperture radar (USGS_ASTRO_SAR_SENSOR_MODEL): the trajectory alone (no attitude),
/// and the range-Doppler parameters. Every time is relative to the image's start
/// (`startingTimeS`), not absolute: an absolute ET of 3e8 s has a step of 6e-8 s, which moves
/// Mini-RF's 4.7 ms lines by 1e-5 px (QUIRKS S9).
struct SarState {
  std::string imageId;
  int lines = 0;
  int samples = 0;
  EllipsoidRadii ellipsoid;
  double minHeightM = 0.0;
  double maxHeightM = 0.0;

  double startingTimeS = 0.0;  ///< ET of the image's start; the times below are relative to it
  double centerTimeS = 0.0;    ///< ET
  double endingTimeS = 0.0;    ///< relative
  double exposureDurationS = 0.0;  ///< one line
  double scaledPixelWidthM = 0.0;  ///< ground range of one sample
  double wavelengthM = 0.0;
  bool lookLeft = false;

  double t0EphemS = 0.0;  ///< time of the first node, relative to the start
  double dtEphemS = 0.0;  ///< spacing of the nodes
  std::vector<double> positionsM;       ///< x, y, z per node, body-fixed
  std::vector<double> velocitiesMPerS;  ///< x, y, z per node, body-fixed

  /// Ground-to-slant range cubics (c0..c3 per row) at rangeTimesS (relative to the start).
  std::vector<double> rangeCoefficients;
  std::vector<double> rangeTimesS;
};

/// A projected image (USGS_ASTRO_PROJECTED_SENSOR_MODEL): a line scanner's image resampled onto
/// a map; its pixels are the map's (QUIRKS S10).
struct ProjectedState {
  LineScanState camera;      ///< the line scanner the image was taken with
  GeoTransform geoTransform; ///< image (line, sample) -> map (x, y)
  std::string projection;    ///< the map's definition (a PROJ string, or anything OGR reads)
};

}  // namespace swath
