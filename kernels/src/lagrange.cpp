#include <swath/error.h>
#include <swath/lagrange.h>
#include <swath/utilities.h>

#include <cmath>
#include <string>

namespace swath {

void lagrangeInterp(const int& numTime, const double* valueArray, const double& startTime,
                    const double& delTime, const double& time, const int& vectorLength,
                    const int& i_order, double* valueVector) {
  if (numTime < 2) {
    throw Error(Error::INDEX_OUT_OF_RANGE,
                "At least 2 points are required to perform Lagrange interpolation.",
                "lagrangeInterp");
  }
  // The reference reads uninitialised weights for odd orders and returns zeros for orders
  // <= 0 (QUIRKS U6); swath refuses orders that cannot interpolate at all.
  if (i_order < 2) {
    throw Error(Error::INVALID_USE,
                "The interpolation order must be at least 2, got " + std::to_string(i_order) +
                    ".",
                "lagrangeInterp");
  }
  if (!std::isfinite(delTime) || delTime == 0.0) {
    throw Error(Error::INVALID_USE, "The time step must be finite and non-zero.",
                "lagrangeInterp");
  }
  if (vectorLength < 1) {
    throw Error(Error::INVALID_USE,
                "The vector length must be at least 1, got " + std::to_string(vectorLength) +
                    ".",
                "lagrangeInterp");
  }
  lagrangeInterpPoint(numTime, valueArray, startTime, delTime, time, vectorLength,
                      lagrangeOrderLimit(i_order), valueVector);
}

}  // namespace swath
