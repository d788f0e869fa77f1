// The line scanner's detector curve (detector_curve.h) as SIMD lanes across samples: the very
// template detectorCurveOf the one-point face runs with T = double, on a Highway vector
// (lane_vector-inl.h), the model chosen once per call. No FMA (as every lane file): every
// target gives the one-point bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/detector_curve_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/detector_curve.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

template <class M>
HWY_FLATTEN void CurvesOf(const typename M::Params& params, const FocalPlaneAffine& a,
                          const double* HWY_RESTRICT s, double* const out[4], std::size_t n) {
  constexpr int N = 2;
  using Lane = LaneVectorOf<N>;
  const std::size_t lanes = laneCount<N>();
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const line_scan::DetectorCurveOf<Lane> c =
        line_scan::detectorCurveOf<M>(params, a, loadLanesCount<N>(s + i, count));
    const Lane* const values[4] = {&c.u[0], &c.u[1], &c.du[0], &c.du[1]};
    for (int j = 0; j < 4; ++j) storeLanesCount(*values[j], out[j] + i, count);
  }
}

void DetectorCurves(const DistortionModel& model, const FocalPlaneAffine& a,
                    const double* HWY_RESTRICT s, double* ux, double* uy, double* dux,
                    double* duy, std::size_t n) {
  double* const out[4] = {ux, uy, dux, duy};
  model.visit([&](const auto& bound) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
      CurvesOf<M>(bound.params, a, s, out, n);
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(DetectorCurves);

void detectorCurves(const DistortionModel& model, const FocalPlaneAffine& a, const double* s,
                    double* ux, double* uy, double* dux, double* duy, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(DetectorCurves)(model, a, s, ux, uy, dux, duy, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
