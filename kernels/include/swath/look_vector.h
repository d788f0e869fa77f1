#pragma once
/// The camera look vector (imaging ray) of an undistorted focal-plane point: the per-point
/// formula behind the seed's createCameraLookVector, shared with the batch face.

#include <cmath>
#include <limits>

namespace swath {

/// The unit vector along (-x * zDirection, -y * zDirection, -focalLength), in camera
/// coordinates, for undistorted focal-plane point (x, y) and focal length in the same unit (mm).
/// QUIRKS U3, as the reference: zDirection flips only x and y, the z component is always
/// -focalLength (the sensor models depend on it), so a negative focal length looks along +z.
/// When the vector is zero (x = y = 0 and focalLength = 0, or zDirection = 0 and
/// focalLength = 0) it has no direction: every component is NaN.
template <typename T>
inline void lookFromFocalPlane(T x, T y, T zDirection, T focalLength, T look[3]) {
  using std::sqrt;
  const T lx = -x * zDirection;
  const T ly = -y * zDirection;
  const T lz = -focalLength;
  const T magnitude = sqrt(lx * lx + ly * ly + lz * lz);
  // A select rather than a branch on the divisions, so a loop over it still vectorises.
  const T divisor = magnitude == T(0) ? T(std::numeric_limits<double>::quiet_NaN()) : magnitude;
  look[0] = lx / divisor;
  look[1] = ly / divisor;
  look[2] = lz / divisor;
}

}  // namespace swath
