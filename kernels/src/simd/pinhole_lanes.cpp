// The pinhole projection of pinhole_projection_batch.h as SIMD lanes across points: the
// differences, the rotation's products and sums, the selects and divisions of pinholeProject in
// its order (no FMA), so every target gives the one-point function's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/pinhole_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

void PinholeProject(const double* c, const double* r, double focalLength,
                    const double* HWY_RESTRICT x, const double* HWY_RESTRICT y,
                    const double* HWY_RESTRICT z, double* HWY_RESTRICT focalX,
                    double* HWY_RESTRICT focalY, PointStatus* HWY_RESTRICT status,
                    std::size_t n) {
  const Dd d;
  const Vd cx = hn::Set(d, c[0]), cy = hn::Set(d, c[1]), cz = hn::Set(d, c[2]);
  Vd m[9];
  for (int j = 0; j < 9; ++j) m[j] = hn::Set(d, r[j]);
  const Vd f = hn::Set(d, focalLength), zero = hn::Zero(d);
  // Statuses: ok for every point first (one memset), then the lanes of a vector that has a
  // point not seen, from the masks (the enumerators' values as doubles).
  static_assert(static_cast<int>(PointStatus::ok) == 0);
  if (n == 0) return;  // an empty span's data() may be null, which memset may not take
  std::memset(static_cast<void*>(status), 0, n * sizeof(PointStatus));
  const Vd invalidInput = hn::Set(d, static_cast<double>(PointStatus::invalidInput));
  const Vd outOfDomain = hn::Set(d, static_cast<double>(PointStatus::outOfDomain));
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd px = hn::Sub(LoadCount(d, x + i, count), cx);
    const Vd py = hn::Sub(LoadCount(d, y + i, count), cy);
    const Vd pz = hn::Sub(LoadCount(d, z + i, count), cz);
    const Vd vx = hn::Add(hn::Add(hn::Mul(m[0], px), hn::Mul(m[1], py)), hn::Mul(m[2], pz));
    const Vd vy = hn::Add(hn::Add(hn::Mul(m[3], px), hn::Mul(m[4], py)), hn::Mul(m[5], pz));
    const Vd vz = hn::Add(hn::Add(hn::Mul(m[6], px), hn::Mul(m[7], py)), hn::Mul(m[8], pz));
    const auto finite = hn::And(hn::And(hn::IsFinite(px), hn::IsFinite(py)), hn::IsFinite(pz));
    const auto seen = hn::And(finite, hn::Gt(vz, zero));
    const Vd ux = hn::IfThenElseZero(seen, hn::Div(hn::Mul(f, vx), vz));
    const Vd uy = hn::IfThenElseZero(seen, hn::Div(hn::Mul(f, vy), vz));
    StoreCount(d, ux, focalX + i, count);
    StoreCount(d, uy, focalY + i, count);
    if (hn::AllTrue(d, seen)) return;
    HWY_ALIGN double code[kMaxLanes];
    hn::Store(hn::IfThenElse(finite, hn::IfThenZeroElse(seen, outOfDomain), invalidInput), d,
              code);
    for (std::size_t k = 0; k < count; ++k) {
      status[i + k] = static_cast<PointStatus>(static_cast<int>(code[k]));
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(PinholeProject);

void pinholeProject(const double* c, const double* bodyToCamera, double focalLength,
                    const double* x, const double* y, const double* z, double* focalX,
                    double* focalY, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(PinholeProject)(c, bodyToCamera, focalLength, x, y, z, focalX, focalY,
                                       status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
