#pragma once
/// The power forms (lagrange_power_form.h) of an ephemeris' intervals as the SIMD lanes read
/// them: c_m's (x, y, z, 0) at row 4 m, each interval's rows 32-byte aligned, so that no row's
/// load spans two cache lines (rows of three put 3 of every 8 across a line boundary).

#include "lagrange_power_form.h"

#include <cstddef>
#include <vector>

namespace swath {

inline constexpr std::size_t kLagrangeRowStride = 4;
/// Doubles per interval in the table.
inline constexpr std::size_t kLagrangeFormDoubles = kLagrangeRowStride * kLagrangeMaxOrder;

/// lagrangePowerForm's rows of three as rows of four, into form[0 .. kLagrangeFormDoubles),
/// the fourth lanes zero; its return value.
bool lagrangePowerFormRows(int numTime, const double* values, int index, int orderLimit,
                           double* form) noexcept;

/// The power forms of intervals [first, first + count) of numTime samples of three values.
class LagrangePowerTable {
 public:
  LagrangePowerTable() = default;
  LagrangePowerTable(int numTime, const double* values, int orderLimit, int first, int count);

  /// Interval `index`'s form (first <= index < first + count), or nullptr where
  /// lagrangePowerForm refused its samples.
  const double* at(int index) const {
    const auto k = static_cast<std::size_t>(index - first_);
    return usable_[k] ? data() + k * kLagrangeFormDoubles : nullptr;
  }
  /// Every interval of the samples, each usable: a time inside the data finds its form at
  /// data() + kLagrangeFormDoubles * interval, and its value is finite.
  bool wholeAndUsable() const { return wholeAndUsable_; }
  const double* data() const { return storage_.data() + offset_; }

 private:
  std::vector<double> storage_;
  std::size_t offset_ = 0;  // of the first 32-byte boundary in storage_
  std::vector<char> usable_;
  int first_ = 0;
  bool wholeAndUsable_ = false;
};

/// The table of every interval of the samples at orderLimit, kept by the calling thread for its
/// next batch over equal samples (thread_memo.h), or built into `unkept` where it is too large
/// to keep. Valid until the thread's next call.
const LagrangePowerTable& wholeLagrangePowerTable(int numTime, const double* values,
                                                  int orderLimit, LagrangePowerTable& unkept);

}  // namespace swath
