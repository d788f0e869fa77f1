#pragma once
// Blocks of ground pixels that no pixel of the image sees, told from each block's boundary
// alone, so that a pipeline writes them as nodata without solving their pixels: a regional
// DEM under one CTX strip is mostly such blocks, and the tiles along a footprint's edge are
// partly. Internal to the engine (dem2image, ortho).
//
// Why the boundary decides. At one height h, groundToImage maps a block (a rectangle of
// ground) continuously and one to one into the image plane. The image rectangle R is
// connected, so it meets the mapped block only if it meets the mapped boundary curve or lies
// wholly inside that curve. The block's pixels have heights between its lowest and highest,
// h0 and h1; as a pixel's height goes from h0 to h1 its image point moves along a nearly
// straight path (the ray's parallax). So a block is declared outside when, with its boundary
// pixel centres solved at h0 and at h1 (every kBoundaryStep pixels and each corner):
//  - every boundary point has a solution (status ok, finite coordinates);
//  - no segment between consecutive boundary points at either height, nor between a point's
//    two heights, comes within a margin of R. The margin is a quarter of the longest such
//    segment plus kMarginPx: the mapped boundary between two samples bows away from their
//    chord by a small fraction of its length for any smooth camera;
//  - R's centre is inside neither closed curve (the whole image seen inside the block);
//  - the parallax of every boundary point is at most a quarter of R's smaller side, so that R
//    cannot lie between the curves of the two heights without touching one.
// The curves are first clamped to R grown by a quarter of its size on every side: a line
// scanner's points beyond its pose table have estimated lines only (line_scan_projector.h),
// scattered but beyond the table's ends, which are a quarter of the image from it. Clamping
// moves no point into R and is continuous, so the argument holds on the clamped curves.
// A tile is tried whole, then in quarters down to kSmallestBlock pixels, but only where its
// boundary is neither wholly outside nor wholly inside R (a footprint's edge crosses it): a
// tile the image sees whole costs one test (2 x 128 solves of its 65,536 pixels), and the
// footprint's edge a few more. Anything not declared outside is solved pixel by pixel as
// without the test: the test only skips work, and tests compare whole rasters with the test
// disabled.

#include "dem_to_image_approx.h"

#include <swath/dem_heights.h>
#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <algorithm>
#include <limits>
#include <span>
#include <vector>

