#pragma once
// Map coordinates and heights of a DEM's pixel centres -> body-fixed X, Y, Z of the DEM's own
// ellipsoid, a tile at a time: the closed form on a separable grid, OGR's batch transformation
// otherwise. Internal to the engine (dem2image; ortho uses the closed form's tables).

#include <swath/geo_transform.h>
#include <swath/soa_views.h>
#include <swath/srs.h>
#include <swath/srs_transform.h>

#include <mutex>
#include <optional>
#include <span>
#include <vector>

namespace swath::dem_to_image {

/// The part of a separable grid that does not depend on the height: each row's cos and sin of
/// latitude and the two radii of curvature terms of bodyFromGeodetic (ellipsoid.h), each
/// column's cos and sin of longitude.
struct SeparableTables {
  std::vector<double> cosLat, sinLat, radiusU, radiusZ;  // one per row
  std::vector<double> cosLon, sinLon;                    // one per column
};

SeparableTables makeSeparableTables(const SeparableGeodeticGrid& grid, double semiMajorM,
                                    double semiMinorM);

/// bodyFromGeodetic (ellipsoid.h) from a row's terms (cos and sin of latitude, the radii) and a
/// column's (cos and sin of longitude): the same operations in the same order.
inline void bodyFromTerms(double cosLat, double sinLat, double radiusU, double radiusZ,
                          double cosLon, double sinLon, double heightM, double& x, double& y,
                          double& z) {
  const double u = cosLat * (radiusU + heightM);
  z = sinLat * (radiusZ + heightM);
  x = u * cosLon;
  y = u * sinLon;
}

/// bodyFromTerms with the row's and column's terms looked up.
inline void bodyFromTables(const SeparableTables& t, int row, int column, double heightM,
                           double& x, double& y, double& z) {
  const auto r = static_cast<std::size_t>(row);
  const auto c = static_cast<std::size_t>(column);
  bodyFromTerms(t.cosLat[r], t.sinLat[r], t.radiusU[r], t.radiusZ[r], t.cosLon[c], t.sinLon[c],
                heightM, x, y, z);
}

/// bodyFromTables for `count` pixels of one row from `column0` on: the row's terms in locals
/// and the columns' through pointers, the four arrays distinct (__restrict), so that the loop
/// vectorises (a store through double* could otherwise alias the tables, which would be
/// re-read at every pixel); bodyFromTerms either way, so the same bits.
inline void bodyFromTablesRow(const SeparableTables& t, int row, int column0, std::size_t count,
                              const double* __restrict heightsM, double* __restrict x,
                              double* __restrict y, double* __restrict z) {
  const auto r = static_cast<std::size_t>(row);
  const double cosLat = t.cosLat[r], sinLat = t.sinLat[r];
  const double radiusU = t.radiusU[r], radiusZ = t.radiusZ[r];
  const double* const cosLon = t.cosLon.data() + column0;
  const double* const sinLon = t.sinLon.data() + column0;
  for (std::size_t c = 0; c < count; ++c) {
    bodyFromTerms(cosLat, sinLat, radiusU, radiusZ, cosLon[c], sinLon[c], heightsM[c], x[c],
                  y[c], z[c]);
  }
}

/// How a pipeline turns a DEM's pixels into body-fixed points. Shared by all threads; each
/// thread keeps its own OGR transformation (OgrScratch), cloned under the clone mutex.
class MapToBody {
 public:
  /// `forceOgr`: the OGR path even on a separable grid.
  MapToBody(const Srs& demSrs, const GeoTransform& gt, int width, int height, bool forceOgr);

  bool separable() const { return tables_.has_value(); }

  struct OgrScratch {
    std::optional<SrsTransform> transform;
    std::vector<PointStatus> status;
  };

  /// Body-fixed points of the window (x0, y0, width, height) of the DEM, row-major, from its
  /// heights (NaN where the DEM has none: those points come out NaN).
  void tile(int x0, int y0, int width, int height, std::span<const double> heightsM, XyzOut out,
            OgrScratch& scratch) const;
  /// Body-fixed points of arbitrary DEM pixels (rows[i], columns[i]) at heightsM[i]: the same
  /// arithmetic as tile(), for the approximate mode's lattice nodes and checks.
  void pixels(std::span<const int> rows, std::span<const int> columns,
              std::span<const double> heightsM, XyzOut out, OgrScratch& scratch) const;

 private:
  void cloneInto(OgrScratch& scratch) const;

  GeoTransform gt_;
  std::optional<SeparableTables> tables_;
  std::optional<SrsTransform> prototype_;
  mutable std::mutex cloneMutex_;
};

}  // namespace swath::dem_to_image
