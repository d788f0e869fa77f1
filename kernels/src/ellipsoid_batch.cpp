#include <swath/batch_status.h>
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
                                  std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkAxes(e, "ellipsoidHeightBatch");
  const bool writeAchieved = !achievedPrecisionM.empty();
  checkBatchSizes("ellipsoidHeightBatch", n, points,
                  XyViewT<double>{heightsM, writeAchieved ? achievedPrecisionM : heightsM});
  for (std::size_t i = 0; i < n; ++i) {
    const EllipsoidHeight h = geodeticHeight(points.x[i], points.y[i], points.z[i], e.semiMajorM,
                                             e.semiMinorM, desiredPrecisionM);
    heightsM[i] = h.heightM;
    if (writeAchieved) achievedPrecisionM[i] = h.achievedPrecisionM;
    status[i] = h.status;
  }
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
  for (std::size_t i = 0; i < n; ++i) {
    const double lat = latitudesRad[i], lon = longitudesRad[i], h = heightsM[i];
    const EcefVector p = bodyFromGeodetic(lat, lon, h, e.semiMajorM, e.semiMinorM);
    points.x[i] = p.x;
    points.y[i] = p.y;
    points.z[i] = p.z;
    status[i] = closedFormStatus(finite3(lat, lon, h), finite3(p.x, p.y, p.z));
  }
  return BatchSummary::of(status);
}

}  // namespace swath
