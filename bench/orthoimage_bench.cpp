// swath ortho's pipeline, I/O included: read the DEM GeoTIFF, orthorectify ctx_isd.json's image
// (400 x 5056 Float32 GeoTIFF) onto the DEM's N x N grid (bilinear), write the tiled GeoTIFF
// (default options: ZSTD level 1, pipelines/output_defaults.h), all in a temporary folder; one
// thread and every core. The DEM (synthetic, built once per size outside the timed loop) lies
// wholly inside the image's footprint, so that every output pixel goes through groundToImage and
// the resampling. N is the benchmark's argument: orthoimage/ctx_isd/512 for a quick run, 4096 for
// the 16.8 Mpx grid of the issue. Counters: Mpx_per_s (output pixels, wall time), valid (fraction
// of pixels with a value). Registration is skipped when ../shared is absent.
// orthoimage/{linescan,frame}/...: the same on the synthetic scene's cameras
// (synthetic_bench_scene.h), whose footprints cover 78 % of the DEM; these need nothing from
// ../shared.
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>

#include <benchmark/benchmark.h>

#include "synthetic_bench_scene.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace swath;
namespace fs = std::filesystem;

fs::path isdPath() { return fs::path(SWATH_SHARED_DIR) / "isds" / "ctx_isd.json"; }
fs::path workDir() { return fs::temp_directory_path() / "swath_orthoimage_bench"; }

/// The model, its image file and a DEM file of size x size pixels inside its footprint.
struct Scene {
  std::unique_ptr<SensorModel> model;
  fs::path image;
  fs::path dem;
};

const Scene& scene(int size) {
  static std::map<int, Scene> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  Scene s;
  s.model = std::make_unique<SensorModel>(SensorModel::fromIsdFile(isdPath()));
  const SensorModel& m = *s.model;
  fs::create_directories(workDir());
  s.image = workDir() / "ctx_image.tif";
  if (!fs::exists(s.image)) {
    RasterSpec spec;
    spec.width = m.samples();
    spec.height = m.lines();
    spec.type = BandType::float32;
    RasterWriter w(s.image, spec);
    std::vector<float> v(static_cast<std::size_t>(m.lines()) * m.samples());
    for (int i = 0; i < m.lines(); ++i) {
      for (int j = 0; j < m.samples(); ++j) {
        v[static_cast<std::size_t>(i) * m.samples() + j] =
            static_cast<float>(100.0 + 50.0 * std::sin(0.05 * i) * std::cos(0.01 * j));
      }
    }
    w.write(1, RasterWindow{0, 0, m.samples(), m.lines()}, std::span<const float>(v));
    w.commit();
  }
  // A square of 1.2 km around the image centre's ground point: CTX's footprint is a strip
  // about 2.4 km along track by 30 km across, turned on the map, and the square fits inside it.
  // Equirectangular with its standard parallel at the centre (80 S), gentle relief.
  const SensorModel::Ground c = m.imageToGroundPoint(m.lines() / 2.0, m.samples() / 2.0, 0.0);
  const double r = std::hypot(c.xyzM[0], c.xyzM[1], c.xyzM[2]);
  const double latDeg = std::asin(c.xyzM[2] / r) * 180.0 / std::numbers::pi;
  const double lonDeg = std::atan2(c.xyzM[1], c.xyzM[0]) * 180.0 / std::numbers::pi;
  SyntheticDemOptions o;
  o.width = size;
  o.height = size;
  o.pixelSizeM = 1200.0 / size;
  o.centreLongitudeDeg = lonDeg;
  o.centreLatitudeDeg = latDeg;
  o.srs = "+proj=eqc +lat_ts=" + std::to_string(latDeg) + " +lon_0=" + std::to_string(lonDeg) +
          " +R=3396190 +units=m +no_defs";
  o.regionalAmplitudeM = 100.0;
  o.roughAmplitudeM = 20.0;
  o.craterCount = 10;
  Executor executor;
  const SyntheticDem d = makeSyntheticDem(o, executor);
  s.dem = workDir() / ("dem_" + std::to_string(size) + ".tif");
  writeGridBand(s.dem, d.grid, d.heightsM, "height");
  return cache.emplace(size, std::move(s)).first->second;
}

void runOrtho(benchmark::State& state, const SensorModel& model, const fs::path& image,
              const fs::path& demPath, int threads) {
  const int size = static_cast<int>(state.range(0));
  Executor executor({threads});
  fs::create_directories(workDir());
  const fs::path out = workDir() / ("ortho_" + std::to_string(size) + ".tif");
  OrthoSummary summary;
  for (auto _ : state) {
    const DemSurface dem = DemSurface::fromFile(demPath);
    summary = writeOrthoimage(model, image, dem, out, {}, executor);
  }
  fs::remove(out);
  const double pixels = static_cast<double>(size) * size;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(pixels));
  state.counters["Mpx_per_s"] =
      benchmark::Counter(pixels * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["valid"] = static_cast<double>(summary.valid) / pixels;
  state.counters["threads"] = executor.threads();
}

void runCtx(benchmark::State& state, int threads) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  runOrtho(state, *s.model, s.image, s.dem, threads);
}

/// The synthetic scene's camera `isd` and `image`, over its DEM at the benchmark's size.
void runSynthetic(benchmark::State& state, bool lineScan, int threads) {
  bench::BenchScene& s = bench::BenchScene::instance();
  static const SensorModel lineScanModel = SensorModel::fromIsdFile(s.paths.lineScanIsd);
  static const SensorModel frameModel = SensorModel::fromIsdFile(s.paths.frameIsd);
  runOrtho(state, lineScan ? lineScanModel : frameModel,
           lineScan ? s.paths.lineScanImage : s.paths.frameImage,
           s.dem(static_cast<int>(state.range(0))), threads);
}

// orthoimage/<linescan|frame|ctx_isd>/<1_thread|all_cores>/<N>.
const bool kRegistered = [] {
  for (const auto& [suffix, threads] : {std::pair{"1_thread", 1}, std::pair{"all_cores", 0}}) {
    for (const bool lineScan : {true, false}) {
      benchmark::RegisterBenchmark(
          (std::string("orthoimage/") + (lineScan ? "linescan/" : "frame/") + suffix).c_str(),
          [threads = threads, lineScan](benchmark::State& st) { runSynthetic(st, lineScan, threads); })
          ->Arg(512)
          ->Arg(4096)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    if (!fs::exists(isdPath())) continue;
    benchmark::RegisterBenchmark((std::string("orthoimage/ctx_isd/") + suffix).c_str(),
                                 [threads = threads](benchmark::State& st) { runCtx(st, threads); })
        ->Arg(512)
        ->Arg(4096)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return true;
}();

}  // namespace
