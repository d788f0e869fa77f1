#pragma once
/// Lane arithmetic for the distortion models. A model's formulas are templates on a lane type
/// T: `double` for one point (the scalar face), or a SIMD vector of doubles for many points
/// (the batch face: kernels/src/simd/distortion_lanes.cpp, compiled once per instruction set).
/// A lane type has + - * / (with a double on either side), comparisons that give a mask
/// (`bool` for double) with && || !, a static `Constant(v)`, and the free functions below
/// (found by argument-dependent lookup for the vector types).
///
/// Only IEEE-exact operations are used (+ - * /, sqrt, comparisons, selects; no FMA:
/// -ffp-contract=off), so lane k of a vector evaluation equals the double evaluation bit for
/// bit; that is what lets a batch equal the scalar face exactly, under every SIMD target.

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace swath::distortion {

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

/// The mask type of lane type T (bool for double).
template <class T>
using MaskOf = decltype(std::declval<const T&>() < std::declval<const T&>());

/// `v` in every lane of T.
template <class T>
T splat(double v) {
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else {
    return T::Constant(v);
  }
}

/// A mask with every lane set.
template <class T>
MaskOf<T> everyLane() {
  const T zero = splat<T>(0.0);
  return zero == zero;
}

/// c ? a : b, lane by lane.
inline double select(bool c, double a, double b) { return c ? a : b; }

/// Whether any lane of the mask is set.
inline bool anyOf(bool m) { return m; }

/// Whether every lane of the mask is set.
inline bool allOf(bool m) { return m; }

/// |v|, lane by lane.
inline double absOf(double v) { return std::abs(v); }

/// sqrt(v), lane by lane.
inline double sqrtOf(double v) { return std::sqrt(v); }

/// v rounded toward zero, lane by lane.
inline double truncOf(double v) { return std::trunc(v); }

/// table[index] per lane; `index` holds whole numbers in range.
inline double gatherOf(const double* table, double index) {
  return table[static_cast<std::size_t>(index)];
}

/// max(|a|, |b|), lane by lane. Written as a compare and select (not std::max / pmax, whose NaN
/// rules differ between scalar and SIMD code).
template <class T>
T maxAbs(const T& a, const T& b) {
  const T aa = absOf(a);
  const T ab = absOf(b);
  return select(aa > ab, aa, ab);
}

}  // namespace swath::distortion
