// Line scanner throughput, as ../shared/reference/throughput.md timed the reference: random
// image points over the whole image at height 0 for imageToGround, and the ground points of
// those for groundToImage, on ctxLineScan.json and ctx_isd.json. Three variants: a scalar
// loop over the one-point face, the serial batch face, and the batch sliced by the Executor
// on all cores. The model is built from the reference's own model_state (the ISD-to-state
// builder lives elsewhere); registration is skipped when ../shared is absent. Counters:
// ns_per_point (wall time per point, whole batch) and ref_ns (the reference, one thread).
#include <swath/execution/executor.h>
#include <swath/sensors/line_scan_model.h>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace swath;

constexpr std::size_t kPoints = 1 << 16;

std::filesystem::path sensorsDir() {
  return std::filesystem::path(SWATH_SHARED_DIR) / "reference" / "sensors";
}

std::array<double, 3> arr3(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

/// The reference's model_state as a LineScanState (every field used here is a plain number).
LineScanState stateFromModelState(const nlohmann::json& ms) {
  LineScanState s;
  s.lines = static_cast<int>(ms["m_nLines"].get<double>());
  s.samples = static_cast<int>(ms["m_nSamples"].get<double>());
  DetectorParams& d = s.interior.detector;
  d.sampleOrigin = ms["m_detectorSampleOrigin"];
  d.lineOrigin = ms["m_detectorLineOrigin"];
  d.sampleSumming = ms["m_detectorSampleSumming"];
  d.lineSumming = ms["m_detectorLineSumming"];
  d.startingSample = ms["m_startingDetectorSample"];
  d.startingLine = ms["m_startingDetectorLine"];
  d.iTransS = arr3(ms["m_iTransS"]);
  d.iTransL = arr3(ms["m_iTransL"]);
  s.interior.focalLengthMm = ms["m_focalLength"];
  s.interior.distortion = static_cast<DistortionType>(ms["m_distortionType"].get<int>());
  s.interior.distortionCoefficients = ms["m_opticalDistCoeffs"].get<std::vector<double>>();
  s.ellipsoid = {ms["m_majorAxis"].get<double>(), ms["m_minorAxis"].get<double>()};
  const auto lines = ms["m_intTimeLines"].get<std::vector<double>>();
  const auto starts = ms["m_intTimeStartTimes"].get<std::vector<double>>();
  const auto times = ms["m_intTimes"].get<std::vector<double>>();
  for (std::size_t i = 0; i < lines.size(); ++i) s.lineScanRate.push_back({lines[i], starts[i], times[i]});
  s.t0EphemS = ms["m_t0Ephem"];
  s.dtEphemS = ms["m_dtEphem"];
  s.positionsM = ms["m_positions"].get<std::vector<double>>();
  s.t0QuatS = ms["m_t0Quat"];
  s.dtQuatS = ms["m_dtQuat"];
  s.quatsXyzw = ms["m_quaternions"].get<std::vector<double>>();
  s.zDirection = ms["m_zDirection"];
  return s;
}

/// One ISD's model with its benchmark inputs, built on first use.
struct Workload {
  std::unique_ptr<LineScanModel> model;
  std::vector<double> line, sample, height, x, y, z;
};

const Workload& workload(const std::string& isd) {
  static std::map<std::string, Workload> cache;
  auto it = cache.find(isd);
  if (it != cache.end()) return it->second;
  std::ifstream in(sensorsDir() / isd);
  const nlohmann::json j = nlohmann::json::parse(in);
  Workload w;
  w.model = std::make_unique<LineScanModel>(
      stateFromModelState(j["results"]["USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL"]["model_state"]));
  std::uint64_t s = 0x243F6A8885A308D3ull;
  auto next = [&s] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1p-53;
  };
  w.height.assign(1, 0.0);
  for (std::size_t i = 0; i < kPoints; ++i) {
    const double line = next() * w.model->state().lines;
    const double sample = next() * w.model->state().samples;
    const GroundResult g = w.model->imageToGround(line, sample, 0.0);
    if (g.status != PointStatus::ok) continue;
    w.line.push_back(line);
    w.sample.push_back(sample);
    w.x.push_back(g.xyzM[0]);
    w.y.push_back(g.xyzM[1]);
    w.z.push_back(g.xyzM[2]);
  }
  return cache.emplace(isd, std::move(w)).first->second;
}

