// The push-frame camera: construction, timing, and its scalar and batch faces (the per-point
// templates of push_frame_model_point.h, the distortion model resolved once per call or batch).
#include "sensors/batch_slices.h"
#include "sensors/push_frame_model_point.h"

#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/sensors/push_frame_model.h>

#include <string>
#include <type_traits>

namespace swath {
namespace {

constexpr const char* kConstructor = "PushFrameModel";

const PushFrameState& checked(const PushFrameState& s) {
  const PushFrameLayout l = pushFrameLayout(s);
  const auto bad = [](const std::string& what) {
    throw Error(Error::INVALID_SENSOR_MODEL_STATE, "Push-frame state: " + what, kConstructor);
  };
  if (!(s.timing.exposureDurationS > 0.0) || !(s.timing.interframeDelayS > 0.0)) {
    bad("exposure duration and interframe delay must be positive");
  }
  if (l.reducedFrameletHeight <= 0 || l.summedFrameletHeight <= 0 || l.framelets <= 0) {
    bad("the framelets make no image (framelet height " +
        std::to_string(s.timing.frameletHeight) + ", overlap " +
        std::to_string(s.timing.numLinesOverlap) + ", " + std::to_string(s.camera.lines) +
        " lines)");
  }
  if (!std::isfinite(s.startingTimeS)) bad("the starting time must be finite");
  return s;
}

template <class F>
decltype(auto) withModel(const PushFrameModel& m, F&& f) {
  return m.camera().distortion().visit([&](const auto& bound) -> decltype(auto) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    return f(std::type_identity<M>{}, bound.params);
  });
}

constexpr const char* kImageToGround = "PushFrameModel::imageToGroundBatch";
constexpr const char* kGroundToImage = "PushFrameModel::groundToImageBatch";

void checkGroundToImage(std::size_t n, XyzIn ground, LineSampleOut pixels,
                        std::span<double> precision) {
  checkBatchSizes(kGroundToImage, n, ground, pixels);
  batch_slices::checkOptional(kGroundToImage, n, precision.size(), "precision");
}

}  // namespace

PushFrameModel::PushFrameModel(PushFrameState state)
    : state_((checked(state), std::move(state))),
      layout_(pushFrameLayout(state_)),
      camera_(state_.camera) {}

double PushFrameModel::exposureTime(int exposure) const {
  // Absolute, then relative to the centre, as the reference forms it (getImageTime).
  const double t = state_.startingTimeS + 0.5 * state_.timing.exposureDurationS +
                   exposure * state_.timing.interframeDelayS;
  return t - state_.camera.centerTimeS;
}

int PushFrameModel::exposureOfLine(double line) const {
  // The reference's int conversion: truncation towards zero.
  const int framelet = static_cast<int>(line / layout_.summedFrameletHeight);
  return state_.timing.frameletOrderReversed ? layout_.framelets - framelet - 1 : framelet;
}

GroundResult PushFrameModel::imageToGround(double line, double sample, double heightM,
                                           const ImageToGroundOptions& options) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return push_frame::imageToGroundPoint<M>(*this, params, line, sample, heightM, options);
  });
}

ImageResult PushFrameModel::groundToImage(double x, double y, double z) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return push_frame::groundToImagePoint<M>(*this, params, x, y, z);
  });
}

BatchSummary PushFrameModel::imageToGroundBatch(LineSampleIn pixels,
                                                std::span<const double> heightsM, XyzOut ground,
                                                std::span<double> precisionM,
                                                std::span<PointStatus> status,
                                                const ImageToGroundOptions& options) const {
  const std::size_t n = status.size();
  batch_slices::checkImageToGround(kImageToGround, n, pixels, heightsM, ground, precisionM);
  withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    const bool oneHeight = heightsM.size() == 1;
    for (std::size_t i = 0; i < n; ++i) {
      const GroundResult g = push_frame::imageToGroundPoint<M>(
          *this, params, pixels.line[i], pixels.sample[i], heightsM[oneHeight ? 0 : i], options);
      ground.x[i] = g.xyzM[0];
      ground.y[i] = g.xyzM[1];
      ground.z[i] = g.xyzM[2];
      if (!precisionM.empty()) precisionM[i] = g.achievedPrecisionM;
      status[i] = g.status;
    }
  });
  return BatchSummary::of(status);
}

BatchSummary PushFrameModel::groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                                std::span<double> precisionPx,
                                                std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkGroundToImage(n, ground, pixels, precisionPx);
  withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    for (std::size_t i = 0; i < n; ++i) {
      const ImageResult r =
          push_frame::groundToImagePoint<M>(*this, params, ground.x[i], ground.y[i], ground.z[i]);
      pixels.line[i] = r.line;
      pixels.sample[i] = r.sample;
      if (!precisionPx.empty()) precisionPx[i] = r.achievedPrecisionPx;
      status[i] = r.status;
    }
  });
  return BatchSummary::of(status);
}

BatchSummary PushFrameModel::imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                                std::span<const double> heightsM, XyzOut ground,
                                                std::span<double> precisionM,
                                                std::span<PointStatus> status,
                                                const ImageToGroundOptions& options) const {
  batch_slices::checkImageToGround(kImageToGround, status.size(), pixels, heightsM, ground,
                                   precisionM);
  return batch_slices::sliceImageToGround(
      executor, pixels, heightsM, ground, precisionM, status,
      [&](LineSampleIn p, std::span<const double> h, XyzOut g, std::span<double> pr,
          std::span<PointStatus> st) { return imageToGroundBatch(p, h, g, pr, st, options); });
}

BatchSummary PushFrameModel::groundToImageBatch(Executor& executor, XyzIn ground,
                                                LineSampleOut pixels,
                                                std::span<double> precisionPx,
                                                std::span<PointStatus> status) const {
  checkGroundToImage(status.size(), ground, pixels, precisionPx);
  return batch_slices::sliceGroundToImage(
      executor, ground, pixels, precisionPx, status,
      [&](XyzIn g, LineSampleOut p, std::span<double> pr, std::span<PointStatus> st,
          std::size_t, std::size_t) { return groundToImageBatch(g, p, pr, st); });
}

}  // namespace swath
