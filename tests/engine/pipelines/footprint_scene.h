#pragma once
// What the pipeline tests of one sensor model over a DEM made for its footprint share: the DEM
// (synthetic relief at the centre of the footprint, on the ISD's ellipsoid, in an
// equirectangular SRS), a band read whole, the body-fixed points of the DEM's pixel centres,
// and the plane of image coordinates the orthoimage tests resample.

#include <swath/ellipsoid.h>
#include <swath/execution/executor.h>
#include <swath/geo_transform.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs_transform.h>
#include <swath/synthetic/synthetic_dem.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace swath::test {

/// A `size` x `size` DEM of `pixelM` metre pixels centred where `model` sees the centre of its
/// image at height 0, written to dir/dem.tif; returns its path.
inline std::filesystem::path writeFootprintDem(const SensorModel& model,
                                               const std::filesystem::path& dir, int size,
                                               double pixelM) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const auto c = model.imageToGroundPoint(model.lines() / 2.0, model.samples() / 2.0, 0.0);
  const EllipsoidRadii r = model.ellipsoid();
  const GeodeticPoint g =
      geodeticFromBody(c.xyzM[0], c.xyzM[1], c.xyzM[2], r.semiMajorM, r.semiMinorM, 1e-9);
  SyntheticDemOptions o;
  o.width = o.height = size;
  o.pixelSizeM = pixelM;
  o.centreLongitudeDeg = g.longitudeRad * kDeg;
  o.centreLatitudeDeg = g.latitudeRad * kDeg;
  o.srs = "+proj=eqc +lat_ts=" + std::to_string(o.centreLatitudeDeg) +
          " +lon_0=" + std::to_string(o.centreLongitudeDeg) + " +a=" +
          std::to_string(r.semiMajorM) + " +b=" + std::to_string(r.semiMinorM) +
          " +units=m +no_defs";
  o.craterCount = 10;
  o.regionalAmplitudeM = 300.0;
  o.roughAmplitudeM = 50.0;
  Executor executor({1});
  const SyntheticDem dem = makeSyntheticDem(o, executor);
  const std::filesystem::path path = dir / "dem.tif";
  writeGridBand(path, dem.grid, dem.heightsM, "height");
  return path;
}

inline std::vector<double> band(const RasterReader& r, int b) {
  std::vector<double> v(static_cast<std::size_t>(r.width()) * r.height());
  r.read(b, RasterWindow{0, 0, r.width(), r.height()}, std::span<double>(v));
  return v;
}

/// The body-fixed point of every DEM pixel centre, and its height.
struct DemPoints {
  std::vector<double> x, y, z, h;
};

inline DemPoints demPoints(const std::filesystem::path& path) {
  const RasterReader dem(path, SrsRequirement::required);
  DemPoints p;
  p.h = band(dem, 1);
  const std::size_t n = p.h.size();
  p.x.resize(n);
  p.y.resize(n);
  p.z = p.h;
  for (int r = 0; r < dem.height(); ++r) {
    for (int c = 0; c < dem.width(); ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * dem.width() + c;
      mapFromPixel(dem.geoTransform(), r + 0.5, c + 0.5, p.x[i], p.y[i]);
    }
  }
  std::vector<PointStatus> status(n);
  SrsTransform::bodyFromMap(dem.srs()).transform(XyzIn{p.x, p.y, p.z}, XyzOut{p.x, p.y, p.z},
                                                 status);
  return p;
}

/// The image the orthoimage tests resample: a plane of its own coordinates.
inline double planeOf(double line, double sample) { return 0.05 * line + 0.1 * sample; }

}  // namespace swath::test
