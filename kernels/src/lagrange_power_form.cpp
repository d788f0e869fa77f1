#include "lagrange_power_form.h"

#include <cmath>

namespace swath {
namespace {

/// basis[n/2 - 1][m][j]: coefficient m of the Lagrange basis polynomial w_j of order n,
/// prod_{i != j} (tau - m_i) / prod_{i != j} (j - i), nodes m_i = i - n/2 + 1. The product's
/// coefficients are integers (exact), the quotient rounded once.
struct PowerBasis {
  double basis[4][kLagrangeMaxOrder][kLagrangeMaxOrder] = {};
};

constexpr PowerBasis makePowerBasis() {
  PowerBasis b;
  for (int half = 1; half <= kLagrangeMaxOrder / 2; ++half) {
    const int order = 2 * half;
    const int firstNode = 1 - half;
    for (int j = 0; j < order; ++j) {
      double product[kLagrangeMaxOrder] = {1.0};
      double denominator = 1.0;
      int degree = 0;
      for (int i = 0; i < order; ++i) {
        if (i == j) continue;
        const double node = firstNode + i;
        for (int m = degree + 1; m > 0; --m) product[m] = product[m - 1] - node * product[m];
        product[0] = -node * product[0];
        ++degree;
        denominator *= static_cast<double>(j - i);
      }
      for (int m = 0; m < order; ++m) b.basis[half - 1][m][j] = product[m] / denominator;
    }
  }
  return b;
}

constexpr PowerBasis kPowerBasis = makePowerBasis();

}  // namespace

bool lagrangePowerFormRows(int numTime, const double* values, int components, int index,
                           int orderLimit, double* rows) noexcept {
  // Beyond this a coefficient (up to 160 times the samples) could overflow where the
  // Lagrange form does not.
  constexpr double kLargestSample = 1e290;
  constexpr int kStride = static_cast<int>(kPowerFormRowStride);
  for (std::size_t k = 0; k < kPowerFormDoubles; ++k) rows[k] = 0.0;
  const int order = lagrangeOrderAt(numTime, index, orderLimit);
  const double* stencil = values + components * static_cast<long>(index - order / 2 + 1);
  for (int k = 0; k < components * order; ++k) {
    if (!(std::abs(stencil[k]) <= kLargestSample)) return false;
  }
  const auto& basis = kPowerBasis.basis[order / 2 - 1];
  // Samples outermost: independent sums (long double spills through memory at many cycles an
  // access: 1.4 us an interval; doubles 20 times less). Each c_m is within 8 eps sum_j |basis|
  // |sample| of the exact sum, so the polynomial within 1.5e-13 of the largest sample at
  // |tau| <= 1 (160 of the bound above), typically a few ulps.
  for (int j = 0; j < order; ++j) {
    for (int m = 0; m < order; ++m) {
      for (int c = 0; c < components; ++c) {
        rows[kStride * m + c] += basis[m][j] * stencil[components * j + c];
      }
    }
  }
  return true;
}

}  // namespace swath
