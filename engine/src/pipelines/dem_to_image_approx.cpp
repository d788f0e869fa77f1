// dem2image's bounded-error mode (dem_to_image_approx.h).
#include "dem_to_image_approx.h"
#include "dem_to_image_line_scan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace swath::dem_to_image {
namespace {

constexpr int kStartCell = 32;
constexpr int kSmallestCell = 4;
// Four corners at two heights, then five checks: a row of the solver's block per cell.
constexpr int kCornerSolves = 8;
constexpr int kChecks = 5;
constexpr int kSolvesPerCell = kCornerSolves + kChecks;

/// A block of the tile's pixels, tile-relative, with its lowest and highest DEM height.
struct Cell {
  int r0 = 0, c0 = 0, rows = 0, cols = 0;
  double hLo = 0.0, hHi = 0.0;
  int loIndex = 0, hiIndex = 0;  // tile-relative row-major indices of the extremes
};

/// The image point of a cell's pixel from its corner solutions (line or sample at the low
/// height: lo[0..3] = (r0, c0), (r0, c1), (r1, c0), (r1, c1); at the high height: hi[0..3]).
/// Bilinear in the pixel, linear in its height; evaluated a row at a time (row()), so that a
/// pixel costs a few multiply-adds and no division.
struct CellBlend {
  std::array<double, 4> loLine{}, loSample{}, hiLine{}, hiSample{};
  double r0 = 0.0, c0 = 0.0, invRowSpan = 1.0, invColSpan = 1.0, hLo = 0.0, invHeightSpan = 0.0;

  /// One row of the cell: each quantity is start + u * slope, u = (c - c0) / colSpan.
  struct Row {
    double c0, invColSpan, hLo, invHeightSpan;
    double start[4], slope[4];  // low line, low sample, high line, high sample

    void at(int c, double h, double& line, double& sample) const {
      const double u = (c - c0) * invColSpan;
      const double w = (h - hLo) * invHeightSpan;
      const double lLo = start[0] + u * slope[0], sLo = start[1] + u * slope[1];
      const double lHi = start[2] + u * slope[2], sHi = start[3] + u * slope[3];
      line = lLo + w * (lHi - lLo);
      sample = sLo + w * (sHi - sLo);
    }
  };

  Row row(int r) const {
    const double v = (r - r0) * invRowSpan;
    Row out{c0, invColSpan, hLo, invHeightSpan, {}, {}};
    const std::array<const std::array<double, 4>*, 4> q{&loLine, &loSample, &hiLine, &hiSample};
    for (std::size_t k = 0; k < 4; ++k) {
      const std::array<double, 4>& p = *q[k];
      const double top = p[1] - p[0], bottom = p[3] - p[2];
      out.start[k] = p[0] + v * (p[2] - p[0]);
      out.slope[k] = top + v * (bottom - top);
    }
    return out;
  }

