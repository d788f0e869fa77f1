// Lagrange interpolation of an equally spaced ephemeris (lagrange.h) as SIMD lanes: each lane
// finds its stencil from its time's fractional index, builds the weights from tau with the
// stencil's constant inverse denominators, and gathers its samples. A vector whose lanes do not
// all use the full order (times within order/2 samples of either end) goes point by point
// through the scalar face's lagrangeInterpPoint, so every lane gives the scalar face's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/lagrange_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/batch_status.h>
#include <swath/lagrange.h>
#include <swath/simd_target.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

void LagrangeInterp3(const EphemerisSamples& e, const double* times, double* x, double* y,
                     double* z, PointStatus* status, std::size_t n) {
  const Dd d;
  const hn::RebindToSigned<Dd> di;
  const std::size_t lanes = hn::Lanes(d);
  const int order = e.orderLimit;
  const int half = order / 2;
  const Vd start = hn::Set(d, e.startTime), spacing = hn::Set(d, e.delTime);
  const Vd lastInterval = hn::Set(d, static_cast<double>(e.count - 2)), zero = hn::Zero(d);
  // The full order is used where half - 1 <= index < count - half (lagrangeStencil's rule).
  const Vd lowest = hn::Set(d, static_cast<double>(half - 1));
  const Vd highest = hn::Set(d, static_cast<double>(e.count - half));
  const double* inverse = kLagrangeInverseDenominators[half - 1];
  const int firstNode = 1 - half;
  double* out[3] = {x, y, z};
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const Vd t = count == lanes ? hn::LoadU(d, times + i) : LoadPadded(d, times + i, count);
    const Vd fractionalIndex = hn::Div(hn::Sub(t, start), spacing);
    Vd clamped = hn::Trunc(fractionalIndex);
    clamped = hn::IfThenElse(hn::Lt(clamped, lastInterval), clamped, lastInterval);
    clamped = hn::IfThenElse(hn::Gt(clamped, zero), clamped, zero);
    const bool fullOrder =
        hn::AllTrue(d, hn::And(hn::Ge(clamped, lowest), hn::Lt(clamped, highest)));
    if (!fullOrder) {
      for (std::size_t j = i; j < i + count; ++j) {
        double v[3];
        lagrangeInterpPoint(e.count, e.values, e.startTime, e.delTime, times[j], 3, order, v);
        x[j] = v[0];
        y[j] = v[1];
        z[j] = v[2];
      }
    } else {
      const Vd tau = hn::Sub(fractionalIndex, clamped);
      Vd before[kLagrangeMaxOrder], after[kLagrangeMaxOrder];
      before[0] = hn::Set(d, 1.0);
      for (int j = 1; j < order; ++j) {
        before[j] = hn::Mul(before[j - 1], hn::Sub(tau, hn::Set(d, firstNode + j - 1)));
      }
      after[order - 1] = hn::Set(d, 1.0);
      for (int j = order - 2; j >= 0; --j) {
        after[j] = hn::Mul(after[j + 1], hn::Sub(tau, hn::Set(d, firstNode + j + 1)));
      }
      // Sample index of component 0 of the stencil's first sample: 3 (index - half + 1).
      const auto first = hn::Add(hn::ConvertTo(di, clamped), hn::Set(di, 1 - half));
      const auto first3 = hn::Add(hn::Add(first, first), first);
      Vd sum[3] = {zero, zero, zero};
      for (int j = 0; j < order; ++j) {
        const Vd weight = hn::Mul(hn::Mul(before[j], after[j]), hn::Set(d, inverse[j]));
        for (int c = 0; c < 3; ++c) {
          const auto index = hn::Add(first3, hn::Set(di, 3 * j + c));
          sum[c] = hn::Add(sum[c], hn::Mul(weight, hn::GatherIndex(d, e.values, index)));
        }
      }
      for (int c = 0; c < 3; ++c) {
        if (count == lanes) {
          hn::StoreU(sum[c], d, out[c] + i);
        } else {
          StorePartial(d, sum[c], out[c] + i, count);
        }
      }
    }
    for (std::size_t j = i; j < i + count; ++j) {
      status[j] = closedFormStatus(std::isfinite(times[j]), finite3(x[j], y[j], z[j]));
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(LagrangeInterp3);

void lagrangeInterp3(const EphemerisSamples& e, const double* times, double* x, double* y,
                     double* z, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(LagrangeInterp3)(e, times, x, y, z, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
