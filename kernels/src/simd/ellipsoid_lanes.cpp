// The ellipsoid both ways (ellipsoid.h) as SIMD lanes: heights of body-fixed points
// (geodeticHeight) and body-fixed points of geodetic coordinates (bodyFromGeodetic), each lane
// the per-point function's operations in its order, so that every target gives its bits.
//
// Heights: the meridian foot's Newton iteration (detail::ellipseFoot) with per-lane masks: a
// lane stops when the scalar loop would, keeps the height and last change it would keep, and
// reports notConverged where it would. Lanes the iteration cannot take exactly (a coordinate
// not finite; a point on the axis or in the equatorial plane, closed-form special cases; a
// magnitude outside [1e-15, 1e15], where the scalar face's hypot or error-free products
// might leave the plain-square range) go through geodeticHeight itself, lane by lane.
//
// FMA: the scalar face's error-free products use std::fma (the double-double support
// distance). On AVX2 and AVX-512 the lanes use the fused multiply-add the same way, which
// rounds identically; SSE4 and the baseline, which have none, take Dekker's exact product
// (Veltkamp's split), whose low part equals the fused one whenever nothing underflows, which
// the magnitude range above guarantees. Every other operation is an unfused Add, Sub, Mul,
// Div or Sqrt.
//
// Points: sin and cos by sin_cos.h's polynomial, repeated here (no FMA); angles beyond its
// range, through bodyFromGeodetic lane by lane.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/ellipsoid_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/batch_status.h>
#include <swath/ellipsoid.h>
#include <swath/simd_target.h>
#include <swath/sin_cos.h>

#include <algorithm>
#include <cstring>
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

