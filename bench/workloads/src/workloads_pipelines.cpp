// The raster pipelines as benchmark workloads, for the synthetic scene's cameras (linescan,
// frame): dem2image/ and ortho/<camera> over the scene built at 256 x 256 with its DEM
// evaluated again at the side that gives the benchmark's point count (sceneDemAtSize), so that
// a point is a DEM pixel; ortho_grid/<camera> over a scene made at the image size its point
// count needs, a point being an image pixel. The figures of one and of T threads time the
// whole pipeline, GeoTIFFs read and written (I/O included); the scalar and batch faces are the
// per-point core (groundToImage of the DEM's points; the DEM intersection of the pixels).
#include <swath/isd_reader.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>
#include <swath/raster.h>
#include <swath/surface/dem_intersection.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_scene.h>
#include <swath/workloads/workload.h>

#include <cmath>
#include <memory>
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

/// Which whole pipeline a workload's figures of one and of T threads time.
enum class Pipeline { demToImage, demToImageApprox, ortho };

/// The approximate mode's figure: the goal is stated at 0.01 px, uncompressed Float32.
constexpr double kApproxThresholdPx = 0.01;

/// dem2image/<camera> and ortho/<camera>: a point is a pixel of the DEM (the LUT's and, on
/// the DEM's own grid, the orthoimage's). Their scalar and batch faces are the per-pixel core
/// both share, groundToImage of every DEM pixel's body-fixed point.
class DemGridWorkload : public Workload {
 public:
  DemGridWorkload(Pipeline pipeline, bool lineScan) : pipeline_(pipeline), lineScan_(lineScan) {}

  std::string name() const override {
    const char* prefix = pipeline_ == Pipeline::ortho              ? "ortho/"
                         : pipeline_ == Pipeline::demToImageApprox ? "dem2image_approx/"
                                                                   : "dem2image/";
    return prefix + camera();
  }
  std::string detail() const override {
    return std::string("swath synth's ") + (lineScan_ ? "line scanner" : "frame camera") +
           " over a DEM of N^2 pixels, DEM pixels per second; threads: the whole pipeline (" +
           (pipeline_ == Pipeline::ortho ? "ortho of the scene's image onto the DEM's grid, "
                                           "bilinear, default creation options"
            : pipeline_ == Pipeline::demToImageApprox
                ? "dem2image --error-threshold 0.01 --type Float32 -co COMPRESS=NONE"
                : "dem2image, default creation options") +
           "), GeoTIFF in and out";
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
      model_.emplace(SensorModel::fromIsd(readIsd(isd, camera() + ".json")));
    }
    // A DEM of side ceil(sqrt(points)); the points are its first `points` pixels.
    const int side = std::max(2, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(points)))));
    folder_ = fs::temp_directory_path() / ("swath_workload_" + camera());
    fs::create_directories(folder_);
    demPath_ = folder_ / ("dem_" + std::to_string(side) + ".tif");
    outPath_ = folder_ / (pipeline_ == Pipeline::ortho              ? "ortho.tif"
                          : pipeline_ == Pipeline::demToImageApprox ? "lut_approx.tif"
                                                                    : "lut.tif");
    imagePath_ = folder_ / "image.tif";
    Executor executor;
    if (!fs::exists(demPath_)) {
      const SyntheticDem dem = sceneDemAtSize(scene, side, executor);
      writeGridBand(demPath_, dem.grid, dem.heightsM, "height");
    }
    if (pipeline_ == Pipeline::ortho && !fs::exists(imagePath_)) writeImage(scene);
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
    if (pipeline_ == Pipeline::ortho) {
      // The DEM is read inside the timed run, as swath ortho reads it.
      const DemSurface dem = DemSurface::fromFile(demPath_);
      writeOrthoimage(*model_, imagePath_, dem, outPath_, OrthoOptions{}, executor);
    } else if (pipeline_ == Pipeline::demToImageApprox) {
      DemToImageOptions options;
      options.errorThresholdPx = kApproxThresholdPx;
      options.type = BandType::float32;
      options.creationOptions = {"COMPRESS=NONE"};
      demToImage(*model_, demPath_, outPath_, options, executor);
    } else {
      demToImage(*model_, demPath_, outPath_, DemToImageOptions{}, executor);
    }
  }
  std::vector<std::span<const double>> outputs() const override { return {line_, sample_}; }
  std::span<const PointStatus> statuses() const override { return status_; }

 private:
  std::string camera() const { return lineScan_ ? "linescan" : "frame"; }

  /// The scene's image of this camera, as swath synth writes it (no georeferencing).
  void writeImage(const SyntheticScene& scene) const {
    RasterSpec spec;
    spec.width = model_->samples();
    spec.height = model_->lines();
    spec.bandDescriptions = {"image"};
    spec.type = BandType::float32;
    RasterWriter writer(imagePath_, spec);
    writer.write(1, RasterWindow{0, 0, spec.width, spec.height},
                 std::span<const float>(lineScan_ ? scene.lineScanImage : scene.frameImage));
    writer.commit();
  }

  Pipeline pipeline_;
  bool lineScan_;
  std::optional<SensorModel> model_;
  fs::path folder_, demPath_, outPath_, imagePath_;
  std::vector<double> x_, y_, z_, line_, sample_;
  std::vector<PointStatus> status_;
};

