// Distortion throughput per model and direction: the seed-compatible scalar loop, swath's
// batch on one thread, and the batch on all cores (tbb::parallel_for slicing the views and
// calling the same serial batch kernel). Inputs are those of swath bench
// (distortion_bench_sets.h: throughput.md's coefficient sets and point ranges), 1e6 points
// uniform in the square, default tolerances. The reference's own ns/point from that table is
// reported as `ref_ns` beside each.
#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>
#include <swath/workloads/distortion_bench_sets.h>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <string>
#include <vector>

namespace {

using namespace swath;

constexpr std::size_t kPoints = 1'000'000;

struct Points {
  std::vector<double> x, y;
};

enum class Variant { seedScalar, batch, batchAllCores };

void run(benchmark::State& state, DistortionType type, bool remove, Variant variant) {
  const DistortionBenchSet& set = distortionBenchSet(type);
  Points in;
  distortionBenchPoints(set, kPoints, in.x, in.y);
  std::vector<double> ox(kPoints), oy(kPoints);
  std::vector<PointStatus> status(kPoints);
  const DistortionModel model(type, set.coefficients, set.focalLengthMm);
  const XyIn inView{in.x, in.y};
  const XyOut outView{ox, oy};
  for (auto _ : state) {
    switch (variant) {
      case Variant::seedScalar:
        for (std::size_t i = 0; i < kPoints; ++i) {
          if (remove) {
            removeDistortion(in.x[i], in.y[i], ox[i], oy[i], set.coefficients, set.focalLengthMm, type);
          } else {
            applyDistortion(in.x[i], in.y[i], ox[i], oy[i], set.coefficients, set.focalLengthMm, type);
          }
        }
        break;
      case Variant::batch:
        if (remove) {
          removeDistortionBatch(model, inView, outView, status);
        } else {
          applyDistortionBatch(model, inView, outView, status);
        }
        break;
      case Variant::batchAllCores:
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, kPoints, 16384),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            const std::size_t n = r.end() - r.begin();
                            const auto st = std::span<PointStatus>(status).subspan(r.begin(), n);
                            if (remove) {
                              removeDistortionBatch(model, inView.subview(r.begin(), n),
                                                    outView.subview(r.begin(), n), st);
                            } else {
                              applyDistortionBatch(model, inView.subview(r.begin(), n),
                                                   outView.subview(r.begin(), n), st);
                            }
                          });
        break;
    }
    benchmark::DoNotOptimize(ox.data());
    benchmark::DoNotOptimize(oy.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(kPoints));
  state.counters["ref_ns"] = remove ? set.referenceRemoveNs : set.referenceApplyNs;
}

// BM_<RemoveDistortion|ApplyDistortion>_<MODEL>_<SeedScalar|Batch|BatchAllCores>, for every
// model of the list.
const bool kRegistered = [] {
  forEachDistortionModel([](auto tag) {
    using Model = typename decltype(tag)::type;
    std::string key(Model::kIsdKey);
    for (const bool remove : {true, false}) {
      const std::string concept_ = remove ? "BM_RemoveDistortion_" : "BM_ApplyDistortion_";
      const std::pair<const char*, Variant> variants[] = {{"_SeedScalar", Variant::seedScalar},
                                                          {"_Batch", Variant::batch},
                                                          {"_BatchAllCores",
                                                           Variant::batchAllCores}};
      for (const auto& [suffix, variant] : variants) {
        benchmark::RegisterBenchmark((concept_ + key + suffix).c_str(),
                                     [remove, variant = variant](benchmark::State& s) {
                                       run(s, Model::kType, remove, variant);
                                     })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  });
  return true;
}();

}  // namespace
