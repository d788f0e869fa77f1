// Map -> body-fixed for the DEM-to-image pipeline (dem_to_image_body.h).
#include "dem_to_image_body.h"

#include <swath/pipelines/dem_to_image.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace swath::dem_to_image {

SeparableTables makeSeparableTables(const SeparableGeodeticGrid& grid, double semiMajorM,
                                    double semiMinorM) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  SeparableTables t;
  const std::size_t rows = grid.latitudeDeg.size();
  t.cosLat.resize(rows);
  t.sinLat.resize(rows);
  t.radiusU.resize(rows);
  t.radiusZ.resize(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    // As bodyFromGeodetic: the support function of the meridian ellipse at the normal, then
    // a^2 / support and b^2 / support, the distances along the normal's two components.
    const double lat = grid.latitudeDeg[r] * kRadPerDeg;
    const double cosLat = std::cos(lat);
    const double sinLat = std::sin(lat);
    const double an = semiMajorM * cosLat;
    const double bn = semiMinorM * sinLat;
    const double support = std::sqrt(an * an + bn * bn);
    t.cosLat[r] = cosLat;
    t.sinLat[r] = sinLat;
    t.radiusU[r] = semiMajorM * semiMajorM / support;
    t.radiusZ[r] = semiMinorM * semiMinorM / support;
  }
  const std::size_t columns = grid.longitudeDeg.size();
  t.cosLon.resize(columns);
  t.sinLon.resize(columns);
  for (std::size_t c = 0; c < columns; ++c) {
    const double lon = grid.longitudeDeg[c] * kRadPerDeg;
    t.cosLon[c] = std::cos(lon);
    t.sinLon[c] = std::sin(lon);
  }
  return t;
}

MapToBody::MapToBody(const Srs& demSrs, const GeoTransform& gt, int width, int height,
                     bool forceOgr)
    : gt_(gt) {
  if (!forceOgr) {
    if (const auto grid = separableGeodeticGrid(demSrs, gt, width, height)) {
      tables_ = makeSeparableTables(*grid, demSrs.semiMajorM, demSrs.semiMinorM);
      return;
    }
  }
  prototype_ = SrsTransform::bodyFromMap(demSrs);
}

void MapToBody::tile(int x0, int y0, int width, int height, std::span<const double> heightsM,
                     XyzOut out, OgrScratch& scratch) const {
  if (tables_) {
    const auto w = static_cast<std::size_t>(width);
    for (int r = 0; r < height; ++r) {
      const std::size_t i = static_cast<std::size_t>(r) * w;
      bodyFromTablesRow(*tables_, y0 + r, x0, w, heightsM.data() + i, out.x.data() + i,
                        out.y.data() + i, out.z.data() + i);
    }
    return;
  }
  cloneInto(scratch);
  std::size_t i = 0;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c, ++i) {
      mapFromPixel(gt_, y0 + r + 0.5, x0 + c + 0.5, out.x[i], out.y[i]);
      out.z[i] = heightsM[i];
    }
  }
  scratch.status.resize(out.size());
  // One OGR call for the whole tile, in place.
  scratch.transform->transform(out, out, scratch.status);
}

void MapToBody::cloneInto(OgrScratch& scratch) const {
  if (scratch.transform) return;
  // OGR's Clone reads the prototype's PROJ objects: one thread at a time.
  const std::lock_guard<std::mutex> lock(cloneMutex_);
  scratch.transform = prototype_->clone();
}

void MapToBody::pixels(std::span<const int> rows, std::span<const int> columns,
                       std::span<const double> heightsM, XyzOut out, OgrScratch& scratch) const {
  const std::size_t n = rows.size();
  if (tables_) {
    for (std::size_t i = 0; i < n; ++i) {
      bodyFromTables(*tables_, rows[i], columns[i], heightsM[i], out.x[i], out.y[i], out.z[i]);
    }
    return;
  }
  cloneInto(scratch);
  for (std::size_t i = 0; i < n; ++i) {
    mapFromPixel(gt_, rows[i] + 0.5, columns[i] + 0.5, out.x[i], out.y[i]);
    out.z[i] = heightsM[i];
  }
  scratch.status.resize(n);
  scratch.transform->transform(out, out, scratch.status);
}

}  // namespace swath::dem_to_image

namespace swath {

DemBodyPoints demBodyPoints(const RasterReader& dem, const RasterWindow& window,
                            MapToBodyPath path) {
  const dem_to_image::MapToBody mapToBody(dem.srs(), dem.geoTransform(), dem.width(),
                                          dem.height(), path == MapToBodyPath::ogr);
  const std::size_t n = window.pixelCount();
  std::vector<double> heights(n);
  dem.read(1, window, heights);
  const std::optional<double> nodata = dem.nodata(1);
  for (double& h : heights) {
    if (nodata && h == *nodata) h = std::numeric_limits<double>::quiet_NaN();
  }
  DemBodyPoints out;
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  out.separable = mapToBody.separable();
  dem_to_image::MapToBody::OgrScratch scratch;
  mapToBody.tile(window.x0, window.y0, window.width, window.height, heights,
                 XyzOut{out.x, out.y, out.z}, scratch);
  return out;
}

}  // namespace swath
