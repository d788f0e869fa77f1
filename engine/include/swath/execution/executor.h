#pragma once
/// Runs serial batch kernels over slices of a batch under oneTBB. The parallel body only slices:
/// every slice is handed to the same serial kernel that the single-threaded path calls, and every
/// point is computed independently of the others, so results are identical bit for bit whatever
/// the thread count, grain size or partitioner.

#include <swath/batch_summary.h>
#include <swath/execution/fork_join_edges.h>

#include <cstddef>
#include <utility>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_reduce.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

namespace swath {

enum class Partitioner { automatic, simple, staticSplit };

struct ParallelOptions {
  /// Worker threads; 0 means every core oneTBB sees.
  int threads = 0;
  /// Points per slice. bench/executor_bench.cpp (focal plane and apply RADIAL, 1e6 and 1e7
  /// points, 2 threads): 1k to 16k points per slice are equally fast, 256k loses a third at 1e6
  /// points; 16k keeps a slice's SoA working set in L2 with dozens of slices per core.
  std::size_t grainSize = 16384;
  /// The same benchmark: automatic and simple are equal; static loses up to 40% at 1e6 points
  /// when the machine has other work.
  Partitioner partitioner = Partitioner::automatic;
};

class Executor {
 public:
  explicit Executor(ParallelOptions options = {});

  int threads() const { return threads_; }
  const ParallelOptions& options() const { return options_; }

  /// Calls `body(begin, end)` on disjoint slices of at most about grainSize points covering
  /// [0, n).
  template <class Body>
  void forEachSlice(std::size_t n, Body&& body) {
    summarise(n, options_.grainSize, [&](std::size_t begin, std::size_t end) {
      body(begin, end);
      return BatchSummary{};
    });
  }

  /// Like forEachSlice, for a `body(begin, end)` that returns the BatchSummary of its slice
  /// (with indices of the whole batch); returns the merged summary.
  template <class Body>
  BatchSummary summarise(std::size_t n, Body&& body) {
    return summarise(n, options_.grainSize, std::forward<Body>(body));
  }

  /// The same with an explicit grain, for work items that are not points (tiles, rows).
  template <class Body>
  BatchSummary summarise(std::size_t n, std::size_t grainSize, Body&& body) {
    if (n == 0) return {};
    if (threads_ == 1 || n <= grainSize) return body(std::size_t{0}, n);
    BatchSummary total;
    arena_.execute([&] {
      const tbb::blocked_range<std::size_t> range(0, n, grainSize);
      const auto slice = [&](const tbb::blocked_range<std::size_t>& r, BatchSummary acc) {
        ForkJoinEdges::sliceStarts();
        acc.merge(body(r.begin(), r.end()));
        ForkJoinEdges::sliceEnds();
        return acc;
      };
      const auto join = [](BatchSummary a, const BatchSummary& b) {
        a.merge(b);
        return a;
      };
      // After the range and the closures the slices read are built: they are published too.
      ForkJoinEdges::beforeFork();
      switch (options_.partitioner) {
        case Partitioner::automatic:
          total = tbb::parallel_reduce(range, BatchSummary{}, slice, join, tbb::auto_partitioner());
          break;
        case Partitioner::simple:
          total = tbb::parallel_reduce(range, BatchSummary{}, slice, join, tbb::simple_partitioner());
          break;
        case Partitioner::staticSplit:
          total = tbb::parallel_reduce(range, BatchSummary{}, slice, join, tbb::static_partitioner());
          break;
      }
    });
    ForkJoinEdges::afterJoin();
    return total;
  }

 private:
  ParallelOptions options_;
  int threads_;
  tbb::task_arena arena_;
};

}  // namespace swath
