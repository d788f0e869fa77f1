#pragma once
/// One of the sensor models swath builds from an ISD, behind one face: the CLI and the
/// pipelines ask imageToGround and groundToImage of whole batches without caring which model an
/// ISD describes. The model is chosen once (std::variant), never per point.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/frame_model.h>
#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/projected_model.h>
#include <swath/sensors/push_frame_model.h>
#include <swath/sensors/sar_model.h>
#include <swath/soa_views.h>

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <variant>

namespace swath {

class SensorModel {
 public:
  /// readIsd, the state with ALE's conventions, then the model. Throws swath::Error naming the
  /// file for anything that stops a model being built.
  static SensorModel fromIsdFile(const std::filesystem::path& isdPath);
  static SensorModel fromIsd(const Isd& isd);

  /// "frame camera", "line scanner", "push frame", "SAR" or "projected image".
  std::string kindName() const;
  int lines() const;
  int samples() const;
  EllipsoidRadii ellipsoid() const;

  /// The line scanner behind the facade, or nullptr for any other model (a projected image's
  /// camera included: its pixels are the map's): for pipelines that use
  /// what only the line scanner offers (its exact detector-line residual, a warm start).
  const LineScanModel* lineScanModel() const { return std::get_if<LineScanModel>(&model_); }
  /// The SAR behind the facade, or nullptr: its pixels see along circles, not rays.
  const SarModel* sarModel() const { return std::get_if<SarModel>(&model_); }

  /// One point through the model's scalar face: body-fixed x, y, z (m) and a status.
  struct Ground {
    std::array<double, 3> xyzM;
    PointStatus status;
  };
  struct Pixel {
    double line, sample;
    PointStatus status;
  };
  Ground imageToGroundPoint(double line, double sample, double heightM) const;
  Pixel groundToImagePoint(double x, double y, double z) const;

  /// Body-fixed points where the pixels' rays meet the surface at the given geodetic heights
  /// (one per point, or one for all); precision (m) may be empty.
  BatchSummary imageToGround(Executor& executor, LineSampleIn pixels,
                             std::span<const double> heightsM, XyzOut ground,
                             std::span<double> precisionM, std::span<PointStatus> status) const;

  /// The serial kernels behind the two above, for a caller that slices the batch itself.
  BatchSummary imageToGround(LineSampleIn pixels, std::span<const double> heightsM, XyzOut ground,
                             std::span<double> precisionM, std::span<PointStatus> status) const;
  BatchSummary groundToImage(XyzIn ground, LineSampleOut pixels, std::span<double> precisionPx,
                             std::span<PointStatus> status) const;

  /// The pixels that see body-fixed points; precision (px) may be empty.
  BatchSummary groundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                             std::span<double> precisionPx, std::span<PointStatus> status) const;

 private:
  using Model =
      std::variant<FrameModel, LineScanModel, PushFrameModel, SarModel, ProjectedModel>;
  explicit SensorModel(Model model) : model_(std::move(model)) {}
  Model model_;
};

}  // namespace swath
