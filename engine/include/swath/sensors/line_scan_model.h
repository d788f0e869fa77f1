#pragma once
/// The line scanner (USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL) built from a LineScanState: the
/// reference implementation's geometry (USGSCSM UsgsAstroLsSensorModel, conventions in
/// ../notes/sensor_conventions.md §2.2), with an intersection at true geodetic height and a
/// safeguarded groundToImage.
///
/// Conventions, as the reference:
///  - the time of image line L (relative to centerTimeS) comes from the rate table row
///    [L0, T0, dt] with the largest L0 <= L: t = T0 + dt (L - L0 + 0.5);
///  - position and attitude at t: order-8 Lagrange interpolation of the equally spaced nodes
///    (orders 6, 4, 2 within 3, 2, 1 nodes of the ends), the quaternion component by
///    component, neither normalised nor sign-fixed before the matrix (which divides by |q|^2);
///  - the focal plane of pixel (L, S) is that of (0, S): the detector is one line, image line
///    L only says when it was read; removeDistortion; the camera look vector is
///    (-x zDirection, -y zDirection, -f) normalised (QUIRKS U3); it is rotated to the body
///    frame by the quaternion's matrix; it defines a line, not a half-line: the reference
///    takes the intersection nearest the camera on either side (real ISDs' look vectors point
///    away from the body, USGSCSM's synthetic ones towards it), and so does swath;
///  - no light-aberration correction (the reference's imageToGround does not apply one).
///
/// Departures (QUIRKS S1-S3): imageToGround meets the surface at true geodetic height h (the
/// reference: the inflated ellipsoid a + h, b + h), a ray that never reaches it is
/// noIntersection; achieved precisions are always written and non-negative; groundToImage is a
/// bracketed, safeguarded search for the root of the detector-line residual, not a 15-step
/// secant.
///
/// Work that does not depend on the point is done once, in the constructor: the focal-plane
/// affine map, the distortion parameters, the Lagrange weight denominators, and the look-up
/// tables groundToImage starts from (a piecewise-linear copy of the trajectory and attitude
/// every few lines, and the bend of the detector line that the distortion causes), and the
/// pose as piecewise polynomials of the line, on which groundToImage's Newton search runs.