  void at(int r, int c, double h, double& line, double& sample) const {
    row(r).at(c, h, line, sample);
  }
};

/// The cell's extremes of height; false when a pixel has none.
bool measure(Cell& cell, int tileWidth, std::span<const double> heightsM,
             std::span<const unsigned char> noHeight) {
  cell.hLo = std::numeric_limits<double>::infinity();
  cell.hHi = -cell.hLo;
  for (int r = cell.r0; r < cell.r0 + cell.rows; ++r) {
    for (int c = cell.c0; c < cell.c0 + cell.cols; ++c) {
      const int i = r * tileWidth + c;
      if (noHeight[static_cast<std::size_t>(i)]) return false;
      const double h = heightsM[static_cast<std::size_t>(i)];
      if (h < cell.hLo) {
        cell.hLo = h;
        cell.loIndex = i;
      }
      if (h > cell.hHi) {
        cell.hHi = h;
        cell.hiIndex = i;
      }
    }
  }
  return true;
}

/// Where cell c goes: to `pending` (interpolated if its checks pass) when every pixel has a
/// height; else, or when `split`, its four quarters each the same way, down to kSmallestCell;
/// to `exact` (pixel by pixel) when it cannot be split further.
void placeCell(Cell c, bool split, int tileWidth, std::span<const double> heightsM,
               std::span<const unsigned char> noHeight, std::vector<Cell>& pending,
               std::vector<Cell>& exact) {
  if (!split && c.rows >= 2 && c.cols >= 2 && measure(c, tileWidth, heightsM, noHeight)) {
    pending.push_back(c);
    return;
  }
  if (c.rows / 2 < kSmallestCell || c.cols / 2 < kSmallestCell) {
    exact.push_back(c);
    return;
  }
  const int rTop = c.rows / 2, cLeft = c.cols / 2;
  for (const auto& [r0, rows] : {std::pair{c.r0, rTop}, std::pair{c.r0 + rTop, c.rows - rTop}}) {
    for (const auto& [c0, cols] :
         {std::pair{c.c0, cLeft}, std::pair{c.c0 + cLeft, c.cols - cLeft}}) {
      placeCell(Cell{r0, c0, rows, cols}, false, tileWidth, heightsM, noHeight, pending, exact);
    }
  }
}

bool nearEdge(double v, double extent, double margin) {
  return std::abs(v) < margin || std::abs(v - extent) < margin;
}

/// Whether every value between the corner values lo and hi stays farther than `margin` from
/// both edges (0 and extent): all of them inside, or all beyond one edge. A billionth of a
/// pixel more, for the rounding of the blend between the corners.
bool clearOfEdge(const std::array<double, 4>& lo, const std::array<double, 4>& hi,
                 double extent, double margin) {
  const double least = std::min({lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]});
  const double most = std::max({lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]});
  const double pad = margin + 1e-9 * (std::abs(extent) + 1.0);
  return (least >= pad && most <= extent - pad) || most <= -pad || least >= extent + pad;
}

}  // namespace

void ModelSolver::solve(XyzIn ground, std::span<const unsigned char> noHeight, int width,
                        int height, LineSampleOut pixels, std::span<PointStatus> status) const {
  if (projector_ != nullptr) {
    WarmCounters wc;
    lineScanTile(*projector_, ground, noHeight, width, height, pixels, status, wc);
    if (evaluations_ != nullptr) *evaluations_ += wc.evaluations;
    if (coldStarts_ != nullptr) *coldStarts_ += wc.coldStarts;
  } else {
    model_.groundToImage(ground, pixels, {}, status);
  }
}

