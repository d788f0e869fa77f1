#include "simd/lanes.h"

#include <swath/error.h>
#include <swath/ellipsoid.h>
#include <swath/ellipsoid_batch.h>

#include <cmath>
#include <string>

namespace swath {
namespace {

// Checked once per batch: with bad axes no point has a height.
void checkAxes(const Ellipsoid& e, const char* function) {
  if (!(e.semiMajorM > 0.0 && e.semiMinorM > 0.0 && std::isfinite(e.semiMajorM) &&
        std::isfinite(e.semiMinorM))) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": the semi-axes must be positive and finite, got " +
                    std::to_string(e.semiMajorM) + " and " + std::to_string(e.semiMinorM),
                function);
  }
}

}  // namespace

BatchSummary ellipsoidHeightBatch(const Ellipsoid& e, XyzIn points, double desiredPrecisionM,
                                  std::span<double> heightsM, std::span<double> achievedPrecisionM,
                                  std::span<PointStatus> status, int maxIterations) {
  const std::size_t n = status.size();
  checkAxes(e, "ellipsoidHeightBatch");
  const bool writeAchieved = !achievedPrecisionM.empty();
  checkBatchSizes("ellipsoidHeightBatch", n, points,
                  XyViewT<double>{heightsM, writeAchieved ? achievedPrecisionM : heightsM});
  simd::ellipsoidHeights(e.semiMajorM, e.semiMinorM, desiredPrecisionM, maxIterations,
                         points.x.data(), points.y.data(), points.z.data(), heightsM.data(),
                         writeAchieved ? achievedPrecisionM.data() : nullptr, status.data(), n);
  return BatchSummary::of(status);
}

BatchSummary bodyFromGeodeticBatch(const Ellipsoid& e, std::span<const double> latitudesRad,
                                   std::span<const double> longitudesRad,
                                   std::span<const double> heightsM, XyzOut points,
                                   std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("bodyFromGeodeticBatch", n, points,
                  XyzViewT<const double>{latitudesRad, longitudesRad, heightsM});
  checkAxes(e, "bodyFromGeodeticBatch");
  simd::bodyFromGeodetic(e.semiMajorM, e.semiMinorM, latitudesRad.data(), longitudesRad.data(),
                         heightsM.data(), points.x.data(), points.y.data(), points.z.data(),
                         status.data(), n);
  return BatchSummary::of(status);
}

}  // namespace swath
