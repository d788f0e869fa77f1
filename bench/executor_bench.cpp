// How the executor's grain size and partitioner change the throughput of a bandwidth-bound
// kernel (focal plane from pixel) and a compute-bound one (apply RADIAL distortion) over 1e7 and
// 1e6 points on every core: the evidence behind ParallelOptions' defaults.
#include <swath/execution/executor.h>
#include <swath/workloads/workload.h>

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace swath;

std::unique_ptr<Workload> workloadNamed(const std::string& name) {
  for (auto& w : makeWorkloads({})) {
    if (w->name() == name) return std::move(w);
  }
  return nullptr;
}

void BM_Executor_Grain(benchmark::State& state, const char* kernel, Partitioner partitioner) {
  static std::unique_ptr<Workload> w;
  if (!w || w->name() != kernel) w = workloadNamed(kernel);
  const auto n = static_cast<std::size_t>(state.range(1));
  w->prepare(n);
  Executor executor({0, static_cast<std::size_t>(state.range(0)), partitioner});
  for (auto _ : state) {
    executor.forEachSlice(n, [&](std::size_t b, std::size_t e) { w->runBatch(b, e); });
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  w->prepare(0);
}

void grains(benchmark::internal::Benchmark* b) {
  for (int64_t points : {1'000'000, 10'000'000}) {
    for (int64_t grain : {1024, 4096, 16384, 65536, 262144}) b->Args({grain, points});
  }
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_Executor_Grain, focal_auto, "focal_from_pixel", Partitioner::automatic)->Apply(grains);
BENCHMARK_CAPTURE(BM_Executor_Grain, focal_simple, "focal_from_pixel", Partitioner::simple)->Apply(grains);
BENCHMARK_CAPTURE(BM_Executor_Grain, focal_static, "focal_from_pixel", Partitioner::staticSplit)->Apply(grains);
BENCHMARK_CAPTURE(BM_Executor_Grain, radial_auto, "apply_distortion/RADIAL", Partitioner::automatic)->Apply(grains);
BENCHMARK_CAPTURE(BM_Executor_Grain, radial_simple, "apply_distortion/RADIAL", Partitioner::simple)->Apply(grains);
BENCHMARK_CAPTURE(BM_Executor_Grain, radial_static, "apply_distortion/RADIAL", Partitioner::staticSplit)->Apply(grains);

}  // namespace
