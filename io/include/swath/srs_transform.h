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
