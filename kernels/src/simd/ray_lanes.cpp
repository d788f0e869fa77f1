// The ray-ellipsoid intersection (ray_intersection.h) as SIMD lanes, for the case that is
// closed form: one height whose inflated ellipsoid is the surface itself (h = 0, or a
// sphere). Each lane runs detail::ellipsoidRoots and intersectAtHeight's choice of the first
// root in front of the sensor, operation for operation in the scalar order and without FMA,
// so every target gives the one-ray face's bits, statuses included: invalidInput for a
// non-finite ray, noIntersection for a miss or a surface behind the sensor.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/ray_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/ellipse_foot-inl.h"
#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

void IntersectExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                          const double c[3], const double* HWY_RESTRICT dx,
                          const double* HWY_RESTRICT dy, const double* HWY_RESTRICT dz,
                          double* HWY_RESTRICT x, double* HWY_RESTRICT y, double* HWY_RESTRICT z,
                          double* HWY_RESTRICT precision, PointStatus* HWY_RESTRICT status,
                          std::size_t n) {
  const Dd d;
  const Vd c0 = hn::Set(d, c[0]), c1 = hn::Set(d, c[1]), c2 = hn::Set(d, c[2]);
  const Vd k = hn::Set(d, inflated.k);
  const Vd rr = hn::Set(d, inflated.radius * inflated.radius);
  const Vd zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd rounding = hn::Set(d, surface.roundingM);
  HWY_ALIGN double finiteFlags[kMaxLanes];
  HWY_ALIGN double okFlags[kMaxLanes];
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd d0 = LoadCount(d, dx + i, count);
    const Vd d1 = LoadCount(d, dy + i, count);
    const Vd d2 = LoadCount(d, dz + i, count);
    // detail::ellipsoidRoots, term for term.
    const Vd kd2 = hn::Mul(k, d2);
    const Vd a = hn::Add(hn::Add(hn::Mul(d0, d0), hn::Mul(d1, d1)), hn::Mul(kd2, d2));
    const Vd inverseA = hn::Div(one, a);
    const Vd s0 = hn::Mul(
        hn::Neg(hn::Add(hn::Add(hn::Mul(d0, c0), hn::Mul(d1, c1)), hn::Mul(kd2, c2))),
        inverseA);
    const Vd p0 = hn::Add(c0, hn::Mul(s0, d0));
    const Vd p1 = hn::Add(c1, hn::Mul(s0, d1));
    const Vd p2 = hn::Add(c2, hn::Mul(s0, d2));
    const Vd b = hn::Add(hn::Add(hn::Mul(d0, p0), hn::Mul(d1, p1)), hn::Mul(kd2, p2));
    const Vd cc = hn::Sub(
        hn::Add(hn::Add(hn::Mul(p0, p0), hn::Mul(p1, p1)), hn::Mul(hn::Mul(k, p2), p2)), rr);
    const Vd disc = hn::Sub(hn::Mul(b, b), hn::Mul(a, cc));
    const auto hit = hn::Ge(disc, zero);  // false for NaN, as !(disc >= 0) is true
    const Vd root = hn::Sqrt(hn::Max(disc, zero));
    const Vd minusB = hn::Neg(b);
    const Vd s1 = hn::Add(s0, hn::Mul(hn::Sub(minusB, root), inverseA));
    const Vd s2 = hn::Add(s0, hn::Mul(hn::Add(minusB, root), inverseA));
    // The first root in front of the sensor.
    const Vd s = hn::IfThenElse(hit, hn::IfThenElse(hn::Gt(s1, zero), s1, s2), hn::Set(d, -1.0));
    const auto finite = hn::And(hn::And(hn::IsFinite(d0), hn::IsFinite(d1)), hn::IsFinite(d2));
    const auto ok = hn::And(finite, hn::Gt(s, zero));
    const Vd px = hn::IfThenElse(ok, hn::Add(c0, hn::Mul(s, d0)), nan);
    const Vd py = hn::IfThenElse(ok, hn::Add(c1, hn::Mul(s, d1)), nan);
    const Vd pz = hn::IfThenElse(ok, hn::Add(c2, hn::Mul(s, d2)), nan);
    StoreCount(d, px, x + i, count);
    StoreCount(d, py, y + i, count);
    StoreCount(d, pz, z + i, count);
    if (precision != nullptr) {
      StoreCount(d, hn::IfThenElse(ok, rounding, inf), precision + i, count);
    }
    if (hn::AllTrue(d, ok)) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      MarkOk(status + i, count, hn::Lanes(d));
      return;
    }
    hn::Store(hn::IfThenElseZero(finite, one), d, finiteFlags);
    hn::Store(hn::IfThenElseZero(ok, one), d, okFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = finiteFlags[j] == 0.0 ? PointStatus::invalidInput
                      : okFlags[j] != 0.0   ? PointStatus::ok
                                            : PointStatus::noIntersection;
    }
  });
}

