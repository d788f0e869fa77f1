// A 4 x 4 transpose of doubles in registers, for lanes that load rows of four values (a pose
// table's or a power form's coefficients of four points) and need them by component. Included
// once per Highway target (the toggle below is Highway's per-target include guard).
#if defined(SWATH_SIMD_TRANSPOSE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWATH_SIMD_TRANSPOSE_INL_H_
#undef SWATH_SIMD_TRANSPOSE_INL_H_
#else
#define SWATH_SIMD_TRANSPOSE_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET != HWY_SCALAR
/// a, b, c, e: rows of four (vectors of four doubles); v[u] = (a_u, b_u, c_u, e_u).
template <class D>
HWY_INLINE void Transpose4(D d, hn::Vec<D> a, hn::Vec<D> b, hn::Vec<D> c, hn::Vec<D> e,
                           hn::Vec<D> v[4]) {
  const auto ab0 = hn::InterleaveLower(d, a, b), ab1 = hn::InterleaveUpper(d, a, b);
  const auto ce0 = hn::InterleaveLower(d, c, e), ce1 = hn::InterleaveUpper(d, c, e);
  v[0] = hn::ConcatLowerLower(d, ce0, ab0);
  v[1] = hn::ConcatLowerLower(d, ce1, ab1);
  v[2] = hn::ConcatUpperUpper(d, ce0, ab0);
  v[3] = hn::ConcatUpperUpper(d, ce1, ab1);
}
#endif

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
