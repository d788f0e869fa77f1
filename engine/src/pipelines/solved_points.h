#pragma once
// Which of a tile's points ortho resamples (those with a DEM height and a solution; the
// statuses of the others tallied) and the box of image coordinates they need. Internal to the
// engine (ortho).

#include <swath/batch_summary.h>
#include <swath/point_status.h>

#include <cstddef>
#include <span>

namespace swath::pipelines {

/// Of the tile (x0, y0, width pixels wide) of a raster `rasterWidth` pixels wide, row-major:
/// every point whose height is NaN (no DEM height) or whose status is not ok gets line NaN
/// (nodata, whatever the model left there); the others keep theirs. The statuses of the
/// points with a height are added to `summary` (counts, and the first failure by its index in
/// the whole raster, if `summary` has none yet). Returns the points without a height.
std::size_t keepSolvedPoints(std::span<const double> heights,
                             std::span<const PointStatus> status, std::span<double> line,
                             int x0, int y0, int width, std::size_t rasterWidth,
                             BatchSummary& summary);

/// The smallest and largest line and sample of the points inside the image (line 0 to
/// `lines`, sample 0 to `samples`; a NaN line is outside): infinities the wrong way round
/// (min +inf, max -inf) when none is.
struct ImageBox {
  double lineMin, lineMax, sampleMin, sampleMax;
};
ImageBox imageBoxOf(std::span<const double> line, std::span<const double> sample, double lines,
                    double samples);

}  // namespace swath::pipelines
