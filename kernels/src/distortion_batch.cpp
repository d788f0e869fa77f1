#include <swath/distortion/direction.h>
#include <swath/distortion_batch.h>
#include <swath/error.h>

#include "simd/lanes.h"

#include <string>
#include <type_traits>

namespace swath {
namespace {

enum class Way { remove, apply };

// [[gnu::flatten]]: inline the whole computation (model, solver) into the one-point kernel.
template <Way way>
[[gnu::flatten]] DistortionPoint onePoint(const DistortionModel& model, double x, double y,
                                          const SolveOptions& options) {
  return model.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    distortion::Solution<double> s;
    if constexpr (way == Way::remove) {
      s = distortion::removeLanes<Model>(bound.params, x, y, options);
    } else {
      s = distortion::applyLanes<Model>(bound.params, x, y, options);
    }
    return DistortionPoint{s.x, s.y, static_cast<PointStatus>(static_cast<int>(s.status)),
                           static_cast<int>(s.iterations), s.residual};
  });
}

void checkViews(XyIn in, XyOut out, std::span<PointStatus> status, const char* function) {
  if (!in.sizesAgree() || !out.sizesAgree() || out.size() != in.size() ||
      status.size() != in.size()) {
    throw Error(Error::INVALID_USE,
                "Batch views must have one length: input x " + std::to_string(in.x.size()) +
                    ", y " + std::to_string(in.y.size()) + "; output x " +
                    std::to_string(out.x.size()) + ", y " + std::to_string(out.y.size()) +
                    "; status " + std::to_string(status.size()),
                function);
  }
}

}  // namespace

DistortionPoint removeDistortionPoint(const DistortionModel& model, double dx, double dy,
                                      const SolveOptions& options) {
  return onePoint<Way::remove>(model, dx, dy, options);
}

DistortionPoint applyDistortionPoint(const DistortionModel& model, double ux, double uy,
                                     const SolveOptions& options) {
  return onePoint<Way::apply>(model, ux, uy, options);
}

// The batch runs as SIMD lanes (simd/distortion_lanes.cpp), the same templates on vectors.

BatchSummary removeDistortionBatch(const DistortionModel& model, XyIn distorted,
                                   XyOut undistorted, std::span<PointStatus> status,
                                   const SolveOptions& options) {
  checkViews(distorted, undistorted, status, "removeDistortionBatch");
  simd::removeDistortion(model, distorted.x.data(), distorted.y.data(), undistorted.x.data(),
                         undistorted.y.data(), status.data(), status.size(), options);
  return BatchSummary::of(status);
}

BatchSummary applyDistortionBatch(const DistortionModel& model, XyIn undistorted,
                                  XyOut distorted, std::span<PointStatus> status,
                                  const SolveOptions& options) {
  checkViews(undistorted, distorted, status, "applyDistortionBatch");
  simd::applyDistortion(model, undistorted.x.data(), undistorted.y.data(), distorted.x.data(),
                        distorted.y.data(), status.data(), status.size(), options);
  return BatchSummary::of(status);
}

}  // namespace swath
