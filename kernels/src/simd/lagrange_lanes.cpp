// Lagrange interpolation of an equally spaced ephemeris (lagrange.h) as SIMD lanes. Each
// interval's polynomial is rewritten in powers of tau (power_form_table.h: a table of every
// interval, which the thread keeps for its next batch over the same samples; for a batch with
// fewer points than intervals, a table of those its times fall in, or each point's own); then
// per vector of times: each lane's fractional index, interval and tau across points, and point
// by point the polynomial by Estrin's scheme, a row of coefficients (x, y, z, 0) as one vector.
// Not the scalar face's bits: the same polynomial in another basis, within a few ulps of the
// samples' magnitude (1e-12 relative, the rule; tests/kernels/lagrange_batch_test.cpp).
// A time outside the data (extrapolation), NaN or infinite, and an interval whose samples the
// power form refuses (non-finite, huge) take the scalar face's Lagrange form in their lane
// alone: its bits, as before.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/lagrange_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/batch_status.h>
#include <swath/lagrange.h>
#include <swath/power_form_table.h>
#include <swath/simd_target.h>

#include "lagrange_power_form.h"
#include "thread_memo.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

// A sample's components, (x, y, z, next x): one vector on AVX2 and wider, two on 128 bits.
using D4 = hn::CappedTag<double, 4>;
inline constexpr std::size_t kRowLanes = hn::MaxLanes(D4());
inline constexpr std::size_t kRowParts = 4 / kRowLanes;
static_assert(kRowParts * kRowLanes == 4);

inline constexpr std::size_t kFormDoubles = kPowerFormDoubles;
static_assert(kPowerFormRowStride == 4);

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

/// One row part's polynomial at tau, by Estrin's scheme (pairs c_2q + c_2q+1 tau, then powers
/// tau^2 and tau^4: three dependent products and sums, not Order); `row` is c_0's first lane
/// in rows of four (PowerFormRows). Both evaluations below use it: the same bits.
template <int Order>
HWY_INLINE hn::Vec<D4> PowerFormAt(const double* row, hn::Vec<D4> t, hn::Vec<D4> t2,
                                   hn::Vec<D4> t4) {
  const D4 d4;
  constexpr int kPairs = Order / 2;
  hn::Vec<D4> pair[kPairs];
  for (int q = 0; q < kPairs; ++q) {
    pair[q] = hn::Add(hn::LoadU(d4, row + 8 * q), hn::Mul(hn::LoadU(d4, row + 8 * q + 4), t));
  }
  hn::Vec<D4> sum = pair[0];
  if constexpr (kPairs >= 2) sum = hn::Add(sum, hn::Mul(pair[1], t2));
  if constexpr (kPairs == 3) sum = hn::Add(sum, hn::Mul(pair[2], t4));
  if constexpr (kPairs == 4) {
    sum = hn::Add(sum, hn::Mul(hn::Add(pair[2], hn::Mul(pair[3], t2)), t4));
  }
  return sum;
}

/// Each point's interval polynomial at its tau (PowerFormAt). form[p] is point p's
/// coefficients (rows of four, PowerFormRows: c_m loaded as (x, y, z, 0)); power[0..2][p] its
/// tau, tau^2 and tau^4.
template <int Order, std::size_t kPoints>
HWY_INLINE void EvaluateVector(const double* const* form,
                               const double (*power)[kMaxLanes], double (*result)[4]) {
  const D4 d4;
  for (std::size_t p = 0; p < kPoints; ++p) {
    const auto t = hn::Set(d4, power[0][p]);
    const auto t2 = hn::Set(d4, power[1][p]);
    const auto t4 = hn::Set(d4, power[2][p]);
    for (std::size_t k = 0; k < kRowParts; ++k) {
      hn::Store(PowerFormAt<Order>(form[p] + k * kRowLanes, t, t2, t4), d4,
                result[p] + k * kRowLanes);
    }
  }
}

