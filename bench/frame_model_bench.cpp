// Frame camera throughput, both directions, on the two ISDs the reference was timed on
// (../shared/reference/throughput.md): messmdis_isd.json (TRANSVERSE, 512 x 512) and
// cassiniiss_isd.json (RADIAL, 1024 x 1024). As there: random pixels over the whole image at
// height 0; groundToImage of the imageToGround of those. Three variants: the scalar face in a
// loop, the serial batch kernel on one thread, and the batch sliced over every core by the
// Executor. `time_per_point` is wall-clock (the runs use real time); `ref_ns` is the
// reference's single-thread ns/point.
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/frame_model.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace swath;

constexpr std::size_t kPoints = 1 << 20;

struct Workload {
  std::unique_ptr<FrameModel> model;
  std::vector<double> line, sample, height, x, y, z;
};

const Workload& workload(const std::string& file) {
  static std::map<std::string, Workload> cache;
  auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  Workload w;
  w.model = std::make_unique<FrameModel>(
      FrameModel::fromIsd(readIsd(std::filesystem::path(SWATH_SHARED_DIR) / "isds" / file)));
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> lines(0.0, w.model->state().lines);
  std::uniform_real_distribution<double> samples(0.0, w.model->state().samples);
  w.line.resize(kPoints);
  w.sample.resize(kPoints);
  w.height.assign(1, 0.0);
  w.x.resize(kPoints);
  w.y.resize(kPoints);
  w.z.resize(kPoints);
  for (std::size_t i = 0; i < kPoints; ++i) {
    w.line[i] = lines(rng);
    w.sample[i] = samples(rng);
  }
  std::vector<PointStatus> status(kPoints);
  w.model->imageToGround(LineSampleIn{w.line, w.sample}, w.height, XyzOut{w.x, w.y, w.z}, {},
                         status);
  return cache.emplace(file, std::move(w)).first->second;
}

enum class Variant { scalar, batch, batchAllCores };

void run(benchmark::State& state, const std::string& file, bool toGround, Variant variant,
         double referenceNs) {
  const Workload& w = workload(file);
  const FrameModel& model = *w.model;
  std::vector<double> a(kPoints), b(kPoints), c(kPoints), precision(kPoints);
  std::vector<PointStatus> status(kPoints);
  Executor executor(ParallelOptions{variant == Variant::batchAllCores ? 0 : 1});
  for (auto _ : state) {
    if (variant == Variant::scalar) {
      for (std::size_t i = 0; i < kPoints; ++i) {
        if (toGround) {
          const GroundPoint p = model.imageToGround(w.line[i], w.sample[i], 0.0);
          a[i] = p.x;
          b[i] = p.y;
          c[i] = p.z;
        } else {
          const ImagePoint p = model.groundToImage(w.x[i], w.y[i], w.z[i]);
          a[i] = p.line;
          b[i] = p.sample;
        }
      }
    } else if (toGround) {
      model.imageToGround(executor, LineSampleIn{w.line, w.sample}, w.height, XyzOut{a, b, c},
                          precision, status);
    } else {
      model.groundToImage(executor, XyzIn{w.x, w.y, w.z}, LineSampleOut{a, b}, precision,
                          status);
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(kPoints));
  // Seconds per point (printed with its SI prefix, e.g. "12.3ns").
  state.counters["time_per_point"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(kPoints),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ref_ns"] = referenceNs;
  state.counters["threads"] = executor.threads();
}

// BM_Frame<ImageToGround|GroundToImage>_<isd stem>_<Scalar|Batch|BatchAllCores>, registered
// only when the ISD is there.
const bool kRegistered = [] {
  struct Case {
    const char* file;
    const char* stem;
    double imageToGroundNs;  // throughput.md
    double groundToImageNs;
  };
  const Case cases[] = {{"messmdis_isd.json", "messmdis_isd", 157.9, 59.0},
                        {"cassiniiss_isd.json", "cassiniiss_isd", 44.8, 63.5}};
  for (const Case& c : cases) {
    if (!std::filesystem::exists(std::filesystem::path(SWATH_SHARED_DIR) / "isds" / c.file)) {
      continue;
    }
    for (const bool toGround : {true, false}) {
      const std::pair<const char*, Variant> variants[] = {
          {"_Scalar", Variant::scalar}, {"_Batch", Variant::batch},
          {"_BatchAllCores", Variant::batchAllCores}};
      for (const auto& [suffix, variant] : variants) {
        const std::string name = std::string(toGround ? "BM_FrameImageToGround_"
                                                      : "BM_FrameGroundToImage_") +
                                 c.stem + suffix;
        const std::string file = c.file;
        const double ref = toGround ? c.imageToGroundNs : c.groundToImageNs;
        benchmark::RegisterBenchmark(name.c_str(),
                                     [file, toGround, variant = variant, ref](benchmark::State& s) {
                                       run(s, file, toGround, variant, ref);
                                     })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  return true;
}();

}  // namespace
