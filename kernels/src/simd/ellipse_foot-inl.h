// The meridian foot of ellipsoid.h (detail::meridianFoot, the general case of ellipseFoot) on
// SIMD lanes, shared by the ellipsoid's heights (ellipsoid_lanes.cpp) and the ray's Newton
// steps (ray_lanes.cpp). Each lane repeats the scalar function's operations in its order, so
// every target gives its bits.
//
// FMA: the scalar face's error-free products use std::fma (the double-double support
// distance). On AVX2 and AVX-512 the lanes use the fused multiply-add the same way, which
// rounds identically; SSE4 and the baseline, which have none, take Dekker's exact product
// (Veltkamp's split), whose low part equals the fused one whenever nothing underflows, which
// the magnitude range below guarantees. Every other operation is an unfused Add, Sub, Mul,
// Div or Sqrt. Included once per Highway target (the toggle is Highway's per-target guard).
#if defined(SWATH_SIMD_ELLIPSE_FOOT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWATH_SIMD_ELLIPSE_FOOT_INL_H_
#undef SWATH_SIMD_ELLIPSE_FOOT_INL_H_
#else
#define SWATH_SIMD_ELLIPSE_FOOT_INL_H_
#endif

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"

#include <algorithm>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2 && !defined(HWY_DISABLE_BMI2_FMA)
/// a * b = hi + lo exactly, by the fused multiply-add (as the scalar face's twoProduct).
HWY_INLINE void TwoProduct(Vd a, Vd b, Vd& hi, Vd& lo) {
  hi = hn::Mul(a, b);
  lo = hn::MulSub(a, b, hi);
}
/// r - q * q rounded once (the scalar face's std::fma(-q, q, r)).
HWY_INLINE Vd SquareDeficit(Vd q, Vd r) { return hn::NegMulAdd(q, q, r); }
#else
HWY_INLINE void Split(Vd a, Vd& high, Vd& low) {
  const Vd t = hn::Mul(hn::Set(Dd(), 134217729.0), a);  // 2^27 + 1
  high = hn::Sub(t, hn::Sub(t, a));
  low = hn::Sub(a, high);
}
/// a * b = hi + lo exactly (Dekker), the fused product's low part where nothing underflows.
HWY_INLINE void TwoProduct(Vd a, Vd b, Vd& hi, Vd& lo) {
  hi = hn::Mul(a, b);
  Vd ah, al, bh, bl;
  Split(a, ah, al);
  Split(b, bh, bl);
  lo = hn::Add(hn::Add(hn::Add(hn::Sub(hn::Mul(ah, bh), hi), hn::Mul(ah, bl)), hn::Mul(al, bh)),
               hn::Mul(al, bl));
}
/// r - q * q rounded once, for q the rounded square root of r: r - hi is exact (Sterbenz), so
/// (r - hi) - lo is the one rounding the fused form makes.
HWY_INLINE Vd SquareDeficit(Vd q, Vd r) {
  Vd hi, lo;
  TwoProduct(q, q, hi, lo);
  return hn::Sub(hn::Sub(r, hi), lo);
}
#endif

HWY_INLINE void TwoSum(Vd a, Vd b, Vd& hi, Vd& lo) {
  hi = hn::Add(a, b);
  const Vd bVirtual = hn::Sub(hi, a);
  lo = hn::Add(hn::Sub(a, hn::Sub(hi, bVirtual)), hn::Sub(b, bVirtual));
}

/// Magnitudes the lanes take exactly: every square and error-free product of the iteration
/// then stays far from overflow and underflow, and every hypotInRange is a plain square root.
constexpr double kLeastMagnitude = 1e-15;
constexpr double kGreatestMagnitude = 1e15;
/// A coordinate whose square's low part could underflow goes to the scalar face.
constexpr double kLeastCoordinate = 1e-140;
/// Axes whose ratio is larger go to the scalar face as a whole batch.
constexpr double kGreatestAxisRatio = 1e3;

/// Whether the lanes take the axes (a, b) at all.
inline bool axesFitLanes(double semiMajor, double semiMinor) {
  const double longAxis = std::max(semiMajor, semiMinor);
  const double shortAxis = std::min(semiMajor, semiMinor);
  return shortAxis >= kLeastMagnitude && longAxis <= kGreatestMagnitude &&
         longAxis <= kGreatestAxisRatio * shortAxis;
}

/// The meridian ellipse (semi-axes L >= S) and what the iteration derives from it once.
struct MeridianLanes {
  bool oblate;
  Vd longAxis, shortAxis, s2, c, zero, two, one;
  MeridianLanes(double semiMajor, double semiMinor) : oblate(semiMajor >= semiMinor) {
    const Dd d;
    const double l = oblate ? semiMajor : semiMinor;
    const double s = oblate ? semiMinor : semiMajor;
    longAxis = hn::Set(d, l);
    shortAxis = hn::Set(d, s);
    s2 = hn::Set(d, s * s);
    c = hn::Set(d, (l - s) * (l + s) / (s * s));
    zero = hn::Zero(d);
    two = hn::Set(d, 2.0);
    one = hn::Set(d, 1.0);
  }
};

