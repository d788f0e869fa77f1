#include <swath/batch_status.h>
#include <swath/lagrange.h>
#include <swath/lagrange_batch.h>
#include <swath/rotation_matrix.h>

#include "simd/lanes.h"

#include <cmath>
#include <string>

namespace swath {
namespace {

/// The checks lagrangeInterp makes, once per batch; returns the order limit.
int checkSamples(const EquallySpacedSamples& s, int components, int order, const char* function) {
  if (s.count < 2) {
    throw Error(Error::INDEX_OUT_OF_RANGE, "At least 2 points are required to perform Lagrange interpolation.",
                function);
  }
  if (s.components != components ||
      s.values.size() != static_cast<std::size_t>(s.count) * static_cast<std::size_t>(components)) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": expected " + std::to_string(s.count) + " samples of " +
                    std::to_string(components) + " values, got " + std::to_string(s.values.size()) +
                    " values",
                function);
  }
  if (!std::isfinite(s.delTime) || s.delTime == 0.0 || !std::isfinite(s.startTime)) {
    throw Error(Error::INVALID_USE, std::string(function) + ": the sample spacing must be finite and non-zero",
                function);
  }
  if (order < 2) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": the interpolation order must be at least 2, got " +
                    std::to_string(order),
                function);
  }
  return lagrangeOrderLimit(order);
}

}  // namespace

BatchSummary lagrangeInterpBatch(const EquallySpacedSamples& samples, std::span<const double> times,
                                 int order, XyzOut out, std::span<PointStatus> status) {
  const int limit = checkSamples(samples, 3, order, "lagrangeInterpBatch");
  const std::size_t n = status.size();
  checkBatchSizes("lagrangeInterpBatch", n, out, XyViewT<const double>{times, times});
  // SIMD lanes (simd/lagrange_lanes.cpp): the scalar face's polynomial in powers of tau, to
  // 1e-12 relative; its bits outside the data.
  simd::lagrangeInterp3({samples.count, samples.values.data(), samples.startTime,
                         samples.delTime, limit},
                        times.data(), out.x.data(), out.y.data(), out.z.data(), status.data(), n);
  return BatchSummary::of(status);
}

BatchSummary interpolateQuaternionsBatch(const EquallySpacedSamples& samples,
                                         std::span<const double> times, int order, QuatXyzwOut out,
                                         std::span<PointStatus> status) {
  const int limit = checkSamples(samples, 4, order, "interpolateQuaternionsBatch");
  const std::size_t n = status.size();
  checkBatchSizes("interpolateQuaternionsBatch", n, out, XyViewT<const double>{times, times});
  const double* values = samples.values.data();
  for (std::size_t i = 0; i < n; ++i) {
    double q[4];
    lagrangeInterpPoint(samples.count, values, samples.startTime, samples.delTime, times[i], 4,
                        limit, q);
    const bool unit = normalizeQuatXyzw(q);
    out.x[i] = q[0];
    out.y[i] = q[1];
    out.z[i] = q[2];
    out.w[i] = q[3];
    status[i] = !std::isfinite(times[i]) ? PointStatus::invalidInput
                : unit                  ? PointStatus::ok
                                        : PointStatus::outOfDomain;
  }
  return BatchSummary::of(status);
}

}  // namespace swath
