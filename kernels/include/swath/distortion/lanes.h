#pragma once
/// Lane arithmetic for the distortion models. A model's closed form is a template on its scalar
/// type T, instantiated with double (one point) or Lanes<W> (W points at once; Eigen maps the
/// array onto SIMD registers). Only IEEE-exact operations are used (+ - * /, sqrt, comparisons,
/// selects), so lane k of a Lanes<W> evaluation equals the double evaluation bit for bit; that
/// is what lets a batch equal the scalar face exactly.

#include <Eigen/Core>

#include <cmath>
#include <type_traits>

namespace swath::distortion {

template <int W>
using Lanes = Eigen::Array<double, W, 1>;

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

/// `v` in every lane of T.
template <class T>
T splat(double v) {
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else {
    return T::Constant(v);
  }
}

/// c ? a : b, lane by lane.
inline double select(bool c, double a, double b) { return c ? a : b; }

template <class Mask, int W>
Lanes<W> select(const Eigen::ArrayBase<Mask>& c, const Lanes<W>& a, const Lanes<W>& b) {
  return c.select(a, b);
}

/// |v|, lane by lane.
inline double absOf(double v) { return std::abs(v); }

template <int W>
Lanes<W> absOf(const Lanes<W>& v) {
  return v.abs();
}

/// sqrt(v), lane by lane.
inline double sqrtOf(double v) { return std::sqrt(v); }

template <int W>
Lanes<W> sqrtOf(const Lanes<W>& v) {
  return v.sqrt();
}

/// max(|a|, |b|), lane by lane. Written as a compare and select (not std::max / pmax, whose NaN
/// rules differ between scalar and SIMD code).
template <class T>
T maxAbs(const T& a, const T& b) {
  const T aa = absOf(a);
  const T ab = absOf(b);
  return select(aa > ab, aa, ab);
}

/// Lane k of v (v itself for double).
inline double lane(double v, int) { return v; }

template <int W>
double lane(const Lanes<W>& v, int k) {
  return v(k);
}

}  // namespace swath::distortion
