// Lagrange interpolation of an equally spaced ephemeris (lagrange.h) as SIMD lanes, in two
// passes per vector of times. Across points: each lane's fractional index, interval and tau,
// and the full order's weights from tau with the order's constant inverse denominators (no
// division but the fractional index's, as the scalar face). Then point by point: the weighted
// sum of the stencil's samples, a sample's three components as one vector (loaded from the
// time-major array: the fourth lane is the next sample's x, computed and discarded), so that
// there is no gather and each component sums in increasing j, the scalar face's order. A lane
// of lower order (a time within order/2 samples of either end) takes its stencil from the
// scalar lagrangeStencil and the same sum: every lane gives the scalar face's bits.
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

// A sample's components, (x, y, z, next x): one vector on AVX2 and wider, two on 128 bits.
using D4 = hn::CappedTag<double, 4>;
inline constexpr std::size_t kRowLanes = hn::MaxLanes(D4());
inline constexpr std::size_t kRowParts = 4 / kRowLanes;
static_assert(kRowParts * kRowLanes == 4);

/// sum_j weight[j] * sample (first + j), in increasing j, for one point's `used` samples.
HWY_INLINE void CombineOne(const double* weight, std::size_t weightStride, int used,
                           const double* const* rows, double* result) {
  const D4 d4;
  hn::Vec<D4> sum[kRowParts];
  for (std::size_t k = 0; k < kRowParts; ++k) sum[k] = hn::Zero(d4);
  for (int j = 0; j < used; ++j) {
    const auto w = hn::Set(d4, weight[j * weightStride]);
    for (std::size_t k = 0; k < kRowParts; ++k) {
      sum[k] = hn::Add(sum[k], hn::Mul(w, hn::LoadU(d4, rows[j] + k * kRowLanes)));
    }
  }
  for (std::size_t k = 0; k < kRowParts; ++k) hn::Store(sum[k], d4, result + k * kRowLanes);
}

/// The same sums for a whole vector of points of one order, the points interleaved: a point's
/// sum is a chain of Order dependent additions, so one point at a time waits on their latency.
/// first[p] points at component 0 of point p's first sample, whose Order samples are
/// consecutive and none the array's last.
template <int Order, std::size_t kPoints>
HWY_INLINE void CombineVector(const double (*weights)[kMaxLanes], const double* const* first,
                              double (*result)[4]) {
  const D4 d4;
  hn::Vec<D4> sum[kPoints][kRowParts];
  for (std::size_t p = 0; p < kPoints; ++p) {
    for (std::size_t k = 0; k < kRowParts; ++k) sum[p][k] = hn::Zero(d4);
  }
  for (int j = 0; j < Order; ++j) {
    for (std::size_t p = 0; p < kPoints; ++p) {
      const auto w = hn::Set(d4, weights[j][p]);
      for (std::size_t k = 0; k < kRowParts; ++k) {
        sum[p][k] =
            hn::Add(sum[p][k], hn::Mul(w, hn::LoadU(d4, first[p] + 3 * j + k * kRowLanes)));
      }
    }
  }
  for (std::size_t p = 0; p < kPoints; ++p) {
    for (std::size_t k = 0; k < kRowParts; ++k) {
      hn::Store(sum[p][k], d4, result[p] + k * kRowLanes);
    }
  }
}