enum class Variant { scalar, batch, batchAllCores };
enum class Direction { imageToGround, groundToImage };

void run(benchmark::State& state, const std::string& isd, Direction dir, Variant variant,
         double referenceNs) {
  const Workload& w = workload(isd);
  const LineScanModel& m = *w.model;
  const std::size_t n = w.line.size();
  std::vector<double> a(n), b(n), c(n), precision(n);
  std::vector<PointStatus> status(n);
  std::vector<int> iterations(n);
  Executor executor;
  const LineSampleIn pixels{w.line, w.sample};
  const XyzIn ground{w.x, w.y, w.z};
  for (auto _ : state) {
    if (dir == Direction::imageToGround) {
      switch (variant) {
        case Variant::scalar:
          for (std::size_t i = 0; i < n; ++i) {
            const GroundResult g = m.imageToGround(w.line[i], w.sample[i], 0.0);
            a[i] = g.xyzM[0];
            b[i] = g.xyzM[1];
            c[i] = g.xyzM[2];
            status[i] = g.status;
          }
          break;
        case Variant::batch:
          m.imageToGroundBatch(pixels, w.height, XyzOut{a, b, c}, precision, status);
          break;
        case Variant::batchAllCores:
          m.imageToGroundBatch(executor, pixels, w.height, XyzOut{a, b, c}, precision, status);
          break;
      }
    } else {
      switch (variant) {
        case Variant::scalar:
          for (std::size_t i = 0; i < n; ++i) {
            const ImageResult p = m.groundToImage(w.x[i], w.y[i], w.z[i]);
            a[i] = p.line;
            b[i] = p.sample;
            status[i] = p.status;
          }
          break;
        case Variant::batch:
          m.groundToImageBatch(ground, LineSampleOut{a, b}, precision, status, iterations);
          break;
        case Variant::batchAllCores:
          m.groundToImageBatch(executor, ground, LineSampleOut{a, b}, precision, status,
                               iterations);
          break;
      }
    }
    benchmark::DoNotOptimize(a.data());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
  state.counters["ns_per_point"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ref_ns"] = referenceNs;
  if (dir == Direction::groundToImage && variant != Variant::scalar) {
    double total = 0.0;
    for (int it : iterations) total += it;
    state.counters["evaluations"] = total / static_cast<double>(n);
  }
}

// line_scan_<image_to_ground|ground_to_image>/<ISD stem>/<scalar|batch|batch_all_cores>.
const bool kRegistered = [] {
  struct Case {
    const char* isd;
    const char* stem;
    double imageToGroundNs;  // throughput.md
    double groundToImageNs;
  };
  const Case cases[] = {{"ctxLineScan.json", "ctxLineScan", 332.6, 1163.5},
                        {"ctx_isd.json", "ctx_isd", 350.1, 1139.3}};
  for (const Case& c : cases) {
    if (!std::filesystem::exists(sensorsDir() / c.isd)) continue;
    for (const Direction dir : {Direction::imageToGround, Direction::groundToImage}) {
      const std::pair<const char*, Variant> variants[] = {{"scalar", Variant::scalar},
                                                          {"batch", Variant::batch},
                                                          {"batch_all_cores",
                                                           Variant::batchAllCores}};
      for (const auto& [suffix, variant] : variants) {
        const std::string name = std::string(dir == Direction::imageToGround
                                                 ? "line_scan_image_to_ground/"
                                                 : "line_scan_ground_to_image/") +
                                 c.stem + "/" + suffix;
        const double ref = dir == Direction::imageToGround ? c.imageToGroundNs : c.groundToImageNs;
        benchmark::RegisterBenchmark(name.c_str(),
                                     [isd = std::string(c.isd), dir, variant = variant,
                                      ref](benchmark::State& s) { run(s, isd, dir, variant, ref); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
    }
  }
  return true;
}();

}  // namespace
