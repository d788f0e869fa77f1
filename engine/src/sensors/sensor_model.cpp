#include <swath/sensors/sensor_model.h>
#include <swath/sensors/sensor_state_builder.h>

namespace swath {

SensorModel SensorModel::fromIsdFile(const std::filesystem::path& isdPath) {
  return fromIsd(readIsd(isdPath));
}

SensorModel SensorModel::fromIsd(const Isd& isd) {
  if (isd.kind == SensorModelKind::frame) return SensorModel(FrameModel(buildFrameState(isd)));
  return SensorModel(LineScanModel(buildLineScanState(isd)));
}

std::string SensorModel::kindName() const {
  return std::holds_alternative<FrameModel>(model_) ? "frame camera" : "line scanner";
}

int SensorModel::lines() const {
  return std::visit([](const auto& m) { return m.state().lines; }, model_);
}

int SensorModel::samples() const {
  return std::visit([](const auto& m) { return m.state().samples; }, model_);
}

EllipsoidRadii SensorModel::ellipsoid() const {
  return std::visit([](const auto& m) { return m.state().ellipsoid; }, model_);
}

SensorModel::Ground SensorModel::imageToGroundPoint(double line, double sample,
                                                    double heightM) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    const GroundPoint g = frame->imageToGround(line, sample, heightM);
    return {{g.x, g.y, g.z}, g.status};
  }
  const GroundResult g = std::get<LineScanModel>(model_).imageToGround(line, sample, heightM);
  return {g.xyzM, g.status};
}

SensorModel::Pixel SensorModel::groundToImagePoint(double x, double y, double z) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    const ImagePoint p = frame->groundToImage(x, y, z);
    return {p.line, p.sample, p.status};
  }
  const ImageResult p = std::get<LineScanModel>(model_).groundToImage(x, y, z);
  return {p.line, p.sample, p.status};
}

BatchSummary SensorModel::imageToGround(Executor& executor, LineSampleIn pixels,
                                        std::span<const double> heightsM, XyzOut ground,
                                        std::span<double> precisionM,
                                        std::span<PointStatus> status) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    return frame->imageToGround(executor, pixels, heightsM, ground, precisionM, status);
  }
  return std::get<LineScanModel>(model_).imageToGroundBatch(executor, pixels, heightsM, ground,
                                                            precisionM, status);
}

BatchSummary SensorModel::groundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                        std::span<double> precisionPx,
                                        std::span<PointStatus> status) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    return frame->groundToImage(executor, ground, pixels, precisionPx, status);
  }
  return std::get<LineScanModel>(model_).groundToImageBatch(executor, ground, pixels, precisionPx,
                                                            status);
}

BatchSummary SensorModel::imageToGround(LineSampleIn pixels, std::span<const double> heightsM,
                                        XyzOut ground, std::span<double> precisionM,
                                        std::span<PointStatus> status) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    return frame->imageToGround(pixels, heightsM, ground, precisionM, status);
  }
  return std::get<LineScanModel>(model_).imageToGroundBatch(pixels, heightsM, ground, precisionM,
                                                            status);
}

BatchSummary SensorModel::groundToImage(XyzIn ground, LineSampleOut pixels,
                                        std::span<double> precisionPx,
                                        std::span<PointStatus> status) const {
  if (const auto* frame = std::get_if<FrameModel>(&model_)) {
    return frame->groundToImage(ground, pixels, precisionPx, status);
  }
  return std::get<LineScanModel>(model_).groundToImageBatch(ground, pixels, precisionPx, status);
}

}  // namespace swath