/// The power forms of the intervals a batch's times fall in: the thread's table of every
/// interval when the batch has at least as many points (WholePowerFormTable, given by the
/// caller), else a table of the intervals [first, first + count) when it has at least as many
/// points as those, else each point's own, computed as it comes (the same function every way,
/// so the same bits whatever the slicing).
class PowerForms {
 public:
  PowerForms(const EphemerisSamples& e, const PowerFormTable* whole, int first, int count,
             std::size_t points)
      : e_(e), table_(whole) {
    if (table_ != nullptr || count <= 0 || static_cast<std::size_t>(count) > points) return;
    local_ = PowerFormTable(e.count, e.values, 3, e.orderLimit, first, count);
    table_ = &local_;
  }

  /// A table of every interval, each usable (PowerFormTable::wholeAndUsable).
  bool whole() const { return table_ != nullptr && table_->wholeAndUsable(); }
  const double* table() const { return table_ != nullptr ? table_->data() : nullptr; }

  /// Interval `index`'s power form, or nullptr where lagrangePowerForm refuses it; `scratch`
  /// holds it when there is no table.
  const double* at(int index, double* scratch) const {
    if (table_ == nullptr) {
      return lagrangePowerFormRows(e_.count, e_.values, 3, index, e_.orderLimit, scratch) ? scratch
                                                                                      : nullptr;
    }
    return table_->at(index);
  }

 private:
  const EphemerisSamples& e_;
  const PowerFormTable* table_;
  PowerFormTable local_;
};

/// The intervals [first, last] that the batch's finite times fall in (first > last if none).
HWY_INLINE void IntervalRange(const EphemerisSamples& e, const double* times, std::size_t n,
                              int& first, int& last) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const double inf = std::numeric_limits<double>::infinity();
  Vd lowest = hn::Set(d, inf), highest = hn::Set(d, -inf);
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const Vd t = count == lanes ? hn::LoadU(d, times + i) : LoadPadded(d, times + i, count);
    const auto finite = hn::IsFinite(t);
    lowest = hn::Min(lowest, hn::IfThenElse(finite, t, hn::Set(d, inf)));
    highest = hn::Max(highest, hn::IfThenElse(finite, t, hn::Set(d, -inf)));
  }
  first = 1;
  last = 0;
  const double low = hn::GetLane(hn::MinOfLanes(d, lowest));
  const double high = hn::GetLane(hn::MaxOfLanes(d, highest));
  if (!(low <= high)) return;
  // The interval lagrangeStencil takes, monotone in the time (decreasing for delTime < 0).
  const auto interval = [&](double time) {
    const double clamped = std::trunc((time - e.startTime) / e.delTime);
    return static_cast<int>(std::clamp(clamped, 0.0, static_cast<double>(e.count - 2)));
  };
  first = std::min(interval(low), interval(high));
  last = std::max(interval(low), interval(high));
}

/// Points per block of the fast path: the block's intervals, powers of tau and form addresses
/// are computed first (a pass across vectors), then its polynomials. Per vector, the address
/// of a row waits on the division, the rounding and the address arithmetic, and the outputs
/// on the rows' loads and the polynomial: one vector's chain is longer than the processor's
/// window holds, so vector after vector it was latency-bound; split into passes, the
/// polynomials' loads find their addresses already in memory. 32 points: as fast as 64 on
/// 3e4 points, 5 to 10 % faster on 1e6 (128: slower; AVX2).
inline constexpr std::size_t kBlockPoints = 32;

/// Batches from this many points prefetch their outputs (LagrangeAtOrder): 786 kB of x, y
/// and z, more than a core's L2 holds on the machines measured.
inline constexpr std::size_t kPrefetchFrom = std::size_t{1} << 15;

