#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/execution/executor.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

namespace swath {
namespace {

// A per-point kernel with enough floating point to expose any order dependence; every fifth
// point "fails" so that the summary has something to count.
BatchSummary sampleKernel(std::size_t begin, std::size_t end, std::vector<double>& out,
                          std::vector<PointStatus>& status) {
  for (std::size_t i = begin; i < end; ++i) {
    const double x = 1e-3 * static_cast<double>(i);
    out[i] = std::sin(x) * std::exp(-x * 1e-3) + std::sqrt(x + 1.0);
    status[i] = (i % 5 == 3) ? PointStatus::notConverged : PointStatus::ok;
  }
  return BatchSummary::of(std::span<const PointStatus>(status).subspan(begin, end - begin), begin);
}

struct SliceRun {
  std::vector<double> out;
  std::vector<PointStatus> status;
  BatchSummary summary;
};

SliceRun runWith(ParallelOptions options, std::size_t n) {
  Executor executor(options);
  SliceRun r{std::vector<double>(n), std::vector<PointStatus>(n), {}};
  r.summary = executor.summarise(
      n, [&](std::size_t b, std::size_t e) { return sampleKernel(b, e, r.out, r.status); });
  return r;
}

TEST(Executor, ResultsAreBitIdenticalForEveryThreadCountAndPartitioner) {
  const std::size_t n = 200003;
  const SliceRun serial = runWith({1, 16384, Partitioner::automatic}, n);
  for (int threads : {1, 2, 3, 8}) {
    for (auto part : {Partitioner::automatic, Partitioner::simple, Partitioner::staticSplit}) {
      for (std::size_t grain : {std::size_t{1000}, std::size_t{16384}}) {
        const SliceRun r = runWith({threads, grain, part}, n);
        ASSERT_EQ(0, std::memcmp(serial.out.data(), r.out.data(), n * sizeof(double)))
            << threads << " threads";
        ASSERT_EQ(serial.status, r.status);
        EXPECT_EQ(serial.summary.counts, r.summary.counts);
        EXPECT_EQ(serial.summary.firstFailureIndex, r.summary.firstFailureIndex);
      }
    }
  }
}

TEST(Executor, SummaryCountsEveryPointAndFindsTheFirstFailure) {
  const SliceRun r = runWith({2, 1000, Partitioner::simple}, 100000);
  EXPECT_EQ(r.summary.total(), 100000u);
  EXPECT_EQ(r.summary.count(PointStatus::notConverged), 20000u);
  EXPECT_EQ(r.summary.firstFailureIndex, 3u);
  EXPECT_EQ(r.summary.firstFailureStatus, PointStatus::notConverged);
}

TEST(Executor, SlicesCoverTheRangeExactlyOnce) {
  const std::size_t n = 77777;
  std::vector<std::atomic<int>> hits(n);
  Executor executor({2, 500, Partitioner::automatic});
  executor.forEachSlice(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
  });
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
}

TEST(Executor, EmptyBatchRunsNothing) {
  Executor executor({2, 100, Partitioner::automatic});
  bool called = false;
  const BatchSummary s = executor.summarise(0, [&](std::size_t, std::size_t) {
    called = true;
    return BatchSummary{};
  });
  EXPECT_FALSE(called);
  EXPECT_EQ(s.total(), 0u);
  EXPECT_TRUE(s.allOk());
}

TEST(Executor, RejectsNegativeThreadsAndZeroGrain) {
  EXPECT_THROW(Executor({-1, 100, Partitioner::automatic}), Error);
  EXPECT_THROW(Executor({1, 0, Partitioner::automatic}), Error);
  EXPECT_GE(Executor({0, 100, Partitioner::automatic}).threads(), 1);
}

}  // namespace
}  // namespace swath
