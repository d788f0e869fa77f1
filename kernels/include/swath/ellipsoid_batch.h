#pragma once
/// The batch faces of the ellipsoid (ellipsoid.h): heights of many body-fixed points (the
/// formula behind computeEllipsoidElevation), and body-fixed points from geodetic latitude,
/// longitude and height.

#include <swath/batch_summary.h>
#include <swath/ellipsoid.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

struct Ellipsoid {
  double semiMajorM = 0.0;  ///< equatorial
  double semiMinorM = 0.0;  ///< polar
};

/// Both throw swath::Error when a semi-axis is not positive and finite.

/// Height of each point, iterated to desiredPrecisionM; achievedPrecisionM (may be empty: not
/// written) gets the last change. Status as geodeticHeight (notConverged after maxIterations
/// keeps the latest). The points run as SIMD lanes, each giving geodeticHeight's bits.
BatchSummary ellipsoidHeightBatch(const Ellipsoid& e, XyzIn points, double desiredPrecisionM,
                                  std::span<double> heightsM, std::span<double> achievedPrecisionM,
                                  std::span<PointStatus> status,
                                  int maxIterations = kEllipsoidMaxIterations);

/// Body-fixed point of each (latitude, longitude) in radians and height in metres: SIMD lanes
/// giving bodyFromGeodetic's bits.
BatchSummary bodyFromGeodeticBatch(const Ellipsoid& e, std::span<const double> latitudesRad,
                                   std::span<const double> longitudesRad,
                                   std::span<const double> heightsM, XyzOut points,
                                   std::span<PointStatus> status);

}  // namespace swath
