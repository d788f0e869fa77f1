// The DEM-to-image lookup table (swath dem2image) in DEM pixels per second, I/O included: an N x N
// DEM GeoTIFF is read, and the two-band LUT GeoTIFF written, in a temporary folder, on one thread
// and on every core, with the default output (ZSTD level 1, PREDICTOR=3:
// pipelines/output_defaults.h) and uncompressed (-co COMPRESS=NONE, to show what it costs). DEMs:
// the synthetic scene's at size N under its line scanner and frame camera (dem_to_image/linescan,
// dem_to_image/frame, synthetic_bench_scene.h; scalar_loop on its central 256 rows); one over the
// footprint of ctx_isd.json (dem_to_image/ctx_isd), 1.1 times its across-track width, most of which
// the 400-line image does not see; and one the CTX image sees whole (ctx_isd/inside_*). Compute
// only, on the central 256 rows of the inside DEM: the fast projector as the pipeline runs it
// (projector_loop) and a scalar per-pixel loop over SensorModel::groundToImagePoint (cold-started,
// the seed-compatible face; scalar_loop, on the other DEM). N is the benchmark's argument (4096 for
// the figure, 512 for a quick run); SWATH_BENCH_CO adds one creation option (codec
// experiments). The ctx_isd cases are skipped when ../shared is absent. Counters: Mpx_per_s
// (items/s / 1e6), valid (fraction of the DEM's pixels the image sees), residuals (residual
// evaluations a point: the fast projector's pose evaluations, or the secant's exact ones), exact
// (points handed to the model's exact groundToImage).
#include "pipelines/dem_to_image_line_scan.h"
#include "synthetic_bench_scene.h"

#include <swath/execution/executor.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs_transform.h>
#include <swath/synthetic/synthetic_dem.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

namespace {

using namespace swath;
namespace fs = std::filesystem;

fs::path isdPath() { return fs::path(SWATH_SHARED_DIR) / "isds" / "ctx_isd.json"; }

const SensorModel& model() {
  static const SensorModel m = SensorModel::fromIsdFile(isdPath());
  return m;
}

/// A folder of this process's, removed at exit.
struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("swath_bench_dem2image_" + std::to_string(static_cast<long>(::getpid())));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

const fs::path& tempDir() {
  static const TempDir dir;
  return dir.path;
}

/// The N x N DEM over the CTX footprint: equirectangular on the ISD's ellipsoid, centred on
/// the image centre, its width 1.1 times the footprint's across-track extent (about the image's
/// own 6 m pixels at N = 4096); the image sees the rows within its 2.4 km along the track.
/// `inside`: its width 0.9 times the footprint's along-track extent instead, so that the image
/// sees every pixel (the per-point cost of the points that are seen).
const fs::path& demFile(int n, bool inside = false) {
  static std::map<std::pair<int, bool>, fs::path> cache;
  auto it = cache.find({n, inside});
  if (it != cache.end()) return it->second;
  const SensorModel& m = model();
  const EllipsoidRadii r = m.ellipsoid();
  const std::string srs = "+proj=eqc +a=" + std::to_string(r.semiMajorM) +
                          " +b=" + std::to_string(r.semiMinorM) + " +units=m +no_defs";
  const auto c = m.imageToGroundPoint(0.5 * m.lines(), 0.5 * m.samples(), 0.0);
  const auto left = m.imageToGroundPoint(0.5 * m.lines(), 0.0, 0.0);
  const auto right = m.imageToGroundPoint(0.5 * m.lines(), m.samples(), 0.0);
  const double across = std::hypot(left.xyzM[0] - right.xyzM[0], left.xyzM[1] - right.xyzM[1],
                                   left.xyzM[2] - right.xyzM[2]);
  const auto top = m.imageToGroundPoint(0.0, 0.5 * m.samples(), 0.0);
  const auto bottom = m.imageToGroundPoint(m.lines(), 0.5 * m.samples(), 0.0);
  const double along = std::hypot(top.xyzM[0] - bottom.xyzM[0], top.xyzM[1] - bottom.xyzM[1],
                                  top.xyzM[2] - bottom.xyzM[2]);
  const Srs map = Srs::fromUserInput(srs);
  std::vector<double> x{c.xyzM[0]}, y{c.xyzM[1]}, z{c.xyzM[2]};
  std::vector<PointStatus> status(1);
  SrsTransform(bodyFixedSrsOf(map), geographicSrsOf(map))
      .transform(XyzIn{x, y, z}, XyzOut{x, y, z}, status);
  SyntheticDemOptions o;
  o.width = n;
  o.height = n;
  o.pixelSizeM = inside ? 0.9 * along / n : 1.1 * across / n;
  o.centreLongitudeDeg = x[0];
  o.centreLatitudeDeg = y[0];
  o.srs = srs;
  o.regionalAmplitudeM = 300.0;
  o.roughAmplitudeM = 60.0;
  Executor executor;
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  const fs::path path =
      tempDir() / ("dem_" + std::string(inside ? "inside_" : "") + std::to_string(n) + ".tif");
  writeGridBand(path, dem.grid, dem.heightsM, "height");
  return cache.emplace(std::make_pair(n, inside), path).first->second;
}

void setRate(benchmark::State& state, std::size_t pixels) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(pixels));
  state.counters["Mpx_per_s"] =
      benchmark::Counter(static_cast<double>(pixels) * 1e-6,
                         benchmark::Counter::kIsIterationInvariantRate);
}

