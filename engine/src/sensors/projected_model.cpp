// The projected image: pixels through the geotransform to the map, the map through OGR to
// longitude and latitude, and those onto the ISD's ellipsoid at the requested height. The scalar
// faces are batches of one point, so that both give the same values.
#include "sensors/batch_slices.h"

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/sensors/projected_model.h>
#include <swath/srs.h>
#include <swath/srs_transform.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <vector>

namespace swath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr const char* kImageToGround = "ProjectedModel::imageToGroundBatch";
constexpr const char* kGroundToImage = "ProjectedModel::groundToImageBatch";
// Geodetic latitude of a ground point: far below a map's rounding.
constexpr double kGeodeticPrecisionM = 1e-9;

GeoTransformInverse checkedInverse(const GeoTransform& gt) {
  try {
    return invertGeoTransform(gt);
  } catch (const Error& e) {
    throw Error(Error::INVALID_SENSOR_MODEL_STATE,
                "Projected image: the geotransform cannot be inverted (" + e.getMessage() + ")",
                "ProjectedModel");
  }
}

}  // namespace

/// The map -> geographic and geographic -> map transformations, cloned once per thread from a
/// prototype (an OGR transformation is not thread-safe; cloning reads the prototype, so it is
/// serialised).
struct ProjectedModel::Projections {
  struct Pair {
    SrsTransform geographicFromMap;
    SrsTransform mapFromGeographic;
  };
  Pair prototype;
  bool longitudePositiveWest = false;
  std::mutex cloning;
  tbb::enumerable_thread_specific<Pair> local;

  explicit Projections(const std::string& projection)
      : prototype(makePair(Srs::fromUserInput(projection))),
        local([this] {
          const std::lock_guard lock(cloning);
          return Pair{prototype.geographicFromMap.clone(), prototype.mapFromGeographic.clone()};
        }) {
    longitudePositiveWest = prototype.geographicFromMap.target().longitudePositiveWest;
  }

  static Pair makePair(const Srs& map) {
    const Srs geographic = geographicSrsOf(map);
    return Pair{SrsTransform(map, geographic), SrsTransform(geographic, map)};
  }
};

ProjectedModel::ProjectedModel(ProjectedState state)
    : state_(std::move(state)),
      camera_(state_.camera),
      inverse_(checkedInverse(state_.geoTransform)),
      projections_(std::make_shared<Projections>(state_.projection)) {}

ProjectedModel::~ProjectedModel() = default;
ProjectedModel::ProjectedModel(const ProjectedModel&) = default;
ProjectedModel::ProjectedModel(ProjectedModel&&) noexcept = default;

GroundResult ProjectedModel::imageToGround(double line, double sample, double heightM) const {
  GroundResult out;
  double x = 0.0, y = 0.0, z = 0.0, precision = 0.0;
  PointStatus status = PointStatus::invalidInput;
  imageToGroundBatch({std::span(&line, 1), std::span(&sample, 1)}, std::span(&heightM, 1),
                     {std::span(&x, 1), std::span(&y, 1), std::span(&z, 1)},
                     std::span(&precision, 1), std::span(&status, 1));
  out.xyzM = {x, y, z};
  out.achievedPrecisionM = precision;
  out.status = status;
  return out;
}

ImageResult ProjectedModel::groundToImage(double x, double y, double z) const {
  ImageResult out;
  double precision = 0.0;
  PointStatus status = PointStatus::invalidInput;
  groundToImageBatch({std::span(&x, 1), std::span(&y, 1), std::span(&z, 1)},
                     {std::span(&out.line, 1), std::span(&out.sample, 1)},
                     std::span(&precision, 1), std::span(&status, 1));
  out.achievedPrecisionPx = precision;
  out.status = status;
  return out;
}

