#pragma once
/// One interval's Lagrange polynomial (lagrange.h) rewritten in powers of tau, for the batch
/// face: p(tau) = sum_m c_m tau^m, so that a point costs a short polynomial (Estrin's scheme)
/// instead of the weights' products and a weighted sum. The same polynomial as the Lagrange
/// form, in another basis: values agree to rounding (a few ulps of the samples' magnitude),
/// not bit for bit. The coefficients are sums of the samples times the basis polynomials'
/// coefficients (exact integers over exact denominators, rounded once).

#include <swath/lagrange.h>

namespace swath {

/// Doubles per interval: c_0 ... c_7, each (x, y, z); those beyond the interval's order zero.
inline constexpr int kLagrangePowerFormSize = 3 * kLagrangeMaxOrder;

/// The power form of interval `index` (0 <= index <= numTime - 2) of numTime samples of three
/// values (time-major), at the order lagrangeOrderAt gives, into form[0 .. 24): c_m's
/// component c at form[3 m + c]. Returns false, leaving `form` zero, when a sample of its
/// stencil is not finite or above 1e290 in magnitude: there the Lagrange form's overflows and
/// NaNs are the answer, which the caller computes instead. Where it returns true, the
/// polynomial is finite for |tau| <= 1: the |c_m| sum to at most 160 times the largest
/// sample (a basis polynomial's coefficients sum to at most prod_{i != j} (1 + |m_i|) over
/// its denominator, 2880 / 144 at order 8).
bool lagrangePowerForm(int numTime, const double* values, int index, int orderLimit,
                       double* form) noexcept;

}  // namespace swath
