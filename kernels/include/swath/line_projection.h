#pragma once
/// The line scanner's projection of a ground point through a pose that moves with the image
/// line, and its derivative in the line: what each Newton evaluation of the engine's cold
/// groundToImage needs (line_scan_projector.h). A template on the lane type (double for one
/// point, a SIMD vector for many: distortion/lanes.h), so that the lanes of
/// projectAlongLinesBatch are the one-point function's operations, in its order.

#include <swath/distortion/lanes.h>

#include <cstddef>

namespace swath::line_scan {

/// The undistorted focal-plane point p (mm) of a ground point and d p / d line; `seen` is
/// false where the point is not on the imaged side of the camera (then p means nothing).
template <class T>
struct LineProjectionOf {
  T p[2];
  T dp[2];
  distortion::MaskOf<T> seen;
};

/// x seen from position c with body-from-sensor matrix r (row-major) of quaternion q, moving
/// by dc and dq a line: v = R^T (x - c), p = focalScale (v_x, v_y) / v_z (computeDetectorView),
/// seen where v_z viewSide > 0. dR/dL = [omega]x R for R = R(q / |q|), with the body-frame rate
/// omega = 2 vec(q' (x) q*) / |q|^2 (Hamilton product; the part of q' along q, which only
/// changes |q|, drops out); then v' = -R^T (omega x w + c').
template <class T>
LineProjectionOf<T> projectAlongLine(const T c[3], const T r[9], const T q[4], const T dc[3],
                                     const T dq[4], const T x[3], double viewSide,
                                     double focalScale) {
  const T w[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
  const T vx = r[0] * w[0] + r[3] * w[1] + r[6] * w[2];
  const T vy = r[1] * w[0] + r[4] * w[1] + r[7] * w[2];
  const T vz = r[2] * w[0] + r[5] * w[1] + r[8] * w[2];
  LineProjectionOf<T> out;
  out.seen = vz * viewSide > 0.0;
  const T k = 2.0 / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const T ox = k * (q[3] * dq[0] - dq[3] * q[0] + (q[1] * dq[2] - q[2] * dq[1]));
  const T oy = k * (q[3] * dq[1] - dq[3] * q[1] + (q[2] * dq[0] - q[0] * dq[2]));
  const T oz = k * (q[3] * dq[2] - dq[3] * q[2] + (q[0] * dq[1] - q[1] * dq[0]));
  const T gx = oy * w[2] - oz * w[1] + dc[0];
  const T gy = oz * w[0] - ox * w[2] + dc[1];
  const T gz = ox * w[1] - oy * w[0] + dc[2];
  const T dvx = -(r[0] * gx + r[3] * gy + r[6] * gz);
  const T dvy = -(r[1] * gx + r[4] * gy + r[7] * gz);
  const T dvz = -(r[2] * gx + r[5] * gy + r[8] * gz);
  const T invVz = 1.0 / vz;
  const T scale = focalScale * invVz;
  out.p[0] = vx * scale;
  out.p[1] = vy * scale;
  const T rz = dvz * invVz;
  out.dp[0] = scale * (dvx - vx * rz);
  out.dp[1] = scale * (dvy - vy * rz);
  return out;
}

/// Poses of many points, SoA (c[i][k] component i of point k, as PosesOut), with their line
/// derivatives.
struct LinePosesIn {
  const double* c[3];
  const double* r[9];
  const double* q[4];
  const double* dc[3];
  const double* dq[4];
};

/// The projections of many points, SoA; seen[k] as LineProjectionOf::seen.
struct LineProjectionsOut {
  double* p[2];
  double* dp[2];
  bool* seen;
};

/// projectAlongLine for points k < n, each through its own pose: x, y, z and every array of
/// `poses` and `out` hold n values.
void projectAlongLinesBatch(const LinePosesIn& poses, const double* x, const double* y,
                            const double* z, double viewSide, double focalScale,
                            const LineProjectionsOut& out, std::size_t n);

}  // namespace swath::line_scan