void approximateTile(const MapToBody& mapToBody, const ExactSolver& solver, int x0, int y0,
                     int width, int height, std::span<const double> heightsM,
                     std::span<const unsigned char> noHeight, double lines, double samples,
                     double thresholdPx, LineSampleOut pixels, std::span<PointStatus> status,
                     ApproxScratch& s, MapToBody::OgrScratch& ogr, ApproxCounters& counters) {
  std::vector<Cell> pending, exact;
  for (int r0 = 0; r0 < height; r0 += kStartCell) {
    for (int c0 = 0; c0 < width; c0 += kStartCell) {
      const Cell cell{r0, c0, std::min(kStartCell, height - r0), std::min(kStartCell, width - c0)};
      placeCell(cell, false, width, heightsM, noHeight, pending, exact);
    }
  }

  const double accept = 0.5 * thresholdPx;
  s.edgePixels.clear();
  while (!pending.empty()) {
    // Every pending cell's corners and checks in one block of the solver's.
    const std::size_t n = pending.size() * kSolvesPerCell;
    s.rows.resize(n);
    s.columns.resize(n);
    for (auto* v : {&s.h, &s.x, &s.y, &s.z, &s.line, &s.sample}) v->resize(n);
    s.status.resize(n);
    s.noHeight.assign(n, 0);
    for (std::size_t k = 0; k < pending.size(); ++k) {
      const Cell& c = pending[k];
      const int r1 = c.r0 + c.rows - 1, c1 = c.c0 + c.cols - 1;
      const std::array<int, kChecks> checkRows{c.r0 + c.rows / 2, c.loIndex / width,
                                               c.hiIndex / width, c.r0 + c.rows / 4,
                                               c.r0 + (3 * c.rows) / 4};
      const std::array<int, kChecks> checkCols{c.c0 + c.cols / 2, c.loIndex % width,
                                               c.hiIndex % width, c.c0 + (3 * c.cols) / 4,
                                               c.c0 + c.cols / 4};
      std::size_t i = k * kSolvesPerCell;
      for (const double h : {c.hLo, c.hHi}) {
        for (const auto& [r, col] : {std::pair{c.r0, c.c0}, std::pair{c.r0, c1},
                                     std::pair{r1, c.c0}, std::pair{r1, c1}}) {
          s.rows[i] = y0 + r;
          s.columns[i] = x0 + col;
          s.h[i++] = h;
        }
      }
      for (int j = 0; j < kChecks; ++j, ++i) {
        s.rows[i] = y0 + checkRows[static_cast<std::size_t>(j)];
        s.columns[i] = x0 + checkCols[static_cast<std::size_t>(j)];
        s.h[i] = heightsM[static_cast<std::size_t>(checkRows[static_cast<std::size_t>(j)] * width +
                                                   checkCols[static_cast<std::size_t>(j)])];
      }
    }
    mapToBody.pixels(s.rows, s.columns, s.h, XyzOut{s.x, s.y, s.z}, ogr);
    solver.solve(XyzIn{s.x, s.y, s.z}, s.noHeight, kSolvesPerCell,
                 static_cast<int>(pending.size()), LineSampleOut{s.line, s.sample}, s.status);
    counters.solves += n;

    std::vector<Cell> next;
    for (std::size_t k = 0; k < pending.size(); ++k) {
      const Cell& c = pending[k];
      const std::size_t base = k * kSolvesPerCell;
      bool solved = true;
      for (std::size_t j = 0; j < kSolvesPerCell; ++j) solved &= s.status[base + j] == PointStatus::ok;
      if (!solved) {
        // A corner or check without a solution (past the image's edge): smaller cells.
        placeCell(c, true, width, heightsM, noHeight, next, exact);
        continue;
      }
      CellBlend blend;
      for (std::size_t q = 0; q < 4; ++q) {
        blend.loLine[q] = s.line[base + q];
        blend.loSample[q] = s.sample[base + q];
        blend.hiLine[q] = s.line[base + 4 + q];
        blend.hiSample[q] = s.sample[base + 4 + q];
      }
      blend.r0 = c.r0;
      blend.c0 = c.c0;
      blend.invRowSpan = 1.0 / (c.rows - 1);
      blend.invColSpan = 1.0 / (c.cols - 1);
      blend.hLo = c.hLo;
      blend.invHeightSpan = c.hHi > c.hLo ? 1.0 / (c.hHi - c.hLo) : 0.0;
      double worst = 0.0;
      for (std::size_t j = kCornerSolves; j < kSolvesPerCell; ++j) {
        double l, sm;
        blend.at(s.rows[base + j] - y0, s.columns[base + j] - x0, s.h[base + j], l, sm);
        worst = std::max({worst, std::abs(l - s.line[base + j]), std::abs(sm - s.sample[base + j])});
      }
      if (!(worst <= accept)) {
        placeCell(c, true, width, heightsM, noHeight, next, exact);
        continue;
      }
      counters.largestCheckedErrorPx = std::max(counters.largestCheckedErrorPx, worst);
      // Multilinear in the pixel and its height, the blend stays between its eight corner
      // values: a cell whose corners are all clear of the image's edges has no pixel near
      // them, and its rows need no test a pixel.
      if (clearOfEdge(blend.loLine, blend.hiLine, lines, thresholdPx) &&
          clearOfEdge(blend.loSample, blend.hiSample, samples, thresholdPx)) {
        for (int r = c.r0; r < c.r0 + c.rows; ++r) {
          const CellBlend::Row row = blend.row(r);
          const std::size_t first = static_cast<std::size_t>(r * width);
          for (int col = c.c0; col < c.c0 + c.cols; ++col) {
            const std::size_t i = first + static_cast<std::size_t>(col);
            row.at(col, heightsM[i], pixels.line[i], pixels.sample[i]);
            status[i] = PointStatus::ok;
          }
        }
        counters.interpolated += static_cast<std::size_t>(c.rows * c.cols);
        continue;
      }
      for (int r = c.r0; r < c.r0 + c.rows; ++r) {
        const CellBlend::Row row = blend.row(r);
        for (int col = c.c0; col < c.c0 + c.cols; ++col) {
          const std::size_t i = static_cast<std::size_t>(r * width + col);
          double l, sm;
          row.at(col, heightsM[i], l, sm);
          pixels.line[i] = l;
          pixels.sample[i] = sm;
          status[i] = PointStatus::ok;
          // Whether it is seen may hang on the error: decided by the exact solution.
          if (nearEdge(l, lines, thresholdPx) || nearEdge(sm, samples, thresholdPx)) {
            s.edgePixels.push_back(i);
          }
        }
      }
      counters.interpolated += static_cast<std::size_t>(c.rows * c.cols);
    }
    pending = std::move(next);
  }
  counters.interpolated -= s.edgePixels.size();

  // Pixels near the image's edge, one block.
  if (!s.edgePixels.empty()) {
    const std::size_t n = s.edgePixels.size();
    s.rows.resize(n);
    s.columns.resize(n);
    for (auto* v : {&s.h, &s.x, &s.y, &s.z, &s.line, &s.sample}) v->resize(n);
    s.status.resize(n);
    s.noHeight.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = s.edgePixels[k];
      s.rows[k] = y0 + static_cast<int>(i / static_cast<std::size_t>(width));
      s.columns[k] = x0 + static_cast<int>(i % static_cast<std::size_t>(width));
      s.h[k] = heightsM[i];
    }
    mapToBody.pixels(s.rows, s.columns, s.h, XyzOut{s.x, s.y, s.z}, ogr);
    solver.solve(XyzIn{s.x, s.y, s.z}, s.noHeight, static_cast<int>(n), 1,
                 LineSampleOut{s.line, s.sample}, s.status);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = s.edgePixels[k];
      pixels.line[i] = s.line[k];
      pixels.sample[i] = s.sample[k];
      status[i] = s.status[k];
    }
    counters.exact += n;
  }

  // Cells solved exactly, pixel by pixel, each as its own block.
  for (const Cell& c : exact) {
    const std::size_t n = static_cast<std::size_t>(c.rows * c.cols);
    for (auto* v : {&s.h, &s.x, &s.y, &s.z, &s.line, &s.sample}) v->resize(n);
    s.status.resize(n);
    s.noHeight.resize(n);
    for (int r = 0; r < c.rows; ++r) {
      for (int col = 0; col < c.cols; ++col) {
        const std::size_t from = static_cast<std::size_t>((c.r0 + r) * width + c.c0 + col);
        const std::size_t to = static_cast<std::size_t>(r * c.cols + col);
        s.h[to] = heightsM[from];
        s.noHeight[to] = noHeight[from];
      }
    }
    mapToBody.tile(x0 + c.c0, y0 + c.r0, c.cols, c.rows, s.h, XyzOut{s.x, s.y, s.z}, ogr);
    solver.solve(XyzIn{s.x, s.y, s.z}, s.noHeight, c.cols, c.rows,
                 LineSampleOut{s.line, s.sample}, s.status);
    for (int r = 0; r < c.rows; ++r) {
      for (int col = 0; col < c.cols; ++col) {
        const std::size_t to = static_cast<std::size_t>((c.r0 + r) * width + c.c0 + col);
        const std::size_t from = static_cast<std::size_t>(r * c.cols + col);
        pixels.line[to] = s.line[from];
        pixels.sample[to] = s.sample[from];
        status[to] = s.status[from];
      }
    }
    counters.exact += n;
  }
}

}  // namespace swath::dem_to_image
