#pragma once
/// Batch coordinate transformation between spatial reference systems through OGR
/// (OGRCoordinateTransformation::Transform on whole arrays, PROJ underneath), above all
/// between a DEM's SRS and the body-fixed Cartesian frame of the same ellipsoid or sphere:
/// map (x, y, height) <-> body-fixed (X, Y, Z), metres.
///
/// Axis order is fixed here, whatever the CRS's definition says: a geographic CRS's arrays
/// are (longitude, latitude, height) in degrees and metres (GDAL's traditional GIS order, set
/// explicitly, and extended to the IAU "Ographic" CRSs with a west-pointing longitude, which
/// GDAL's traditional order leaves latitude first); a projected CRS's are (easting, northing,
/// height); a geocentric one's (X, Y, Z). The height is above the CRS's own ellipsoid, along
/// its normal (PROJ's ellipsoidal height), also for a planetocentric-latitude CRS such as
/// IAU_2015:49902. West-positive longitudes stay west-positive: PROJ turns them into the
/// body-fixed frame's east-positive one.
///
/// Threads. An SrsTransform is not thread-safe (OGR's transformation keeps PROJ state and
/// this class keeps a scratch array). Give each thread its own: clone() makes an independent
/// copy cheaply, e.g. once per worker in the engine's per-thread scratch.

#include <swath/batch_summary.h>
#include <swath/geo_transform.h>
#include <swath/point_status.h>
#include <swath/soa_views.h>
#include <swath/srs.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

class OGRCoordinateTransformation;

namespace swath {

/// The body-fixed geocentric CRS (X, Y, Z in metres) of `srs`'s datum and ellipsoid: the
/// frame sensor models compute in, when the ISD's radii are the DEM's.
Srs bodyFixedSrsOf(const Srs& srs);

/// The geographic CRS (longitude, latitude in degrees) that `srs` is based on: `srs` itself
/// when it is geographic, the base of a projected CRS, the datum's of a geocentric one.
Srs geographicSrsOf(const Srs& srs);

class SrsTransform {
 public:
  /// From `source` to `target`. Throws swath::Error (INVALID_USE) with GDAL's reason when OGR
  /// finds no transformation between them (e.g. two different bodies).
  SrsTransform(const Srs& source, const Srs& target);
  ~SrsTransform();
  SrsTransform(SrsTransform&&) noexcept;
  SrsTransform& operator=(SrsTransform&&) noexcept;

  /// map (x, y, height) -> body-fixed (X, Y, Z) of the same ellipsoid.
  static SrsTransform bodyFromMap(const Srs& map);
  /// body-fixed (X, Y, Z) -> map (x, y, height).
  static SrsTransform mapFromBody(const Srs& map);

  const Srs& source() const { return source_; }
  const Srs& target() const { return target_; }

  /// An independent copy, for another thread.
  SrsTransform clone() const;

  /// Transforms every point of `in` into `out` in one OGR call. `out` may be `in` itself
  /// (the same arrays: in place). A point that fails (outside the projection's domain,
  /// non-finite input) gets NaN in `out` and PointStatus::outOfDomain (invalidInput for a
  /// non-finite input); the others ok. Throws swath::Error (INVALID_USE) only when the
  /// lengths disagree.
  BatchSummary transform(XyzIn in, XyzOut out, std::span<PointStatus> status) const;
  /// The same for 2-D points (height 0 where the transformation needs one).
  BatchSummary transform(XyIn in, XyOut out, std::span<PointStatus> status) const;

 private:
  SrsTransform(Srs source, Srs target, std::unique_ptr<OGRCoordinateTransformation> ct);
  BatchSummary run(std::size_t n, double* x, double* y, double* z,
                   std::span<PointStatus> status) const;

  Srs source_;
  Srs target_;
  std::unique_ptr<OGRCoordinateTransformation> ct_;
  mutable std::vector<int> success_;  // OGR's per-point flags, reused from batch to batch
};

/// The geodetic longitude of every column and latitude of every row of a raster grid, for the
/// SRSs where the one depends on the column only and the other on the row only: geographic
/// grids and equirectangular (plate carree) ones, north-up. Longitudes are east-positive
/// (negated from a west-positive CRS), as the body-fixed frame's; latitudes geodetic, on the
/// SRS's own ellipsoid.
///
/// Why: OGR transforms a few million points a second on one core (PROJ's pipeline per point,
/// measured 3.6-4.2 Mpts/s for Mars equirectangular -> body-fixed on this machine, loaded), far
/// below what a raster pipeline needs. On a separable grid, width + height transformations
/// give every pixel's longitude and latitude, and the body-fixed point follows from the
/// kernels' closed form (bodyFromGeodetic, with the row's and column's sines and cosines
/// computed once).
struct SeparableGeodeticGrid {
  std::vector<double> longitudeDeg;  ///< at each column's pixel centre (width values)
  std::vector<double> latitudeDeg;   ///< at each row's pixel centre (height values)
};

/// The separable grid of a width x height raster with geotransform `gt` in `map`, or nothing
/// when the grid is rotated, the SRS is not separable (polar stereographic, ...), or its base
/// is not a geographic CRS with geodetic latitude (IAU "Ocentric" ellipsoids). Separability
/// is not assumed from the projection's name: it is checked by transforming the corners, the
/// centre and a diagonal of the grid through OGR point by point and comparing (1e-9 degrees).
std::optional<SeparableGeodeticGrid> separableGeodeticGrid(const Srs& map, const GeoTransform& gt,
                                                           int width, int height);

/// How a DEM's ellipsoid compares with an ISD's (radii in metres).
struct RadiiComparison {
  double semiMajorDifferenceM = 0.0;  ///< DEM's minus ISD's
  double semiMinorDifferenceM = 0.0;
  bool agree = true;  ///< both differences within the tolerance
  /// When they do not agree: a one-line warning for the user, naming both sets of radii.
  std::string warning;
};

/// Compares `dem`'s semi-axes with the ISD's. They agree when each differs by at most
/// `toleranceM` (1 mm by default: radii are given to the metre or the 10 m in ISDs and IAU
/// reports, so any real difference is far larger). A disagreement means heights above the
/// DEM's ellipsoid are not heights above the ISD's; the pipelines convert through the DEM's
/// own ellipsoid and warn.
RadiiComparison compareRadii(const Srs& dem, double isdSemiMajorM, double isdSemiMinorM,
                             double toleranceM = 1e-3);

}  // namespace swath
