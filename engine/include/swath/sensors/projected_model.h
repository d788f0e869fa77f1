#pragma once
/// A projected image (USGS_ASTRO_PROJECTED_SENSOR_MODEL): a line scanner's image resampled onto
/// a map, whose pixels are the map's. The reference's plugin builds it from any line-scan ISD
/// that carries `geotransform` and `projection` (USGSCSM 2.1.0 UsgsAstroProjectedSensorModel;
/// docs/sensor_conventions.md §2.6).
///
/// Geometry (QUIRKS S10): pixel (line, sample) is map point x, y = the geotransform of (line,
/// sample) (GDAL's convention, no half pixel); the map's inverse projection (PROJ, through OGR)
/// gives its longitude and latitude; imageToGround(line, sample, h) is the body-fixed point at
/// geodetic height h there, on the ISD's ellipsoid (where the map's ellipsoid differs, longitude
/// and latitude are carried over unchanged, as PROJ does between two ellipsoids without a datum
/// shift). groundToImage is the reverse: the point's longitude and latitude on the ISD's
/// ellipsoid, projected, through the inverse geotransform. The reference passes an
/// uninitialised height to PROJ; swath passes h.
///
/// The camera is kept for what needs the image's acquisition (swath info), not for the
/// geometry, which is the map's.

#include <swath/batch_summary.h>
#include <swath/point_status.h>
#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/sensor_state.h>
#include <swath/soa_views.h>

#include <memory>
#include <span>

namespace swath {

class Executor;

class ProjectedModel {
 public:
  /// Throws Error (INVALID_SENSOR_MODEL_STATE) for a camera state LineScanModel refuses, a
  /// geotransform that cannot be inverted; Error (INVALID_USE) quoting the projection when OGR
  /// does not understand it.
  explicit ProjectedModel(ProjectedState state);
  ~ProjectedModel();
  ProjectedModel(const ProjectedModel&);
  ProjectedModel(ProjectedModel&&) noexcept;
  ProjectedModel& operator=(const ProjectedModel&) = delete;
  ProjectedModel& operator=(ProjectedModel&&) = delete;

  const ProjectedState& state() const { return state_; }
  const LineScanModel& camera() const { return camera_; }

  /// outOfDomain where the map has no longitude and latitude (outside the projection).
  GroundResult imageToGround(double line, double sample, double heightM) const;
  ImageResult groundToImage(double x, double y, double z) const;

  /// The batch faces: one OGR transformation per call; the same values as the scalar faces.
  BatchSummary imageToGroundBatch(LineSampleIn pixels, std::span<const double> heightsM,
                                  XyzOut ground, std::span<double> precisionM,
                                  std::span<PointStatus> status) const;
  BatchSummary groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;
  /// The same sliced by `executor`; identical results for any thread count.
  BatchSummary imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                  std::span<const double> heightsM, XyzOut ground,
                                  std::span<double> precisionM,
                                  std::span<PointStatus> status) const;
  BatchSummary groundToImageBatch(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;

 private:
  struct Projections;  // the map's OGR transformations, one pair per thread
  ProjectedState state_;
  LineScanModel camera_;
  GeoTransformInverse inverse_;
  std::shared_ptr<Projections> projections_;
};

}  // namespace swath
