// The line scanner's moving-pose projection (line_projection.h) as SIMD lanes across points:
// the very template projectAlongLine the one-point face runs with T = double, instantiated on
// a Highway vector (lane_vector-inl.h), each lane through its own pose. No FMA (as every lane
// file): every target gives the one-point bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/line_projection_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/line_projection.h>
#include <swath/simd_target.h>

#include <algorithm>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

HWY_FLATTEN void ProjectAlongLines(const line_scan::LinePosesIn& poses,
                                   const double* HWY_RESTRICT x, const double* HWY_RESTRICT y,
                                   const double* HWY_RESTRICT z, double viewSide,
                                   double focalScale, const line_scan::LineProjectionsOut& out,
                                   std::size_t n) {
  using Lane = LaneVectorOf<1>;
  const LaneTag d;
  const std::size_t lanes = laneCount<1>();
  HWY_ALIGN double flags[HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const auto load = [&](const double* from) { return loadLanesCount<1>(from + i, count); };
    Lane c[3], r[9], q[4], dc[3], dq[4], p[3];
    for (int j = 0; j < 3; ++j) {
      c[j] = load(poses.c[j]);
      dc[j] = load(poses.dc[j]);
    }
    for (int j = 0; j < 9; ++j) r[j] = load(poses.r[j]);
    for (int j = 0; j < 4; ++j) {
      q[j] = load(poses.q[j]);
      dq[j] = load(poses.dq[j]);
    }
    p[0] = load(x);
    p[1] = load(y);
    p[2] = load(z);
    const line_scan::LineProjectionOf<Lane> pr =
        line_scan::projectAlongLine(c, r, q, dc, dq, p, viewSide, focalScale);
    for (int j = 0; j < 2; ++j) {
      storeLanesCount(pr.p[j], out.p[j] + i, count);
      storeLanesCount(pr.dp[j], out.dp[j] + i, count);
    }
    hn::Store(hn::IfThenElseZero(pr.seen.m[0], hn::Set(d, 1.0)), d, flags);
    for (std::size_t k = 0; k < count; ++k) out.seen[i + k] = flags[k] != 0.0;
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(ProjectAlongLines);

void projectAlongLines(const line_scan::LinePosesIn& poses, const double* x, const double* y,
                       const double* z, double viewSide, double focalScale,
                       const line_scan::LineProjectionsOut& out, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(ProjectAlongLines)(poses, x, y, z, viewSide, focalScale, out, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