/// detail::ellipsoidRoots on lanes, term for term: `hit` where the ray meets |p|_K = r.
HWY_INLINE void EllipsoidRootsLanes(const Vd c[3], Vd d0, Vd d1, Vd d2, Vd r, Vd k,
                                    hn::Mask<Dd>& hit, Vd& s1, Vd& s2) {
  const Vd kd2 = hn::Mul(k, d2);
  const Vd a = hn::Add(hn::Add(hn::Mul(d0, d0), hn::Mul(d1, d1)), hn::Mul(kd2, d2));
  const Vd inverseA = hn::Div(hn::Set(Dd(), 1.0), a);
  const Vd s0 = hn::Mul(
      hn::Neg(hn::Add(hn::Add(hn::Mul(d0, c[0]), hn::Mul(d1, c[1])), hn::Mul(kd2, c[2]))),
      inverseA);
  const Vd p0 = hn::Add(c[0], hn::Mul(s0, d0));
  const Vd p1 = hn::Add(c[1], hn::Mul(s0, d1));
  const Vd p2 = hn::Add(c[2], hn::Mul(s0, d2));
  const Vd b = hn::Add(hn::Add(hn::Mul(d0, p0), hn::Mul(d1, p1)), hn::Mul(kd2, p2));
  const Vd cc = hn::Sub(
      hn::Add(hn::Add(hn::Mul(p0, p0), hn::Mul(p1, p1)), hn::Mul(hn::Mul(k, p2), p2)),
      hn::Mul(r, r));
  const Vd disc = hn::Sub(hn::Mul(b, b), hn::Mul(a, cc));
  hit = hn::Ge(disc, hn::Zero(Dd()));
  const Vd root = hn::Sqrt(hn::Max(disc, hn::Zero(Dd())));
  const Vd minusB = hn::Neg(b);
  s1 = hn::Add(s0, hn::Mul(hn::Sub(minusB, root), inverseA));
  s2 = hn::Add(s0, hn::Mul(hn::Add(minusB, root), inverseA));
}

/// max(a, b) as std::max(a, b) gives it: b only where a < b (so the sign of a zero is a's).
HWY_INLINE Vd StdMax(Vd a, Vd b) { return hn::IfThenElse(hn::Lt(a, b), b, a); }