void pipelineOn(benchmark::State& state, const SensorModel& m, const fs::path& dem,
                int threads, bool compressed) {
  const int n = static_cast<int>(state.range(0));
  const fs::path out = tempDir() / ("lut_" + std::to_string(n) + ".tif");
  Executor executor(ParallelOptions{.threads = threads});
  DemToImageOptions options;
  if (!compressed) options.creationOptions = {"COMPRESS=NONE"};
  if (const char* extra = std::getenv("SWATH_BENCH_CO")) options.creationOptions.push_back(extra);
  DemToImageSummary s;
  for (auto _ : state) {
    s = demToImage(m, dem, out, options, executor);
    benchmark::DoNotOptimize(s.valid);
  }
  setRate(state, s.pixels);
  state.counters["threads"] = executor.threads();
  state.counters["valid"] = static_cast<double>(s.valid) / static_cast<double>(s.pixels);
  state.counters["residuals"] = static_cast<double>(s.residualEvaluations) /
                                static_cast<double>(s.pixels - s.demNodata);
  state.counters["exact"] = static_cast<double>(s.coldStarts);
  std::error_code ignored;
  fs::remove(out, ignored);
}

void pipeline(benchmark::State& state, int threads, bool compressed, bool inside) {
  pipelineOn(state, model(), demFile(static_cast<int>(state.range(0)), inside), threads,
             compressed);
}

/// The synthetic scene's line scanner or frame camera (synthetic_bench_scene.h).
const SensorModel& syntheticModel(bool lineScan) {
  bench::BenchScene& scene = bench::BenchScene::instance();
  static const SensorModel lineScanModel = SensorModel::fromIsdFile(scene.paths.lineScanIsd);
  static const SensorModel frameModel = SensorModel::fromIsdFile(scene.paths.frameIsd);
  return lineScan ? lineScanModel : frameModel;
}

/// The synthetic scene's camera over its DEM at the benchmark's size.
void syntheticPipeline(benchmark::State& state, bool lineScan, int threads, bool compressed) {
  pipelineOn(state, syntheticModel(lineScan),
             bench::BenchScene::instance().dem(static_cast<int>(state.range(0))), threads,
             compressed);
}

/// The seed-compatible face point by point over the central rows (at most 256) of `demPath`.
void scalarLoopOn(benchmark::State& state, const SensorModel& m, const fs::path& demPath) {
  const int n = static_cast<int>(state.range(0));
  const RasterReader dem(demPath, SrsRequirement::required);
  const int rows = std::min(n, 256);
  const RasterWindow window{0, (n - rows) / 2, n, rows};
  const DemBodyPoints p = demBodyPoints(dem, window);
  std::vector<double> line(p.x.size()), sample(p.x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      const SensorModel::Pixel px = m.groundToImagePoint(p.x[i], p.y[i], p.z[i]);
      line[i] = px.line;
      sample[i] = px.sample;
    }
    benchmark::DoNotOptimize(line.data());
    benchmark::DoNotOptimize(sample.data());
    benchmark::ClobberMemory();
  }
  setRate(state, p.x.size());
}

void syntheticScalarLoop(benchmark::State& state, bool lineScan) {
  scalarLoopOn(state, syntheticModel(lineScan),
               bench::BenchScene::instance().dem(static_cast<int>(state.range(0))));
}

/// The seed-compatible face point by point, on the central rows of the CTX DEM where the
/// image sees it.
void scalarLoop(benchmark::State& state) {
  scalarLoopOn(state, model(), demFile(static_cast<int>(state.range(0))));
}

