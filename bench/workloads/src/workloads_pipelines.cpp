// The raster pipelines as benchmark workloads: dem2image/<ISD file stem> for the synthetic
// scene's cameras (linescan.json, frame.json). The scene is built at 256 x 256 and its DEM
// evaluated again at the side that gives the benchmark's point count (sceneDemAtSize), so that
// a point is a DEM pixel. The scalar loop is the seed-compatible groundToImagePoint on every
// pixel's body-fixed point, the batch face the model's batch groundToImage, and the whole run,
// which the figures of one and of T threads time, the dem2image pipeline itself: DEM GeoTIFF
// read, LUT GeoTIFF written (I/O included).
#include <swath/isd_reader.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/raster.h>
#include <swath/synthetic/synthetic_scene.h>
#include <swath/workloads/workload.h>

#include <cmath>
#include <optional>
#include <string>

namespace swath {

namespace {

namespace fs = std::filesystem;

/// The synthetic scene the workloads share, made on first use.
const SyntheticScene& benchmarkScene() {
  static const SyntheticScene scene = [] {
    SyntheticSceneOptions o;
    o.size = 256;
    Executor executor;
    return makeSyntheticScene(o, executor);
  }();
  return scene;
}

class DemToImageWorkload : public Workload {
 public:
  explicit DemToImageWorkload(bool lineScan) : lineScan_(lineScan) {}

  std::string name() const override {
    return std::string("dem2image/") + (lineScan_ ? "linescan" : "frame");
  }
  std::string detail() const override {
    return std::string("swath synth's ") + (lineScan_ ? "line scanner" : "frame camera") +
           " over a DEM of N^2 pixels, DEM pixels per second; threads: the whole pipeline, "
           "GeoTIFF in and out";
  }
  std::size_t inputBytesPerPoint() const override { return sizeof(float); }
  std::size_t largestBenchmarkPoints() const override { return 4096 * 4096; }
  bool hasWholeRun() const override { return true; }

  void prepare(std::size_t points) override {
    x_.clear();
    y_.clear();
    z_.clear();
    line_.clear();
    sample_.clear();
    status_.clear();
    if (points == 0) return;
    const SyntheticScene& scene = benchmarkScene();
    if (!model_) {
      const nlohmann::json& isd = lineScan_ ? scene.lineScanIsd : scene.frameIsd;
      model_.emplace(SensorModel::fromIsd(readIsd(isd, lineScan_ ? "linescan.json" : "frame.json")));
    }
    // A DEM of side ceil(sqrt(points)); the points are its first `points` pixels.
    const int side = std::max(2, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(points)))));
    folder_ = fs::temp_directory_path() / ("swath_workload_" + name().substr(10));
    fs::create_directories(folder_);
    demPath_ = folder_ / ("dem_" + std::to_string(side) + ".tif");
    lutPath_ = folder_ / "lut.tif";
    Executor executor;
    if (!fs::exists(demPath_)) {
      const SyntheticDem dem = sceneDemAtSize(scene, side, executor);
      writeGridBand(demPath_, dem.grid, dem.heightsM, "height");
    }
    const RasterReader reader(demPath_, SrsRequirement::required);
    DemBodyPoints body = demBodyPoints(reader, RasterWindow{0, 0, side, side});
    body.x.resize(points);
    body.y.resize(points);
    body.z.resize(points);
    x_ = std::move(body.x);
    y_ = std::move(body.y);
    z_ = std::move(body.z);
    line_.assign(points, 0.0);
    sample_.assign(points, 0.0);
    status_.assign(points, PointStatus::ok);
  }
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      const SensorModel::Pixel p = model_->groundToImagePoint(x_[i], y_[i], z_[i]);
      line_[i] = p.line;
      sample_[i] = p.sample;
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    const std::size_t n = e - b;
    const auto cut = [&](std::vector<double>& v) { return std::span<double>(v).subspan(b, n); };
    model_->groundToImage(XyzIn{cut(x_), cut(y_), cut(z_)}, {cut(line_), cut(sample_)}, {},
                          std::span<PointStatus>(status_).subspan(b, n));
  }
  void runWhole(Executor& executor) override {
    demToImage(*model_, demPath_, lutPath_, DemToImageOptions{}, executor);
  }
  std::vector<std::span<const double>> outputs() const override { return {line_, sample_}; }
  std::span<const PointStatus> statuses() const override { return status_; }

 private:
  bool lineScan_;
  std::optional<SensorModel> model_;
  fs::path folder_, demPath_, lutPath_;
  std::vector<double> x_, y_, z_, line_, sample_;
  std::vector<PointStatus> status_;
};

}  // namespace

void addPipelineWorkloads(WorkloadList& out) {
  out.push_back(std::make_unique<DemToImageWorkload>(true));
  out.push_back(std::make_unique<DemToImageWorkload>(false));
}

}  // namespace swath
