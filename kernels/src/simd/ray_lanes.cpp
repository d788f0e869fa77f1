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
  const std::size_t lanes = hn::Lanes(d);
  const Vd c0 = hn::Set(d, c[0]), c1 = hn::Set(d, c[1]), c2 = hn::Set(d, c[2]);
  const Vd k = hn::Set(d, inflated.k);
  const Vd rr = hn::Set(d, inflated.radius * inflated.radius);
  const Vd zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd rounding = hn::Set(d, surface.roundingM);
  HWY_ALIGN double finiteFlags[kMaxLanes];
  HWY_ALIGN double okFlags[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const Vd d0 = full ? hn::LoadU(d, dx + i) : LoadPadded(d, dx + i, count);
    const Vd d1 = full ? hn::LoadU(d, dy + i) : LoadPadded(d, dy + i, count);
    const Vd d2 = full ? hn::LoadU(d, dz + i) : LoadPadded(d, dz + i, count);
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
    if (full) {
      hn::StoreU(px, d, x + i);
      hn::StoreU(py, d, y + i);
      hn::StoreU(pz, d, z + i);
      if (precision != nullptr) hn::StoreU(hn::IfThenElse(ok, rounding, inf), d, precision + i);
    } else {
      StorePartial(d, px, x + i, count);
      StorePartial(d, py, y + i, count);
      StorePartial(d, pz, z + i, count);
      if (precision != nullptr) {
        StorePartial(d, hn::IfThenElse(ok, rounding, inf), precision + i, count);
      }
    }
    if (hn::AllTrue(d, ok)) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + i), 0, count * sizeof(PointStatus));
      continue;
    }
    hn::Store(hn::IfThenElseZero(finite, one), d, finiteFlags);
    hn::Store(hn::IfThenElseZero(ok, one), d, okFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = finiteFlags[j] == 0.0 ? PointStatus::invalidInput
                      : okFlags[j] != 0.0   ? PointStatus::ok
                                            : PointStatus::noIntersection;
    }
  }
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
  const std::size_t lanes = hn::Lanes(d);
  const Vd k = hn::Set(d, inflated.k);
  const Vd rr = hn::Set(d, inflated.radius * inflated.radius);
  const Vd zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const Vd inf = hn::Set(d, std::numeric_limits<double>::infinity());
  const Vd roundingScale = hn::Set(d, 8.0 * std::numeric_limits<double>::epsilon());
  const Vd largerAxis = hn::Set(d, std::max(surface.semiMajorM, surface.semiMinorM));
  HWY_ALIGN double finiteFlags[kMaxLanes];
  HWY_ALIGN double okFlags[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const auto load = [&](const double* from) {
      return full ? hn::LoadU(d, from + i) : LoadPadded(d, from + i, count);
    };
    const Vd c0 = load(cx), c1 = load(cy), c2 = load(cz);
    const Vd e0 = load(dx), e1 = load(dy), e2 = load(dz);
    const auto finite = hn::And(hn::And(hn::IsFinite(e0), hn::IsFinite(e1)), hn::IsFinite(e2));
    const auto sensorAbove = hn::Gt(
        hn::Add(hn::Add(hn::Mul(c0, c0), hn::Mul(c1, c1)), hn::Mul(hn::Mul(k, c2), c2)), rr);
    const Vd outward =
        hn::Add(hn::Add(hn::Mul(c0, e0), hn::Mul(c1, e1)), hn::Mul(hn::Mul(k, c2), e2));
    const Vd towards = hn::IfThenElse(hn::Gt(outward, zero), hn::Set(d, -1.0), one);
    const Vd d0 = hn::Mul(towards, e0), d1 = hn::Mul(towards, e1), d2 = hn::Mul(towards, e2);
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
    const auto hit = hn::Ge(disc, zero);
    const Vd root = hn::Sqrt(hn::Max(disc, zero));
    const Vd minusB = hn::Neg(b);
    const Vd s1 = hn::Add(s0, hn::Mul(hn::Sub(minusB, root), inverseA));
    const Vd s2 = hn::Add(s0, hn::Mul(hn::Add(minusB, root), inverseA));
    const Vd s = hn::IfThenElse(hit, hn::IfThenElse(hn::Gt(s1, zero), s1, s2), hn::Set(d, -1.0));
    const auto ok = hn::And(hn::And(finite, sensorAbove), hn::Gt(s, zero));
    const Vd px = hn::IfThenElse(ok, hn::Add(c0, hn::Mul(s, d0)), nan);
    const Vd py = hn::IfThenElse(ok, hn::Add(c1, hn::Mul(s, d1)), nan);
    const Vd pz = hn::IfThenElse(ok, hn::Add(c2, hn::Mul(s, d2)), nan);
    // placeSensor: 8 eps (max |c_i| + max(a, b)).
    const Vd range = hn::Max(hn::Max(hn::Abs(c0), hn::Abs(c1)), hn::Abs(c2));
    const Vd rounding = hn::Mul(roundingScale, hn::Add(range, largerAxis));
    const Vd pr = hn::IfThenElse(ok, rounding, inf);
    if (full) {
      hn::StoreU(px, d, x + i);
      hn::StoreU(py, d, y + i);
      hn::StoreU(pz, d, z + i);
      if (precision != nullptr) hn::StoreU(pr, d, precision + i);
    } else {
      StorePartial(d, px, x + i, count);
      StorePartial(d, py, y + i, count);
      StorePartial(d, pz, z + i, count);
      if (precision != nullptr) StorePartial(d, pr, precision + i, count);
    }
    if (hn::AllTrue(d, ok)) {
      std::memset(static_cast<void*>(status + i), 0, count * sizeof(PointStatus));
      continue;
    }
    hn::Store(hn::IfThenElseZero(finite, one), d, finiteFlags);
    hn::Store(hn::IfThenElseZero(ok, one), d, okFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = finiteFlags[j] == 0.0 ? PointStatus::invalidInput
                      : okFlags[j] != 0.0   ? PointStatus::ok
                                            : PointStatus::noIntersection;
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(IntersectExactHeight);
HWY_EXPORT(IntersectLinesExactHeight);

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

}  // namespace swath::simd
#endif  // HWY_ONCE
