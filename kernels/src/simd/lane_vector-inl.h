// Highway vectors of doubles (N of them, LaneVectorOf<N>) as a lane type of distortion/lanes.h: the arithmetic operators
// (a double on either side), comparisons giving a LaneMask, and select / absOf / sqrtOf /
// truncOf / gatherOf / anyOf found by argument-dependent lookup, so that the models' formula
// templates (written once, for T = double too) run on whole vectors. Plain Highway operations,
// no FMA: lane k equals the double computation bit for bit.
//
// The operators are `inline`, not Highway's always_inline: a model's template is defined
// outside the per-target region, so its instantiation carries no target attribute, and GCC
// refuses to force a target function into it. The kernels that use these types are
// HWY_FLATTEN instead, which inlines the whole chain into the target function. Included once
// per Highway target (the toggle below is Highway's per-target include guard).
#if defined(SWATH_SIMD_LANE_VECTOR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWATH_SIMD_LANE_VECTOR_INL_H_
#undef SWATH_SIMD_LANE_VECTOR_INL_H_
#else
#define SWATH_SIMD_LANE_VECTOR_INL_H_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using LaneTag = hn::ScalableTag<double>;
using Vd = hn::Vec<LaneTag>;
using Md = hn::Mask<LaneTag>;

/// N vectors per lane value: N independent vectors per operation, so that the long
/// dependency chains of the solvers (sqrt, divisions, gathers) of one overlap with the
/// others' (the distortion lanes run four, distortion_lanes.cpp).
template <int N>
struct LaneMaskOf {
  Md m[N];
};

template <int N>
struct LaneVectorOf {
  Vd v[N];
  static LaneVectorOf Constant(double c) {
    LaneVectorOf r;
    for (int k = 0; k < N; ++k) r.v[k] = hn::Set(LaneTag(), c);
    return r;
  }
};

/// Lanes of one LaneVectorOf<N>.
template <int N>
inline std::size_t laneCount() { return N * hn::Lanes(LaneTag()); }

template <int N, class F>
inline LaneVectorOf<N> each(F f) {
  LaneVectorOf<N> r;
  for (int k = 0; k < N; ++k) r.v[k] = f(k);
  return r;
}

template <int N, class F>
inline LaneMaskOf<N> eachMask(F f) {
  LaneMaskOf<N> r;
  for (int k = 0; k < N; ++k) r.m[k] = f(k);
  return r;
}

inline Vd vec(double c) { return hn::Set(LaneTag(), c); }

#define SWATH_LANE_ARITHMETIC(op, fn)                                                      \
  template <int N>                                                                         \
  inline LaneVectorOf<N> operator op(LaneVectorOf<N> a, LaneVectorOf<N> b) {               \
    return each<N>([&](int k) { return hn::fn(a.v[k], b.v[k]); });                        \
  }                                                                                        \
  template <int N>                                                                         \
  inline LaneVectorOf<N> operator op(LaneVectorOf<N> a, double b) {                        \
    const Vd vb = vec(b);                                                                  \
    return each<N>([&](int k) { return hn::fn(a.v[k], vb); });                             \
  }                                                                                        \
  template <int N>                                                                         \
  inline LaneVectorOf<N> operator op(double a, LaneVectorOf<N> b) {                        \
    const Vd va = vec(a);                                                                  \
    return each<N>([&](int k) { return hn::fn(va, b.v[k]); });                             \
  }
SWATH_LANE_ARITHMETIC(+, Add)
SWATH_LANE_ARITHMETIC(-, Sub)
SWATH_LANE_ARITHMETIC(*, Mul)
SWATH_LANE_ARITHMETIC(/, Div)
#undef SWATH_LANE_ARITHMETIC

template <int N>
inline LaneVectorOf<N> operator-(LaneVectorOf<N> a) {
  return each<N>([&](int k) { return hn::Neg(a.v[k]); });
}

#define SWATH_LANE_COMPARISON(op, fn)                                                      \
  template <int N>                                                                         \
  inline LaneMaskOf<N> operator op(LaneVectorOf<N> a, LaneVectorOf<N> b) {                 \
    return eachMask<N>([&](int k) { return hn::fn(a.v[k], b.v[k]); });                    \
  }                                                                                        \
  template <int N>                                                                         \
  inline LaneMaskOf<N> operator op(LaneVectorOf<N> a, double b) {                          \
    const Vd vb = vec(b);                                                                  \
    return eachMask<N>([&](int k) { return hn::fn(a.v[k], vb); });                         \
  }
