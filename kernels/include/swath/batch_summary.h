#pragma once
/// What a batch reports: how many points ended in each status, and the first failure.
/// Merging is associative and commutative (sums and a minimum), so a summary reduced over
/// threads in any order is the same as the serial one.

#include <swath/point_status.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>

namespace swath {

struct BatchSummary {
  static constexpr std::size_t kNoFailure = std::numeric_limits<std::size_t>::max();

  std::array<std::size_t, kPointStatusCount> counts{};
  std::size_t firstFailureIndex = kNoFailure;  ///< index in the whole batch
  PointStatus firstFailureStatus = PointStatus::ok;

  std::size_t count(PointStatus s) const { return counts[static_cast<std::size_t>(s)]; }
  std::size_t total() const {
    std::size_t n = 0;
    for (std::size_t c : counts) n += c;
    return n;
  }
  std::size_t failures() const { return total() - count(PointStatus::ok); }
  bool allOk() const { return firstFailureIndex == kNoFailure; }

  void merge(const BatchSummary& other) {
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += other.counts[i];
    if (other.firstFailureIndex < firstFailureIndex) {
      firstFailureIndex = other.firstFailureIndex;
      firstFailureStatus = other.firstFailureStatus;
    }
  }

  /// This summary with its first failure's index moved by `offset` (a slice's summary made
  /// into one of the whole batch).
  BatchSummary offsetBy(std::size_t offset) const {
    BatchSummary s = *this;
    if (s.firstFailureIndex != kNoFailure) s.firstFailureIndex += offset;
    return s;
  }

  /// The summary of `statuses`, whose first element is point `offset` of the whole batch.
  static BatchSummary of(std::span<const PointStatus> statuses, std::size_t offset = 0) {
    static_assert(sizeof(PointStatus) == 1 && static_cast<int>(PointStatus::ok) == 0);
    BatchSummary s;
    const std::size_t n = statuses.size();
    std::size_t i = 0;
    while (i < n) {
      // Eight ok points are a zero word: counted at once, since a count per point is a chain
      // of increments of one counter through memory, several cycles a point.
      if (i + 8 <= n) {
        std::uint64_t word;
        std::memcpy(&word, statuses.data() + i, sizeof word);
        if (word == 0) {
          s.counts[0] += 8;
          i += 8;
          continue;
        }
      }
      const std::size_t end = std::min(n, i + 8);
      for (; i < end; ++i) {
        const PointStatus st = statuses[i];
        ++s.counts[static_cast<std::size_t>(st)];
        if (st != PointStatus::ok && s.firstFailureIndex == kNoFailure) {
          s.firstFailureIndex = offset + i;
          s.firstFailureStatus = st;
        }
      }
    }
    return s;
  }
};

}  // namespace swath
