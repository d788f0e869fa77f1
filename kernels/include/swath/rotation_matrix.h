#pragma once
/// Row-major 3x3 rotation matrices from a quaternion and from three angles: the per-point
/// formulas behind the seed's calculateRotationMatrixFromQuaternions and
/// calculateRotationMatrixFromEuler, templated on the scalar type (as Ceres' rotation.h) so that
/// batch kernels and automatic differentiation use the same code.

#include <cmath>
#include <limits>

namespace swath {

/// Scale the quaternion q = (x, y, z, w), scalar LAST, to unit length in place. Returns false,
/// with q set to NaN, when it is zero or has a NaN or infinite component (no direction).
/// Components too large or too small to square (beyond about 1e+-154, where the reference's
/// norm overflows or underflows and it returns NaN or infinities) are first scaled by the
/// largest of them, so every other quaternion normalises correctly.
template <typename T>
inline bool normalizeQuatXyzw(T q[4]) {
  using std::abs;
  using std::sqrt;
  // The range where a plain sum of squares is accurate (see kSafeSquaresMin in ecef_math.h).
  const T squares = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(squares >= T(0x1p-968) && squares <= T(0x1p+968))) {
    T largest = T(0);
    bool finite = true;
    for (int i = 0; i < 4; ++i) {
      const T a = abs(q[i]);
      // Written so that a NaN component fails the test.
      if (!(a <= T(std::numeric_limits<double>::max()))) finite = false;
      if (a > largest) largest = a;
    }
    if (!finite || !(largest > T(0))) {
      for (int i = 0; i < 4; ++i) q[i] = T(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    for (int i = 0; i < 4; ++i) q[i] /= largest;
  }
  const T norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] /= norm;
  return true;
}

/// The rotation matrix r (row-major) of the unit quaternion q = (x, y, z, w), scalar last, in
/// the homogeneous form (diagonal w^2 + x^2 - y^2 - z^2, ...; Shuster, "A survey of attitude
/// representations", J. Astronaut. Sci. 41(4), 1993, with the scalar moved last). Applied to a
/// column vector it rotates by q; it is the sensor-to-body matrix of an ISD quaternion.
template <typename T>
inline void rotationMatrixFromQuatXyzw(const T q[4], T r[9]) {
  const T x = q[0], y = q[1], z = q[2], w = q[3];
  r[0] = x * x - y * y - z * z + w * w;
  r[1] = T(2) * (x * y - z * w);
  r[2] = T(2) * (x * z + y * w);
  r[3] = T(2) * (x * y + z * w);
  r[4] = -x * x + y * y - z * z + w * w;
  r[5] = T(2) * (y * z - x * w);
  r[6] = T(2) * (x * z - y * w);
  r[7] = T(2) * (y * z + x * w);
  r[8] = -x * x - y * y + z * z + w * w;
}

/// The rotation matrix r (row-major) R = Rz(e[2]) * Ry(e[1]) * Rx(e[0]), angles in radians,
/// each elementary rotation right-handed (Rx(a) = [1 0 0; 0 cos a -sin a; 0 sin a cos a], ...).
/// So e[0] turns about X (omega), e[1] about Y (phi), e[2] about Z (kappa), applied in that
/// order to a column vector (QUIRKS U2: the seed's text calls e[0] the yaw about Z; the
/// reference, and so swath, do this).
template <typename T>
inline void rotationMatrixFromEuler(const T e[3], T r[9]) {
  using std::cos;
  using std::sin;
  const T ca = cos(e[0]), sa = sin(e[0]);
  const T cb = cos(e[1]), sb = sin(e[1]);
  const T cc = cos(e[2]), sc = sin(e[2]);
  r[0] = cb * cc;
  r[1] = -ca * sc + sa * sb * cc;
  r[2] = sa * sc + ca * sb * cc;
  r[3] = cb * sc;
  r[4] = ca * cc + sa * sb * sc;
  r[5] = -sa * cc + ca * sb * sc;
  r[6] = -sb;
  r[7] = sa * cb;
  r[8] = ca * cb;
}

}  // namespace swath
