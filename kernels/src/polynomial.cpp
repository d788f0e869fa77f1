#include <swath/polynomial.h>
#include <swath/utilities.h>

#include <stdexcept>
#include <string>

namespace swath {

namespace {

void requireCoefficients(const std::vector<double>& coeffs) {
  if (coeffs.empty()) throw std::invalid_argument("Polynomial coeffs must be non-empty.");
}

}  // namespace

double evaluatePolynomial(const std::vector<double>& coeffs, double x) {
  requireCoefficients(coeffs);
  return polynomialValue<double>(coeffs, x);
}

double evaluatePolynomialDerivative(const std::vector<double>& coeffs, double x) {
  requireCoefficients(coeffs);
  return polynomialDerivativeValue<double>(coeffs, x);
}

double polynomialRoot(const std::vector<double>& coeffs, double guess, double threshold,
                      int maxIterations) {
  requireCoefficients(coeffs);
  const PolynomialRootResult r = polynomialNewtonRoot(coeffs, guess, threshold, maxIterations);
  switch (r.status) {
    case PointStatus::ok:
      return r.root;
    case PointStatus::singular:
      // The reference quotes the original guess, not the iterate where the slope vanished.
      throw std::invalid_argument("Derivative at guess (" + std::to_string(guess) +
                                  ") is too close to 0.");
    default:
      throw std::invalid_argument("Root finder did not converge after " +
                                  std::to_string(maxIterations) + " iterations");
  }
}

}  // namespace swath