#include <swath/batch_summary.h>
#include <swath/distortion_models.h>
#include <swath/focal_plane.h>
#include <swath/line_table.h>
#include <swath/point_status.h>
#include <swath/pose_interpolation.h>
#include <swath/sensors/sensor_state.h>
#include <swath/soa_views.h>

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace swath {

class Executor;

namespace line_scan {
class PoseTable;
}

/// How imageToGround intersects.
struct ImageToGroundOptions {
  /// Newton along the ray (h != 0 on a flattened body) stops once |height - h| is at most this
  /// (metres), or its step is below the rounding of the point (ray_intersection.h).
  double precisionM = 1.0e-9;
  int maxIterations = 30;
};

/// How groundToImage searches.
struct GroundToImageOptions {
  /// Converged once the estimated distance of the line to the root is at most this (pixels).
  /// Down to 1e-10 px; below the rounding noise of the residual the search stops when its step
  /// reaches the rounding level of the line.
  double tolerancePx = 1.0e-10;
  /// Evaluations of the exact residual allowed.
  int maxIterations = 60;
  /// Where the exact search starts; NaN: swath's own first guess (the look-up tables).
  double initialLine = std::numeric_limits<double>::quiet_NaN();
};

/// One imageToGround result.
struct GroundResult {
  std::array<double, 3> xyzM{std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::quiet_NaN()};
  /// |geodetic height of the point - requested height|, an estimate (m), >= 0.
  double achievedPrecisionM = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;  ///< points Newton evaluated along the ray (0 at h = 0: closed form)
  PointStatus status = PointStatus::invalidInput;
};

/// One groundToImage result.
struct ImageResult {
  double line = std::numeric_limits<double>::quiet_NaN();
  double sample = std::numeric_limits<double>::quiet_NaN();
  /// Size of the last correction applied to (line, sample), pixels, >= 0: an upper bound of
  /// the remaining error (the correction is superlinearly accurate).
  double achievedPrecisionPx = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;  ///< evaluations of the exact residual
  PointStatus status = PointStatus::invalidInput;
};

/// The ray a pixel sees along.
struct ImageRay {
  std::array<double, 3> originM{};
  std::array<double, 3> direction{};  ///< unit vector
  PointStatus status = PointStatus::invalidInput;
};

/// The detector-line residual of a ground point at one image line.
struct LineResidual {
  double offset = std::numeric_limits<double>::quiet_NaN();  ///< image lines
  double sample = std::numeric_limits<double>::quiet_NaN();
  bool imagedSide = false;
};

/// Sensor position and attitude at one time.
struct LineScanPose {
  std::array<double, 3> positionM{};
  std::array<double, 4> quatXyzw{};  ///< interpolated, not normalised
  std::array<double, 9> bodyFromSensor{};  ///< row-major, from the normalised quaternion
};

class LineScanModel {
 public:
  /// Throws Error (INVALID_SENSOR_MODEL_STATE) for a state no geometry can come from: no
  /// positions or attitudes, a zero node spacing, no rate table, a focal length, summing or
  /// radius that is not positive, a singular focal-plane map; Error (INDEX_OUT_OF_RANGE) for a
  /// wrong distortion coefficient count.
  explicit LineScanModel(LineScanState state);

  const LineScanState& state() const { return state_; }

  /// Time of image line `line`, seconds relative to centerTimeS.
  double lineTime(double line) const;
  /// Position and attitude at time `timeS` (relative to centerTimeS).
  LineScanPose poseAt(double timeS) const;

  /// The imaging ray of pixel (line, sample): the sensor position and the unit look direction,
  /// body-fixed. status is outOfDomain where the distortion cannot be removed.
  ImageRay imageRay(double line, double sample) const;

  /// The point at geodetic height heightM where the ray of pixel (line, sample) meets it.
  GroundResult imageToGround(double line, double sample, double heightM,
                             const ImageToGroundOptions& options = {}) const;
  /// The pixel that sees body-fixed point (x, y, z).
  ImageResult groundToImage(double x, double y, double z,
                            const GroundToImageOptions& options = {}) const;

  /// The detector-line residual groundToImage solves: the image-line offset from the detector
  /// line of body-fixed point (x, y, z) seen at the time of image line `line` (zero on the
  /// line that sees it), and its sample there, as the reference computes them (NaN where the
  /// distortion cannot be applied). `imagedSide` is false when the point is on the imaging
  /// line's extension behind the camera, where swath's search does not look.
  LineResidual lineResidual(double x, double y, double z, double line) const;

  /// imageToGround for every point, serially (the Executor slices it). `heightsM` holds one
  /// height per point, or exactly one for all. `precisionM` may be empty (not written).
  /// Sizes are checked once: Error (INVALID_USE).
  BatchSummary imageToGroundBatch(LineSampleIn pixels, std::span<const double> heightsM,
                                  XyzOut ground, std::span<double> precisionM,
                                  std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  /// groundToImage for every point, serially. `precisionPx` and `iterations` may be empty.
  BatchSummary groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx, std::span<PointStatus> status,
                                  std::span<int> iterations = {},
                                  const GroundToImageOptions& options = {}) const;

  /// The batch faces sliced by `executor`; identical results for any thread count.
  BatchSummary imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                  std::span<const double> heightsM, XyzOut ground,
                                  std::span<double> precisionM, std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  BatchSummary groundToImageBatch(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx, std::span<PointStatus> status,
                                  std::span<int> iterations = {},
                                  const GroundToImageOptions& options = {}) const;

  /// Implementation data, public so that the per-point code (a template on the distortion
  /// model, in the source files) can read it; not part of the API.
  using Grid = LagrangeGrid;
  /// groundToImage's look-up table (kernels' line_table.h: the table's root runs there, one
  /// point at a time or as lanes).
  using TableNode = line_scan::LineTableNode;
  using Tables = line_scan::LineTable;

  const Grid& positionGrid() const { return positionGrid_; }
  const Grid& quatGrid() const { return quatGrid_; }
  bool sharedStencil() const { return sharedStencil_; }
  /// The positions and attitudes with their grids, as the pose kernels read them.
  PoseEphemeris poseEphemeris() const {
    PoseEphemeris e{positionGrid_, state_.positionsM.data(), quatGrid_, state_.quatsXyzw.data(),
                    sharedStencil_};
    e.positionForms = poseForms_->positions.data();
    e.quatForms = poseForms_->quats.data();
    return e;
  }
  const FocalPlaneAffine& focalPlane() const { return affine_; }
  const DistortionModel& distortion() const { return distortion_; }
  const Tables& tables() const { return tables_; }
  /// The pose as piecewise polynomials of the line over the look-up table's lines, built once
  /// (engine/src/sensors/line_scan_projector.h): groundToImage's fast cold search.
  const line_scan::PoseTable& poseTable() const { return *poseTable_; }
  /// The relative curvature (per line) of the residual one exact Newton evaluation of the
  /// cold search leaves, measured once along the image (0 before): what its acceptance rule
  /// takes, where it exceeds the projector's own bound.
  double exactCurvature() const { return exactCurvature_; }

 private:
  void buildTables();
  /// The cold search's start (LineTable::rootCorrection) and exactCurvature(): after the
  /// pose table.
  void calibrateExactSearch();

  LineScanState state_;
  Grid positionGrid_;
  Grid quatGrid_;
  bool sharedStencil_ = false;
  FocalPlaneAffine affine_;
  DistortionModel distortion_;
  Tables tables_;
  /// The pose grids' interval polynomials in powers of tau (kernels' power_form_table.h), or
  /// two empty tables where a node's value is too large or not finite for them.
  struct PoseForms {
    PowerFormTable positions, quats;
  };
  /// Shared by copies: they depend on the state only, which a model never changes.
  std::shared_ptr<const PoseForms> poseForms_;
  std::shared_ptr<const line_scan::PoseTable> poseTable_;
  double exactCurvature_ = 0.0;
};

}  // namespace swath