/// The whole batch at one order limit (a template parameter, so that the weights' products
/// and the sums unroll and stay in registers).
template <int Order>
HWY_INLINE void LagrangeAtOrder(const EphemerisSamples& e, const double* HWY_RESTRICT times,
                                double* HWY_RESTRICT x, double* HWY_RESTRICT y,
                                double* HWY_RESTRICT z, PointStatus* HWY_RESTRICT status,
                                std::size_t n) {
  const Dd d;
  constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  static_assert(kLanes <= kMaxLanes);
  const std::size_t lanes = hn::Lanes(d);
  constexpr int order = Order;
  constexpr int half = order / 2;
  const Vd start = hn::Set(d, e.startTime), spacing = hn::Set(d, e.delTime);
  const Vd lastInterval = hn::Set(d, static_cast<double>(e.count - 2)), zero = hn::Zero(d);
  const double* inverse = kLagrangeInverseDenominators[half - 1];
  constexpr int firstNode = 1 - half;
  // The last sample has no next x to fill its fourth lane: read it from a padded copy. A
  // point left to the one-point path reads zeros in the interleaved sums (then overwritten).
  HWY_ALIGN double lastSample[4] = {};
  const double* last = e.values + 3 * static_cast<std::size_t>(e.count - 1);
  std::copy(last, last + 3, lastSample);
  HWY_ALIGN double zeros[3 * kLagrangeMaxOrder + 1] = {};
  HWY_ALIGN double interval[kMaxLanes];
  HWY_ALIGN double weights[kLagrangeMaxOrder][kMaxLanes];
  HWY_ALIGN double result[kMaxLanes][4];
  const double* first[kMaxLanes];
  bool alone[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const Vd t = count == lanes ? hn::LoadU(d, times + i) : LoadPadded(d, times + i, count);
    const Vd fractionalIndex = hn::Div(hn::Sub(t, start), spacing);
    Vd clamped = hn::Trunc(fractionalIndex);
    clamped = hn::IfThenElse(hn::Lt(clamped, lastInterval), clamped, lastInterval);
    clamped = hn::IfThenElse(hn::Gt(clamped, zero), clamped, zero);
    hn::Store(clamped, d, interval);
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
    for (int j = 0; j < order; ++j) {
      hn::Store(hn::Mul(hn::Mul(before[j], after[j]), hn::Set(d, inverse[j])), d, weights[j]);
    }
    // Read the weights back from memory: one broadcasting load each (a load port), where g++
    // would otherwise broadcast from registers with a lane permute each (the shuffle port).
    asm volatile("" : : "r"(&weights[0][0]) : "memory");
    bool anyAlone = false;
    for (std::size_t p = 0; p < lanes; ++p) {
      const int index = static_cast<int>(interval[p]);
      // The full order where half - 1 <= index < count - half (lagrangeStencil's rule), and
      // the last sample, index + half, read through its padded copy.
      alone[p] = index < half - 1 || index + half >= e.count - 1;
      anyAlone = anyAlone || alone[p];
      first[p] = alone[p] ? zeros : e.values + 3 * static_cast<std::size_t>(index - half + 1);
    }
    CombineVector<Order, kLanes>(weights, first, result);
    if (anyAlone) {
      for (std::size_t p = 0; p < count; ++p) {
        if (!alone[p]) continue;
        const LagrangeStencil stencil =
            lagrangeStencil(e.count, e.startTime, e.delTime, times[i + p], order);
        const double* rows[kLagrangeMaxOrder];
        for (int j = 0; j < stencil.order; ++j) {
          const int sample = stencil.first + j;
          rows[j] = sample == e.count - 1 ? lastSample
                                          : e.values + 3 * static_cast<std::size_t>(sample);
        }
        CombineOne(stencil.weight, 1, stencil.order, rows, result[p]);
      }
    }
    if (count == lanes) {
      // result holds (x, y, z, -) per point: de-interleaved into one vector per coordinate.
      Vd vx, vy, vz, unused;
      hn::LoadInterleaved4(d, &result[0][0], vx, vy, vz, unused);
      hn::StoreU(vx, d, x + i);
      hn::StoreU(vy, d, y + i);
      hn::StoreU(vz, d, z + i);
      const auto ok = hn::And(hn::And(hn::IsFinite(vx), hn::IsFinite(vy)), hn::IsFinite(vz));
      if (hn::AllTrue(d, ok)) {
        static_assert(static_cast<int>(PointStatus::ok) == 0);
        std::memset(static_cast<void*>(status + i), 0, lanes * sizeof(PointStatus));
        continue;
      }
    }
    for (std::size_t p = 0; p < count; ++p) {
      x[i + p] = result[p][0];
      y[i + p] = result[p][1];
      z[i + p] = result[p][2];
      status[i + p] = closedFormStatus(std::isfinite(times[i + p]),
                                       finite3(result[p][0], result[p][1], result[p][2]));
    }
  }
}

void LagrangeInterp3(const EphemerisSamples& e, const double* HWY_RESTRICT times,
                     double* HWY_RESTRICT x, double* HWY_RESTRICT y, double* HWY_RESTRICT z,
                     PointStatus* HWY_RESTRICT status, std::size_t n) {
  switch (e.orderLimit) {
    case 2: LagrangeAtOrder<2>(e, times, x, y, z, status, n); break;
    case 4: LagrangeAtOrder<4>(e, times, x, y, z, status, n); break;
    case 6: LagrangeAtOrder<6>(e, times, x, y, z, status, n); break;
    default: LagrangeAtOrder<8>(e, times, x, y, z, status, n); break;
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
