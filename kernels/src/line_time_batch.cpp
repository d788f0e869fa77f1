#include "simd/lanes.h"

#include <swath/error.h>
#include <swath/line_time_batch.h>

#include <string>

namespace swath {

bool lineTimesBatch(const LineRate& rate, std::span<const double> lines, std::span<double> times) {
  if (lines.size() != times.size()) {
    throw Error(Error::INVALID_USE,
                "lineTimesBatch: lines and times must have the same length (got " +
                    std::to_string(lines.size()) + " and " + std::to_string(times.size()) + ")",
                "lineTimesBatch");
  }
  return simd::lineTimes(rate, lines.data(), times.data(), lines.size());
}

}  // namespace swath