void IntersectAlongRays(const RaySurface& surface, const InflatedSurface& inflated,
                        const double c[3], const double* HWY_RESTRICT dx,
                        const double* HWY_RESTRICT dy, const double* HWY_RESTRICT dz,
                        double* HWY_RESTRICT x, double* HWY_RESTRICT y, double* HWY_RESTRICT z,
                        double* HWY_RESTRICT precision, PointStatus* HWY_RESTRICT status,
                        std::size_t n) {
  const auto scalarRay = [&](std::size_t i) {
    const double d[3] = {dx[i], dy[i], dz[i]};
    const RayHit hit = intersectAtHeight(surface, inflated, c, d);
    x[i] = hit.x;
    y[i] = hit.y;
    z[i] = hit.z;
    if (precision != nullptr) precision[i] = hit.achievedPrecisionM;
    status[i] = hit.status;
  };
  const double a = surface.semiMajorM, b = surface.semiMinorM, h = inflated.heightM;
  if (!axesFitLanes(a, b)) {
    for (std::size_t i = 0; i < n; ++i) scalarRay(i);
    return;
  }
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const Dd d;
  const MeridianLanes m(a, b);
  const bool above = surface.sensorHeightM > h;
  const Vd side = hn::Set(d, above ? -1.0 : 1.0);
  const Vd vc[3] = {hn::Set(d, c[0]), hn::Set(d, c[1]), hn::Set(d, c[2])};
  const Vd inflatedRadius = hn::Set(d, inflated.radius), inflatedK = hn::Set(d, inflated.k);
  const Vd sphereRadius = hn::Set(d, std::max(a, b) + std::abs(h));
  const double footPrecision = 0.1 * surface.desiredPrecisionM;
  const Vd footTarget = hn::Set(d, footPrecision > 0.0 ? footPrecision : 0.0);
  const Vd desired = hn::Set(d, surface.desiredPrecisionM);
  const Vd vh = hn::Set(d, h);
  const Vd zero = m.zero, one = m.one, minusOne = hn::Set(d, -1.0);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd noiseScale = hn::Set(d, 4.0 * kEps), leastSlope = hn::Set(d, 1e-3);
  const auto none = hn::FirstN(d, 0);
  // Lane outcomes, kept as doubles for the store at the end.
  const Vd kOk = zero, kMiss = one, kNotConverged = hn::Set(d, 2.0), kScalar = hn::Set(d, 3.0);
  HWY_ALIGN double outcomes[kMaxLanes];

  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd d0 = LoadCount(d, dx + i, count);
    const Vd d1 = LoadCount(d, dy + i, count);
    const Vd d2 = LoadCount(d, dz + i, count);
    const auto finite = hn::And(hn::And(hn::IsFinite(d0), hn::IsFinite(d1)), hn::IsFinite(d2));
    // A non-finite ray is invalidInput: the scalar face says so.
    Vd outcome = hn::IfThenElse(finite, kNotConverged, kScalar);
    Vd rx = nan, ry = nan, rz = nan, rp = inf;

    // 1. The inflated ellipsoid's root on the sensor's side, else the containing sphere's.
    auto inflatedHit = none;
    Vd s1 = zero, s2 = zero;
    if (inflated.valid) {
      EllipsoidRootsLanes(vc, d0, d1, d2, inflatedRadius, inflatedK, inflatedHit, s1, s2);
    }
    auto sphereHit = none;
    Vd e1 = zero, e2 = zero;
    EllipsoidRootsLanes(vc, d0, d1, d2, sphereRadius, one, sphereHit, e1, e2);
    const Vd sphereS = above ? StdMax(e1, zero) : e2;
    const auto sphereOk = hn::And(sphereHit, hn::Ge(sphereS, zero));
    Vd s = hn::IfThenElse(inflatedHit, above ? s1 : s2, minusOne);
    const auto needSphere = hn::Not(hn::Gt(s, zero));
    auto missed = hn::And(finite, hn::AndNot(sphereOk, needSphere));
    auto nearSide = needSphere;
    auto restarted = needSphere;
    s = hn::IfThenElse(needSphere, sphereS, s);
    auto active = hn::AndNot(missed, finite);
    const Vd dLength =
        hn::Sqrt(hn::Add(hn::Add(hn::Mul(d0, d0), hn::Mul(d1, d1)), hn::Mul(d2, d2)));
    const Vd leastDivisor = hn::Mul(leastSlope, dLength);

    // 2. Newton along the ray, each lane until the one-ray loop would stop.
    for (int iteration = 0; iteration < surface.maxIterations && !hn::AllFalse(d, active);
         ++iteration) {
      const Vd px = hn::Add(vc[0], hn::Mul(s, d0));
      const Vd py = hn::Add(vc[1], hn::Mul(s, d1));
      const Vd pz = hn::Add(vc[2], hn::Mul(s, d2));
      rx = hn::IfThenElse(active, px, rx);
      ry = hn::IfThenElse(active, py, ry);
      rz = hn::IfThenElse(active, pz, rz);
      const FootLanes foot =
          MeridianFoot(m, px, py, pz, footTarget, kEllipsoidMaxIterations, active);
      // A foot the lanes cannot take exactly: that ray goes through the one-ray face whole.
      const auto irregular = hn::AndNot(foot.regular, active);
      outcome = hn::IfThenElse(irregular, kScalar, outcome);
      active = hn::AndNot(irregular, active);
      const Vd residual = hn::Sub(foot.height, vh);
      const Vd u = hn::Sqrt(hn::Add(hn::Mul(px, px), hn::Mul(py, py)));
      const Vd slope = hn::Add(
          hn::Div(hn::Mul(foot.normalU, hn::Add(hn::Mul(px, d0), hn::Mul(py, d1))), u),
          hn::Mul(foot.normalZ, d2));
      const auto towards = hn::Gt(hn::Mul(side, slope), zero);
      const Vd pointSize = hn::Max(hn::Max(hn::Abs(px), hn::Abs(py)), hn::Abs(pz));
      const Vd noise =
          hn::Div(hn::Mul(noiseScale, pointSize), StdMax(hn::Abs(slope), leastDivisor));
      const Vd step = hn::IfThenElseZero(towards, hn::Div(hn::Neg(residual), slope));
      const auto converged = hn::And(
          active, hn::Or(hn::Le(hn::Abs(residual), desired),
                         hn::And(towards, hn::Le(hn::Abs(step), noise))));
      if (!hn::AllFalse(d, converged)) {
        const Vd last = hn::Add(s, step);
        rx = hn::IfThenElse(converged, hn::Add(vc[0], hn::Mul(last, d0)), rx);
        ry = hn::IfThenElse(converged, hn::Add(vc[1], hn::Mul(last, d1)), ry);
        rz = hn::IfThenElse(converged, hn::Add(vc[2], hn::Mul(last, d2)), rz);
        rp = hn::IfThenElse(converged, hn::Add(hn::Abs(residual), foot.achieved), rp);
        outcome = hn::IfThenElse(converged, kOk, outcome);
        active = hn::AndNot(converged, active);
      }
      // Moving away from the root: a miss on the near side, else one restart.
      const auto away = hn::AndNot(towards, active);
      const auto proven = hn::And(away, hn::Or(nearSide, restarted));
      const auto restart = hn::AndNot(proven, away);
      const auto lost = hn::Or(proven, hn::AndNot(sphereOk, restart));
      missed = hn::Or(missed, lost);
      active = hn::AndNot(lost, active);
      const auto restartNow = hn::And(restart, sphereOk);
      s = hn::IfThenElse(restartNow, sphereS, s);
      restarted = hn::Or(restarted, restartNow);
      // Otherwise a Newton step, to the near side whichever side it started on.
      const auto stepping = hn::And(active, towards);
      Vd next = hn::Add(s, step);
      if (above) next = StdMax(next, zero);
      s = hn::IfThenElse(stepping, next, s);
      nearSide = hn::Or(nearSide, hn::Or(stepping, restartNow));
    }
    outcome = hn::IfThenElse(missed, kMiss, outcome);
    rx = hn::IfThenElse(missed, nan, rx);
    ry = hn::IfThenElse(missed, nan, ry);
    rz = hn::IfThenElse(missed, nan, rz);
    rp = hn::IfThenElse(missed, inf, rp);
    StoreCount(d, rx, x + i, count);
    StoreCount(d, ry, y + i, count);
    StoreCount(d, rz, z + i, count);
    if (precision != nullptr) StoreCount(d, rp, precision + i, count);
    if (hn::AllTrue(d, hn::Eq(outcome, kOk))) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      MarkOk(status + i, count, hn::Lanes(d));
      return;
    }
    hn::Store(outcome, d, outcomes);
    for (std::size_t j = 0; j < count; ++j) {
      if (outcomes[j] == 3.0) {
        scalarRay(i + j);
      } else {
        status[i + j] = outcomes[j] == 0.0   ? PointStatus::ok
                        : outcomes[j] == 1.0 ? PointStatus::noIntersection
                                             : PointStatus::notConverged;
      }
    }
  });
}

