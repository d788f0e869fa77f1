#pragma once
/// Lane arithmetic for the distortion models. A model's closed form is a template on its scalar
/// type T and is evaluated with T = double, one point at a time; W points at once are W
/// evaluations in a loop over the lanes of plain arrays (Lanes<W>), which g++ turns into SIMD
/// code. Only IEEE-exact operations are used (+ - * /, sqrt, comparisons, selects) and nothing
/// is contracted or reassociated, so lane k of a W-lane evaluation equals the one-point
/// evaluation bit for bit; that is what lets a batch equal the scalar face exactly.
///
/// Why not Eigen arrays: the solvers' bookkeeping (which lane is still iterating, its status)
/// is per lane, and with Eigen it ended up as scalar code between vector expressions; written
/// as one loop over plain arrays, arithmetic and bookkeeping vectorise together.

#include <array>
#include <cmath>

namespace swath::distortion {

/// One coordinate (or one piece of solver state) of W points.
template <int W>
using Lanes = std::array<double, W>;

/// Per-lane state of a solver (flags, status codes, iteration counts) is kept in Lanes<W> too,
/// as small whole numbers in doubles: a loop that mixes it with coordinates then has one
/// element type and vectorises (SSE2 has no 64-bit integer compare, and a narrower type would
/// need repacking).

/// The lane loops that must vectorise: not unrolled before the vectoriser sees them.
#define SWATH_LANE_LOOP _Pragma("GCC unroll 1")

/// A point of the focal plane (mm).
template <class T>
struct Point2 {
  T x;
  T y;
};

/// d(out)/d(in) of a 2-D map: xy = d out.x / d in.y.
template <class T>
struct Jacobian2 {
  T xx;
  T xy;
  T yx;
  T yy;
};

/// `v` as a T (the models' closed forms are written for any scalar type T).
template <class T>
T splat(double v) {
  return T(v);
}

/// c ? a : b. Both sides are already evaluated, so this is a select, not a branch.
/// In lane loops, a lane's state is read into a local first and the select is written back
/// from locals only (`v[k] = c ? n : old`): a select that re-reads v[k] becomes a conditional
/// store, which g++ 12 cannot vectorise without masked stores (AVX-512).
inline double select(bool c, double a, double b) { return c ? a : b; }

/// c ? a : b for lane state (flags, status codes, counts: small whole numbers held in
/// doubles), exact for those. Arithmetic rather than a select: with a select, g++ defers the
/// load of a value used in one arm only into that arm, and a conditional load stops the loop
/// vectorising (SSE2 has no masked loads).
inline double pickState(bool c, double a, double b) {
  const double w = c ? 1.0 : 0.0;
  return b + w * (a - b);
}

inline double absOf(double v) { return std::abs(v); }

inline double sqrtOf(double v) { return std::sqrt(v); }

/// max(|a|, |b|), written as a compare and select (not std::max / maxpd, whose NaN rules
/// differ between scalar and SIMD code).
inline double maxAbs(double a, double b) {
  const double aa = std::abs(a);
  const double ab = std::abs(b);
  return aa > ab ? aa : ab;
}

/// |v| <= the largest double: false for NaN and infinities. A compare, so it vectorises
/// (std::isfinite is a library call to the vectoriser).
inline bool finite(double v) { return std::abs(v) <= 1.7976931348623157e308; }

}  // namespace swath::distortion