/// ortho_grid/<camera>: geolocation arrays of every pixel (step 1) of a scene whose images are
/// ceil(sqrt(N)) pixels a side, over that scene's own DEM; a point is an array element (an
/// image pixel). The scalar face is the DEM intersection one pixel at a time, the batch face
/// the intersector's batch over a slice, the whole run swath ortho-grid itself (its one- and
/// T-thread figures). The two faces march every ray from the top: a warm start takes its
/// guesses from the other rays of its batch, so that a slice's results would depend on where
/// the slices fall; the whole run's batches are its own, whatever the thread count.
class OrthoGridWorkload : public Workload {
 public:
  explicit OrthoGridWorkload(bool lineScan) : lineScan_(lineScan) {}

  std::string name() const override { return "ortho_grid/" + camera(); }
  std::string detail() const override {
    return std::string("swath synth's ") + (lineScan_ ? "line scanner" : "frame camera") +
           " at N^2 image pixels over its DEM, geolocation elements (step 1) per second; "
           "threads: the whole ortho-grid, GeoTIFF in and out";
  }
  std::size_t inputBytesPerPoint() const override { return 2 * sizeof(double); }
  // The scene is rendered at the image's size for every N: a larger one costs minutes.
  std::size_t largestBenchmarkPoints() const override { return 1024 * 1024; }
  bool hasWholeRun() const override { return true; }

  void prepare(std::size_t points) override {
    for (auto* v : {&line_, &sample_, &x_, &y_, &z_, &mapX_, &mapY_, &height_}) v->clear();
    status_.clear();
    if (points == 0) return;
    const int side = std::max(16, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(points)))));
    if (side != side_) {
      intersector_.reset();
      Executor executor;
      SyntheticSceneOptions o;
      o.size = side;
      const SyntheticScene scene = makeSyntheticScene(o, executor);
      const nlohmann::json& isd = lineScan_ ? scene.lineScanIsd : scene.frameIsd;
      model_.emplace(SensorModel::fromIsd(readIsd(isd, camera() + ".json")));
      folder_ = fs::temp_directory_path() / ("swath_workload_ortho_grid_" + camera());
      fs::create_directories(folder_);
      demPath_ = folder_ / ("dem_" + std::to_string(side) + ".tif");
      outPath_ = folder_ / "geoloc.tif";
      writeGridBand(demPath_, scene.dem.grid, scene.dem.heightsM, "height");
      dem_.emplace(DemSurface::fromFile(demPath_));
      DemIntersectionOptions everyRayMarches;
      everyRayMarches.warmStart = false;
      intersector_ = std::make_unique<DemIntersector>(*model_, *dem_, everyRayMarches);
      side_ = side;
    }
    for (auto* v : {&line_, &sample_, &x_, &y_, &z_, &mapX_, &mapY_, &height_}) {
      v->assign(points, 0.0);
    }
    status_.assign(points, PointStatus::ok);
    for (std::size_t i = 0; i < points; ++i) {
      line_[i] = static_cast<double>(i / static_cast<std::size_t>(side)) + 0.5;
      sample_[i] = static_cast<double>(i % static_cast<std::size_t>(side)) + 0.5;
    }
  }
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) intersectSlice(i, i + 1);
  }
  void runBatch(std::size_t b, std::size_t e) override { intersectSlice(b, e); }
  void runWhole(Executor& executor) override {
    GeolocationGridOptions options;
    options.dem = demPath_;
    writeGeolocationGrid(*model_, outPath_, options, executor);
  }
  std::vector<std::span<const double>> outputs() const override { return {x_, y_, z_}; }
  std::span<const PointStatus> statuses() const override { return status_; }

 private:
  std::string camera() const { return lineScan_ ? "linescan" : "frame"; }

  void intersectSlice(std::size_t b, std::size_t e) {
    const std::size_t n = e - b;
    const auto cut = [&](std::vector<double>& v) { return std::span<double>(v).subspan(b, n); };
    intersector_->intersect(
        LineSampleIn{cut(line_), cut(sample_)},
        DemHitsOut{XyzOut{cut(x_), cut(y_), cut(z_)}, cut(mapX_), cut(mapY_), cut(height_)},
        std::span<PointStatus>(status_).subspan(b, n));
  }

  bool lineScan_;
  int side_ = 0;
  std::optional<SensorModel> model_;
  std::optional<DemSurface> dem_;
  std::unique_ptr<DemIntersector> intersector_;
  fs::path folder_, demPath_, outPath_;
  std::vector<double> line_, sample_, x_, y_, z_, mapX_, mapY_, height_;
  std::vector<PointStatus> status_;
};

}  // namespace

void addPipelineWorkloads(WorkloadList& out) {
  out.push_back(std::make_unique<DemGridWorkload>(Pipeline::demToImage, true));
  out.push_back(std::make_unique<DemGridWorkload>(Pipeline::demToImage, false));
  out.push_back(std::make_unique<DemGridWorkload>(Pipeline::demToImageApprox, true));
  out.push_back(std::make_unique<DemGridWorkload>(Pipeline::ortho, true));
  out.push_back(std::make_unique<DemGridWorkload>(Pipeline::ortho, false));
  out.push_back(std::make_unique<OrthoGridWorkload>(true));
  out.push_back(std::make_unique<OrthoGridWorkload>(false));
}

}  // namespace swath
