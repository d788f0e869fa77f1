#pragma once
/// A benchmark workload: one kernel, its seed-compatible scalar loop and its batch face, over
/// inputs it builds itself. `swath bench` and the Google Benchmark program in bench/ run the
/// same workloads, so the figures in README.md and those a user measures on their own node come
/// from one definition.

#include <swath/execution/executor.h>
#include <swath/point_status.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace swath {

class Workload {
 public:
  virtual ~Workload() = default;

  /// Stable name, as in `swath bench --json` ("focal_from_pixel", "remove_distortion/RADIAL").
  virtual std::string name() const = 0;
  /// What the inputs are (coefficients, ranges, source ISD), for the report.
  virtual std::string detail() const = 0;
  /// Bytes of input per point, for the memcpy comparison.
  virtual std::size_t inputBytesPerPoint() const = 0;
  /// The largest batch the benchmark program sweeps to (the sensor models stop at 1e6: a
  /// line-scan groundToImage of 1e7 points is seconds per run).
  virtual std::size_t largestBenchmarkPoints() const { return 10'000'000; }
  /// Builds inputs and outputs for `points` points. Not timed.
  virtual void prepare(std::size_t points) = 0;
  /// The seed-compatible scalar function called once per point, over [begin, end).
  virtual void runScalar(std::size_t begin, std::size_t end) = 0;
  /// The batch face over the slice [begin, end) (thread-safe for disjoint slices).
  virtual void runBatch(std::size_t begin, std::size_t end) = 0;
  /// The arrays the last run wrote, one per output coordinate, and the batch face's statuses:
  /// what tests compare between the scalar face, the batch face and thread counts.
  virtual std::vector<std::span<const double>> outputs() const = 0;
  /// A whole-raster pipeline (dem2image): its one-thread and T-thread figures time
  /// runWhole() on an executor of that many threads, files in and out, instead of the batch
  /// face over slices.
  virtual bool hasWholeRun() const { return false; }
  virtual void runWhole(Executor& /*executor*/) {}
  virtual std::span<const PointStatus> statuses() const = 0;
};

struct WorkloadConfig {
  /// Folder of real ISDs for the sensor-model workloads; empty: those are left out.
  std::filesystem::path isdDir;
};

/// Every workload swath knows, in report order.
std::vector<std::unique_ptr<Workload>> makeWorkloads(const WorkloadConfig& config);

/// Registration of one family of workloads; each family lives in its own file.
using WorkloadList = std::vector<std::unique_ptr<Workload>>;
void addUtilityWorkloads(WorkloadList& out);
void addDistortionWorkloads(WorkloadList& out);
/// The sensor models on the ISDs of throughput.md found in `isdDir` (none when it is empty).
void addSensorWorkloads(const std::filesystem::path& isdDir, WorkloadList& out);
/// dem2image on the synthetic scene's cameras.
void addPipelineWorkloads(WorkloadList& out);

}  // namespace swath