/// Each point of a block by PowerFormAt, as EvaluateVector (the same bits), its tau, tau^2 and
/// tau^4 at power[0..2][p] and its coefficients at form[p], into x, y, z. On AVX2 (four
/// points a vector, a row one vector) the four points' (x, y, z, -) go from registers into
/// one vector per coordinate by shuffles; elsewhere through memory (LoadInterleaved4).
template <int Order>
HWY_INLINE void EvaluateBlock(const double* const* form, const double (*power)[kBlockPoints],
                              double* HWY_RESTRICT x, double* HWY_RESTRICT y,
                              double* HWY_RESTRICT z) {
  const Dd d;
  constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  const std::size_t lanes = hn::Lanes(d);
#if HWY_TARGET != HWY_SCALAR  // (no interleaving shuffles there)
  if constexpr (kLanes == 4 && kRowParts == 1) {
    const D4 d4;
    const auto point = [&](std::size_t p) {
      return PowerFormAt<Order>(form[p], hn::Set(d4, power[0][p]), hn::Set(d4, power[1][p]),
                                hn::Set(d4, power[2][p]));
    };
    for (std::size_t i = 0; i < kBlockPoints; i += 4) {
      const auto r0 = point(i), r1 = point(i + 1), r2 = point(i + 2), r3 = point(i + 3);
      const auto xz01 = hn::InterleaveLower(d4, r0, r1), xz23 = hn::InterleaveLower(d4, r2, r3);
      const auto yw01 = hn::InterleaveUpper(d4, r0, r1), yw23 = hn::InterleaveUpper(d4, r2, r3);
      hn::StoreU(hn::ConcatLowerLower(d4, xz23, xz01), d4, x + i);
      hn::StoreU(hn::ConcatLowerLower(d4, yw23, yw01), d4, y + i);
      hn::StoreU(hn::ConcatUpperUpper(d4, xz23, xz01), d4, z + i);
    }
    return;
  }
#endif
  {
    HWY_ALIGN double powers[3][kMaxLanes];
    HWY_ALIGN double result[kMaxLanes][4];
    for (std::size_t i = 0; i < kBlockPoints; i += lanes) {
      for (int k = 0; k < 3; ++k) std::copy_n(power[k] + i, lanes, powers[k]);
      EvaluateVector<Order, kLanes>(form + i, powers, result);
      Vd vx, vy, vz, unused;
      hn::LoadInterleaved4(d, &result[0][0], vx, vy, vz, unused);
      hn::StoreU(vx, d, x + i);
      hn::StoreU(vy, d, y + i);
      hn::StoreU(vz, d, z + i);
    }
  }
}

