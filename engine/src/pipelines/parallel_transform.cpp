#include "pipelines/parallel_transform.h"

#include <swath/error.h>

namespace swath::pipelines {

ParallelTransform::ParallelTransform(SrsTransform prototype) : prototype_(std::move(prototype)) {}

BatchSummary ParallelTransform::transform(Executor& executor, XyIn in, XyOut out,
                                          std::span<PointStatus> status) {
  checkBatchSizes("ParallelTransform::transform", status.size(), in, out);
  return executor.summarise(status.size(), [&](std::size_t begin, std::size_t end) {
    std::optional<SrsTransform>& local = clones_.local();
    if (!local) {
      const std::lock_guard lock(cloning_);
      local.emplace(prototype_.clone());
    }
    const std::size_t count = end - begin;
    return local->transform(in.subview(begin, count), out.subview(begin, count),
                            status.subspan(begin, count))
        .offsetBy(begin);
  });
}

}  // namespace swath::pipelines