/// The meridian ellipse (semi-axes L >= S) and what the iteration derives from it once.
struct MeridianLanes {
  Vd longAxis, shortAxis, c, zero, two, one;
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

/// The height along the normal of iterate w (ellipseFoot's heightAt).
HWY_INLINE Vd HeightAt(const MeridianLanes& m, Vd e0, Vd e0lo, Vd e1, Vd e1lo, Vd w) {
  const Vd m0 = hn::Mul(e0, w);
  const Vd m1 = hn::Mul(e1, hn::Add(w, m.c));
  const Vd norm = hn::Sqrt(hn::Add(hn::Mul(m0, m0), hn::Mul(m1, m1)));
  return SupportDistance(m, e0, e0lo, e1, e1lo, hn::Div(m0, norm), hn::Div(m1, norm));
}

/// Magnitudes the lanes take exactly: every square and error-free product of the iteration
/// then stays far from overflow and underflow, and every hypotInRange is a plain square root.
constexpr double kLeastMagnitude = 1e-15;
constexpr double kGreatestMagnitude = 1e15;
/// A coordinate whose square's low part could underflow goes to the scalar face.
constexpr double kLeastCoordinate = 1e-140;
/// Axes whose ratio is larger go to the scalar face as a whole batch.
constexpr double kGreatestAxisRatio = 1e3;

void EllipsoidHeights(double semiMajor, double semiMinor, double desiredPrecision,
                      int maxIterations, const double* HWY_RESTRICT px,
                      const double* HWY_RESTRICT py, const double* HWY_RESTRICT pz,
                      double* HWY_RESTRICT heights, double* HWY_RESTRICT achieved,
                      PointStatus* HWY_RESTRICT status, std::size_t n) {
  const auto scalarPoint = [&](std::size_t i) {
    const EllipsoidHeight h = geodeticHeight(px[i], py[i], pz[i], semiMajor, semiMinor,
                                             desiredPrecision, maxIterations);
    heights[i] = h.heightM;
    if (achieved != nullptr) achieved[i] = h.achievedPrecisionM;
    status[i] = h.status;
  };
  const bool oblate = semiMajor >= semiMinor;
  const double longAxis = oblate ? semiMajor : semiMinor;
  const double shortAxis = oblate ? semiMinor : semiMajor;
  if (!(shortAxis >= kLeastMagnitude && longAxis <= kGreatestMagnitude &&
        longAxis <= kGreatestAxisRatio * shortAxis)) {
    for (std::size_t i = 0; i < n; ++i) scalarPoint(i);
    return;
  }
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  MeridianLanes m;
  m.longAxis = hn::Set(d, longAxis);
  m.shortAxis = hn::Set(d, shortAxis);
  const double s2 = shortAxis * shortAxis;
  m.c = hn::Set(d, (longAxis - shortAxis) * (longAxis + shortAxis) / s2);
  m.zero = hn::Zero(d);
  m.one = hn::Set(d, 1.0);
  m.two = hn::Set(d, 2.0);
  const Vd vs2 = hn::Set(d, s2);
  const Vd widen = hn::Set(d, 1.0 + 4.0 * kEps);
  const Vd target = hn::Set(d, desiredPrecision > 0.0 ? desiredPrecision : 0.0);
  const Vd relativeNoise = hn::Set(d, 8.0 * kEps);
  const Vd absoluteNoise = hn::Set(d, 64.0 * kEps * kEps);
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd least = hn::Set(d, kLeastMagnitude), greatest = hn::Set(d, kGreatestMagnitude);
  const Vd leastCoordinate = hn::Set(d, kLeastCoordinate);
  HWY_ALIGN double regularFlags[kMaxLanes];
  HWY_ALIGN double convergedFlags[kMaxLanes];

  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const Vd x = full ? hn::LoadU(d, px + i) : LoadPadded(d, px + i, count);
    const Vd y = full ? hn::LoadU(d, py + i) : LoadPadded(d, py + i, count);
    const Vd z = full ? hn::LoadU(d, pz + i) : LoadPadded(d, pz + i, count);
    // meridianFoot: u = hypot(x, y) as hi + lo.
    Vd xx, xxLo, yy, yyLo, uu, uuLo;
    TwoProduct(x, x, xx, xxLo);
    TwoProduct(y, y, yy, yyLo);
    TwoSum(xx, yy, uu, uuLo);
    uuLo = hn::Add(uuLo, hn::Add(xxLo, yyLo));
    const Vd u = hn::Sqrt(uu);
    const Vd uLo = hn::Div(hn::Add(SquareDeficit(u, uu), uuLo), hn::Mul(m.two, u));
    const Vd v = hn::Abs(z);
    const auto inRange = [&](Vd a) { return hn::And(hn::Ge(a, least), hn::Le(a, greatest)); };
    const auto coordinateOk = [&](Vd a) {
      return hn::Or(hn::Eq(a, m.zero), hn::Ge(hn::Abs(a), leastCoordinate));
    };
    const auto regular =
        hn::And(hn::And(inRange(u), inRange(v)), hn::And(coordinateOk(x), coordinateOk(y)));
    if (hn::AllFalse(d, regular)) {
      for (std::size_t j = 0; j < count; ++j) scalarPoint(i + j);
      continue;
    }
    const Vd e0 = oblate ? u : v;
    const Vd e0lo = oblate ? uLo : m.zero;
    const Vd e1 = oblate ? v : u;
    const Vd e1lo = oblate ? m.zero : uLo;

    // ellipseFoot's general case.
    const Vd A = hn::Div(hn::Mul(m.longAxis, e0), vs2);
    const Vd B = hn::Div(e1, m.shortAxis);
    Vd lo = B;
    Vd hi = hn::Mul(hn::Sqrt(hn::Add(hn::Mul(A, A), hn::Mul(B, B))), widen);
    const Vd r0 = hn::Div(e0, m.longAxis), r1 = hn::Div(e1, m.shortAxis);
    const Vd start = hn::Sqrt(hn::Add(hn::Mul(r0, r0), hn::Mul(r1, r1)));
    Vd w = hn::IfThenElse(hn::Lt(start, lo), lo, hn::IfThenElse(hn::Lt(hi, start), hi, start));
    Vd height = HeightAt(m, e0, e0lo, e1, e1lo, w);
    Vd change = inf;
    auto active = regular;
    auto converged = hn::FirstN(d, 0);
    const Vd scale = hn::Add(hn::Add(e0, e1), m.longAxis);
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
      const Vd root = hn::Sqrt(sum);
      const Vd psi = hn::Div(m.one, root);
      const Vd slope =
          hn::Div(hn::Mul(sum, root), hn::Add(hn::Div(q00, wc), hn::Div(q11, w)));
      Vd next = hn::Add(w, hn::Mul(hn::Sub(m.one, psi), slope));
      const auto newtonStep = hn::And(hn::Gt(next, lo), hn::Lt(next, hi));
      next = hn::IfThenElse(newtonStep, next, hn::Mul(hn::Sqrt(lo), hn::Sqrt(hi)));
      const auto still = hn::And(active, hn::Eq(next, w));
      change = hn::IfThenElse(still, m.zero, change);
      converged = hn::Or(converged, still);
      active = hn::AndNot(still, active);
      w = hn::IfThenElse(active, next, w);
      const Vd nextHeight = HeightAt(m, e0, e0lo, e1, e1lo, w);
      change = hn::IfThenElse(active, hn::Abs(hn::Sub(nextHeight, height)), change);
      height = hn::IfThenElse(active, nextHeight, height);
      const Vd noise =
          hn::Add(hn::Mul(relativeNoise, hn::Abs(height)), hn::Mul(absoluteNoise, scale));
      const auto done = hn::And(hn::And(active, newtonStep),
                                hn::Or(hn::Le(change, target), hn::Le(change, noise)));
      converged = hn::Or(converged, done);
      active = hn::AndNot(done, active);
    }
    if (full) {
      hn::StoreU(height, d, heights + i);
      if (achieved != nullptr) hn::StoreU(change, d, achieved + i);
    } else {
      StorePartial(d, height, heights + i, count);
      if (achieved != nullptr) StorePartial(d, change, achieved + i, count);
    }
    const auto allOk = hn::And(regular, converged);
    if (hn::AllTrue(d, allOk)) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + i), 0, count * sizeof(PointStatus));
      continue;
    }
    hn::Store(hn::IfThenElseZero(regular, m.one), d, regularFlags);
    hn::Store(hn::IfThenElseZero(converged, m.one), d, convergedFlags);
    for (std::size_t j = 0; j < count; ++j) {
      if (regularFlags[j] == 0.0) {
        scalarPoint(i + j);
      } else {
        status[i + j] = convergedFlags[j] != 0.0 ? PointStatus::ok : PointStatus::notConverged;
      }
    }
  }
}

