#pragma once
/// Where image pixels' rays meet a DEM: the first crossing of the terrain seen from the camera,
/// so that a ridge hides what lies behind it.
///
/// Method. The ray of a pixel is the line through its ground points at two geodetic heights of
/// the ISD's ellipsoid, one above the DEM's highest point and one below its lowest (the sensor
/// model's imageToGround); a SAR's pixel sees along its range-Doppler circle instead, followed
/// by height between the two. Along that segment, from the camera's end, the height of the ray
/// above the DEM's ellipsoid minus the DEM's height there is sampled every half DEM pixel of
/// horizontal travel until it changes sign, or further where the ray is so far above the
/// terrain that the DEM's steepest slope cannot bring it down within the step (such a step
/// skips no crossing, and a few of them bring a ray from the top to the terrain); the crossing
/// is then refined by the Illinois variant of regula falsi. Every step runs on whole batches.
/// Warm start: a ray whose height above the DEM can be shown to fall all along its segment
/// (its own descent, at least the descent at its lower end since height is convex along a
/// line, outruns the steepest rise of the terrain near it, and no nodata lies near it) meets
/// the terrain once, so that any bracket holds its first crossing. Such a ray, between two
/// solved neighbours of its batch, starts where they met the DEM and takes secant steps,
/// never beyond where that fall rate proves the crossing lies; other rays march.
/// From the body-fixed frame to the DEM's pixels: in closed form on a grid affine in geodetic
/// longitude and latitude (geographic and equirectangular DEMs: geodeticFromBody, then the
/// grid's steps); on any other, one OGR transformation of the batch's points per step.
///
/// Statuses: ok; noIntersection (the ray misses the body, or crosses no DEM height inside the
/// DEM, e.g. it leaves the raster or meets nodata first); the sensor model's own status where
/// it has no ray; notConverged when the refinement does not reach the tolerance.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>
#include <swath/point_status.h>
#include <swath/sensors/sensor_model.h>
#include <swath/soa_views.h>
#include <swath/surface/dem_surface.h>

#include <memory>
#include <span>

namespace swath {

struct DemIntersectionOptions {
  /// Refinement stops once the ray's height above the DEM is at most this (metres).
  double toleranceM = 1.0e-6;
  int maxIterations = 60;
  /// Horizontal travel between samples of the search, DEM pixels.
  double stepPixels = 0.5;
  /// Body-fixed points to DEM pixels in closed form (geodetic latitude and longitude, then
  /// the grid's affine steps) on geographic and equirectangular grids; false: OGR for every
  /// point, as on other grids.
  bool closedForm = true;
  /// Longer steps where the ray is too far above the terrain to meet it within them (by the
  /// DEM's steepest slope and the ray's own descent), and no more steps once the ray is off
  /// the DEM and moving away from it (neither on a SAR's circles); false: every step is
  /// stepPixels, to the segment's end.
  bool adaptiveSteps = true;
  /// Rays between every eighth ray of a batch start their search where their two
  /// solved neighbours met the DEM, where it can be proven that such a ray crosses the
  /// terrain once (see the method); false: every ray marches from the top. Part of the
  /// adaptive steps.
  bool warmStart = true;
};

/// Where the rays met the DEM: body-fixed point, its map coordinates in the DEM's SRS, and its
/// height above the DEM's ellipsoid (the DEM's height there, to the tolerance).
struct DemHitsOut {
  XyzOut bodyM;
  std::span<double> mapX;
  std::span<double> mapY;
  std::span<double> heightM;
};

/// What the searches of an intersector have cost so far, over every call and thread.
struct DemSearchCounts {
  long rays = 0;         ///< with a segment to search (the others miss before any sample)
  long evaluations = 0;  ///< heights of the DEM sampled
  long warmStarted = 0;  ///< rays that started from their neighbours' crossings and kept to it
};

class DemIntersector {
 public:
  /// `model` and `dem` must outlive the intersector. The DEM and the ISD may have different
  /// radii: heights are compared above the DEM's own ellipsoid.
  DemIntersector(const SensorModel& model, const DemSurface& dem,
                 DemIntersectionOptions options = {});
  ~DemIntersector();
  DemIntersector(DemIntersector&&) noexcept;

  /// Every pixel's first crossing, serially. Every span has the batch's length: Error
  /// (INVALID_USE) before any point is touched.
  BatchSummary intersect(LineSampleIn pixels, DemHitsOut hits,
                         std::span<PointStatus> status) const;
  /// The same sliced over `executor`'s threads; identical results for any thread count.
  BatchSummary intersect(Executor& executor, LineSampleIn pixels, DemHitsOut hits,
                         std::span<PointStatus> status) const;

  /// Geodetic longitude and latitude (degrees, on the DEM's ellipsoid; longitudes in -180..180)
  /// of points in the DEM's map coordinates, in place, by the closed form the search used, on
  /// a grid affine in them (geographic and equirectangular DEMs): no OGR transformation.
  /// Returns false, touching nothing, on any other grid. NaN stays NaN.
  bool geographicFromMap(std::span<double> x, std::span<double> y) const;

  DemSearchCounts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swath