namespace swath::pipelines {

/// Pixels between two solved boundary points of a block.
inline constexpr int kBoundaryStep = 8;
/// The smallest margin kept around the image, in image pixels.
inline constexpr double kMarginPx = 2.0;
/// Blocks are not split below this many pixels a side.
inline constexpr int kSmallestBlock = 32;
/// The mark markPixelsOutsideImage leaves in a pixel's noHeight entry.
inline constexpr unsigned char kOutsideImage = 2;

/// The block's (x0, y0, width, height) boundary pixels, once each, in order around it: every
/// `step` pixels along each edge and every corner. Rows and columns are of the whole grid.
void tileBoundary(int x0, int y0, int width, int height, int step, std::vector<int>& rows,
                  std::vector<int>& columns);

enum class BoundaryVerdict {
  outside,    ///< no pixel of the block, at any height between the two, is seen in the image
  inside,     ///< every boundary point is seen in the image
  undecided,  ///< anything else
};

/// The decision of the file comment from the image points of the boundary at the two heights
/// (`low`, `high`, in boundary order, with their statuses), for an image of `lines` x
/// `samples`.
BoundaryVerdict classifyBoundary(LineSampleIn low, std::span<const PointStatus> lowStatus,
                                 LineSampleIn high, std::span<const PointStatus> highStatus,
                                 double lines, double samples);

/// The pixels markPixelsOutsideImage marked, given what an exact solve would leave them (status
/// ok, a line outside the image: NaN) and their mark cleared.
void settleMarkedPixels(std::span<unsigned char> noHeight, std::span<PointStatus> status,
                        std::span<double> line);

/// Buffers reused from tile to tile.
struct OutsideTileScratch {
  std::vector<int> rows, columns;
  std::vector<double> heights, x, y, z, line, sample;
  std::vector<PointStatus> status;
  std::vector<unsigned char> noHeight;
};

/// The verdict on the block (x0, y0, width, height) of the grid at heights lowM and highM:
/// the boundary mapped to body-fixed points by `toBody(rows, columns, heights, out)` and
/// solved by `solver`.
template <class ToBody>
BoundaryVerdict blockVerdict(const ToBody& toBody, const dem_to_image::ExactSolver& solver,
                             int x0, int y0, int width, int height, double lowM, double highM,
                             double lines, double samples, OutsideTileScratch& s) {
  tileBoundary(x0, y0, width, height, kBoundaryStep, s.rows, s.columns);
  const std::size_t n = s.rows.size();
  // Both heights in one batch: the low curve, then the high one.
  for (auto* v : {&s.heights, &s.x, &s.y, &s.z, &s.line, &s.sample}) v->resize(2 * n);
  s.status.resize(2 * n);
  s.noHeight.assign(2 * n, 0);
  s.rows.resize(2 * n);
  s.columns.resize(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    s.rows[n + i] = s.rows[i];
    s.columns[n + i] = s.columns[i];
    s.heights[i] = lowM;
    s.heights[n + i] = highM;
  }
  toBody(std::span<const int>(s.rows), std::span<const int>(s.columns),
         std::span<const double>(s.heights), XyzOut{s.x, s.y, s.z});
  // Two rows of n: the line scanner's warm start runs along each curve.
  solver.solve(XyzIn{s.x, s.y, s.z}, s.noHeight, static_cast<int>(n), 2,
               LineSampleOut{s.line, s.sample}, s.status);
  const std::span<const double> line(s.line), sample(s.sample);
  const std::span<const PointStatus> status(s.status);
  return classifyBoundary(LineSampleIn{line.first(n), sample.first(n)}, status.first(n),
                          LineSampleIn{line.subspan(n), sample.subspan(n)}, status.subspan(n),
                          lines, samples);
}

/// Marks kOutsideImage in `noHeight` (the tile's, row-major; non-zero: no height) for every
/// pixel with a height in blocks of the tile (x0, y0, width, height) that no image pixel sees;
/// `heightsM` are the tile's, NaN wherever noHeight is non-zero. Blocks are split down to
/// `smallestBlock` pixels (the tile's size: the tile whole or nothing). Returns the pixels
/// marked.
template <class ToBody>
std::size_t markPixelsOutsideImage(const ToBody& toBody, const dem_to_image::ExactSolver& solver,
                                   int x0, int y0, int width, int height,
                                   std::span<const double> heightsM,
                                   std::span<unsigned char> noHeight, double lines,
                                   double samples, int smallestBlock, OutsideTileScratch& s) {
  std::size_t marked = 0;
  // Row pointers held in locals: a store through unsigned char may alias anything, and with
  // the spans' fields re-read at every pixel the loops neither vectorise nor run quickly.
  const std::size_t w = static_cast<std::size_t>(width);
  unsigned char* const marks = noHeight.data();
  const double* const heights = heightsM.data();
  const auto visit = [&](auto& self, int r0, int c0, int rows, int cols) -> void {
    const std::size_t n = static_cast<std::size_t>(cols);
    // The block's height range; its pixels without a height are NaN (the callers' rule).
    double lowM = std::numeric_limits<double>::infinity(), highM = -lowM;
    for (int r = r0; r < r0 + rows; ++r) {
      const std::size_t first = static_cast<std::size_t>(r) * w + static_cast<std::size_t>(c0);
      foldHeightRange(heights + first, n, lowM, highM);
    }
    if (!(lowM <= highM)) return;  // nothing to solve in this block anyway
    const BoundaryVerdict v = blockVerdict(toBody, solver, x0 + c0, y0 + r0, cols, rows, lowM,
                                           highM, lines, samples, s);
    if (v == BoundaryVerdict::outside) {
      for (int r = r0; r < r0 + rows; ++r) {
        unsigned char* const m = marks + static_cast<std::size_t>(r) * w +
                                 static_cast<std::size_t>(c0);
        std::size_t rowMarked = 0;
        for (std::size_t c = 0; c < n; ++c) {
          rowMarked += m[c] == 0 ? 1 : 0;
          m[c] = m[c] != 0 ? m[c] : kOutsideImage;
        }
        marked += rowMarked;
      }
      return;
    }
    if (v == BoundaryVerdict::inside || rows < 2 * smallestBlock || cols < 2 * smallestBlock) {
      return;
    }
    const int top = rows / 2, left = cols / 2;
    self(self, r0, c0, top, left);
    self(self, r0, c0 + left, top, cols - left);
    self(self, r0 + top, c0, rows - top, left);
    self(self, r0 + top, c0 + left, rows - top, cols - left);
  };
  visit(visit, 0, 0, height, width);
  return marked;
}

}  // namespace swath::pipelines
