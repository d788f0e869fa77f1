#include <swath/power_form_table.h>

#include "lagrange_power_form.h"

#include <cstdint>

namespace swath {

PowerFormTable::PowerFormTable(int numTime, const double* values, int components,
                               int orderLimit, int first, int count)
    : first_(first) {
  if (count <= 0) return;
  // Seven doubles of padding: the table starts at the storage's first 64-byte boundary, so
  // that an interval's 256 bytes fill four cache lines (not five) and each of Estrin's pairs
  // of rows is one line.
  storage_.assign(static_cast<std::size_t>(count) * kPowerFormDoubles + 7, 0.0);
  const auto address = reinterpret_cast<std::uintptr_t>(storage_.data());
  offset_ = ((64 - address % 64) % 64) / sizeof(double);
  usable_.resize(static_cast<std::size_t>(count));
  bool allUsable = true;
  for (int k = 0; k < count; ++k) {
    usable_[k] = lagrangePowerFormRows(numTime, values, components, first + k, orderLimit,
                                       storage_.data() + offset_ + k * kPowerFormDoubles);
    allUsable = allUsable && usable_[k];
  }
  wholeAndUsable_ = allUsable && first == 0 && count == numTime - 1;
}

}  // namespace swath
