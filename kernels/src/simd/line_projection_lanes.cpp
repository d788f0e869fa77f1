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
#include <cstring>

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
  HWY_ALIGN double buffer[HWY_MAX_BYTES / sizeof(double)];
  const auto load = [&](const double* from, std::size_t i, bool full, std::size_t count) {
    if (full) return loadLanes<1>(from + i);
    // The last partial group: copies of its last point in the padding lanes.
    for (std::size_t k = 0; k < lanes; ++k) buffer[k] = from[i + std::min(k, count - 1)];
    return loadLanes<1>(buffer);
  };
  const auto store = [&](const Lane& v, double* to, std::size_t i, bool full,
                         std::size_t count) {
    if (full) return storeLanes(v, to + i);
    storeLanes(v, buffer);
    std::memcpy(to + i, buffer, count * sizeof(double));
  };
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    Lane c[3], r[9], q[4], dc[3], dq[4], p[3];
    for (int j = 0; j < 3; ++j) {
      c[j] = load(poses.c[j], i, full, count);
      dc[j] = load(poses.dc[j], i, full, count);
    }
    for (int j = 0; j < 9; ++j) r[j] = load(poses.r[j], i, full, count);
    for (int j = 0; j < 4; ++j) {
      q[j] = load(poses.q[j], i, full, count);
      dq[j] = load(poses.dq[j], i, full, count);
    }
    p[0] = load(x, i, full, count);
    p[1] = load(y, i, full, count);
    p[2] = load(z, i, full, count);
    const line_scan::LineProjectionOf<Lane> pr =
        line_scan::projectAlongLine(c, r, q, dc, dq, p, viewSide, focalScale);
    for (int j = 0; j < 2; ++j) {
      store(pr.p[j], out.p[j], i, full, count);
      store(pr.dp[j], out.dp[j], i, full, count);
    }
    hn::Store(hn::IfThenElseZero(pr.seen.m[0], hn::Set(d, 1.0)), d, buffer);
    for (std::size_t k = 0; k < count; ++k) out.seen[i + k] = buffer[k] != 0.0;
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
