#include "lagrange_power_table.h"

#include "thread_memo.h"

#include <cstdint>
#include <span>

namespace swath {

bool lagrangePowerFormRows(int numTime, const double* values, int index, int orderLimit,
                           double* form) noexcept {
  double packed[kLagrangePowerFormSize];
  const bool usable = lagrangePowerForm(numTime, values, index, orderLimit, packed);
  for (int m = 0; m < kLagrangeMaxOrder; ++m) {
    for (int c = 0; c < 3; ++c) form[kLagrangeRowStride * m + c] = packed[3 * m + c];
    form[kLagrangeRowStride * m + 3] = 0.0;
  }
  return usable;
}

LagrangePowerTable::LagrangePowerTable(int numTime, const double* values, int orderLimit,
                                       int first, int count)
    : first_(first) {
  if (count <= 0) return;
  // Three doubles of padding: the table starts at the storage's first 32-byte boundary.
  storage_.assign(static_cast<std::size_t>(count) * kLagrangeFormDoubles + 3, 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(storage_.data());
  offset_ = ((32 - address % 32) % 32) / sizeof(double);
  usable_.resize(static_cast<std::size_t>(count));
  bool allUsable = true;
  for (int k = 0; k < count; ++k) {
    usable_[k] = lagrangePowerFormRows(numTime, values, first + k, orderLimit,
                                       storage_.data() + offset_ + k * kLagrangeFormDoubles);
    allUsable = allUsable && usable_[k];
  }
  wholeAndUsable_ = allUsable && first == 0 && count == numTime - 1;
}

const LagrangePowerTable& wholeLagrangePowerTable(int numTime, const double* values,
                                                  int orderLimit, LagrangePowerTable& unkept) {
  thread_local ThreadMemo<LagrangePowerTable> memo;
  const double order = orderLimit;
  const std::size_t intervals = static_cast<std::size_t>(numTime - 1);
  return memo.get(
      {std::span(values, 3 * static_cast<std::size_t>(numTime)), std::span(&order, 1)},
      intervals * (kLagrangeFormDoubles + 1), unkept, [&](LagrangePowerTable& table) {
        table = LagrangePowerTable(numTime, values, orderLimit, 0, numTime - 1);
      });
}

}  // namespace swath
