#pragma once
/// Polynomials with coefficients lowest power first (coeffs[i] multiplies x^i), their
/// derivative, and Newton's method on them: the per-point formulas behind the seed's
/// evaluatePolynomial, evaluatePolynomialDerivative and polynomialRoot.

#include <swath/point_status.h>

#include <cmath>
#include <cstddef>
#include <span>

namespace swath {

/// sum_i coeffs[i] x^i by Horner's rule; the empty polynomial is 0 (the seed-compatible
/// functions reject it before calling this).
template <typename T>
inline T polynomialValue(std::span<const double> coeffs, T x) {
  T value = T(0);
  for (std::size_t i = coeffs.size(); i-- > 0;) value = value * x + T(coeffs[i]);
  return value;
}

/// sum_i i coeffs[i] x^(i-1) by Horner's rule; 0 for a constant or empty polynomial.
template <typename T>
inline T polynomialDerivativeValue(std::span<const double> coeffs, T x) {
  T value = T(0);
  for (std::size_t i = coeffs.size(); i-- > 1;) {
    value = value * x + T(static_cast<double>(i) * coeffs[i]);
  }
  return value;
}

/// The reference's floor on |p'(x)| below which a Newton step is refused. Kept absolute, as
/// in the reference, so that the same inputs throw.
inline constexpr double kPolynomialRootMinDerivative = 1e-15;

struct PolynomialRootResult {
  double root = 0.0;   ///< the last iterate
  double value = 0.0;  ///< p(root)
  int iterations = 0;  ///< Newton steps taken
  /// ok: |p(root)| < threshold; notConverged: maxIterations steps did not get there;
  /// singular: |p'| < kPolynomialRootMinDerivative at the last iterate, no step possible.
  PointStatus status = PointStatus::ok;
};

/// Newton's method on p from `guess`: x <- x - p(x) / p'(x) until |p(x)| < threshold, with at
/// most maxIterations steps (QUIRKS U9: the seed's count; the reference takes one more step,
/// even with maxIterations = 0). A NaN anywhere ends as notConverged.
inline PolynomialRootResult polynomialNewtonRoot(std::span<const double> coeffs, double guess,
                                                 double threshold, int maxIterations) {
  PolynomialRootResult r;
  r.root = guess;
  r.value = polynomialValue(coeffs, guess);
  for (;;) {
    if (std::abs(r.value) < threshold) {
      r.status = PointStatus::ok;
      return r;
    }
    if (r.iterations >= maxIterations) {
      r.status = PointStatus::notConverged;
      return r;
    }
    const double derivative = polynomialDerivativeValue(coeffs, r.root);
    if (std::abs(derivative) < kPolynomialRootMinDerivative) {
      r.status = PointStatus::singular;
      return r;
    }
    r.root -= r.value / derivative;
    r.value = polynomialValue(coeffs, r.root);
    ++r.iterations;
  }
}

}  // namespace swath
