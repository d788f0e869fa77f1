#pragma once
// The line scanner's groundToImage over one tile of DEM pixels, warm-started from pixel to
// pixel. Internal to the engine (dem2image and ortho).
//
// Neighbouring DEM pixels are seen by neighbouring image pixels, so each point starts from
// the line and sample extrapolated from the two points before it in its chain and is solved
// by the fast projector (line_scan_projector.h): typically one evaluation of its
// tabulated-pose residual. The first column is one chain, down the tile; every row is then a
// chain from its first point. Rows do not depend on one another, so a remove-closed
// distortion's rows run as SIMD lanes (a column at a time: the pose table's poses, the
// projections, the detector curves and the Newton steps of many rows together), each point
// still solve()'s bit for bit; only the tile's first point starts from the model's look-up
// tables. The chains never leave the tile, and tiles are fixed by the output's blocks, so the
// output is the same bit for bit for any thread count.

#include "sensors/line_scan_projector.h"

#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <cstddef>
#include <span>

namespace swath::dem_to_image {

struct WarmCounters {
  /// Evaluations of the fast projector's residual.
  std::size_t evaluations = 0;
  /// Points handed to the model's cold-started exact groundToImage.
  std::size_t coldStarts = 0;
};

/// groundToImage of the tile's width x height points (row-major); points with noHeight set
/// are skipped (status invalidInput, pixels untouched).
void lineScanTile(const line_scan::LineScanProjector& projector, XyzIn ground,
                  std::span<const unsigned char> noHeight, int width, int height,
                  LineSampleOut pixels, std::span<PointStatus> status, WarmCounters& counters);

}  // namespace swath::dem_to_image
