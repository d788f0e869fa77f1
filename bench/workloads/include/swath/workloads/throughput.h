#pragma once
/// Throughput measurement behind `swath bench`: each workload's scalar loop, batch face on one
/// thread and batch face on T threads, and a single-thread memcpy of the same bytes, all in one
/// run on this machine.

#include <swath/execution/executor.h>
#include <swath/workloads/workload.h>

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swath {

struct ThroughputOptions {
  std::size_t points = 10'000'000;
  int threads = 0;  ///< 0: every core
  int repetitions = 3;  ///< the median of this many timed runs is reported
};

struct ThroughputResult {
  std::string kernel;
  std::string detail;
  std::size_t points = 0;
  double scalarPerS = 0;   ///< points per second, seed-compatible scalar loop
  double batchPerS = 0;    ///< points per second, batch face, one thread
  double threadsPerS = 0;  ///< points per second, batch face, T threads
  double memcpyBytesPerS = 0;  ///< single-thread memcpy of the kernel's input bytes
  std::size_t inputBytesPerPoint = 0;

  /// The batch face's input rate as a fraction of memcpy bandwidth.
  double fractionOfCopy() const {
    return memcpyBytesPerS > 0 ? batchPerS * static_cast<double>(inputBytesPerPoint) / memcpyBytesPerS
                               : 0.0;
  }
};

struct ThroughputReport {
  std::string host;
  std::string simd;  ///< the SIMD target the batch kernels ran at (simd_target.h)
  int threads = 0;
  double memcpyBytesPerS = 0;  ///< memcpy of the largest input, for the report's header
  /// The same copy cut in one slice a thread, on the threaded run's threads: the memory
  /// bandwidth that bounds the threaded figures of the memory-bound kernels.
  double memcpyThreadsBytesPerS = 0;
  std::vector<ThroughputResult> kernels;
};

/// Bytes per second of a single-thread memcpy of `bytes` bytes (median of `repetitions`).
double measureMemcpy(std::size_t bytes, int repetitions);
/// The same in one slice a thread of `executor`, each slice first touched by its thread.
double measureMemcpy(std::size_t bytes, int repetitions, Executor& executor);

/// Runs every workload. `progress(i, n, name)` is called before each (may be empty).
ThroughputReport measureThroughput(std::vector<std::unique_ptr<Workload>>& workloads,
                                   const ThroughputOptions& options,
                                   const std::function<void(std::size_t, std::size_t,
                                                            const std::string&)>& progress);

/// The table: kernel, scalar / batch / threads in Mpts/s, batch/scalar, threads/batch, and the
/// fraction of copy bandwidth.
std::string toMarkdown(const ThroughputReport& report);

/// The JSON of `swath bench --json`.
nlohmann::json toJson(const ThroughputReport& report);

/// This machine's host name.
std::string hostName();

}  // namespace swath
