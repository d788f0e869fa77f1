#pragma once
/// The frame camera (USGS_ASTRO_FRAME_SENSOR_MODEL): one exposure from one position with one
/// attitude, built from a FrameState (sensor_state_builder.h). The geometry follows the
/// reference's conventions (notes/sensor_conventions.md §2.1): pixel -> (rolling-shutter jitter
/// removed) -> distorted focal plane -> undistorted -> camera ray M (x, y, +f) -> the surface;
/// and back by the direct projection f (v_x, v_y) / v_z of v = M^T (X - C), distortion applied,
/// pixel, jitter added. Where swath departs from the reference (QUIRKS S1, S2, S7): the ray
/// meets the surface at TRUE geodetic height h (ray_intersection.h), the first intersection in
/// front of the camera is taken, and achieved precision is always written, non-negative.
///
/// Everything that does not depend on the point (rotation matrix, distortion parameters,
/// focal-plane inverse, the sensor's height) is resolved once at construction. Each face has a
/// scalar form, a serial batch kernel over SoA spans, and a parallel form that slices the batch
/// for the Executor and runs the serial kernel on each slice: results are identical bit for bit
/// between the three and for any thread count.

#include <swath/batch_summary.h>
#include <swath/distortion_batch.h>
#include <swath/execution/executor.h>
#include <swath/focal_plane.h>
#include <swath/isd_reader.h>
#include <swath/ray_intersection.h>
#include <swath/sensors/sensor_state.h>
#include <swath/soa_views.h>

#include <array>
#include <limits>
#include <span>

namespace swath {

/// A body-fixed point found for a pixel.
struct GroundPoint {
  double x = std::numeric_limits<double>::quiet_NaN();  ///< body-fixed, m
  double y = std::numeric_limits<double>::quiet_NaN();
  double z = std::numeric_limits<double>::quiet_NaN();
  /// A bound on |height(point) - h| in metres; infinity when there is no point.
  double achievedPrecisionM = std::numeric_limits<double>::infinity();
  PointStatus status = PointStatus::invalidInput;
};

/// A pixel found for a body-fixed point.
struct ImagePoint {
  double line = std::numeric_limits<double>::quiet_NaN();
  double sample = std::numeric_limits<double>::quiet_NaN();
  /// A bound on the pixel's error (max of line and sample), pixels; infinity when none.
  double achievedPrecisionPx = std::numeric_limits<double>::infinity();
  PointStatus status = PointStatus::invalidInput;
};

class FrameModel {
 public:
  /// Throws swath::Error (SENSOR_MODEL_NOT_CONSTRUCTIBLE) for a state no camera can have: radii,
  /// focal length or summing not positive and finite, a singular focal2pixel matrix, a
  /// quaternion of zero length; (INDEX_OUT_OF_RANGE) for a wrong distortion coefficient count.
  explicit FrameModel(FrameState state);
  /// buildFrameState(isd), then the model.
  static FrameModel fromIsd(const Isd& isd);

  const FrameState& state() const { return state_; }

  /// The body-fixed point where pixel (line, sample)'s ray first meets, in front of the camera,
  /// the surface at geodetic height heightM. Status: ok; noIntersection (the ray never comes
  /// down to that height); the distortion's status where the focal-plane point cannot be
  /// undistorted (singular keeps the latest iterate, QUIRKS D8); invalidInput.
  GroundPoint imageToGround(double line, double sample, double heightM) const;

  /// The pixel that sees body-fixed point (x, y, z). Status: ok; outOfDomain (the point is
  /// not in front of the camera, or outside the distortion's domain); notConverged (the
  /// distortion or jitter iteration); invalidInput.
  ImagePoint groundToImage(double x, double y, double z) const;

  /// The serial batch kernel of imageToGround. `heightsM` holds one height per point, or one
  /// for all; `precisionM` may be empty (not written). Every other span has the batch's
  /// length; otherwise Error (INVALID_USE) before any point is touched.
  BatchSummary imageToGround(LineSampleIn pixels, std::span<const double> heightsM,
                             XyzOut ground, std::span<double> precisionM,
                             std::span<PointStatus> status) const;
  /// The same, sliced over `executor`'s threads.
  BatchSummary imageToGround(Executor& executor, LineSampleIn pixels,
                             std::span<const double> heightsM, XyzOut ground,
                             std::span<double> precisionM, std::span<PointStatus> status) const;

  /// The serial batch kernel of groundToImage; `precisionPx` may be empty.
  BatchSummary groundToImage(XyzIn ground, LineSampleOut pixels, std::span<double> precisionPx,
                             std::span<PointStatus> status) const;
  /// The same, sliced over `executor`'s threads.
  BatchSummary groundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                             std::span<double> precisionPx, std::span<PointStatus> status) const;

  /// How far the distortion and jitter iterations go (focal-plane mm; pixels for jitter).
  static constexpr double kDistortionPrecisionMm = 1e-10;
  static constexpr double kJitterTolerancePx = 1e-12;
  static constexpr int kJitterMaxIterations = 50;

 private:
  void groundChunk(std::size_t offset, std::size_t count, LineSampleIn pixels,
                   std::span<const double> heightsM, XyzOut ground, std::span<double> precisionM,
                   std::span<PointStatus> status) const;
  void imageChunk(std::size_t offset, std::size_t count, XyzIn ground, LineSampleOut pixels,
                  std::span<double> precisionPx, std::span<PointStatus> status) const;

  FrameState state_;
  DistortionModel distortion_;
  FocalPlaneAffine affine_;
  SolveOptions solve_;
  std::array<double, 9> cameraToBody_{};  ///< row-major, from the normalised quaternion
  std::array<double, 9> bodyToCamera_{};  ///< its transpose
  RaySurface surface_;
  /// Pixels per focal-plane mm (max norm): turns a focal-plane residual into pixels.
  double pixelsPerMm_ = 0.0;
  bool hasJitter_ = false;
};

}  // namespace swath
