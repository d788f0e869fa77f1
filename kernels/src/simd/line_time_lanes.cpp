// Line times under one rate (line_time_batch.h) as SIMD lanes: lineTimeOf's operations in its
// order, so every target gives its bits, and the lines' finiteness found on the way (v - v is
// +0, all bits clear, only for a finite v), so that a caller needs no second pass for it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/line_time_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

bool LineTimes(const LineRate& rate, const double* HWY_RESTRICT lines,
               double* HWY_RESTRICT times, std::size_t n) {
  const Dd d;
  const hn::RebindToUnsigned<Dd> du;
  const Vd startLine = hn::Set(d, rate.startLine), half = hn::Set(d, 0.5);
  const Vd startTime = hn::Set(d, rate.startTimeS), step = hn::Set(d, rate.integrationTimeS);
  auto anyBits = hn::Zero(du);
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd line = LoadCount(d, lines + i, count);
    StoreCount(d, hn::Add(startTime, hn::Mul(step, hn::Add(hn::Sub(line, startLine), half))),
               times + i, count);
    anyBits = hn::Or(anyBits, hn::BitCast(du, hn::Sub(line, line)));
  });
  return hn::AllTrue(du, hn::Eq(anyBits, hn::Zero(du)));
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(LineTimes);

bool lineTimes(const LineRate& rate, const double* lines, double* times, std::size_t n) {
  applySimdEnvironment();
  return HWY_DYNAMIC_DISPATCH(LineTimes)(rate, lines, times, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