SWATH_LANE_COMPARISON(<, Lt)
SWATH_LANE_COMPARISON(<=, Le)
SWATH_LANE_COMPARISON(>, Gt)
SWATH_LANE_COMPARISON(>=, Ge)
SWATH_LANE_COMPARISON(==, Eq)
#undef SWATH_LANE_COMPARISON

template <int N>
inline LaneMaskOf<N> operator&&(LaneMaskOf<N> a, LaneMaskOf<N> b) {
  return eachMask<N>([&](int k) { return hn::And(a.m[k], b.m[k]); });
}
template <int N>
inline LaneMaskOf<N> operator||(LaneMaskOf<N> a, LaneMaskOf<N> b) {
  return eachMask<N>([&](int k) { return hn::Or(a.m[k], b.m[k]); });
}
template <int N>
inline LaneMaskOf<N> operator!(LaneMaskOf<N> a) {
  return eachMask<N>([&](int k) { return hn::Not(a.m[k]); });
}

template <int N>
inline LaneVectorOf<N> select(LaneMaskOf<N> c, LaneVectorOf<N> a, LaneVectorOf<N> b) {
  return each<N>([&](int k) { return hn::IfThenElse(c.m[k], a.v[k], b.v[k]); });
}
/// The vectors' masks combined first, then one test: one branch, not one a vector.
template <int N>
inline bool anyOf(LaneMaskOf<N> m) {
  Md any = m.m[0];
  for (int k = 1; k < N; ++k) any = hn::Or(any, m.m[k]);
  return !hn::AllFalse(LaneTag(), any);
}
/// Whether every lane of the mask is set.
template <int N>
inline bool allOf(LaneMaskOf<N> m) {
  Md all = m.m[0];
  for (int k = 1; k < N; ++k) all = hn::And(all, m.m[k]);
  return hn::AllTrue(LaneTag(), all);
}
template <int N>
inline LaneVectorOf<N> absOf(LaneVectorOf<N> a) {
  return each<N>([&](int k) { return hn::Abs(a.v[k]); });
}
template <int N>
inline LaneVectorOf<N> sqrtOf(LaneVectorOf<N> a) {
  return each<N>([&](int k) { return hn::Sqrt(a.v[k]); });
}
template <int N>
inline LaneVectorOf<N> truncOf(LaneVectorOf<N> a) {
  return each<N>([&](int k) { return hn::Trunc(a.v[k]); });
}
/// The index holds whole numbers in [0, 2^52): adding 2^52 puts the number in the low bits of
/// the mantissa, so a bit cast and an integer subtraction convert it (AVX2 has no instruction
/// for double to int64, which Highway's ConvertTo emulates at several times the cost).
template <int N>
inline LaneVectorOf<N> gatherOf(const double* table, LaneVectorOf<N> index) {
  const hn::RebindToSigned<LaneTag> di;
  const Vd shift = vec(4503599627370496.0);  // 2^52
  const auto shiftBits = hn::BitCast(di, shift);
  return each<N>([&](int k) {
    const auto i = hn::Sub(hn::BitCast(di, hn::Add(index.v[k], shift)), shiftBits);
    return hn::GatherIndex(LaneTag(), table, i);
  });
}

/// Loads laneCount() doubles (unaligned) / stores them.
template <int N>
inline LaneVectorOf<N> loadLanes(const double* from) {
  const std::size_t lanes = hn::Lanes(LaneTag());
  return each<N>([&](int k) { return hn::LoadU(LaneTag(), from + k * lanes); });
}
template <int N>
inline void storeLanes(const LaneVectorOf<N>& a, double* to) {
  const std::size_t lanes = hn::Lanes(LaneTag());
  for (int k = 0; k < N; ++k) hn::StoreU(a.v[k], LaneTag(), to + k * lanes);
}

/// The first `count` points (at most laneCount<N>()) from `from`: a whole lane value's load,
/// or for the last, partial one copies of its last point in the padding lanes, so that they
/// compute what a real lane does.
template <int N>
inline LaneVectorOf<N> loadLanesCount(const double* from, std::size_t count) {
  if (count == laneCount<N>()) return loadLanes<N>(from);
  HWY_ALIGN double buffer[N * HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t k = 0; k < laneCount<N>(); ++k) buffer[k] = from[std::min(k, count - 1)];
  return loadLanes<N>(buffer);
}

/// The first `count` lanes of `a` to `to`: a whole lane value's store, or a partial copy.
template <int N>
inline void storeLanesCount(const LaneVectorOf<N>& a, double* to, std::size_t count) {
  if (count == laneCount<N>()) return storeLanes(a, to);
  HWY_ALIGN double buffer[N * HWY_MAX_BYTES / sizeof(double)];
  storeLanes(a, buffer);
  std::memcpy(to, buffer, count * sizeof(double));
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
