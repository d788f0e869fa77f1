// The cold groundToImage's Newton step (line_newton.h) as SIMD lanes across points: the very
// template lineNewtonStepOf the one-point face runs with T = double, instantiated on a
// Highway vector (lane_vector-inl.h). No FMA (as every lane file): every target gives the
// one-point bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/line_newton_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/line_newton.h>
#include <swath/simd_target.h>

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

HWY_FLATTEN void LineNewtonSteps(const line_scan::LineNewtonIn& in,
                                 const line_scan::LineNewtonLimits& limits,
                                 const line_scan::LineNewtonOut& out, std::size_t n) {
  constexpr int N = 2;
  using Lane = LaneVectorOf<N>;
  using line_scan::LineNewtonOutcome;
  const std::size_t lanes = laneCount<N>();
  const auto code = [](LineNewtonOutcome o) { return static_cast<double>(o); };
  HWY_ALIGN double codes[N * HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const auto load = [&](const double* from) { return loadLanesCount<N>(from + i, count); };
    const Lane p[2] = {load(in.p[0]), load(in.p[1])};
    const Lane dp[2] = {load(in.dp[0]), load(in.dp[1])};
    const Lane u[2] = {load(in.u[0]), load(in.u[1])};
    const Lane du[2] = {load(in.du[0]), load(in.du[1])};
    const line_scan::LineNewtonStepOf<Lane> step = line_scan::lineNewtonStepOf(
        p, dp, u, du, load(in.sample), load(in.line), load(in.cap), load(in.pieceBegin),
        load(in.pieceEnd), limits);
    storeLanesCount(step.line, out.line + i, count);
    storeLanesCount(step.sample, out.sample + i, count);
    storeLanesCount(step.step, out.step + i, count);
    storeLanesCount(step.cap, out.cap + i, count);
    // The outcome in the header's order of precedence (outside and converged exclude one
    // another).
    Lane o = select(step.converged, Lane::Constant(code(LineNewtonOutcome::converged)),
                    Lane::Constant(code(LineNewtonOutcome::running)));
    o = select(step.outside, Lane::Constant(code(LineNewtonOutcome::outside)), o);
    o = select(step.inner, Lane::Constant(code(LineNewtonOutcome::inner)), o);
    o = select(step.failed, Lane::Constant(code(LineNewtonOutcome::failed)), o);
    storeLanes(o, codes);
    for (std::size_t k = 0; k < count; ++k) {
      out.outcome[i + k] = static_cast<LineNewtonOutcome>(static_cast<int>(codes[k]));
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(LineNewtonSteps);

void lineNewtonSteps(const line_scan::LineNewtonIn& in, const line_scan::LineNewtonLimits& limits,
                     const line_scan::LineNewtonOut& out, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(LineNewtonSteps)(in, limits, out, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
