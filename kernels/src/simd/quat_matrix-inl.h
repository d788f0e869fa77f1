// The body-from-sensor matrix of quaternions (x, y, z, w) as lanes: matrixFromQuat
// (pose_interpolation.h) term for term, so that every target gives the one-point bits.
// Included once per Highway target (the toggle below is Highway's per-target include guard).
#if defined(SWATH_SIMD_QUAT_MATRIX_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWATH_SIMD_QUAT_MATRIX_INL_H_
#undef SWATH_SIMD_QUAT_MATRIX_INL_H_
#else
#define SWATH_SIMD_QUAT_MATRIX_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// r (row-major) of quaternions q, any non-zero length.
template <class D>
HWY_INLINE void MatrixFromQuat(D d, const hn::Vec<D> q[4], hn::Vec<D> r[9]) {
  using V = hn::Vec<D>;
  const V x = q[0], y = q[1], z = q[2], w = q[3];
  const V xx = hn::Mul(x, x), yy = hn::Mul(y, y), zz = hn::Mul(z, z), ww = hn::Mul(w, w);
  const V inv = hn::Div(hn::Set(d, 1.0), hn::Add(hn::Add(hn::Add(xx, yy), zz), ww));
  const V two = hn::Set(d, 2.0);
  const auto twice = [&](V v) { return hn::Mul(hn::Mul(two, v), inv); };
  r[0] = hn::Mul(hn::Add(hn::Sub(hn::Sub(xx, yy), zz), ww), inv);
  r[1] = twice(hn::Sub(hn::Mul(x, y), hn::Mul(z, w)));
  r[2] = twice(hn::Add(hn::Mul(x, z), hn::Mul(y, w)));
  r[3] = twice(hn::Add(hn::Mul(x, y), hn::Mul(z, w)));
  r[4] = hn::Mul(hn::Add(hn::Sub(hn::Add(hn::Neg(xx), yy), zz), ww), inv);
  r[5] = twice(hn::Sub(hn::Mul(y, z), hn::Mul(x, w)));
  r[6] = twice(hn::Sub(hn::Mul(x, z), hn::Mul(y, w)));
  r[7] = twice(hn::Add(hn::Mul(y, z), hn::Mul(x, w)));
  r[8] = hn::Mul(hn::Add(hn::Add(hn::Sub(hn::Neg(xx), yy), zz), ww), inv);
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
