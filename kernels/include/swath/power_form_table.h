#pragma once
/// Every interval's Lagrange polynomial (lagrange.h's rule: order 8, lower near the ends) of
/// equally spaced samples of three or four values, rewritten in powers of tau, laid out for the
/// SIMD lanes: interval k's coefficient c_m as one row of four doubles (a three-valued sample's
/// fourth zero) at at(k) + 4 m, m < 8 (zero beyond the interval's order), each interval's rows
/// 64-byte aligned so that an interval fills four cache lines and no row spans two. The same
/// polynomial as the Lagrange form in another basis: its values agree to rounding, a few ulps
/// of the samples' magnitude, not bit for bit (kernels/src/lagrange_power_form.h gives the bound).

#include <swath/lagrange.h>

#include <cstddef>
#include <vector>

namespace swath {

inline constexpr std::size_t kPowerFormRowStride = 4;
/// Doubles per interval in the table.
inline constexpr std::size_t kPowerFormDoubles = kPowerFormRowStride * kLagrangeMaxOrder;

/// The power forms of intervals [first, first + count) of numTime samples of `components`
/// (3 or 4) values each, time-major, at lagrangeOrderAt(numTime, interval, orderLimit).
class PowerFormTable {
 public:
  PowerFormTable() = default;
  PowerFormTable(int numTime, const double* values, int components, int orderLimit, int first,
                 int count);
  // Moved, never copied: a copy's storage could lose the rows' alignment.
  PowerFormTable(PowerFormTable&&) noexcept = default;
  PowerFormTable& operator=(PowerFormTable&&) noexcept = default;
  PowerFormTable(const PowerFormTable&) = delete;
  PowerFormTable& operator=(const PowerFormTable&) = delete;

  /// Interval `index`'s rows (first <= index < first + count), or nullptr where a sample of
  /// its stencil is not finite or too large for the power form: there the Lagrange form's
  /// overflows and NaNs are the answer.
  const double* at(int index) const {
    const auto k = static_cast<std::size_t>(index - first_);
    return usable_[k] ? data() + k * kPowerFormDoubles : nullptr;
  }
  /// Every interval of the samples, each usable: a time inside the data finds its rows at
  /// data() + kPowerFormDoubles * interval, and their value is finite for 0 <= tau <= 1.
  bool wholeAndUsable() const { return wholeAndUsable_; }
  /// The first interval's rows; nullptr for an empty table.
  const double* data() const { return storage_.empty() ? nullptr : storage_.data() + offset_; }

 private:
  std::vector<double> storage_;
  std::size_t offset_ = 0;  // of the first 64-byte boundary in storage_
  std::vector<char> usable_;
  int first_ = 0;
  bool wholeAndUsable_ = false;
};

/// The interval's polynomial at tau (`rows` from a PowerFormTable), each of the four columns by
/// Estrin's scheme: pairs c_2q + c_2q+1 tau, then tau^2 and tau^4, all eight coefficients
/// (zeros add exactly). The SIMD lanes evaluate it in this order, so they give its bits.
inline void evaluatePowerForm(const double* rows, double tau, double out[4]) {
  const double tau2 = tau * tau, tau4 = tau2 * tau2;
  for (std::size_t c = 0; c < kPowerFormRowStride; ++c) {
    const double* v = rows + c;
    const double p0 = v[0] + v[4] * tau, p1 = v[8] + v[12] * tau;
    const double p2 = v[16] + v[20] * tau, p3 = v[24] + v[28] * tau;
    out[c] = (p0 + p1 * tau2) + (p2 + p3 * tau2) * tau4;
  }
}

}  // namespace swath
