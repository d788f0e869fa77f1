// The camera look of look_vector.h as SIMD lanes across points: the same negations, products,
// square root, select and divisions in the same order (no FMA), so every target gives the
// scalar face's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/look_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

void LookFromFocalPlane(const double* HWY_RESTRICT x, const double* HWY_RESTRICT y,
                        double zDirection, double focalLength, double* HWY_RESTRICT lookX,
                        double* HWY_RESTRICT lookY, double* HWY_RESTRICT lookZ,
                        PointStatus* HWY_RESTRICT status, std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const Vd zd = hn::Set(d, zDirection);
  const Vd lz = hn::Set(d, -focalLength);
  const Vd nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const auto look = [&](Vd vx, Vd vy, Vd& rx, Vd& ry, Vd& rz) {
    const Vd lx = hn::Mul(hn::Neg(vx), zd);
    const Vd ly = hn::Mul(hn::Neg(vy), zd);
    const Vd magnitude =
        hn::Sqrt(hn::Add(hn::Add(hn::Mul(lx, lx), hn::Mul(ly, ly)), hn::Mul(lz, lz)));
    const Vd divisor = hn::IfThenElse(hn::Eq(magnitude, hn::Zero(d)), nan, magnitude);
    rx = hn::Div(lx, divisor);
    ry = hn::Div(ly, divisor);
    rz = hn::Div(lz, divisor);
  };
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    auto bad = hn::FirstN(d, 0);
    for (std::size_t i = begin; i < end; i += lanes) {
      const std::size_t count = std::min(lanes, end - i);
      const bool full = count == lanes;
      Vd rx, ry, rz;
      look(full ? hn::LoadU(d, x + i) : LoadPadded(d, x + i, count),
           full ? hn::LoadU(d, y + i) : LoadPadded(d, y + i, count), rx, ry, rz);
      if (full) {
        hn::StoreU(rx, d, lookX + i);
        hn::StoreU(ry, d, lookY + i);
        hn::StoreU(rz, d, lookZ + i);
      } else {
        StorePartial(d, rx, lookX + i, count);
        StorePartial(d, ry, lookY + i, count);
        StorePartial(d, rz, lookZ + i, count);
      }
      bad = hn::Or(bad, hn::Not(hn::And(hn::And(hn::IsFinite(rx), hn::IsFinite(ry)),
                                        hn::IsFinite(rz))));
    }
    if (hn::AllFalse(d, bad)) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + begin), 0, (end - begin) * sizeof(PointStatus));
    } else {
      for (std::size_t j = begin; j < end; ++j) {
        status[j] = closedFormStatus(finite2(x[j], y[j]), finite3(lookX[j], lookY[j], lookZ[j]));
      }
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(LookFromFocalPlane);

void lookFromFocalPlane(const double* x, const double* y, double zDirection, double focalLength,
                        double* lookX, double* lookY, double* lookZ, PointStatus* status,
                        std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(LookFromFocalPlane)(x, y, zDirection, focalLength, lookX, lookY, lookZ,
                                           status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
