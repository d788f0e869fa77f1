// Sensor-model workloads: image_to_ground/<ISD stem> and ground_to_image/<ISD stem> (and for a line
// scanner ground_to_image_0.001px/<ISD stem>, at the reference's tolerance) for the ISDs
// the reference was timed on (throughput.md), two push frames (THEMIS VIS, LRO WAC) and a SAR
// (Mini-RF; the reference has no figure for these three), from the folder given with --isd-dir: random pixels over
// the whole image at height 0, and the ground points of those pixels.
#include <swath/sensors/sensor_model.h>
#include <swath/workloads/side_by_side.h>
#include <swath/workloads/workload.h>

#include <optional>
#include <random>

namespace swath {
namespace {

/// The reference's desiredPrecision in its groundToImage figures (throughput.md).
constexpr double kReferenceDesiredPrecisionPx = 0.001;

class SensorWorkload : public Workload {
 public:
  /// `referenceTolerancePx`: for a line scanner's groundToImage, the tolerance its search
  /// stops at (the reference's desiredPrecision, 0.001 px, in place of swath's 1e-10 px); the
  /// kernel is then named ground_to_image_0.001px/<ISD stem>.
  SensorWorkload(std::filesystem::path isd, SensorModel model, bool toGround,
                 std::optional<double> referenceTolerancePx = std::nullopt)
      : isd_(std::move(isd)),
        model_(std::move(model)),
        toGround_(toGround),
        tolerancePx_(referenceTolerancePx) {}

  std::string name() const override {
    if (tolerancePx_) return std::string(kReferenceToleranceKernel) + isd_.stem().string();
    return std::string(toGround_ ? "image_to_ground/" : "ground_to_image/") + isd_.stem().string();
  }
  std::string detail() const override {
    return isd_.filename().string() + " (" + model_.kindName() + ", " +
           std::to_string(model_.lines()) + "x" + std::to_string(model_.samples()) +
           "), random pixels, height 0" +
           (tolerancePx_ ? ", tolerance 0.001 px (the reference's desiredPrecision)" : "");
  }
  std::size_t largestBenchmarkPoints() const override { return 1'000'000; }
  std::size_t inputBytesPerPoint() const override { return (toGround_ ? 2 : 3) * sizeof(double); }

  void prepare(std::size_t points) override {
    std::mt19937_64 rng(20261215);
    std::uniform_real_distribution<double> l(0.0, model_.lines()), s(0.0, model_.samples());
    line_.resize(points);
    sample_.resize(points);
    for (std::size_t i = 0; i < points; ++i) {
      line_[i] = l(rng);
      sample_[i] = s(rng);
    }
    x_.assign(points, 0.0);
    y_.assign(points, 0.0);
    z_.assign(points, 0.0);
    status_.assign(points, PointStatus::ok);
    if (!toGround_ && points > 0) {
      Executor executor({0});
      model_.imageToGround(executor, {line_, sample_}, kHeight, {x_, y_, z_}, {}, status_);
    }
  }
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      if (toGround_) {
        const SensorModel::Ground g = model_.imageToGroundPoint(line_[i], sample_[i], 0.0);
        x_[i] = g.xyzM[0];
        y_[i] = g.xyzM[1];
        z_[i] = g.xyzM[2];
      } else if (tolerancePx_) {
        GroundToImageOptions options;
        options.tolerancePx = *tolerancePx_;
        const ImageResult p = model_.lineScanModel()->groundToImage(x_[i], y_[i], z_[i], options);
        line_[i] = p.line;
        sample_[i] = p.sample;
      } else {
        const SensorModel::Pixel p = model_.groundToImagePoint(x_[i], y_[i], z_[i]);
        line_[i] = p.line;
        sample_[i] = p.sample;
      }
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    const std::size_t n = e - b;
    const auto cut = [&](std::vector<double>& v) { return std::span<double>(v).subspan(b, n); };
    const auto status = std::span<PointStatus>(status_).subspan(b, n);
    if (toGround_) {
      model_.imageToGround({cut(line_), cut(sample_)}, kHeight, {cut(x_), cut(y_), cut(z_)}, {},
                           status);
    } else if (tolerancePx_) {
      GroundToImageOptions options;
      options.tolerancePx = *tolerancePx_;
      model_.lineScanModel()->groundToImageBatch(XyzIn{cut(x_), cut(y_), cut(z_)},
                                                 {cut(line_), cut(sample_)}, {}, status, {},
                                                 options);
    } else {
      model_.groundToImage(XyzIn{cut(x_), cut(y_), cut(z_)}, {cut(line_), cut(sample_)}, {},
                           status);
    }
  }
  std::vector<std::span<const double>> outputs() const override {
    if (toGround_) return {x_, y_, z_};
    return {line_, sample_};
  }
  std::span<const PointStatus> statuses() const override { return status_; }

 private:
  static constexpr std::array<double, 1> kHeight{0.0};
  std::filesystem::path isd_;
  SensorModel model_;
  bool toGround_;
  std::optional<double> tolerancePx_;
  std::vector<double> line_, sample_, x_, y_, z_;
  std::vector<PointStatus> status_;
};

}  // namespace

void addSensorWorkloads(const std::filesystem::path& isdDir, WorkloadList& out) {
  if (isdDir.empty()) return;
  for (const char* stem : {"messmdis_isd", "cassiniiss_isd", "ctxLineScan", "ctx_isd",
                           "themisvis_isd", "lrolrocwac_isd", "lrominirf_isd"}) {
    const std::filesystem::path isd = isdDir / (std::string(stem) + ".json");
    if (!std::filesystem::exists(isd)) continue;
    out.push_back(std::make_unique<SensorWorkload>(isd, SensorModel::fromIsdFile(isd), true));
    out.push_back(std::make_unique<SensorWorkload>(isd, SensorModel::fromIsdFile(isd), false));
    // The line scanner's groundToImage is a search: also at the reference's tolerance, the
    // same work as its figure.
    SensorModel model = SensorModel::fromIsdFile(isd);
    if (model.lineScanModel() != nullptr) {
      out.push_back(std::make_unique<SensorWorkload>(isd, std::move(model), false,
                                                     kReferenceDesiredPrecisionPx));
    }
  }
}

}  // namespace swath
