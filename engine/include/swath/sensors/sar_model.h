#pragma once
/// The synthetic-aperture radar (USGS_ASTRO_SAR_SENSOR_MODEL: LRO Mini-RF) built from a
/// SarState: range-Doppler geometry, the reference implementation's conventions (USGSCSM 2.1.0
/// UsgsAstroSarSensorModel; docs/sensor_conventions.md §2.5).
///
/// Conventions, as the reference:
///  - image line L is seen at time (L - 0.5) * exposure after the image's start, at zero
///    Doppler: the ground point lies in the plane through the sensor perpendicular to its
///    velocity;
///  - sample S is ground range g = (S - 0.5) * scaledPixelWidth; the slant range is the cubic
///    c0 + c1 g + c2 g^2 + c3 g^3, its coefficients interpolated to the line's time by order-8
///    Lagrange over the ISD's rows as if they were equally spaced from the first time, one
///    (last - first) / rows apart (the reference's spacing, whatever the times are);
///  - position and velocity at a time: order-8 Lagrange of the equally spaced nodes;
///  - the ground point is on the circle of that slant range about the sensor in the zero-Doppler
///    plane, on the side the radar looks (right or left of the velocity);
///  - groundToImage: the time of zero Doppler, then the ground range whose slant range is the
///    point's distance.
///
/// Departures (QUIRKS S1, S2, S9): times relative to the image's start, not absolute; the point
/// is at true geodetic height h (the reference iterates the radius of a sphere to 1 mm);
/// achieved precisions always written; groundToImage solves both roots to 1e-10 px, and a point
/// the radar cannot see (on the other side of the track, or broadside to the track outside the
/// image's time window padded by a quarter of its length, as the reference searches) gets a
/// status instead of a pixel.

#include <swath/batch_summary.h>
#include <swath/point_status.h>
#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/sensor_state.h>
#include <swath/soa_views.h>

#include <array>
#include <span>

namespace swath {

class Executor;

class SarModel {
 public:
  /// Throws Error (INVALID_SENSOR_MODEL_STATE) for a state no geometry can come from: fewer
  /// than two nodes or a zero spacing, no range coefficients (or not one row per time), an
  /// exposure, pixel width, wavelength or radius that is not positive, an empty image.
  explicit SarModel(SarState state);

  const SarState& state() const { return state_; }

  /// Time of image line `line`, seconds after the image's start.
  double lineTime(double line) const { return (line - 0.5) * state_.exposureDurationS; }
  /// Position (m) and velocity (m/s), body-fixed, at `timeS` after the start.
  void stateAt(double timeS, double positionM[3], double velocityMPerS[3]) const;
  /// The ground-to-slant range cubic (c0..c3) at `timeS` after the start.
  std::array<double, 4> rangeCoefficientsAt(double timeS) const;

  /// The point of pixel (line, sample) at geodetic height heightM. noIntersection where the
  /// range circle does not reach that height; outOfDomain for a slant range that is not
  /// positive.
  GroundResult imageToGround(double line, double sample, double heightM,
                             const ImageToGroundOptions& options = {}) const;
  /// iterations: Doppler and range evaluations.
  ImageResult groundToImage(double x, double y, double z) const;

  /// The batch faces: the scalar ones per point (bit for bit); sizes as LineScanModel's.
  BatchSummary imageToGroundBatch(LineSampleIn pixels, std::span<const double> heightsM,
                                  XyzOut ground, std::span<double> precisionM,
                                  std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  BatchSummary groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;
  /// The same sliced by `executor`; identical results for any thread count.
  BatchSummary imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                  std::span<const double> heightsM, XyzOut ground,
                                  std::span<double> precisionM, std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  BatchSummary groundToImageBatch(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;

 private:
  SarState state_;
  int nodes_ = 0;
  int rangeRows_ = 0;
  double rangeT0S_ = 0.0;  ///< the reference's range-coefficient grid: first time
  double rangeDtS_ = 0.0;  ///< and spacing
};

}  // namespace swath
