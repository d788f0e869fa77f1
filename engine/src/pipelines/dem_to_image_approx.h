#pragma once
// dem2image's bounded-error mode (--error-threshold PX, gdalwarp's -et): exact solutions on a
// lattice of cells in each tile, interpolated in between, with the bound checked, not assumed.
//
// A cell is a block of DEM pixels (32 x 32 to start with). Its four corner pixels are solved
// exactly at the lowest and the highest DEM height inside the cell; a pixel's image point is
// the bilinear blend of the corners at each of the two heights, then the linear blend between
// the two by its own height (a DEM pixel's image point moves along a nearly straight line as
// its height changes: the ray's parallax). Each cell is then tested: five of its own pixels
// (its centre, its lowest and highest, two quarter points) are solved exactly at their own
// heights, and the cell is accepted only when all five are within half the threshold, in line
// and in sample; otherwise it is split in four and tried again, down to 4 x 4 pixels, below
// which it is solved exactly pixel by pixel. So are cells with a DEM nodata pixel or a corner
// or check without a solution (split first, the same way: a hole or the image's edge costs
// the cells around it, not the whole start cell), and every interpolated pixel within the
// threshold of the image's edge (so that the nodata mask is the exact one).
//
// The check samples a cell, it does not bound it mathematically: tests compare whole rasters
// with the exact output (every valid pixel within the threshold, the same nodata mask).
// Deterministic per tile, so the output is the same for any thread count.

#include "dem_to_image_body.h"
#include "sensors/line_scan_projector.h"

#include <swath/sensors/sensor_model.h>

#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

namespace swath::dem_to_image {

/// The exact groundToImage of the pipeline over a row-major block of points: width x height,
/// points with noHeight set skipped. Called a few times a tile, never per point.
class ExactSolver {
 public:
  virtual ~ExactSolver() = default;
  virtual void solve(XyzIn ground, std::span<const unsigned char> noHeight, int width,
                     int height, LineSampleOut pixels, std::span<PointStatus> status) const = 0;
};

/// The pipelines' exact groundToImage: the line scanner's warm-started fast projector
/// (dem_to_image_line_scan.h) when there is one, the model's batch otherwise. Counts the
/// projector's evaluations and cold starts into `evaluations` and `coldStarts` when given.
class ModelSolver final : public ExactSolver {
 public:
  ModelSolver(const SensorModel& model, const line_scan::LineScanProjector* projector,
              std::atomic<std::size_t>* evaluations = nullptr,
              std::atomic<std::size_t>* coldStarts = nullptr)
      : model_(model), projector_(projector), evaluations_(evaluations), coldStarts_(coldStarts) {}

  void solve(XyzIn ground, std::span<const unsigned char> noHeight, int width, int height,
             LineSampleOut pixels, std::span<PointStatus> status) const override;

 private:
  const SensorModel& model_;
  const line_scan::LineScanProjector* projector_;
  std::atomic<std::size_t>* evaluations_;
  std::atomic<std::size_t>* coldStarts_;
};

struct ApproxCounters {
  std::size_t interpolated = 0;   ///< pixels given an interpolated image point
  std::size_t exact = 0;          ///< pixels solved exactly (edges, nodata, failed cells)
  std::size_t solves = 0;         ///< exact solutions of lattice corners and checks
  double largestCheckedErrorPx = 0.0;  ///< over the checks of the accepted cells
};

/// Buffers reused from tile to tile.
struct ApproxScratch {
  std::vector<int> rows, columns;
  std::vector<double> h, x, y, z, line, sample;
  std::vector<PointStatus> status;
  std::vector<unsigned char> noHeight;
  std::vector<std::size_t> edgePixels;
};

/// The image points of the tile (x0, y0, width, height) of the DEM, heights `heightsM` (NaN
/// where noHeight is set), into `pixels` and `status` (as the exact path leaves them: ok
/// with a point, invalidInput where noHeight, the model's status otherwise).
void approximateTile(const MapToBody& mapToBody, const ExactSolver& solver, int x0, int y0,
                     int width, int height, std::span<const double> heightsM,
                     std::span<const unsigned char> noHeight, double lines, double samples,
                     double thresholdPx, LineSampleOut pixels, std::span<PointStatus> status,
                     ApproxScratch& scratch, MapToBody::OgrScratch& ogr,
                     ApproxCounters& counters);

}  // namespace swath::dem_to_image
