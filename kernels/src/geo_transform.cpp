#include <swath/error.h>
#include <swath/geo_transform.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <string>

namespace swath {

namespace {

GeoTransform checkedGeoTransform(const std::vector<double>& geoTransform,
                                 const std::string& function) {
  if (geoTransform.size() != 6) {
    throw Error(Error::INVALID_USE,
                "A GDAL geotransform has 6 terms, got " + std::to_string(geoTransform.size()) +
                    ".",
                function);
  }
  return GeoTransform::fromGdal(std::span<const double, 6>(geoTransform.data(), 6));
}

}  // namespace

GeoTransformInverse invertGeoTransform(const GeoTransform& gt) {
  const double terms[6] = {gt.originX,     gt.pixelWidth,     gt.rowRotation,
                           gt.originY,     gt.columnRotation, gt.pixelHeight};
  for (double t : terms) {
    if (!std::isfinite(t)) {
      throw Error(Error::ILLEGAL_MATH_OPERATION,
                  "The geotransform has a term that is not finite; it cannot be inverted.",
                  "invertGeoTransform");
    }
  }
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double det = gt.pixelWidth * gt.pixelHeight - gt.rowRotation * gt.columnRotation;
  const double bound = 4.0 * kEps *
                       (std::abs(gt.pixelWidth * gt.pixelHeight) +
                        std::abs(gt.rowRotation * gt.columnRotation));
  if (!(std::abs(det) > bound)) {
    throw Error(Error::ILLEGAL_MATH_OPERATION,
                "The geotransform is singular (gt[1]*gt[5] - gt[2]*gt[4] is zero to rounding): "
                "map coordinates have no pixel.",
                "invertGeoTransform");
  }
  GeoTransformInverse inv;
  inv.originX = gt.originX;
  inv.originY = gt.originY;
  if (gt.rowRotation == 0.0 && gt.columnRotation == 0.0) {
    inv.sampleFromX = 1.0 / gt.pixelWidth;
    inv.sampleFromY = 0.0;
    inv.lineFromX = 0.0;
    inv.lineFromY = 1.0 / gt.pixelHeight;
  } else {
    inv.sampleFromX = gt.pixelHeight / det;
    inv.sampleFromY = -gt.rowRotation / det;
    inv.lineFromX = -gt.columnRotation / det;
    inv.lineFromY = gt.pixelWidth / det;
  }
  return inv;
}

std::vector<double> pixelToMeter(double line, double sample,
                                 const std::vector<double>& geoTransform) {
  const GeoTransform gt = checkedGeoTransform(geoTransform, "pixelToMeter");
  double x = 0.0, y = 0.0;
  mapFromPixel(gt, line, sample, x, y);
  // QUIRKS U14: y first, as the reference.
  return {y, x};
}

std::vector<double> meterToPixel(double meter_x, double meter_y,
                                 const std::vector<double>& geoTransform) {
  const GeoTransformInverse inv =
      invertGeoTransform(checkedGeoTransform(geoTransform, "meterToPixel"));
  double line = 0.0, sample = 0.0;
  pixelFromMap(inv, meter_x, meter_y, line, sample);
  return {line, sample};
}

}  // namespace swath
