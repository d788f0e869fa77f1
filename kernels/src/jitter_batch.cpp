#include <swath/batch_status.h>
#include <swath/jitter_batch.h>

#include "simd/lanes.h"

#include <cstdint>
#include <limits>

namespace swath {
namespace {

/// The lanes index lines with 32-bit integers: images of fewer than 2^31 lines (all of them).
bool simdLanesTake(const JitterParams& params) {
  return !params.lineTimes.empty() &&
         params.lineTimes.size() <=
             static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
}

}  // namespace

BatchSummary removeJitterBatch(const JitterParams& params, LineSampleIn jittered,
                               LineSampleOut dejittered, std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("removeJitterBatch", n, jittered, dejittered);
  if (simdLanesTake(params)) {  // SIMD lanes (simd/jitter_lanes.cpp)
    simd::removeJitter(params, jittered.line.data(), jittered.sample.data(),
                       dejittered.line.data(), dejittered.sample.data(), status.data(), n);
    return BatchSummary::of(status);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double l = jittered.line[i], s = jittered.sample[i];
    double dl, ds;
    removeJitterPoint(params, l, s, dl, ds);
    dejittered.line[i] = dl;
    dejittered.sample[i] = ds;
    status[i] = closedFormStatus(finite2(l, s), finite2(dl, ds));
  }
  return BatchSummary::of(status);
}

BatchSummary addJitterBatch(const JitterParams& params, LineSampleIn image, double tolerance,
                            int maxIts, LineSampleOut jittered, std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("addJitterBatch", n, image, jittered);
  if (simdLanesTake(params)) {  // SIMD lanes, a convergence mask per vector
    simd::addJitter(params, image.line.data(), image.sample.data(), tolerance, maxIts,
                    jittered.line.data(), jittered.sample.data(), status.data(), n);
    return BatchSummary::of(status);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double l = image.line[i], s = image.sample[i];
    double jl, js;
    const bool converged = addJitterPoint(params, l, s, tolerance, maxIts, jl, js);
    jittered.line[i] = jl;
    jittered.sample[i] = js;
    status[i] = !finite2(l, s)    ? PointStatus::invalidInput
                : converged       ? PointStatus::ok
                                  : PointStatus::notConverged;
  }
  return BatchSummary::of(status);
}

}  // namespace swath
