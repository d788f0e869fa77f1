#include <swath/error.h>
#include <swath/execution/executor.h>

#include <oneapi/tbb/info.h>
#include <string>

namespace swath {
namespace {

int resolveThreads(const ParallelOptions& options) {
  if (options.threads < 0) {
    throw Error(Error::INVALID_USE,
                "threads must be 0 (all cores) or a positive count, got " +
                    std::to_string(options.threads) + ".",
                "Executor");
  }
  if (options.grainSize == 0) {
    throw Error(Error::INVALID_USE, "grain size must be at least 1 point.", "Executor");
  }
  return options.threads == 0 ? tbb::info::default_concurrency() : options.threads;
}

}  // namespace

Executor::Executor(ParallelOptions options)
    : options_(options), threads_(resolveThreads(options)), arena_(threads_) {}

}  // namespace swath
