// Distortion workloads for swath bench: remove_distortion/<MODEL> and apply_distortion/<MODEL>
// for every model of the list, on the sets of throughput.md (distortion_bench_sets.h), the seed
// face called per point against the batch face.
#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>
#include <swath/workloads/distortion_bench_sets.h>
#include <swath/workloads/workload.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace swath {
namespace {

class DistortionWorkload : public Workload {
 public:
  DistortionWorkload(const DistortionBenchSet& set, bool remove)
      : set_(set), remove_(remove),
        model_(set.type, set.coefficients, set.focalLengthMm, "DistortionWorkload") {}

  std::string name() const override {
    return std::string(remove_ ? "remove_distortion/" : "apply_distortion/") +
           std::string(set_.name);
  }
  std::string detail() const override {
    return std::string(set_.source) + ", points uniform in [-" + std::to_string(set_.halfRangeMm) +
           ", " + std::to_string(set_.halfRangeMm) + "]^2 mm, default tolerances";
  }
  std::size_t inputBytesPerPoint() const override { return 2 * sizeof(double); }
  void prepare(std::size_t points) override {
    distortionBenchPoints(set_, points, x_, y_);
    ox_.assign(points, 0.0);
    oy_.assign(points, 0.0);
    status_.assign(points, PointStatus::ok);
  }
  void runScalar(std::size_t b, std::size_t e) override {
    for (std::size_t i = b; i < e; ++i) {
      if (remove_) {
        removeDistortion(x_[i], y_[i], ox_[i], oy_[i], set_.coefficients, set_.focalLengthMm,
                         set_.type);
      } else {
        applyDistortion(x_[i], y_[i], ox_[i], oy_[i], set_.coefficients, set_.focalLengthMm,
                        set_.type);
      }
    }
  }
  void runBatch(std::size_t b, std::size_t e) override {
    const std::size_t n = e - b;
    const XyIn in{std::span<const double>(x_).subspan(b, n),
                  std::span<const double>(y_).subspan(b, n)};
    const XyOut out{std::span<double>(ox_).subspan(b, n), std::span<double>(oy_).subspan(b, n)};
    const auto st = std::span<PointStatus>(status_).subspan(b, n);
    if (remove_) {
      removeDistortionBatch(model_, in, out, st);
    } else {
      applyDistortionBatch(model_, in, out, st);
    }
  }

  std::vector<std::span<const double>> outputs() const override { return {ox_, oy_}; }
  std::span<const PointStatus> statuses() const override { return status_; }

 private:
  const DistortionBenchSet& set_;
  bool remove_;
  DistortionModel model_;
  std::vector<double> x_, y_, ox_, oy_;
  std::vector<PointStatus> status_;
};

}  // namespace

void addDistortionWorkloads(WorkloadList& out) {
  forEachDistortionModel([&out](auto tag) {
    using Model = typename decltype(tag)::type;
    const DistortionBenchSet& set = distortionBenchSet(Model::kType);
    out.push_back(std::make_unique<DistortionWorkload>(set, true));
    out.push_back(std::make_unique<DistortionWorkload>(set, false));
  });
}

}  // namespace swath