/// sin_cos.h's sinCos for angles within its polynomial range, operation for operation.
HWY_INLINE void SinCosLanes(Vd x, Vd& sinX, Vd& cosX) {
  namespace k = detail::sincos;
  const Dd d;
  const hn::RebindToUnsigned<Dd> du;
  const Vd shift = hn::Set(d, k::kRoundShift);
  const Vd shifted = hn::Add(hn::Mul(x, hn::Set(d, k::kInvPio2)), shift);
  const Vd kq = hn::Sub(shifted, shift);
  const auto quadrant = hn::And(hn::BitCast(du, shifted), hn::Set(du, 3));
  const Vd r1 = hn::Sub(x, hn::Mul(kq, hn::Set(d, k::kPio2Part1)));
  const Vd w1 = hn::Mul(kq, hn::Set(d, k::kPio2Part2));
  const Vd r2 = hn::Sub(r1, w1);
  const Vd w2 = hn::Sub(hn::Mul(kq, hn::Set(d, k::kPio2Part2Tail)), hn::Sub(hn::Sub(r1, r2), w1));
  const Vd y0 = hn::Sub(r2, w2);
  const Vd y1 = hn::Sub(hn::Sub(r2, y0), w2);

  const Vd z = hn::Mul(y0, y0);
  const Vd zz = hn::Mul(z, z);
  const auto c = [&](double value) { return hn::Set(d, value); };
  const Vd rs = hn::Add(hn::Add(c(k::kS2), hn::Mul(z, hn::Add(c(k::kS3), hn::Mul(z, c(k::kS4))))),
                        hn::Mul(hn::Mul(z, zz), hn::Add(c(k::kS5), hn::Mul(z, c(k::kS6)))));
  const Vd v = hn::Mul(z, y0);
  const Vd half = c(0.5);
  const Vd s = hn::Sub(
      y0, hn::Sub(hn::Sub(hn::Mul(z, hn::Sub(hn::Mul(half, y1), hn::Mul(v, rs))), y1),
                  hn::Mul(v, c(k::kS1))));
  const Vd rc = hn::Add(
      hn::Mul(z, hn::Add(c(k::kC1), hn::Mul(z, hn::Add(c(k::kC2), hn::Mul(z, c(k::kC3)))))),
      hn::Mul(hn::Mul(zz, zz),
              hn::Add(c(k::kC4), hn::Mul(z, hn::Add(c(k::kC5), hn::Mul(z, c(k::kC6)))))));
  const Vd hz = hn::Mul(half, z);
  const Vd one = c(1.0);
  const Vd w = hn::Sub(one, hz);
  const Vd cs =
      hn::Add(w, hn::Add(hn::Sub(hn::Sub(one, w), hz), hn::Sub(hn::Mul(z, rc), hn::Mul(y0, y1))));

  const auto bit = [&](hn::Vec<decltype(du)> q, unsigned b) {
    return hn::RebindMask(d, hn::Ne(hn::And(q, hn::Set(du, b)), hn::Zero(du)));
  };
  const auto swap = bit(quadrant, 1);
  const Vd sinR = hn::IfThenElse(swap, cs, s);
  const Vd cosR = hn::IfThenElse(swap, s, cs);
  sinX = hn::IfThenElse(bit(quadrant, 2), hn::Neg(sinR), sinR);
  cosX = hn::IfThenElse(bit(hn::Add(quadrant, hn::Set(du, 1)), 2), hn::Neg(cosR), cosR);
}

