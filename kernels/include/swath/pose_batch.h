#pragma once
/// The batch face of pose_interpolation.h: a camera's pose at many times, and the body-fixed
/// look of many focal-plane points each through its own pose. SoA in and out; the same
/// operations as the scalar face, as SIMD lanes, so every target gives its bits.

#include <swath/pose_interpolation.h>

#include <cmath>
#include <cstddef>
#include <span>

namespace swath {

/// Positions and row-major body-from-sensor matrices, one per point (SoA: c[i][k] is
/// component i of point k, r[j][k] matrix element j of point k; q[i][k] quaternion component
/// i, kept only where q[0] is not null).
struct PosesOut {
  double* c[3];
  double* r[9];
  double* q[4] = {};
};

/// interpolatePose(e, times[k]) for every k (the quaternions only where out.q is given). A NaN
/// time gives NaN poses, as the scalar face does.
void interpolatePosesBatch(const PoseEphemeris& e, std::span<const double> times, PosesOut out);

/// The unit body-fixed direction of each undistorted focal-plane point (ux, uy) (mm), seen
/// through its own matrix r (as PosesOut): the camera look (-ux zd, -uy zd, -f), normalised by
/// one reciprocal square root, rotated by r. `r` holds nine arrays of ux.size() values.
void bodyLooksBatch(double zDirection, double focalLengthMm, std::span<const double> ux,
                    std::span<const double> uy, const double* const r[9], double* dirX,
                    double* dirY, double* dirZ);

/// Each pose's position and the look through it, the matrices not kept.
struct PoseLooksOut {
  double* c[3];
  double* dir[3];
};

/// interpolatePosesBatch and bodyLooksBatch in one pass (the same bits): point k's position
/// at times[k], and the look of its focal-plane point (ux[k], uy[k]) through its own matrix.
/// Error (INVALID_USE) unless times, ux and uy have the same length.
void interpolatePoseLooksBatch(const PoseEphemeris& e, std::span<const double> times,
                               double zDirection, double focalLengthMm,
                               std::span<const double> ux, std::span<const double> uy,
                               PoseLooksOut out);

/// The same for one point (the scalar face of bodyLooksBatch).
inline void bodyLook(double zDirection, double focalLengthMm, double ux, double uy,
                     const double r[9], double dir[3]) {
  const double lx = -ux * zDirection, ly = -uy * zDirection, lz = -focalLengthMm;
  const double inv = 1.0 / std::sqrt(lx * lx + ly * ly + lz * lz);
  const double look[3] = {lx * inv, ly * inv, lz * inv};
  dir[0] = r[0] * look[0] + r[1] * look[1] + r[2] * look[2];
  dir[1] = r[3] * look[0] + r[4] * look[1] + r[5] * look[2];
  dir[2] = r[6] * look[0] + r[7] * look[1] + r[8] * look[2];
}

}  // namespace swath
