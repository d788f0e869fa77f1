#pragma once
/// A frame camera's groundToImage for many body-fixed points in one pass: the pinhole
/// projection (pinhole_projection_batch.h), the distortion's application
/// (distortion_batch.h) and the detector's affine map (focal_plane.h), each point kept in
/// registers from its ground coordinates to its pixel. The three steps as separate batch
/// kernels store and reload every intermediate and summarise three status arrays; fused, a
/// point costs what its arithmetic does. Every target gives projectFramePoint's bits: the
/// same operations in the same order (no FMA).

#include <swath/batch_summary.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>
#include <swath/focal_plane.h>
#include <swath/pinhole_projection_batch.h>
#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <array>
#include <limits>
#include <span>

namespace swath {

/// What the projection needs of the camera, held by reference: the sensor's position,
/// the body-to-camera rotation (row-major), the focal length, the distortion with its solve
/// options, and the detector's affine map.
struct FrameProjection {
  const double* centerM;                    ///< 3 values, body-fixed metres
  const std::array<double, 9>* bodyToCamera;
  double focalLengthMm;
  const DistortionModel* distortion;
  distortion::SolveOptions solve;
  const FocalPlaneAffine* affine;
};

/// One point: (line, sample) and its status. invalidInput for a non-finite point, outOfDomain
/// for one not in front of the camera, else the distortion's status; the pixel is NaN
/// wherever the status is not ok.
inline PointStatus projectFramePoint(const FrameProjection& p, double x, double y, double z,
                                     double& line, double& sample) {
  double ux = 0.0, uy = 0.0;
  const PointStatus view =
      pinholeProject(p.centerM, *p.bodyToCamera, p.focalLengthMm, x, y, z, ux, uy);
  const DistortionPoint d = applyDistortionPoint(*p.distortion, ux, uy, p.solve);
  double l = 0.0, s = 0.0;
  pixelFromFocal(*p.affine, d.x, d.y, l, s);
  const PointStatus status = view != PointStatus::ok ? view : d.status;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  line = status == PointStatus::ok ? l : kNaN;
  sample = status == PointStatus::ok ? s : kNaN;
  return status;
}

/// projectFramePoint for every point of `ground`; sizes must agree (swath::Error otherwise).
BatchSummary projectFrameBatch(const FrameProjection& p, XyzIn ground, LineSampleOut pixels,
                       std::span<PointStatus> status);

}  // namespace swath