/// detail::supportDistance, term for term.
HWY_INLINE Vd SupportDistance(const MeridianLanes& m, Vd e0, Vd e0lo, Vd e1, Vd e1lo, Vd n0,
                              Vd n1) {
  Vd p0, p0lo, p1, p1lo, p, plo;
  TwoProduct(e0, n0, p0, p0lo);
  TwoProduct(e1, n1, p1, p1lo);
  TwoSum(p0, p1, p, plo);
  plo = hn::Add(plo, hn::Add(hn::Add(hn::Add(p0lo, p1lo), hn::Mul(e0lo, n0)), hn::Mul(e1lo, n1)));
  Vd ln0, ln0lo, sn1, sn1lo;
  TwoProduct(m.longAxis, n0, ln0, ln0lo);
  TwoProduct(m.shortAxis, n1, sn1, sn1lo);
  Vd l2, l2lo, s2, s2lo, q2, q2lo;
  TwoProduct(ln0, ln0, l2, l2lo);
  TwoProduct(sn1, sn1, s2, s2lo);
  TwoSum(l2, s2, q2, q2lo);
  q2lo = hn::Add(q2lo, hn::Add(hn::Add(l2lo, s2lo),
                               hn::Mul(m.two, hn::Add(hn::Mul(ln0, ln0lo), hn::Mul(sn1, sn1lo)))));
  const Vd q = hn::Sqrt(q2);
  const Vd qlo = hn::IfThenElse(
      hn::Gt(q, m.zero), hn::Div(hn::Add(SquareDeficit(q, q2), q2lo), hn::Mul(m.two, q)), m.zero);
  return hn::Add(hn::Sub(p, q), hn::Sub(plo, qlo));
}

/// The height along the normal (n0, n1) of iterate w (ellipseFoot's heightAt).
HWY_INLINE Vd HeightAt(const MeridianLanes& m, Vd e0, Vd e0lo, Vd e1, Vd e1lo, Vd w, Vd& n0,
                       Vd& n1) {
  const Vd m0 = hn::Mul(e0, w);
  const Vd m1 = hn::Mul(e1, hn::Add(w, m.c));
  const Vd norm = hn::Sqrt(hn::Add(hn::Mul(m0, m0), hn::Mul(m1, m1)));
  n0 = hn::Div(m0, norm);
  n1 = hn::Div(m1, norm);
  return SupportDistance(m, e0, e0lo, e1, e1lo, n0, n1);
}

/// One vector of meridian feet (detail::meridianFoot): the height, its last change, the
/// normal, and which lanes the lanes took (`regular`) and which of those converged.
struct FootLanes {
  Vd height, achieved, normalU, normalZ;
  hn::Mask<Dd> regular, converged;
};

