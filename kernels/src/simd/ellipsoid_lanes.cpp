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
// FMA: on AVX2 and AVX-512 only, for the error-free products that are std::fma in the scalar
// face; the same bits as SSE4's and the baseline's Dekker products (ellipse_foot-inl.h).
//
// Points: sin and cos by sin_cos.h's polynomial, repeated here (no FMA); angles beyond its
// range, through bodyFromGeodetic lane by lane.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/ellipsoid_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/ellipse_foot-inl.h"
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
  if (!axesFitLanes(semiMajor, semiMinor)) {
    for (std::size_t i = 0; i < n; ++i) scalarPoint(i);
    return;
  }
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const MeridianLanes m(semiMajor, semiMinor);
  const Vd target = hn::Set(d, desiredPrecision > 0.0 ? desiredPrecision : 0.0);
  const auto all = hn::FirstN(d, lanes);
  HWY_ALIGN double regularFlags[kMaxLanes];
  HWY_ALIGN double convergedFlags[kMaxLanes];
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd x = LoadCount(d, px + i, count);
    const Vd y = LoadCount(d, py + i, count);
    const Vd z = LoadCount(d, pz + i, count);
    const FootLanes foot = MeridianFoot(m, x, y, z, target, maxIterations, all);
    if (hn::AllFalse(d, foot.regular)) {
      for (std::size_t j = 0; j < count; ++j) scalarPoint(i + j);
      return;
    }
    StoreCount(d, foot.height, heights + i, count);
    if (achieved != nullptr) StoreCount(d, foot.achieved, achieved + i, count);
    if (hn::AllTrue(d, hn::And(foot.regular, foot.converged))) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      MarkOk(status + i, count, hn::Lanes(d));
      return;
    }
    hn::Store(hn::IfThenElseZero(foot.regular, m.one), d, regularFlags);
    hn::Store(hn::IfThenElseZero(foot.converged, m.one), d, convergedFlags);
    for (std::size_t j = 0; j < count; ++j) {
      if (regularFlags[j] == 0.0) {
        scalarPoint(i + j);
      } else {
        status[i + j] = convergedFlags[j] != 0.0 ? PointStatus::ok : PointStatus::notConverged;
      }
    }
  });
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
  const Vd a = hn::Set(d, semiMajor), b = hn::Set(d, semiMinor);
  const Vd aa = hn::Set(d, semiMajor * semiMajor), bb = hn::Set(d, semiMinor * semiMinor);
  const Vd range = hn::Set(d, kSinCosPolynomialRange);
  const Vd one = hn::Set(d, 1.0);
  HWY_ALIGN double polynomialFlags[kMaxLanes];
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd vlat = LoadCount(d, lat + i, count);
    const Vd vlon = LoadCount(d, lon + i, count);
    const Vd vh = LoadCount(d, h + i, count);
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
    StoreCount(d, x, px + i, count);
    StoreCount(d, y, py + i, count);
    StoreCount(d, z, pz + i, count);
    const auto polynomial =
        hn::And(hn::Le(hn::Abs(vlat), range), hn::Le(hn::Abs(vlon), range));
    const auto finite = hn::And(hn::And(hn::IsFinite(x), hn::IsFinite(y)),
                                hn::And(hn::IsFinite(z), hn::IsFinite(vh)));
    if (hn::AllTrue(d, hn::And(polynomial, finite))) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      MarkOk(status + i, count, hn::Lanes(d));
      return;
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
  });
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
