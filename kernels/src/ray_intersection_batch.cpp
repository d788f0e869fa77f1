#include "simd/lanes.h"

#include <swath/error.h>
#include <swath/ray_intersection_batch.h>

#include <cmath>
#include <string>

namespace swath {

namespace {

void checkHeightsAndPrecision(const char* function, std::size_t n,
                              std::span<const double> heightsM, std::span<double> precisionM) {
  if ((heightsM.size() != 1 && heightsM.size() != n) ||
      (!precisionM.empty() && precisionM.size() != n)) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": heights must hold 1 or " + std::to_string(n) +
                    " values and precision 0 or " + std::to_string(n) + " (got " +
                    std::to_string(heightsM.size()) + ", " +
                    std::to_string(precisionM.size()) + ")",
                function);
  }
}

}  // namespace

BatchSummary intersectAtHeightBatch(const RaySurface& surface, const double c[3],
                                    XyzIn directions, std::span<const double> heightsM,
                                    XyzOut points, std::span<double> precisionM,
                                    std::span<PointStatus> status) {
  constexpr const char* kFunction = "intersectAtHeightBatch";
  const std::size_t n = status.size();
  checkBatchSizes(kFunction, n, directions, points);
  checkHeightsAndPrecision(kFunction, n, heightsM, precisionM);
  if (n == 0) return BatchSummary::of(status);
  const bool oneHeight = heightsM.size() == 1;
  const InflatedSurface common = inflatedSurface(surface, heightsM[0]);
  if (oneHeight && common.exact && common.valid) {
    simd::intersectExactHeight(surface, common, c, directions.x.data(), directions.y.data(),
                               directions.z.data(), points.x.data(), points.y.data(),
                               points.z.data(), precisionM.empty() ? nullptr : precisionM.data(),
                               status.data(), n);
    return BatchSummary::of(status);
  }
  if (oneHeight && !common.exact && std::isfinite(common.heightM)) {
    simd::intersectAlongRays(surface, common, c, directions.x.data(), directions.y.data(),
                             directions.z.data(), points.x.data(), points.y.data(),
                             points.z.data(), precisionM.empty() ? nullptr : precisionM.data(),
                             status.data(), n);
    return BatchSummary::of(status);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double d[3] = {directions.x[i], directions.y[i], directions.z[i]};
    const RayHit hit = intersectAtHeight(
        surface, oneHeight ? common : inflatedSurface(surface, heightsM[i]), c, d);
    points.x[i] = hit.x;
    points.y[i] = hit.y;
    points.z[i] = hit.z;
    if (!precisionM.empty()) precisionM[i] = hit.achievedPrecisionM;
    status[i] = hit.status;
  }
  return BatchSummary::of(status);
}

BatchSummary intersectLinesAtHeightBatch(const RaySurface& surface, XyzIn origins,
                                         XyzIn directions, std::span<const double> heightsM,
                                         XyzOut points, std::span<double> precisionM,
                                         std::span<PointStatus> status) {
  constexpr const char* kFunction = "intersectLinesAtHeightBatch";
  const std::size_t n = status.size();
  checkBatchSizes(kFunction, n, origins, directions);
  checkBatchSizes(kFunction, n, directions, points);
  checkHeightsAndPrecision(kFunction, n, heightsM, precisionM);
  if (n == 0) return BatchSummary::of(status);
  const bool oneHeight = heightsM.size() == 1;
  const InflatedSurface common = inflatedSurface(surface, heightsM[0]);
  if (oneHeight && common.exact && common.valid) {
    simd::intersectLinesExactHeight(
        surface, common, origins.x.data(), origins.y.data(), origins.z.data(),
        directions.x.data(), directions.y.data(), directions.z.data(), points.x.data(),
        points.y.data(), points.z.data(), precisionM.empty() ? nullptr : precisionM.data(),
        status.data(), n);
    return BatchSummary::of(status);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const InflatedSurface inflated = oneHeight ? common : inflatedSurface(surface, heightsM[i]);
    const double c[3] = {origins.x[i], origins.y[i], origins.z[i]};
    const double d[3] = {directions.x[i], directions.y[i], directions.z[i]};
    RaySurface placed = surface;
    placeSensor(placed, c, !inflated.exact);
    const RayHit hit = intersectLineAtHeight(placed, inflated, c, d);
    points.x[i] = hit.x;
    points.y[i] = hit.y;
    points.z[i] = hit.z;
    if (!precisionM.empty()) precisionM[i] = hit.achievedPrecisionM;
    status[i] = hit.status;
  }
  return BatchSummary::of(status);
}

}  // namespace swath
