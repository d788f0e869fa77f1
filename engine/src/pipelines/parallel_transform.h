#pragma once
// An SrsTransform run over a batch on the executor's threads. OGR's transformations are not
// thread-safe, so each thread transforms its slices with a clone of its own, made on its first
// slice and kept for the next batches.

#include <swath/execution/executor.h>
#include <swath/srs_transform.h>

#include <mutex>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <optional>
#include <span>

namespace swath::pipelines {

class ParallelTransform {
 public:
  explicit ParallelTransform(SrsTransform prototype);

  /// SrsTransform::transform over slices of the batch; `out` may be `in`.
  BatchSummary transform(Executor& executor, XyIn in, XyOut out, std::span<PointStatus> status);

 private:
  SrsTransform prototype_;
  std::mutex cloning_;  // clone() reads the prototype's OGR object
  tbb::enumerable_thread_specific<std::optional<SrsTransform>> clones_;
};

}  // namespace swath::pipelines
