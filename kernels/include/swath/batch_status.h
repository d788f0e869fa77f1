#pragma once
/// How the closed-form batch kernels give a status to each point without a branch in their
/// loop: a finite result is ok; otherwise the input was not finite (invalidInput) or the
/// parameters leave the result undefined (outOfDomain).

#include <swath/point_status.h>

#include <cmath>

namespace swath {

inline PointStatus closedFormStatus(bool inputFinite, bool outputFinite) {
  return outputFinite ? PointStatus::ok
                      : (inputFinite ? PointStatus::outOfDomain : PointStatus::invalidInput);
}

inline bool finite2(double a, double b) { return std::isfinite(a) && std::isfinite(b); }
inline bool finite3(double a, double b, double c) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}

}  // namespace swath
