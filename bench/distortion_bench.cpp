// Distortion throughput per model and direction: the seed-compatible scalar loop, swath's
// batch on one thread, and the batch on all cores (tbb::parallel_for slicing the views and
// calling the same serial batch kernel). Inputs follow ../shared/reference/throughput.md: the
// same coefficient sets and point ranges, 1e6 points uniform in the square, default
// tolerances. The reference's own ns/point from that table is reported as `ref_ns` beside each.
#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace swath;

constexpr std::size_t kPoints = 1'000'000;

struct BenchSet {
  std::vector<double> coeffs;
  double focalLengthMm;
  double halfRangeMm;
  double referenceRemoveNs;  // throughput.md, ns/point
  double referenceApplyNs;
};

// Coefficients as in throughput.md's "detail" column (from the ISDs it names).
BenchSet benchSet(DistortionType type) {
  switch (type) {
    case RADIAL:  // ctx_isd.json
      return {{-0.0073433925920054505, 2.8375878636241697e-05, 1.2841989124027099e-08},
              352.9271664, 30.0, 3.8, 59.7};
    case TRANSVERSE:  // messmdis_isd.json
      return {{0.0, 1.001854269623802, 0.0, 0.0, -0.0005094440474941111, 0.0,
               1.004010471468856e-05, 0.0, 1.004010471468856e-05, 0.0, 0.0, 0.0, 1.0,
               0.0009060010594996751, 0.0, 0.0003574842626620758, 0.0, 1.004010471468856e-05,
               0.0, 1.004010471468856e-05},
              549.5535053027719, 7.0, 107.6, 12.7};
    case KAGUYALISM:  // kaguyatc_isd.json
      return {{-0.0725, -0.0009649900000000001, 0.00098441, 8.5773e-06, -3.7438e-06, 0.0214,
               -0.0013796, 1.3502e-05, 2.7251e-06, -6.193800000000001e-06},
              72.45, 22.0, 19.0, 49.3};
    case DAWNFC:  // dawnfc_isd.json
      return {{9.2e-06}, 150.08, 7.0, 21.3, 3.9};
    case LROLROCNAC:  // lrolroc_isd.json
      return {{1.81e-05}, 699.62, 17.7, 3.9, 28.6};
    case CAHVOR:  // synthetic
      return {{1e-4, -2.5e-4, 3e-7, 0.35, -0.2, 0.0}, 34.0, 12.0, 5.7, 43.6};
    case LUNARORBITER:  // lohighcamera_isd.json, with INS-533001_OD_K[0..1] (QUIRKS D1)
      return {{-3e-06, 8e-07, -1.11, 0.3, 0.00027963, -2.869e-08}, 609.28, 50.0, 3.6, 3.6};
    case RADTAN:  // dawnfc_radtan.json
      return {{8.4e-06, 0.0, 0.0, 0.0, 0.0}, 150.07, 7.0, 29.8, 7.0};
    case KPLOSHADOWCAM:  // KPLO ShadowCam IK
      return {{-1.741e-05}, 699.275, 18.9, 3.6, 36.9};
  }
  return {};
}

struct Points {
  std::vector<double> x, y;
};

Points uniformPoints(double halfRange) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> u(-halfRange, halfRange);
  Points p;
  p.x.resize(kPoints);
  p.y.resize(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    p.x[i] = u(rng);
    p.y[i] = u(rng);
  }
  return p;
}

enum class Variant { seedScalar, batch, batchAllCores };

void run(benchmark::State& state, DistortionType type, bool remove, Variant variant) {
  const BenchSet set = benchSet(type);
  const Points in = uniformPoints(set.halfRangeMm);
  std::vector<double> ox(kPoints), oy(kPoints);
  std::vector<PointStatus> status(kPoints);
  const DistortionModel model(type, set.coeffs, set.focalLengthMm);
  const XyIn inView{in.x, in.y};
  const XyOut outView{ox, oy};
  for (auto _ : state) {
    switch (variant) {
      case Variant::seedScalar:
        for (std::size_t i = 0; i < kPoints; ++i) {
          if (remove) {
            removeDistortion(in.x[i], in.y[i], ox[i], oy[i], set.coeffs, set.focalLengthMm, type);
          } else {
            applyDistortion(in.x[i], in.y[i], ox[i], oy[i], set.coeffs, set.focalLengthMm, type);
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
