#pragma once
/// Per-point 3-vector formulas behind the EcefVector functions of <swath/utilities.h> (norm,
/// normalized, projection), on plain components so that batch kernels over x[], y[], z[]
/// share them.
///
/// Where the reference computes sqrt(x*x + y*y + z*z) it overflows above about 1e154 and loses
/// everything below about 1e-154 (QUIRKS rule 2: a silent failure, not reproduced). These
/// functions give the reference's exact expression wherever the sum of squares is safely
/// inside the normal range, and otherwise factor out the largest magnitude first, so that the
/// result is right wherever it is representable.

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath {

/// Sums of squares in [kSafeSquaresMin, kSafeSquaresMax] have not overflowed, and their largest
/// term (at least a third of the sum) is far above the subnormal range, so whatever smaller
/// squares lost to underflow (under 2^-1074 each) is below the sum's own rounding: the plain
/// formula is as accurate there as anywhere.
inline constexpr double kSafeSquaresMin = 0x1p-968;
inline constexpr double kSafeSquaresMax = 0x1p+968;

/// The Euclidean length of (x, y, z); NaN if any component is NaN, infinity if any is infinite.
inline double norm3(double x, double y, double z) {
  const double squares = x * x + y * y + z * z;
  if (squares >= kSafeSquaresMin && squares <= kSafeSquaresMax) return std::sqrt(squares);
  if (std::isnan(x) || std::isnan(y) || std::isnan(z)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double largest = std::max({std::abs(x), std::abs(y), std::abs(z)});
  if (largest == 0.0 || std::isinf(largest)) return largest;
  const double a = x / largest, b = y / largest, c = z / largest;
  return largest * std::sqrt(a * a + b * b + c * c);
}

/// (x, y, z) scaled to unit length in place, dividing each component by the norm (QUIRKS U11:
/// division, not multiplication by the reciprocal). The zero vector has no direction and a
/// vector with a NaN or infinite component no finite one: both become NaN.
inline void normalize3(double& x, double& y, double& z) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double squares = x * x + y * y + z * z;
  if (squares >= kSafeSquaresMin && squares <= kSafeSquaresMax) {
    const double n = std::sqrt(squares);
    x /= n;
    y /= n;
    z /= n;
    return;
  }
  const double largest = std::max({std::abs(x), std::abs(y), std::abs(z)});
  if (!(largest > 0.0) || std::isinf(largest) || std::isnan(x) || std::isnan(y) ||
      std::isnan(z)) {
    x = y = z = kNaN;
    return;
  }
  x /= largest;
  y /= largest;
  z /= largest;
  const double n = std::sqrt(x * x + y * y + z * z);
  x /= n;
  y /= n;
  z /= n;
}

/// Projection of a onto b: (a.b / b.b) b, the reference's expression where b.b is safely in
/// range, and the same with b first scaled by its largest magnitude otherwise (exact in real
/// arithmetic, since the ratio is scale-free in b). Onto the zero vector (or a NaN or infinite
/// one) there is no direction: NaN.
inline void project3(double ax, double ay, double az, double bx, double by, double bz,
                     double& px, double& py, double& pz) {
  const double bb = bx * bx + by * by + bz * bz;
  if (!(bb >= kSafeSquaresMin && bb <= kSafeSquaresMax)) {
    const double largest = std::max({std::abs(bx), std::abs(by), std::abs(bz)});
    if (!(largest > 0.0) || std::isinf(largest) || std::isnan(bx) || std::isnan(by) ||
        std::isnan(bz)) {
      px = py = pz = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    bx /= largest;
    by /= largest;
    bz /= largest;
  }
  const double k = (ax * bx + ay * by + az * bz) / (bx * bx + by * by + bz * bz);
  px = k * bx;
  py = k * by;
  pz = k * bz;
}

}  // namespace swath
