// BatchSummary::of against a plain count over every status, for runs of ok points of every
// length around its eight-at-a-time skip and failures anywhere.
#include <gtest/gtest.h>
#include <swath/batch_summary.h>

#include <random>
#include <vector>

namespace swath {
namespace {

TEST(BatchSummary, CountsAndFirstFailureMatchAPlainCount) {
  std::mt19937_64 rng(17);
  for (std::size_t n : {0, 1, 7, 8, 9, 15, 16, 17, 64, 65, 1000}) {
    for (double failureRate : {0.0, 0.01, 0.2, 1.0}) {
      SCOPED_TRACE(std::to_string(n) + " points, failure rate " + std::to_string(failureRate));
      std::bernoulli_distribution fails(failureRate);
      std::uniform_int_distribution<int> kind(1, kPointStatusCount - 1);
      std::vector<PointStatus> statuses(n, PointStatus::ok);
      for (auto& s : statuses) {
        if (fails(rng)) s = static_cast<PointStatus>(kind(rng));
      }
      std::array<std::size_t, kPointStatusCount> counts{};
      std::size_t first = BatchSummary::kNoFailure;
      for (std::size_t i = 0; i < n; ++i) {
        ++counts[static_cast<std::size_t>(statuses[i])];
        if (statuses[i] != PointStatus::ok && first == BatchSummary::kNoFailure) {
          first = i;
        }
      }
      const BatchSummary s = BatchSummary::of(statuses, 100);
      EXPECT_EQ(s.counts, counts);
      EXPECT_EQ(s.firstFailureIndex, first == BatchSummary::kNoFailure ? first : first + 100);
      if (first != BatchSummary::kNoFailure) {
        EXPECT_EQ(s.firstFailureStatus, statuses[first]);
      }
      EXPECT_EQ(s.total(), n);
    }
  }
}

}  // namespace
}  // namespace swath
