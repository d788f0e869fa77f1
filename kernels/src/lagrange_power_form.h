#pragma once
/// One interval's Lagrange polynomial (lagrange.h) rewritten in powers of tau, for the batch
/// face: p(tau) = sum_m c_m tau^m, so that a point costs a short polynomial (Estrin's scheme)
/// instead of the weights' products and a weighted sum. The same polynomial as the Lagrange
/// form, in another basis: values agree to rounding (a few ulps of the samples' magnitude),
/// not bit for bit. The coefficients are sums of the samples times the basis polynomials'
/// coefficients (exact integers over exact denominators, rounded once).

#include <swath/power_form_table.h>

namespace swath {

/// The power form of interval `index` (0 <= index <= numTime - 2) of numTime samples of
/// `components` (3 or 4) values (time-major), at the order lagrangeOrderAt gives, as rows of
/// four (power_form_table.h): c_m's component c at rows[4 m + c], every other of the 32
/// doubles zero. Returns false, leaving `rows` zero, when a sample of its stencil is not
/// finite or above 1e290 in magnitude: there the Lagrange form's overflows and NaNs are the
/// answer, which the caller computes instead. Where it returns true, the polynomial is finite
/// for |tau| <= 1: the |c_m| sum to at most 160 times the largest sample (a basis polynomial's
/// coefficients sum to at most prod_{i != j} (1 + |m_i|) over its denominator, 2880 / 144 at
/// order 8).
bool lagrangePowerFormRows(int numTime, const double* values, int components, int index,
                           int orderLimit, double* rows) noexcept;

}  // namespace swath
