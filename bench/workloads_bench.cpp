// Every workload of `swath bench` (bench/workloads/include/swath/workloads/workload.h) under
// Google Benchmark: BM_<kernel>_Scalar (the seed-compatible function per point),
// BM_<kernel>_Batch (the batch face on one thread) and BM_<kernel>_Threads (the batch face
// sliced by the engine's Executor on every core), from 1e3 to 1e7 points, and BM_<kernel>_Memcpy: a memcpy of the same input bytes, so
// that scripts/bench can put each kernel in proportion to the copy bandwidth. Inputs are built
// outside the timed loop.
#include <swath/execution/executor.h>
#include <swath/workloads/workload.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace swath;

enum class Variant { scalar, batch, threads, memcpy };

std::vector<std::unique_ptr<Workload>>& workloads() {
  static std::vector<std::unique_ptr<Workload>> all = [] {
    WorkloadConfig config;
    const std::filesystem::path isds = std::filesystem::path(SWATH_SHARED_DIR) / "isds";
    if (std::filesystem::is_directory(isds)) config.isdDir = isds;
    return makeWorkloads(config);
  }();
  return all;
}

void runWorkload(benchmark::State& state, Workload* w, Variant variant) {
  const auto n = static_cast<std::size_t>(state.range(0));
  w->prepare(n);
  Executor one({1});
  Executor all({0});
  Executor& executor = variant == Variant::threads ? all : one;
  // The same bytes as the kernel's input, copied: the bandwidth the kernel is measured against.
  std::vector<char> src(variant == Variant::memcpy ? n * w->inputBytesPerPoint() : 0, 1);
  std::vector<char> dst(src.size(), 0);
  for (auto _ : state) {
    if (variant == Variant::memcpy) {
      std::memcpy(dst.data(), src.data(), src.size());
      benchmark::DoNotOptimize(dst.data());
    } else if (variant == Variant::scalar) {
      w->runScalar(0, n);
    } else {
      executor.forEachSlice(n, [&](std::size_t b, std::size_t e) { w->runBatch(b, e); });
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(n * w->inputBytesPerPoint()));
  state.counters["threads"] = executor.threads();
  w->prepare(0);
}

}  // namespace

// Registered from main rather than from a static initialiser: the workloads live in the engine
// library, whose own statics are not guaranteed to be built before this file's.
int main(int argc, char** argv) {
  for (auto& w : workloads()) {
    for (auto [variant, suffix] : {std::pair{Variant::scalar, "_Scalar"},
                                   std::pair{Variant::batch, "_Batch"},
                                   std::pair{Variant::threads, "_Threads"},
                                   std::pair{Variant::memcpy, "_Memcpy"}}) {
      benchmark::RegisterBenchmark(("BM_" + w->name() + suffix).c_str(), runWorkload, w.get(),
                                   variant)
          ->RangeMultiplier(10)
          ->Range(1000, static_cast<int64_t>(w->largestBenchmarkPoints()))
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
