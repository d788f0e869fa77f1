#include "simd/lanes.h"

#include <swath/detector_curve.h>
#include <swath/error.h>

namespace swath::line_scan {

void detectorCurvesBatch(const DistortionModel& model, const FocalPlaneAffine& a,
                         const double* s, double* ux, double* uy, double* dux, double* duy,
                         std::size_t n) {
  const bool removeClosed = model.visit([](const auto& bound) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    return M::kClosedForm == distortion::ClosedForm::remove;
  });
  if (!removeClosed) {
    throw Error(Error::INVALID_USE,
                "detectorCurvesBatch: the distortion model's removal is not closed form",
                "detectorCurvesBatch");
  }
  simd::detectorCurves(model, a, s, ux, uy, dux, duy, n);
}

}  // namespace swath::line_scan