/// intersectLineAtHeight at an exact height, each line from its own origin: the sensor above
/// the surface, the line turned towards the body, then the first root in front of the sensor
/// (ellipsoidRoots and intersectAtHeight's choice, term for term), with placeSensor's
/// rounding of each origin as the precision.
void IntersectLinesExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                               const double* HWY_RESTRICT cx, const double* HWY_RESTRICT cy,
                               const double* HWY_RESTRICT cz, const double* HWY_RESTRICT dx,
                               const double* HWY_RESTRICT dy, const double* HWY_RESTRICT dz,
                               double* HWY_RESTRICT x, double* HWY_RESTRICT y,
                               double* HWY_RESTRICT z, double* HWY_RESTRICT precision,
                               PointStatus* HWY_RESTRICT status, std::size_t n) {
  const Dd d;
  const Vd k = hn::Set(d, inflated.k);
  const Vd radius = hn::Set(d, inflated.radius);
  const Vd rr = hn::Set(d, inflated.radius * inflated.radius);
  const Vd zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd roundingScale = hn::Set(d, 8.0 * std::numeric_limits<double>::epsilon());
  const Vd largerAxis = hn::Set(d, std::max(surface.semiMajorM, surface.semiMinorM));
  HWY_ALIGN double finiteFlags[kMaxLanes];
  HWY_ALIGN double okFlags[kMaxLanes];
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const auto load = [&](const double* from) {
      return LoadCount(d, from + i, count);
    };
    const Vd c0 = load(cx), c1 = load(cy), c2 = load(cz);
    const Vd e0 = load(dx), e1 = load(dy), e2 = load(dz);
    // Every direction component finite: v - v is 0 only for a finite v, NaN otherwise, and a
    // NaN term makes the sum NaN (six operations where IsFinite took four integer ones a value).
    const auto finite = hn::Eq(
        hn::Add(hn::Add(hn::Sub(e0, e0), hn::Sub(e1, e1)), hn::Sub(e2, e2)), zero);
    const auto sensorAbove = hn::Gt(
        hn::Add(hn::Add(hn::Mul(c0, c0), hn::Mul(c1, c1)), hn::Mul(hn::Mul(k, c2), c2)), rr);
    const Vd outward =
        hn::Add(hn::Add(hn::Mul(c0, e0), hn::Mul(c1, e1)), hn::Mul(hn::Mul(k, c2), e2));
    const Vd towards = hn::IfThenElse(hn::Gt(outward, zero), hn::Set(d, -1.0), one);
    const Vd d0 = hn::Mul(towards, e0), d1 = hn::Mul(towards, e1), d2 = hn::Mul(towards, e2);
    const Vd c[3] = {c0, c1, c2};
    auto hit = hn::FirstN(d, 0);
    Vd s1, s2;
    EllipsoidRootsLanes(c, d0, d1, d2, radius, k, hit, s1, s2);
    const Vd s = hn::IfThenElse(hit, hn::IfThenElse(hn::Gt(s1, zero), s1, s2), hn::Set(d, -1.0));
    const auto ok = hn::And(hn::And(finite, sensorAbove), hn::Gt(s, zero));
    const Vd px = hn::IfThenElse(ok, hn::Add(c0, hn::Mul(s, d0)), nan);
    const Vd py = hn::IfThenElse(ok, hn::Add(c1, hn::Mul(s, d1)), nan);
    const Vd pz = hn::IfThenElse(ok, hn::Add(c2, hn::Mul(s, d2)), nan);
    // placeSensor: 8 eps (max |c_i| + max(a, b)).
    const Vd range = hn::Max(hn::Max(hn::Abs(c0), hn::Abs(c1)), hn::Abs(c2));
    const Vd rounding = hn::Mul(roundingScale, hn::Add(range, largerAxis));
    const Vd pr = hn::IfThenElse(ok, rounding, inf);
    StoreCount(d, px, x + i, count);
    StoreCount(d, py, y + i, count);
    StoreCount(d, pz, z + i, count);
    if (precision != nullptr) StoreCount(d, pr, precision + i, count);
    if (hn::AllTrue(d, ok)) {
      MarkOk(status + i, count, hn::Lanes(d));
      return;
    }
    hn::Store(hn::IfThenElseZero(finite, one), d, finiteFlags);
    hn::Store(hn::IfThenElseZero(ok, one), d, okFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = finiteFlags[j] == 0.0 ? PointStatus::invalidInput
                      : okFlags[j] != 0.0   ? PointStatus::ok
                                            : PointStatus::noIntersection;
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(IntersectExactHeight);
HWY_EXPORT(IntersectLinesExactHeight);
HWY_EXPORT(IntersectAlongRays);

void intersectExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                          const double c[3], const double* dx, const double* dy,
                          const double* dz, double* x, double* y, double* z, double* precision,
                          PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(IntersectExactHeight)(surface, inflated, c, dx, dy, dz, x, y, z,
                                             precision, status, n);
}

void intersectLinesExactHeight(const RaySurface& surface, const InflatedSurface& inflated,
                               const double* cx, const double* cy, const double* cz,
                               const double* dx, const double* dy, const double* dz, double* x,
                               double* y, double* z, double* precision, PointStatus* status,
                               std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(IntersectLinesExactHeight)(surface, inflated, cx, cy, cz, dx, dy, dz, x,
                                                  y, z, precision, status, n);
}

void intersectAlongRays(const RaySurface& surface, const InflatedSurface& inflated,
                        const double c[3], const double* dx, const double* dy, const double* dz,
                        double* x, double* y, double* z, double* precision, PointStatus* status,
                        std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(IntersectAlongRays)(surface, inflated, c, dx, dy, dz, x, y, z, precision,
                                           status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
