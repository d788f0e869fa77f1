#pragma once
/// A frame camera's pinhole projection of many body-fixed points: v = R (X - c), the point in
/// camera coordinates (R body to camera, row-major), and its undistorted focal-plane point
/// f (v_x, v_y) / v_z (mm), the camera looking along +z. SoA in and out, as SIMD lanes whose
/// operations are pinholeProject's, in its order: every target gives its bits.

#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <array>
#include <cmath>
#include <span>

namespace swath {

/// One point. Status: invalidInput for a non-finite X - c; outOfDomain for a point not in
/// front of the camera (v_z <= 0 or NaN), whose focal-plane point is then (0, 0); ok otherwise.
inline PointStatus pinholeProject(const double c[3], const std::array<double, 9>& r,
                                  double focalLengthMm, double x, double y, double z,
                                  double& focalX, double& focalY) {
  const double px = x - c[0], py = y - c[1], pz = z - c[2];
  const double vx = r[0] * px + r[1] * py + r[2] * pz;
  const double vy = r[3] * px + r[4] * py + r[5] * pz;
  const double vz = r[6] * px + r[7] * py + r[8] * pz;
  const bool finite = std::isfinite(px) && std::isfinite(py) && std::isfinite(pz);
  const bool seen = finite && vz > 0.0;
  focalX = seen ? focalLengthMm * vx / vz : 0.0;
  focalY = seen ? focalLengthMm * vy / vz : 0.0;
  return !finite ? PointStatus::invalidInput : (seen ? PointStatus::ok : PointStatus::outOfDomain);
}

/// pinholeProject for every point of `ground`; sizes must agree (swath::Error otherwise).
void pinholeProjectBatch(const double c[3], const std::array<double, 9>& bodyToCamera,
                         double focalLengthMm, XyzIn ground, XyOut focal,
                         std::span<PointStatus> status);

}  // namespace swath