/// detail::meridianFoot of (x, y, z) in each lane of `wanted` that the lanes can take exactly
/// (FootLanes::regular); the others are left to geodeticHeight / meridianFoot. Each lane
/// iterates until the scalar loop would stop, with the same tests in the same order.
HWY_INLINE FootLanes MeridianFoot(const MeridianLanes& m, Vd x, Vd y, Vd z, Vd target,
                                  int maxIterations, hn::Mask<Dd> wanted) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const Dd d;
  FootLanes out;
  // u = hypot(x, y) as hi + lo.
  Vd xx, xxLo, yy, yyLo, uu, uuLo;
  TwoProduct(x, x, xx, xxLo);
  TwoProduct(y, y, yy, yyLo);
  TwoSum(xx, yy, uu, uuLo);
  uuLo = hn::Add(uuLo, hn::Add(xxLo, yyLo));
  const Vd u = hn::Sqrt(uu);
  const Vd uLo = hn::Div(hn::Add(SquareDeficit(u, uu), uuLo), hn::Mul(m.two, u));
  const Vd v = hn::Abs(z);
  const Vd least = hn::Set(d, kLeastMagnitude), greatest = hn::Set(d, kGreatestMagnitude);
  const Vd leastCoordinate = hn::Set(d, kLeastCoordinate);
  const auto inRange = [&](Vd a) { return hn::And(hn::Ge(a, least), hn::Le(a, greatest)); };
  const auto coordinateOk = [&](Vd a) {
    return hn::Or(hn::Eq(a, m.zero), hn::Ge(hn::Abs(a), leastCoordinate));
  };
  out.regular = hn::And(wanted, hn::And(hn::And(inRange(u), inRange(v)),
                                        hn::And(coordinateOk(x), coordinateOk(y))));
  out.converged = hn::FirstN(d, 0);
  if (hn::AllFalse(d, out.regular)) {
    out.height = out.achieved = out.normalU = out.normalZ = m.zero;
    return out;
  }
  const Vd e0 = m.oblate ? u : v;
  const Vd e0lo = m.oblate ? uLo : m.zero;
  const Vd e1 = m.oblate ? v : u;
  const Vd e1lo = m.oblate ? m.zero : uLo;

  // ellipseFoot's general case.
  const Vd A = hn::Div(hn::Mul(m.longAxis, e0), m.s2);
  const Vd B = hn::Div(e1, m.shortAxis);
  Vd lo = B;
  Vd hi = hn::Mul(hn::Sqrt(hn::Add(hn::Mul(A, A), hn::Mul(B, B))), hn::Set(d, 1.0 + 4.0 * kEps));
  const Vd r0 = hn::Div(e0, m.longAxis), r1 = hn::Div(e1, m.shortAxis);
  const Vd start = hn::Sqrt(hn::Add(hn::Mul(r0, r0), hn::Mul(r1, r1)));
  Vd w = hn::IfThenElse(hn::Lt(start, lo), lo, hn::IfThenElse(hn::Lt(hi, start), hi, start));
  Vd n0, n1;
  Vd height = HeightAt(m, e0, e0lo, e1, e1lo, w, n0, n1);
  Vd change = hn::Set(d, std::numeric_limits<double>::infinity());
  auto active = out.regular;
  auto converged = out.converged;
  const Vd scale = hn::Add(hn::Add(e0, e1), m.longAxis);
  const Vd relativeNoise = hn::Set(d, 8.0 * kEps);
  const Vd absoluteNoise = hn::Set(d, 64.0 * kEps * kEps);
  for (int iteration = 1; iteration <= maxIterations && !hn::AllFalse(d, active); ++iteration) {
    const Vd wc = hn::Add(w, m.c);
    const Vd q0 = hn::Div(A, wc);
    const Vd q1 = hn::Div(B, w);
    const Vd q00 = hn::Mul(q0, q0), q11 = hn::Mul(q1, q1);
    const Vd sum = hn::Add(q00, q11);
    const auto exact = hn::And(active, hn::Eq(sum, m.one));
    change = hn::IfThenElse(exact, m.zero, change);
    converged = hn::Or(converged, exact);
    active = hn::AndNot(exact, active);
    const auto above = hn::Gt(sum, m.one);
    lo = hn::IfThenElse(above, w, lo);
    hi = hn::IfThenElse(above, hi, w);
    // Newton on psi(w) = (g(w) + 1)^(-1/2) = 1, or a geometric bisection.
    const Vd root = hn::Sqrt(sum);
    const Vd psi = hn::Div(m.one, root);
    const Vd slope = hn::Div(hn::Mul(sum, root), hn::Add(hn::Div(q00, wc), hn::Div(q11, w)));
    Vd next = hn::Add(w, hn::Mul(hn::Sub(m.one, psi), slope));
    const auto newtonStep = hn::And(hn::Gt(next, lo), hn::Lt(next, hi));
    next = hn::IfThenElse(newtonStep, next, hn::Mul(hn::Sqrt(lo), hn::Sqrt(hi)));
    const auto still = hn::And(active, hn::Eq(next, w));
    change = hn::IfThenElse(still, m.zero, change);
    converged = hn::Or(converged, still);
    active = hn::AndNot(still, active);
    w = hn::IfThenElse(active, next, w);
    Vd nextN0, nextN1;
    const Vd nextHeight = HeightAt(m, e0, e0lo, e1, e1lo, w, nextN0, nextN1);
    change = hn::IfThenElse(active, hn::Abs(hn::Sub(nextHeight, height)), change);
    height = hn::IfThenElse(active, nextHeight, height);
    n0 = hn::IfThenElse(active, nextN0, n0);
    n1 = hn::IfThenElse(active, nextN1, n1);
    const Vd noise =
        hn::Add(hn::Mul(relativeNoise, hn::Abs(height)), hn::Mul(absoluteNoise, scale));
    const auto done = hn::And(hn::And(active, newtonStep),
                              hn::Or(hn::Le(change, target), hn::Le(change, noise)));
    converged = hn::Or(converged, done);
    active = hn::AndNot(done, active);
  }
  out.height = height;
  out.achieved = change;
  out.converged = converged;
  out.normalU = m.oblate ? n0 : n1;
  const Vd alongZ = m.oblate ? n1 : n0;
  const hn::RebindToSigned<Dd> di;
  const auto south = hn::RebindMask(d, hn::Lt(hn::BitCast(di, z), hn::Zero(di)));  // signbit
  out.normalZ = hn::IfThenElse(south, hn::Neg(alongZ), alongZ);
  return out;
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
