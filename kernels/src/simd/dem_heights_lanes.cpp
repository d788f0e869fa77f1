// A DEM tile's missing heights and height range (dem_heights.h) as SIMD lanes: a vector of
// heights at a time, the marks from the mask's bits, the range as running vectors of minima
// and maxima that pass NaN by (a comparison with NaN is false).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/dem_heights_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The marks of four lanes (1: missing) by the four bits of their mask, lane 0 the lowest.
alignas(64) inline constexpr unsigned char kMarksOfNibble[16][4] = {
    {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {1, 1, 0, 0}, {0, 0, 1, 0}, {1, 0, 1, 0},
    {0, 1, 1, 0}, {1, 1, 1, 0}, {0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {1, 1, 0, 1},
    {0, 0, 1, 1}, {1, 0, 1, 1}, {0, 1, 1, 1}, {1, 1, 1, 1}};

HWY_ATTR std::size_t MarkMissingHeights(double* HWY_RESTRICT heights,
                                        unsigned char* HWY_RESTRICT missing, std::size_t n,
                                        double nodata) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const auto nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
  const auto noValue = hn::Set(d, nodata);
  std::size_t count = 0;
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto h = hn::LoadU(d, heights + i);
    const auto gone = hn::Or(hn::IsNaN(h), hn::Eq(h, noValue));
    hn::StoreU(hn::IfThenElse(gone, nan, h), d, heights + i);
    std::uint8_t bits[8] = {};
    hn::StoreMaskBits(d, gone, bits);
    if (lanes % 4 == 0) {
      // Four marks at a time from their four bits.
      for (std::size_t k = 0; k < lanes; k += 4) {
        const unsigned nibble = (bits[k / 8] >> (k % 8)) & 0xFu;
        std::memcpy(missing + i + k, kMarksOfNibble[nibble], 4);
      }
    } else {
      for (std::size_t k = 0; k < lanes; ++k) {
        missing[i + k] = static_cast<unsigned char>((bits[k / 8] >> (k % 8)) & 1);
      }
    }
    count += hn::CountTrue(d, gone);
  }
  for (; i < n; ++i) {
    const double h = heights[i];
    const bool gone = (h != h) | (h == nodata);
    heights[i] = gone ? std::numeric_limits<double>::quiet_NaN() : h;
    missing[i] = gone ? 1 : 0;
    count += gone ? 1 : 0;
  }
  return count;
}

HWY_ATTR void FoldHeightRange(const double* HWY_RESTRICT heights, std::size_t n, double& low,
                              double& high) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  // Two running pairs, so that consecutive vectors do not wait on one another.
  auto low0 = hn::Set(d, low), low1 = low0;
  auto high0 = hn::Set(d, high), high1 = high0;
  const auto fold = [&](hn::Vec<decltype(d)> h, hn::Vec<decltype(d)>& lo,
                        hn::Vec<decltype(d)>& hi) {
    lo = hn::IfThenElse(hn::Lt(h, lo), h, lo);
    hi = hn::IfThenElse(hn::Gt(h, hi), h, hi);
  };
  std::size_t i = 0;
  for (; i + 2 * lanes <= n; i += 2 * lanes) {
    fold(hn::LoadU(d, heights + i), low0, high0);
    fold(hn::LoadU(d, heights + i + lanes), low1, high1);
  }
  for (; i + lanes <= n; i += lanes) fold(hn::LoadU(d, heights + i), low0, high0);
  low0 = hn::IfThenElse(hn::Lt(low1, low0), low1, low0);
  high0 = hn::IfThenElse(hn::Gt(high1, high0), high1, high0);
  HWY_ALIGN double lows[HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN double highs[HWY_MAX_BYTES / sizeof(double)];
  hn::Store(low0, d, lows);
  hn::Store(high0, d, highs);
  for (std::size_t k = 0; k < lanes; ++k) {
    low = lows[k] < low ? lows[k] : low;
    high = highs[k] > high ? highs[k] : high;
  }
  for (; i < n; ++i) {
    low = heights[i] < low ? heights[i] : low;
    high = heights[i] > high ? heights[i] : high;
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(MarkMissingHeights);
HWY_EXPORT(FoldHeightRange);

std::size_t markMissingHeights(double* heights, unsigned char* missing, std::size_t n,
                               double nodata) {
  applySimdEnvironment();
  return HWY_DYNAMIC_DISPATCH(MarkMissingHeights)(heights, missing, n, nodata);
}

void foldHeightRange(const double* heights, std::size_t n, double& low, double& high) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(FoldHeightRange)(heights, n, low, high);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