void BodyFromGeodetic(double semiMajor, double semiMinor, const double* HWY_RESTRICT lat,
                      const double* HWY_RESTRICT lon, const double* HWY_RESTRICT h,
                      double* HWY_RESTRICT px, double* HWY_RESTRICT py, double* HWY_RESTRICT pz,
                      PointStatus* HWY_RESTRICT status, std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const Vd a = hn::Set(d, semiMajor), b = hn::Set(d, semiMinor);
  const Vd aa = hn::Set(d, semiMajor * semiMajor), bb = hn::Set(d, semiMinor * semiMinor);
  const Vd range = hn::Set(d, kSinCosPolynomialRange);
  const Vd one = hn::Set(d, 1.0);
  HWY_ALIGN double polynomialFlags[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const Vd vlat = full ? hn::LoadU(d, lat + i) : LoadPadded(d, lat + i, count);
    const Vd vlon = full ? hn::LoadU(d, lon + i) : LoadPadded(d, lon + i, count);
    const Vd vh = full ? hn::LoadU(d, h + i) : LoadPadded(d, h + i, count);
    Vd sinLat, cosLat, sinLon, cosLon;
    SinCosLanes(vlat, sinLat, cosLat);
    SinCosLanes(vlon, sinLon, cosLon);
    const Vd an = hn::Mul(a, cosLat);
    const Vd bn = hn::Mul(b, sinLat);
    const Vd support = hn::Sqrt(hn::Add(hn::Mul(an, an), hn::Mul(bn, bn)));
    const Vd u = hn::Mul(cosLat, hn::Add(hn::Div(aa, support), vh));
    const Vd x = hn::Mul(u, cosLon);
    const Vd y = hn::Mul(u, sinLon);
    const Vd z = hn::Mul(sinLat, hn::Add(hn::Div(bb, support), vh));
    if (full) {
      hn::StoreU(x, d, px + i);
      hn::StoreU(y, d, py + i);
      hn::StoreU(z, d, pz + i);
    } else {
      StorePartial(d, x, px + i, count);
      StorePartial(d, y, py + i, count);
      StorePartial(d, z, pz + i, count);
    }
    const auto polynomial =
        hn::And(hn::Le(hn::Abs(vlat), range), hn::Le(hn::Abs(vlon), range));
    const auto finite = hn::And(hn::And(hn::IsFinite(x), hn::IsFinite(y)),
                                hn::And(hn::IsFinite(z), hn::IsFinite(vh)));
    if (hn::AllTrue(d, hn::And(polynomial, finite))) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + i), 0, count * sizeof(PointStatus));
      continue;
    }
    hn::Store(hn::IfThenElseZero(polynomial, one), d, polynomialFlags);
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t k = i + j;
      if (polynomialFlags[j] == 0.0) {
        const EcefVector p = swath::bodyFromGeodetic(lat[k], lon[k], h[k], semiMajor, semiMinor);
        px[k] = p.x;
        py[k] = p.y;
        pz[k] = p.z;
      }
      status[k] = closedFormStatus(finite3(lat[k], lon[k], h[k]), finite3(px[k], py[k], pz[k]));
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(EllipsoidHeights);
HWY_EXPORT(BodyFromGeodetic);

void ellipsoidHeights(double semiMajor, double semiMinor, double desiredPrecision,
                      int maxIterations, const double* x, const double* y, const double* z,
                      double* heights, double* achieved, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(EllipsoidHeights)(semiMajor, semiMinor, desiredPrecision, maxIterations,
                                         x, y, z, heights, achieved, status, n);
}

void bodyFromGeodetic(double semiMajor, double semiMinor, const double* lat, const double* lon,
                      const double* h, double* x, double* y, double* z, PointStatus* status,
                      std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(BodyFromGeodetic)(semiMajor, semiMinor, lat, lon, h, x, y, z, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