BatchSummary ProjectedModel::imageToGroundBatch(LineSampleIn pixels,
                                                std::span<const double> heightsM, XyzOut ground,
                                                std::span<double> precisionM,
                                                std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  batch_slices::checkImageToGround(kImageToGround, n, pixels, heightsM, ground, precisionM);
  // Map x, y into the output's x and y, then longitude and latitude in place.
  for (std::size_t i = 0; i < n; ++i) {
    mapFromPixel(state_.geoTransform, pixels.line[i], pixels.sample[i], ground.x[i],
                 ground.y[i]);
  }
  Projections::Pair& p = projections_->local.local();
  p.geographicFromMap.transform(XyIn{ground.x, ground.y}, XyOut{ground.x, ground.y}, status);
  const double sign = projections_->longitudePositiveWest ? -1.0 : 1.0;
  const EllipsoidRadii& e = state_.camera.ellipsoid;
  const bool oneHeight = heightsM.size() == 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = heightsM[oneHeight ? 0 : i];
    if (status[i] == PointStatus::ok && !std::isfinite(h)) status[i] = PointStatus::invalidInput;
    if (status[i] != PointStatus::ok) {
      ground.x[i] = ground.y[i] = ground.z[i] = kNaN;
      if (!precisionM.empty()) precisionM[i] = kNaN;
      continue;
    }
    const EcefVector b = bodyFromGeodetic(ground.y[i] * kRadPerDeg,
                                          sign * ground.x[i] * kRadPerDeg, h, e.semiMajorM,
                                          e.semiMinorM);
    ground.x[i] = b.x;
    ground.y[i] = b.y;
    ground.z[i] = b.z;
    // Closed form: the point is at height h to its rounding.
    if (!precisionM.empty()) precisionM[i] = 0.0;
  }
  return BatchSummary::of(status);
}

BatchSummary ProjectedModel::groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                                std::span<double> precisionPx,
                                                std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes(kGroundToImage, n, ground, pixels);
  batch_slices::checkOptional(kGroundToImage, n, precisionPx.size(), "precision");
  const double sign = projections_->longitudePositiveWest ? -1.0 : 1.0;
  const EllipsoidRadii& e = state_.camera.ellipsoid;
  // Longitude and latitude (degrees) into the output's sample and line, then map x, y.
  for (std::size_t i = 0; i < n; ++i) {
    const GeodeticPoint g = geodeticFromBody(ground.x[i], ground.y[i], ground.z[i],
                                             e.semiMajorM, e.semiMinorM, kGeodeticPrecisionM);
    pixels.sample[i] = sign * g.longitudeRad / kRadPerDeg;
    pixels.line[i] = g.latitudeRad / kRadPerDeg;
  }
  Projections::Pair& p = projections_->local.local();
  p.mapFromGeographic.transform(XyIn{pixels.sample, pixels.line}, XyOut{pixels.sample, pixels.line},
                                status);
  for (std::size_t i = 0; i < n; ++i) {
    if (status[i] != PointStatus::ok) {
      pixels.line[i] = pixels.sample[i] = kNaN;
      if (!precisionPx.empty()) precisionPx[i] = kNaN;
      continue;
    }
    const double x = pixels.sample[i], y = pixels.line[i];
    pixelFromMap(inverse_, x, y, pixels.line[i], pixels.sample[i]);
    if (!precisionPx.empty()) precisionPx[i] = 0.0;
  }
  return BatchSummary::of(status);
}

BatchSummary ProjectedModel::imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                                std::span<const double> heightsM, XyzOut ground,
                                                std::span<double> precisionM,
                                                std::span<PointStatus> status) const {
  batch_slices::checkImageToGround(kImageToGround, status.size(), pixels, heightsM, ground,
                                   precisionM);
  return batch_slices::sliceImageToGround(
      executor, pixels, heightsM, ground, precisionM, status,
      [&](LineSampleIn p, std::span<const double> h, XyzOut g, std::span<double> pr,
          std::span<PointStatus> st) { return imageToGroundBatch(p, h, g, pr, st); });
}

BatchSummary ProjectedModel::groundToImageBatch(Executor& executor, XyzIn ground,
                                                LineSampleOut pixels,
                                                std::span<double> precisionPx,
                                                std::span<PointStatus> status) const {
  checkBatchSizes(kGroundToImage, status.size(), ground, pixels);
  batch_slices::checkOptional(kGroundToImage, status.size(), precisionPx.size(), "precision");
  return batch_slices::sliceGroundToImage(
      executor, ground, pixels, precisionPx, status,
      [&](XyzIn g, LineSampleOut p, std::span<double> pr, std::span<PointStatus> st,
          std::size_t, std::size_t) { return groundToImageBatch(g, p, pr, st); });
}

}  // namespace swath
