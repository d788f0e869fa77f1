// Every distortion model both ways as SIMD lanes: direction.h's removeLanes / applyLanes, the
// very templates the scalar face runs with T = double, instantiated on a Highway vector
// (lane_vector-inl.h). Iterative directions stop lane by lane (masks), each lane taking the
// steps the scalar face takes, so every target gives the scalar face's bits and statuses.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/distortion_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/distortion/direction.h>
#include <swath/distortion_models.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <variant>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// Vectors per lane value for model M (lane_vector-inl.h): four, so that the long dependency
/// chains (a square root, a division, a Newton step and the residual, one after the other)
/// of four vectors overlap. Measured (session 10, AVX2, thread CPU time of the batch call,
/// 1e6 points, load 2 to 4): three against two, 5 % to 14 % faster on every iterative
/// direction; four against three, 3 % to 8 % faster again on the radial inverses once their
/// first Newton step lost its bracket (fewer live values), 5 % on KAGUYALISM, the same on
/// TRANSVERSE and LUNARORBITER and on the closed forms (which wait on memory).
template <class M>
inline constexpr int kVectorsFor = 4;

/// The model M one way over n points: whole lane values, then the last partial one padded with
/// copies of its last point.
template <class M, bool kRemove>
HWY_FLATTEN void RunModel(const typename M::Params& p, const double* HWY_RESTRICT inX,
                          const double* HWY_RESTRICT inY, double* outX, double* outY,
                          PointStatus* HWY_RESTRICT status, std::size_t n,
                          const distortion::SolveOptions& options) {
  constexpr int N = kVectorsFor<M>;
  using LaneVector = LaneVectorOf<N>;
  const std::size_t lanes = laneCount<N>();
  constexpr std::size_t kBuffer = N * HWY_MAX_BYTES / sizeof(double);  // N widest vectors
  HWY_ALIGN double codes[kBuffer];
  // The model's shortcut (direction.h) with its limits found once for the batch: a settled
  // vector is stored as it is, every lane ok; the others run the full direction.
  const auto limits = distortion::shortcutLimits<M, kRemove>(p, options);
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const LaneVector x = loadLanesCount<N>(inX + i, count);
    const LaneVector y = loadLanesCount<N>(inY + i, count);
    distortion::Solution<LaneVector> s;
    if (distortion::settledLanes<M, kRemove>(p, limits, x, y, s)) {
      storeLanesCount(s.x, outX + i, count);
      storeLanesCount(s.y, outY + i, count);
      MarkOk(status + i, count, lanes);
      continue;
    }
    if constexpr (kRemove) {
      s = distortion::removeInFull<M>(p, x, y, options);
    } else {
      s = distortion::applyInFull<M>(p, x, y, options);
    }
    storeLanesCount(s.x, outX + i, count);
    storeLanesCount(s.y, outY + i, count);
    if (allOf(s.status == static_cast<double>(PointStatus::ok))) {
      MarkOk(status + i, count, lanes);
      static_assert(static_cast<int>(PointStatus::ok) == 0);
    } else {
      storeLanes(s.status, codes);
      for (std::size_t k = 0; k < count; ++k) {
        status[i + k] = static_cast<PointStatus>(static_cast<int>(codes[k]));
      }
    }
  }
}

template <bool kRemove, class... Models>
void RunAnyModel(ModelList<Models...>, const DistortionModel& model, const double* inX,
                 const double* inY, double* outX, double* outY, PointStatus* status,
                 std::size_t n, const distortion::SolveOptions& options) {
  const auto& bound = model.bound();
  (void)((std::holds_alternative<BoundDistortion<Models>>(bound)
              ? (RunModel<Models, kRemove>(std::get<BoundDistortion<Models>>(bound).params, inX,
                                           inY, outX, outY, status, n, options),
                 true)
              : false) ||
         ...);
}

void RemoveDistortion(const DistortionModel& model, const double* inX, const double* inY,
                      double* outX, double* outY, PointStatus* status, std::size_t n,
                      const distortion::SolveOptions& options) {
  RunAnyModel<true>(DistortionModels{}, model, inX, inY, outX, outY, status, n, options);
}

void ApplyDistortion(const DistortionModel& model, const double* inX, const double* inY,
                     double* outX, double* outY, PointStatus* status, std::size_t n,
                     const distortion::SolveOptions& options) {
  RunAnyModel<false>(DistortionModels{}, model, inX, inY, outX, outY, status, n, options);
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(RemoveDistortion);
HWY_EXPORT(ApplyDistortion);

void removeDistortion(const DistortionModel& model, const double* inX, const double* inY,
                      double* outX, double* outY, PointStatus* status, std::size_t n,
                      const distortion::SolveOptions& options) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(RemoveDistortion)(model, inX, inY, outX, outY, status, n, options);
}

void applyDistortion(const DistortionModel& model, const double* inX, const double* inY,
                     double* outX, double* outY, PointStatus* status, std::size_t n,
                     const distortion::SolveOptions& options) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(ApplyDistortion)(model, inX, inY, outX, outY, status, n, options);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
