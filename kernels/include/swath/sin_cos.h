#pragma once
/// The sine and cosine of one angle, as one polynomial evaluation that the SIMD lanes repeat
/// operation for operation (kernels/src/simd/ellipsoid_lanes.cpp), so that a batch gives the
/// bits of this function on every instruction set: no FMA, no table, no library call.
///
/// Method: fdlibm's, as kept in FreeBSD's msun. The angle is reduced to r = x - k pi/2,
/// |r| <= pi/4 (plus rounding), by Cody and Waite's subtraction of pi/2 in three parts
/// (e_rem_pio2.c's first two steps, always both: 33 + 33 + 53 bits of pi/2, so that an angle
/// next to a multiple of pi/2, such as the double nearest pi/2, keeps its digits), carried as
/// r = y0 + y1. On r the kernels k_sin.c and k_cos.c (polynomials of degree 13 and 14, their
/// coefficients fdlibm's; polynomial error below 2^-58 on |r| <= pi/4) give sin and cos to
/// within one unit in the last place; the quadrant k mod 4 swaps and negates them.
/// Beyond |x| = kSinCosPolynomialRange (and for NaN and infinities) std::sin and std::cos.

#include <bit>
#include <cmath>
#include <cstdint>

namespace swath {

/// Angles (radians) up to this magnitude take the polynomial; the three-part reduction is
/// exact for k < 2^20 (|x| < 1.6e6).
inline constexpr double kSinCosPolynomialRange = 1.0e5;

namespace detail::sincos {

inline constexpr double kInvPio2 = 6.36619772367581382433e-01;
inline constexpr double kPio2Part1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
inline constexpr double kPio2Part2 = 6.07710050630396597660e-11;   // next 33 bits
inline constexpr double kPio2Part2Tail = 2.02226624879595063154e-21;  // pi/2 - part1 - part2
/// 1.5 * 2^52: adding it rounds a double below 2^51 in magnitude to an integer, whose low
/// bits are then the mantissa's.
inline constexpr double kRoundShift = 6755399441055744.0;

inline constexpr double kS1 = -1.66666666666666324348e-01;
inline constexpr double kS2 = 8.33333333332248946124e-03;
inline constexpr double kS3 = -1.98412698298579493134e-04;
inline constexpr double kS4 = 2.75573137070700676789e-06;
inline constexpr double kS5 = -2.50507602534068634195e-08;
inline constexpr double kS6 = 1.58969099521155010221e-10;

inline constexpr double kC1 = 4.16666666666666019037e-02;
inline constexpr double kC2 = -1.38888888888741095749e-03;
inline constexpr double kC3 = 2.48015872894767294178e-05;
inline constexpr double kC4 = -2.75573143513906633035e-07;
inline constexpr double kC5 = 2.08757232129817482790e-09;
inline constexpr double kC6 = -1.13596475577881948265e-11;

}  // namespace detail::sincos

/// sin x and cos x, each within an ulp or so (fdlibm's bound for its kernels).
inline void sinCos(double x, double& sinX, double& cosX) noexcept {
  using namespace detail::sincos;
  if (!(std::abs(x) <= kSinCosPolynomialRange)) {
    sinX = std::sin(x);
    cosX = std::cos(x);
    return;
  }
  const double shifted = x * kInvPio2 + kRoundShift;
  const double k = shifted - kRoundShift;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3U;
  // x - k pi/2 as y0 + y1: k * part1 and k * part2 are exact (33-bit parts, |k| < 2^20).
  const double r1 = x - k * kPio2Part1;
  const double w1 = k * kPio2Part2;
  const double r2 = r1 - w1;
  const double w2 = k * kPio2Part2Tail - ((r1 - r2) - w1);
  const double y0 = r2 - w2;
  const double y1 = (r2 - y0) - w2;

  const double z = y0 * y0;
  const double zz = z * z;
  // k_sin.c with the tail.
  const double rs = kS2 + z * (kS3 + z * kS4) + z * zz * (kS5 + z * kS6);
  const double v = z * y0;
  const double s = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * kS1);
  // k_cos.c.
  const double rc = z * (kC1 + z * (kC2 + z * kC3)) + zz * zz * (kC4 + z * (kC5 + z * kC6));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double c = w + (((1.0 - w) - hz) + (z * rc - y0 * y1));

  const bool swap = (quadrant & 1U) != 0;
  const double sinR = swap ? c : s;
  const double cosR = swap ? s : c;
  sinX = (quadrant & 2U) != 0 ? -sinR : sinR;
  cosX = ((quadrant + 1U) & 2U) != 0 ? -cosR : cosR;
}

}  // namespace swath
