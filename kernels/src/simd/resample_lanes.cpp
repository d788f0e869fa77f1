// Bilinear resampling (resample.h) as SIMD lanes across points: per lane the range test, the
// two taps of each axis clamped to the image and then to the window, the four pixels by
// gathers, and the sums of resampleAt in its order, a term whose weight is zero left out by a
// select (as the scalar loop skips it), so that every target gives resampleAt's bits. Nearest
// and cubic stay with the one-point loop.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/resample_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <algorithm>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// One axis's two taps at coordinates c (inside [0, n]): the window-relative indices of
/// pixels i0 and i0 + 1, i0 = floor(c - 0.5), clamped to the image and then to the window,
/// and their weights 1 - t and t (detail::axisTaps).
struct AxisTaps {
  Vd first, second, weightFirst, weightSecond;
};

HWY_INLINE AxisTaps BilinearTaps(Vd c, int n, int windowFirst, int windowSize) {
  const Dd d;
  const Vd u = hn::Sub(c, hn::Set(d, 0.5));
  const Vd f = hn::Floor(u);
  const Vd t = hn::Sub(u, f);
  const Vd last = hn::Set(d, static_cast<double>(n - 1));
  const Vd first = hn::Set(d, static_cast<double>(windowFirst));
  const Vd lastInWindow = hn::Set(d, static_cast<double>(windowSize - 1));
  const Vd zero = hn::Zero(d);
  // Whole numbers of a few million at most: exact in doubles, clamped as clampedTap does.
  const auto clamped = [&](Vd i) {
    const Vd inImage = hn::Min(hn::Max(i, zero), last);
    return hn::Min(hn::Max(hn::Sub(inImage, first), zero), lastInWindow);
  };
  return {clamped(f), clamped(hn::Add(f, hn::Set(d, 1.0))), hn::Sub(hn::Set(d, 1.0), t), t};
}

void ResampleBilinear(const ImageWindow& w, const double* HWY_RESTRICT line,
                      const double* HWY_RESTRICT sample, float* HWY_RESTRICT out, float nodata,
                      std::size_t n) {
  const Dd d;
  const hn::Rebind<float, Dd> df;
  const hn::Rebind<std::int32_t, Dd> di;
  const std::size_t lanes = hn::Lanes(d);
  const Vd zero = hn::Zero(d);
  const Vd lines = hn::Set(d, static_cast<double>(w.imageLines));
  const Vd samples = hn::Set(d, static_cast<double>(w.imageSamples));
  const Vd stride = hn::Set(d, static_cast<double>(w.stride));
  const Vd nan = hn::NaN(d);
  const Vd nodataV = hn::Set(d, static_cast<double>(nodata));
  // sum + w v where the weight is not zero, else sum: a zero weight's term is left out, as
  // resampleAt skips it (0 v would turn a nodata pixel the point does not need into NaN).
  const auto accumulate = [&](Vd sum, Vd weight, Vd value) {
    return hn::IfThenElse(hn::Ne(weight, zero), hn::Add(sum, hn::Mul(weight, value)), sum);
  };
  const auto pixel = [&](Vd rowOffset, Vd column) {
    const auto index = hn::DemoteTo(di, hn::Add(rowOffset, column));
    return hn::PromoteTo(d, hn::GatherIndex(df, w.pixels, index));
  };
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const Vd l = count == lanes ? hn::LoadU(d, line + i) : LoadPadded(d, line + i, count);
    const Vd s = count == lanes ? hn::LoadU(d, sample + i) : LoadPadded(d, sample + i, count);
    // Written so that NaN coordinates fail the test too; outside lanes compute at 0.
    const auto inside = hn::And(hn::And(hn::Ge(l, zero), hn::Le(l, lines)),
                                hn::And(hn::Ge(s, zero), hn::Le(s, samples)));
    const AxisTaps rows = BilinearTaps(hn::IfThenElseZero(inside, l), w.imageLines,
                                       w.firstLine, w.rows);
    const AxisTaps cols = BilinearTaps(hn::IfThenElseZero(inside, s), w.imageSamples,
                                       w.firstSample, w.columns);
    Vd sum = zero;
    for (int r = 0; r < 2; ++r) {
      const Vd rowWeight = r == 0 ? rows.weightFirst : rows.weightSecond;
      const Vd rowOffset = hn::Mul(r == 0 ? rows.first : rows.second, stride);
      Vd rowSum = accumulate(zero, cols.weightFirst, pixel(rowOffset, cols.first));
      rowSum = accumulate(rowSum, cols.weightSecond, pixel(rowOffset, cols.second));
      sum = accumulate(sum, rowWeight, rowSum);
    }
    // nodata where the value is NaN (a float's round trip through double is exact).
    const Vd value = hn::IfThenElse(inside, sum, nan);
    const auto result = hn::DemoteTo(df, hn::IfThenElse(hn::IsNaN(value), nodataV, value));
    if (count == lanes) {
      hn::StoreU(result, df, out + i);
    } else {
      HWY_ALIGN float buffer[kMaxLanes];
      hn::StoreU(result, df, buffer);
      std::copy(buffer, buffer + count, out + i);
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(ResampleBilinear);

void resampleBilinear(const ImageWindow& window, const double* line, const double* sample,
                      float* out, float nodata, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(ResampleBilinear)(window, line, sample, out, nodata, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
