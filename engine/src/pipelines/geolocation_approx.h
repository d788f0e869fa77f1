#pragma once
// ortho-grid's bounded-error mode (--error-threshold PX, gdalwarp's -et): exact ray-DEM
// intersections on a lattice of cells of the arrays, interpolated in between, with the bound
// checked, not assumed. Internal to the engine.
//
// A cell is a block of kCellPoints x kCellPoints points of one row band of the arrays. Its
// four corners are intersected exactly; a point inside gets the bilinear blend of the corners'
// map coordinates (the DEM SRS's x and y) and the DEM's height there. Each cell is tested
// first: nine of its points (its centre, the four quarter points and the middles of its four
// sides) are intersected exactly, and the cell is accepted only when every one is within half
// the threshold of the interpolation. An error is measured in image pixels: the map
// difference through the inverse of the cell's own map-per-point Jacobian, times the step.
// A rejected cell is split in four and tried again, down to kSmallestCellPoints a side; below
// that, and a cell with a corner or check without a hit, with a DEM hole under an
// interpolated point, or too thin to hold checks, it is intersected point by point. Where a
// ridge hides what lies behind it the first hit jumps; the checks reject a cell such a jump
// crosses at one of its nine points, and the tests compare whole rasters with the exact mode
// (every valid point within the threshold, the same nodata mask).
// Deterministic per band, so the arrays are the same for any thread count.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>
#include <swath/soa_views.h>
#include <swath/surface/dem_intersection.h>
#include <swath/surface/dem_surface.h>

#include <cstddef>
#include <span>

namespace swath::pipelines {

/// Points a cell spans in each direction (its corners kCellPoints apart) to start with; a
/// rejected cell is split in four while its sides keep kSmallestCellPoints.
inline constexpr int kCellPoints = 16;
inline constexpr int kSmallestCellPoints = 8;

struct GeolocationApproxCounters {
  std::size_t interpolated = 0;        ///< points given interpolated coordinates
  std::size_t intersected = 0;         ///< exact intersections: corners, checks, rejected cells
  double largestCheckedErrorPx = 0.0;  ///< over the checks of the accepted cells
};

/// The hits of a row band of `rows` x `columns` points (row-major; pixels[k] the image pixel
/// of point k, `step` image pixels apart), into `hits` and `status` as DemIntersector leaves
/// them; interpolated points get ok, map x, y and height, and NaN body-fixed coordinates.
BatchSummary approximateBand(const DemIntersector& intersector, const DemSurface& dem,
                             Executor& executor, int rows, int columns, int step,
                             double thresholdPx, LineSampleIn pixels, DemHitsOut hits,
                             std::span<PointStatus> status, GeolocationApproxCounters& counters);

}  // namespace swath::pipelines