/// The whole batch at one order limit (a template parameter, so that the polynomials unroll
/// and stay in registers).
template <int Order>
HWY_INLINE void LagrangeAtOrder(const EphemerisSamples& e, const PowerFormTable* wholeTable,
                                const double* HWY_RESTRICT times,
                                double* HWY_RESTRICT x, double* HWY_RESTRICT y,
                                double* HWY_RESTRICT z, PointStatus* HWY_RESTRICT status,
                                std::size_t n) {
  const Dd d;
  constexpr std::size_t kLanes = hn::MaxLanes(Dd());
  static_assert(kLanes <= kMaxLanes && kBlockPoints % kLanes == 0);
  const std::size_t lanes = hn::Lanes(d);
  const Vd start = hn::Set(d, e.startTime), spacing = hn::Set(d, e.delTime);
  const Vd lastInterval = hn::Set(d, static_cast<double>(e.count - 2)), zero = hn::Zero(d);
  const double lastIndex = static_cast<double>(e.count - 1);
  // A batch of at least as many points as intervals tabulates them all; a smaller one only
  // those its times fall in (or none, computing each point's form: cheaper than a table of
  // more intervals than points).
  int firstInterval = 0, lastIntervalUsed = e.count - 2;
  if (n < static_cast<std::size_t>(e.count - 1)) {
    IntervalRange(e, times, n, firstInterval, lastIntervalUsed);
  }
  const PowerForms forms(e, wholeTable, firstInterval, lastIntervalUsed - firstInterval + 1, n);
  // The last sample has no next x to fill its fourth lane: read it from a padded copy.
  HWY_ALIGN double lastSample[4] = {};
  const double* last = e.values + 3 * static_cast<std::size_t>(e.count - 1);
  std::copy(last, last + 3, lastSample);
  // A point left to the one-point path evaluates zeros in the vector pass (then overwritten).
  static const double kZeroForm[kFormDoubles] = {};
  // The fast path's form addresses: table + 256 interval (bytes), from the bits of the
  // interval plus 2^52, which are 2^52's plus the interval (a whole number below 2^52 sits in
  // the low bits of the mantissa), in unsigned arithmetic modulo 2^64.
  const hn::RebindToUnsigned<Dd> du;
  static_assert(kFormDoubles * sizeof(double) == 256);
  const bool whole = forms.whole();
  const Vd twoTo52 = hn::Set(d, 0x1p52);
  const auto formOffset = hn::Set(du, reinterpret_cast<std::uint64_t>(forms.table()) -
                                          std::uint64_t{0x4330000000000000} * 256);
  const Vd lastIndexV = hn::Set(d, lastIndex);

  // Each lane's fractional index, interval and powers of tau, as the scalar face's stencil
  // takes them.
  struct Taus {
    Vd fractionalIndex, clamped, tau, tau2, tau4;
  };
  const auto taus = [&](Vd t) {
    Taus r;
    r.fractionalIndex = hn::Div(hn::Sub(t, start), spacing);
    r.clamped = hn::Trunc(r.fractionalIndex);
    r.clamped = hn::IfThenElse(hn::Lt(r.clamped, lastInterval), r.clamped, lastInterval);
    r.clamped = hn::IfThenElse(hn::Gt(r.clamped, zero), r.clamped, zero);
    r.tau = hn::Sub(r.fractionalIndex, r.clamped);
    r.tau2 = hn::Mul(r.tau, r.tau);
    r.tau4 = hn::Mul(r.tau2, r.tau2);
    return r;
  };

  // One vector of points [i, i + count) (count <= lanes), each lane inside the data by the
  // power form, the others by the scalar face's Lagrange form.
  HWY_ALIGN double interval[kMaxLanes];
  HWY_ALIGN double fraction[kMaxLanes];
  HWY_ALIGN double power[3][kMaxLanes];
  HWY_ALIGN double result[kMaxLanes][4];
  HWY_ALIGN double scratch[kMaxLanes][kFormDoubles] = {};
  const double* form[kMaxLanes];
  bool alone[kMaxLanes];
  const auto oneVector = [&](std::size_t i, std::size_t count) {
    const Vd t = count == lanes ? hn::LoadU(d, times + i) : LoadPadded(d, times + i, count);
    const Taus v = taus(t);
    hn::Store(v.clamped, d, interval);
    hn::Store(v.fractionalIndex, d, fraction);
    hn::Store(v.tau, d, power[0]);
    hn::Store(v.tau2, d, power[1]);
    hn::Store(v.tau4, d, power[2]);
    // Read the powers back from memory: one broadcasting load each (a load port), where g++
    // would otherwise broadcast from registers with a lane permute each (the shuffle port).
    asm volatile("" : : "r"(&power[0][0]) : "memory");
    bool anyAlone = false;
    for (std::size_t p = 0; p < lanes; ++p) {
      // Inside the data (0 <= tau <= 1) the power form; beyond it, extrapolating, and for
      // samples it refuses, the Lagrange form of the scalar face.
      const bool inside = fraction[p] >= 0.0 && fraction[p] <= lastIndex;
      form[p] = inside ? forms.at(static_cast<int>(interval[p]), scratch[p]) : nullptr;
      alone[p] = form[p] == nullptr;
      anyAlone = anyAlone || alone[p];
      if (alone[p]) form[p] = kZeroForm;
    }
    EvaluateVector<Order, kLanes>(form, power, result);
    if (anyAlone) {
      for (std::size_t p = 0; p < count; ++p) {
        if (!alone[p]) continue;
        const LagrangeStencil stencil =
            lagrangeStencil(e.count, e.startTime, e.delTime, times[i + p], Order);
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
        return;
      }
    }
    for (std::size_t p = 0; p < count; ++p) {
      x[i + p] = result[p][0];
      y[i + p] = result[p][1];
      z[i + p] = result[p][2];
      status[i + p] = closedFormStatus(std::isfinite(times[i + p]),
                                       finite3(result[p][0], result[p][1], result[p][2]));
    }
  };

  // Blocks whose times all lie inside the data, with the whole table: first every vector's
  // powers and form addresses, then the polynomials (EvaluateBlock), finite by construction
  // (lagrangePowerForm), so the statuses are one memset. Any other block vector by vector.
  HWY_ALIGN double blockPower[3][kBlockPoints];
  HWY_ALIGN std::uint64_t blockForm[kBlockPoints];
  std::size_t i = 0;
  // The outputs' cache lines four blocks ahead (x, y and z: 24 bytes a point), where the batch
  // is larger than L2 holds: the hardware's prefetchers follow the times, read, but a store
  // that misses waits for its line and the store queue fills (1e6 points, AVX2, blocks of
  // 64: 4.9 against 3.9 ns a point with these; two to eight blocks ahead alike). Below that
  // size they only cost instructions (3 %).
  constexpr std::size_t kPrefetchPoints = 4 * kBlockPoints;
  const bool prefetch = n >= kPrefetchFrom;
  if (whole) {
    for (; i + kBlockPoints <= n; i += kBlockPoints) {
      auto inside = hn::FirstN(d, lanes);
      for (std::size_t k = 0; k < kBlockPoints; k += lanes) {
        const Taus v = taus(hn::LoadU(d, times + i + k));
        hn::Store(v.tau, d, blockPower[0] + k);
        hn::Store(v.tau2, d, blockPower[1] + k);
        hn::Store(v.tau4, d, blockPower[2] + k);
        inside = hn::And(inside, hn::And(hn::Ge(v.fractionalIndex, zero),
                                         hn::Le(v.fractionalIndex, lastIndexV)));
        const auto bits = hn::BitCast(du, hn::Add(v.clamped, twoTo52));
        hn::Store(hn::Add(hn::ShiftLeft<8>(bits), formOffset), du, blockForm + k);
      }
      if (hn::AllTrue(d, inside)) {
        if (prefetch && i + kPrefetchPoints + kBlockPoints <= n) {
          for (std::size_t k = 0; k < kBlockPoints; k += 64 / sizeof(double)) {
            __builtin_prefetch(x + i + kPrefetchPoints + k, 1);
            __builtin_prefetch(y + i + kPrefetchPoints + k, 1);
            __builtin_prefetch(z + i + kPrefetchPoints + k, 1);
          }
        }
        EvaluateBlock<Order>(reinterpret_cast<const double* const*>(blockForm), blockPower,
                             x + i, y + i, z + i);
        static_assert(static_cast<int>(PointStatus::ok) == 0);
        std::memset(static_cast<void*>(status + i), 0, kBlockPoints * sizeof(PointStatus));
      } else {
        for (std::size_t k = 0; k < kBlockPoints; k += lanes) oneVector(i + k, lanes);
      }
    }
  }
  for (; i < n; i += lanes) oneVector(i, std::min(lanes, n - i));
}