/// The pipeline's line-scanner solve alone (dem_to_image_line_scan.h: the fast projector,
/// warm-started along tile rows of 256 x 256) on the central 256 rows of the DEM the image
/// sees whole: the compute part of inside_threads_1, one thread.
void projectorLoop(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const RasterReader dem(demFile(n, true), SrsRequirement::required);
  const int rows = std::min(n, 256);
  const RasterWindow window{0, (n - rows) / 2, n, rows};
  const DemBodyPoints p = demBodyPoints(dem, window);
  const line_scan::LineScanProjector projector(*model().lineScanModel());
  constexpr int kTile = 256;
  const std::size_t tilePixels = static_cast<std::size_t>(kTile) * static_cast<std::size_t>(rows);
  std::vector<double> x(tilePixels), y(tilePixels), z(tilePixels), line(tilePixels),
      sample(tilePixels);
  std::vector<unsigned char> noHeight(tilePixels, 0);
  std::vector<PointStatus> status(tilePixels);
  dem_to_image::WarmCounters counters;
  std::size_t points = 0;
  for (auto _ : state) {
    for (int x0 = 0; x0 < n; x0 += kTile) {
      const int w = std::min(kTile, n - x0);
      state.PauseTiming();
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < w; ++c) {
          const std::size_t from = static_cast<std::size_t>(r) * n + x0 + c;
          const std::size_t to = static_cast<std::size_t>(r) * w + c;
          x[to] = p.x[from];
          y[to] = p.y[from];
          z[to] = p.z[from];
        }
      }
      state.ResumeTiming();
      const std::size_t m = static_cast<std::size_t>(w) * rows;
      dem_to_image::lineScanTile(projector, XyzIn{std::span(x).first(m), std::span(y).first(m),
                                                  std::span(z).first(m)},
                                 std::span(noHeight).first(m), w, rows,
                                 LineSampleOut{std::span(line).first(m), std::span(sample).first(m)},
                                 std::span(status).first(m), counters);
      points += m;
    }
    benchmark::DoNotOptimize(line.data());
    benchmark::ClobberMemory();
  }
  setRate(state, p.x.size());
  state.counters["residuals"] = static_cast<double>(counters.evaluations) / points;
  state.counters["exact"] = static_cast<double>(counters.coldStarts);
}

// dem_to_image/<linescan|frame>/<threads_1|all_cores>[_uncompressed]/N and .../scalar_loop/N
// (the synthetic scene's cameras), dem_to_image/ctx_isd/[inside_]<threads_1|all_cores>[_uncompressed]/N,
// projector_loop/N and dem_to_image/ctx_isd/scalar_loop/N.
const bool kRegistered = [] {
  for (const bool lineScan : {true, false}) {
    const std::string camera = lineScan ? "dem_to_image/linescan/" : "dem_to_image/frame/";
    for (const auto& [suffix, threads, compressed] :
         {std::tuple{"threads_1", 1, true}, std::tuple{"all_cores", 0, true},
          std::tuple{"threads_1_uncompressed", 1, false},
          std::tuple{"all_cores_uncompressed", 0, false}}) {
      benchmark::RegisterBenchmark((camera + suffix).c_str(),
                                   [lineScan, threads = threads, compressed = compressed](
                                       benchmark::State& st) {
                                     syntheticPipeline(st, lineScan, threads, compressed);
                                   })
          ->Arg(512)
          ->Arg(4096)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    benchmark::RegisterBenchmark((camera + "scalar_loop").c_str(),
                                 [lineScan](benchmark::State& st) {
                                   syntheticScalarLoop(st, lineScan);
                                 })
        ->Arg(512)
        ->Arg(4096)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  if (!fs::exists(isdPath())) return false;
  const struct {
    const char* name;
    int threads;
    bool compressed;
    bool inside;
  } cases[] = {{"dem_to_image/ctx_isd/threads_1", 1, true, false},
               {"dem_to_image/ctx_isd/all_cores", 0, true, false},
               {"dem_to_image/ctx_isd/threads_1_uncompressed", 1, false, false},
               {"dem_to_image/ctx_isd/all_cores_uncompressed", 0, false, false},
               {"dem_to_image/ctx_isd/inside_threads_1", 1, true, true},
               {"dem_to_image/ctx_isd/inside_all_cores", 0, true, true},
               {"dem_to_image/ctx_isd/inside_threads_1_uncompressed", 1, false, true},
               {"dem_to_image/ctx_isd/inside_all_cores_uncompressed", 0, false, true}};
  for (const auto& c : cases) {
    benchmark::RegisterBenchmark(
        c.name, [threads = c.threads, compressed = c.compressed, inside = c.inside](
                    benchmark::State& s) { pipeline(s, threads, compressed, inside); })
        ->Arg(512)
        ->Arg(4096)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("dem_to_image/ctx_isd/projector_loop", projectorLoop)
      ->Arg(512)
      ->Arg(4096)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("dem_to_image/ctx_isd/scalar_loop", scalarLoop)
      ->Arg(512)
      ->Arg(4096)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  return true;
}();

}  // namespace
