#include <swath/brent_root.h>
#include <swath/utilities.h>

#include <stdexcept>

namespace swath {

double brentRoot(double lowerBound, double upperBound, std::function<double(double)> func,
                 double epsilon) {
  const RootResult r = brentSolve(lowerBound, upperBound, func, epsilon);
  if (r.status == PointStatus::outOfDomain) {
    throw std::invalid_argument(
        "Function values at the boundaries have the same sign [brentRoot].");
  }
  if (r.status == PointStatus::invalidInput && r.evaluations <= 2) {
    throw std::invalid_argument(
        "The bounds must be finite and the function defined (not NaN) at both [brentRoot].");
  }
  // Not converged within the iteration limit: the best point, as the seed never throws for it.
  // NaN from the function inside the bracket: NaN.
  return r.root;
}

}  // namespace swath
