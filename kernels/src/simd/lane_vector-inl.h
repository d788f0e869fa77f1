// A Highway vector of doubles as a lane type of distortion/lanes.h: the arithmetic operators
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

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using LaneTag = hn::ScalableTag<double>;

struct LaneMask {
  hn::Mask<LaneTag> m;
};

struct LaneVector {
  hn::Vec<LaneTag> v;
  static LaneVector Constant(double c) { return {hn::Set(LaneTag(), c)}; }
};

inline hn::Vec<LaneTag> vec(double c) { return hn::Set(LaneTag(), c); }

inline LaneVector operator+(LaneVector a, LaneVector b) { return {hn::Add(a.v, b.v)}; }
inline LaneVector operator-(LaneVector a, LaneVector b) { return {hn::Sub(a.v, b.v)}; }
inline LaneVector operator*(LaneVector a, LaneVector b) { return {hn::Mul(a.v, b.v)}; }
inline LaneVector operator/(LaneVector a, LaneVector b) { return {hn::Div(a.v, b.v)}; }
inline LaneVector operator+(LaneVector a, double b) { return {hn::Add(a.v, vec(b))}; }
inline LaneVector operator-(LaneVector a, double b) { return {hn::Sub(a.v, vec(b))}; }
inline LaneVector operator*(LaneVector a, double b) { return {hn::Mul(a.v, vec(b))}; }
inline LaneVector operator/(LaneVector a, double b) { return {hn::Div(a.v, vec(b))}; }
inline LaneVector operator+(double a, LaneVector b) { return {hn::Add(vec(a), b.v)}; }
inline LaneVector operator-(double a, LaneVector b) { return {hn::Sub(vec(a), b.v)}; }
inline LaneVector operator*(double a, LaneVector b) { return {hn::Mul(vec(a), b.v)}; }
inline LaneVector operator/(double a, LaneVector b) { return {hn::Div(vec(a), b.v)}; }
inline LaneVector operator-(LaneVector a) { return {hn::Neg(a.v)}; }

inline LaneMask operator<(LaneVector a, LaneVector b) { return {hn::Lt(a.v, b.v)}; }
inline LaneMask operator<=(LaneVector a, LaneVector b) { return {hn::Le(a.v, b.v)}; }
inline LaneMask operator>(LaneVector a, LaneVector b) { return {hn::Gt(a.v, b.v)}; }
inline LaneMask operator>=(LaneVector a, LaneVector b) { return {hn::Ge(a.v, b.v)}; }
inline LaneMask operator==(LaneVector a, LaneVector b) { return {hn::Eq(a.v, b.v)}; }
inline LaneMask operator<(LaneVector a, double b) { return {hn::Lt(a.v, vec(b))}; }
inline LaneMask operator<=(LaneVector a, double b) { return {hn::Le(a.v, vec(b))}; }
inline LaneMask operator>(LaneVector a, double b) { return {hn::Gt(a.v, vec(b))}; }
inline LaneMask operator>=(LaneVector a, double b) { return {hn::Ge(a.v, vec(b))}; }
inline LaneMask operator==(LaneVector a, double b) { return {hn::Eq(a.v, vec(b))}; }

inline LaneMask operator&&(LaneMask a, LaneMask b) { return {hn::And(a.m, b.m)}; }
inline LaneMask operator||(LaneMask a, LaneMask b) { return {hn::Or(a.m, b.m)}; }
inline LaneMask operator!(LaneMask a) { return {hn::Not(a.m)}; }

inline LaneVector select(LaneMask c, LaneVector a, LaneVector b) {
  return {hn::IfThenElse(c.m, a.v, b.v)};
}
inline bool anyOf(LaneMask m) { return !hn::AllFalse(LaneTag(), m.m); }
inline LaneVector absOf(LaneVector a) { return {hn::Abs(a.v)}; }
inline LaneVector sqrtOf(LaneVector a) { return {hn::Sqrt(a.v)}; }
inline LaneVector truncOf(LaneVector a) { return {hn::Trunc(a.v)}; }
inline LaneVector gatherOf(const double* table, LaneVector index) {
  const hn::RebindToSigned<LaneTag> di;
  return {hn::GatherIndex(LaneTag(), table, hn::ConvertTo(di, index.v))};
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