void LagrangeInterp3(const EphemerisSamples& e, const PowerFormTable* whole,
                     const double* HWY_RESTRICT times,
                     double* HWY_RESTRICT x, double* HWY_RESTRICT y, double* HWY_RESTRICT z,
                     PointStatus* HWY_RESTRICT status, std::size_t n) {
  switch (e.orderLimit) {
    case 2: LagrangeAtOrder<2>(e, whole, times, x, y, z, status, n); break;
    case 4: LagrangeAtOrder<4>(e, whole, times, x, y, z, status, n); break;
    case 6: LagrangeAtOrder<6>(e, whole, times, x, y, z, status, n); break;
    default: LagrangeAtOrder<8>(e, whole, times, x, y, z, status, n); break;
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(LagrangeInterp3);

namespace {

/// The table of every interval of the samples, kept by the calling thread for its next batch
/// over equal samples (thread_memo.h), or built into `unkept` where too large to keep.
const PowerFormTable& WholePowerFormTable(const EphemerisSamples& e, PowerFormTable& unkept) {
  thread_local ThreadMemo<PowerFormTable> memo;
  const double order = e.orderLimit;
  const std::size_t intervals = static_cast<std::size_t>(e.count - 1);
  const std::span<const double> values(e.values, 3 * static_cast<std::size_t>(e.count));
  return memo.get({values, std::span(&order, 1)}, intervals * (kPowerFormDoubles + 1), unkept,
                  [&](PowerFormTable& table) {
                    table = PowerFormTable(e.count, e.values, 3, e.orderLimit, 0, e.count - 1);
                  });
}

}  // namespace

void lagrangeInterp3(const EphemerisSamples& e, const double* times, double* x, double* y,
                     double* z, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  // A batch of at least as many points as intervals reads every interval's form from this
  // thread's table, built once for its slices over the same samples.
  PowerFormTable unkept;
  const PowerFormTable* whole =
      n >= static_cast<std::size_t>(e.count - 1)
          ? &WholePowerFormTable(e, unkept)
          : nullptr;
  HWY_DYNAMIC_DISPATCH(LagrangeInterp3)(e, whole, times, x, y, z, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
