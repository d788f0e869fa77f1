#pragma once
/// swath's own face of the distortion models: one point with its status, or a whole batch of
/// points in structure-of-arrays form (x[], y[] in; x[], y[] and PointStatus[] out). The model
/// is chosen once per call; the loops inside do no allocation, call no std::function and
/// switch on nothing per point. A batch never stops at a bad point and never throws once it
/// has started: the point gets NaN (or, if `singular`, the latest iterate) and a status, and
/// the summary counts them. Results are identical, bit for bit, to the one-point functions.

#include <swath/distortion/newton_solver.h>
#include <swath/distortion_models.h>
#include <swath/batch_summary.h>
#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <array>
#include <cstddef>
#include <limits>
#include <span>

namespace swath {

using distortion::SolveOptions;

/// One point's outcome.
struct DistortionPoint {
  double x;
  double y;
  PointStatus status;
  int iterations;   ///< solver steps (0 for a closed form)
  double residual;  ///< |F(result) - input|, max norm, mm (0 for a closed form)
};

/// Distorted -> undistorted for one point.
DistortionPoint removeDistortionPoint(const DistortionModel& model, double dx, double dy,
                                      const SolveOptions& options = {});

/// Undistorted -> distorted for one point.
DistortionPoint applyDistortionPoint(const DistortionModel& model, double ux, double uy,
                                     const SolveOptions& options = {});

/// Distorted -> undistorted for every point. `undistorted` may be `distorted` itself. All
/// views must have the same length; otherwise Error (INVALID_USE) before any point is touched.
BatchSummary removeDistortionBatch(const DistortionModel& model,
                                             XyIn distorted, XyOut undistorted,
                                             std::span<PointStatus> status,
                                             const SolveOptions& options = {});

/// Undistorted -> distorted for every point; as removeDistortionBatch.
BatchSummary applyDistortionBatch(const DistortionModel& model,
                                            XyIn undistorted, XyOut distorted,
                                            std::span<PointStatus> status,
                                            const SolveOptions& options = {});

}  // namespace swath
