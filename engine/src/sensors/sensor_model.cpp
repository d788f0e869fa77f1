#include <swath/sensors/sensor_model.h>
#include <swath/sensors/sensor_state_builder.h>

namespace swath {
namespace {

// The image and body every model has, wherever its state keeps them.
const FrameState& imageState(const FrameModel& m) { return m.state(); }
const LineScanState& imageState(const LineScanModel& m) { return m.state(); }
const LineScanState& imageState(const PushFrameModel& m) { return m.state().camera; }
const SarState& imageState(const SarModel& m) { return m.state(); }
// A projected image has the camera's size (the map grid the reference keeps).
const LineScanState& imageState(const ProjectedModel& m) { return m.state().camera; }

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace

SensorModel SensorModel::fromIsdFile(const std::filesystem::path& isdPath) {
  return fromIsd(readIsd(isdPath));
}

SensorModel SensorModel::fromIsd(const Isd& isd) {
  switch (isd.kind) {
    case SensorModelKind::frame: return SensorModel(FrameModel(buildFrameState(isd)));
    case SensorModelKind::pushFrame: return SensorModel(PushFrameModel(buildPushFrameState(isd)));
    case SensorModelKind::sar: return SensorModel(SarModel(buildSarState(isd)));
    case SensorModelKind::lineScan:
      // An ISD with a geotransform and a projection is a projected image (QUIRKS S10).
      if (isd.projected.present) return SensorModel(ProjectedModel(buildProjectedState(isd)));
      break;
  }
  return SensorModel(LineScanModel(buildLineScanState(isd)));
}

std::string SensorModel::kindName() const {
  return std::visit(Overloaded{[](const FrameModel&) { return "frame camera"; },
                               [](const LineScanModel&) { return "line scanner"; },
                               [](const PushFrameModel&) { return "push frame"; },
                               [](const SarModel&) { return "SAR"; },
                               [](const ProjectedModel&) { return "projected image"; }},
                    model_);
}

int SensorModel::lines() const {
  return std::visit([](const auto& m) { return imageState(m).lines; }, model_);
}

int SensorModel::samples() const {
  return std::visit([](const auto& m) { return imageState(m).samples; }, model_);
}

EllipsoidRadii SensorModel::ellipsoid() const {
  return std::visit([](const auto& m) { return imageState(m).ellipsoid; }, model_);
}

SensorModel::Ground SensorModel::imageToGroundPoint(double line, double sample,
                                                    double heightM) const {
  return std::visit(Overloaded{[&](const FrameModel& m) {
                                 const GroundPoint g = m.imageToGround(line, sample, heightM);
                                 return Ground{{g.x, g.y, g.z}, g.status};
                               },
                               [&](const auto& m) {
                                 const GroundResult g = m.imageToGround(line, sample, heightM);
                                 return Ground{g.xyzM, g.status};
                               }},
                    model_);
}

SensorModel::Pixel SensorModel::groundToImagePoint(double x, double y, double z) const {
  return std::visit(Overloaded{[&](const FrameModel& m) {
                                 const ImagePoint p = m.groundToImage(x, y, z);
                                 return Pixel{p.line, p.sample, p.status};
                               },
                               [&](const auto& m) {
                                 const ImageResult p = m.groundToImage(x, y, z);
                                 return Pixel{p.line, p.sample, p.status};
                               }},
                    model_);
}

BatchSummary SensorModel::imageToGround(Executor& executor, LineSampleIn pixels,
                                        std::span<const double> heightsM, XyzOut ground,
                                        std::span<double> precisionM,
                                        std::span<PointStatus> status) const {
  return std::visit(
      Overloaded{[&](const FrameModel& m) {
                   return m.imageToGround(executor, pixels, heightsM, ground, precisionM, status);
                 },
                 [&](const auto& m) {
                   return m.imageToGroundBatch(executor, pixels, heightsM, ground, precisionM,
                                               status);
                 }},
      model_);
}

BatchSummary SensorModel::groundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                        std::span<double> precisionPx,
                                        std::span<PointStatus> status) const {
  return std::visit(
      Overloaded{[&](const FrameModel& m) {
                   return m.groundToImage(executor, ground, pixels, precisionPx, status);
                 },
                 [&](const auto& m) {
                   return m.groundToImageBatch(executor, ground, pixels, precisionPx, status);
                 }},
      model_);
}

BatchSummary SensorModel::imageToGround(LineSampleIn pixels, std::span<const double> heightsM,
                                        XyzOut ground, std::span<double> precisionM,
                                        std::span<PointStatus> status) const {
  return std::visit(
      Overloaded{[&](const FrameModel& m) {
                   return m.imageToGround(pixels, heightsM, ground, precisionM, status);
                 },
                 [&](const auto& m) {
                   return m.imageToGroundBatch(pixels, heightsM, ground, precisionM, status);
                 }},
      model_);
}

BatchSummary SensorModel::groundToImage(XyzIn ground, LineSampleOut pixels,
                                        std::span<double> precisionPx,
                                        std::span<PointStatus> status) const {
  return std::visit(
      Overloaded{[&](const FrameModel& m) {
                   return m.groundToImage(ground, pixels, precisionPx, status);
                 },
                 [&](const auto& m) {
                   return m.groundToImageBatch(ground, pixels, precisionPx, status);
                 }},
      model_);
}

}  // namespace swath
