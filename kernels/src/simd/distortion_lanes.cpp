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

#include <cstring>
#include <variant>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// The model M one way over n points: whole vectors, then the last partial vector padded with
/// copies of its last point.
template <class M, bool kRemove>
HWY_FLATTEN void RunModel(const typename M::Params& p, const double* HWY_RESTRICT inX,
                          const double* HWY_RESTRICT inY, double* outX, double* outY,
                          PointStatus* HWY_RESTRICT status, std::size_t n,
                          const distortion::SolveOptions& options) {
  const LaneTag d;
  const std::size_t lanes = hn::Lanes(d);
  const auto ok = hn::Set(d, static_cast<double>(PointStatus::ok));
  HWY_ALIGN double codes[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const LaneVector x{full ? hn::LoadU(d, inX + i) : LoadPadded(d, inX + i, count)};
    const LaneVector y{full ? hn::LoadU(d, inY + i) : LoadPadded(d, inY + i, count)};
    distortion::Solution<LaneVector> s;
    if constexpr (kRemove) {
      s = distortion::removeLanes<M>(p, x, y, options);
    } else {
      s = distortion::applyLanes<M>(p, x, y, options);
    }
    if (full) {
      hn::StoreU(s.x.v, d, outX + i);
      hn::StoreU(s.y.v, d, outY + i);
    } else {
      StorePartial(d, s.x.v, outX + i, count);
      StorePartial(d, s.y.v, outY + i, count);
    }
    if (hn::AllTrue(d, hn::Eq(s.status.v, ok))) {
      std::memset(static_cast<void*>(status + i), 0, count * sizeof(PointStatus));
      static_assert(static_cast<int>(PointStatus::ok) == 0);
    } else {
      hn::Store(s.status.v, d, codes);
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
