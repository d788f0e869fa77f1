#include <swath/ellipsoid.h>
#include <swath/utilities.h>

namespace swath {

double computeEllipsoidElevation(double x, double y, double z, double semiMajor, double semiMinor,
                                 double desired_precision, double* achieved_precision) {
  const EllipsoidHeight h = geodeticHeight(x, y, z, semiMajor, semiMinor, desired_precision);
  if (achieved_precision != nullptr) *achieved_precision = h.achievedPrecisionM;
  return h.heightM;
}

}  // namespace swath
