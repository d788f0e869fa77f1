// ortho-grid's bounded-error mode (geolocation_approx.h).
#include "pipelines/geolocation_approx.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace swath::pipelines {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A cell of the band: rows r0..r1 and columns c0..c1 of points, corners included.
struct Cell {
  int r0, r1, c0, c1;
};

/// Exact intersections of a list of the band's points, gathered into arrays of their own and
/// scattered back into the band's.
class ExactBatch {
 public:
  void add(std::size_t point) { points_.push_back(point); }
  bool empty() const { return points_.empty(); }

  void run(const DemIntersector& intersector, Executor& executor, LineSampleIn pixels,
           DemHitsOut hits, std::span<PointStatus> status) {
    const std::size_t n = points_.size();
    for (auto* v : {&line_, &sample_, &x_, &y_, &z_, &mapX_, &mapY_, &height_}) v->resize(n);
    status_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      line_[k] = pixels.line[points_[k]];
      sample_[k] = pixels.sample[points_[k]];
    }
    intersector.intersect(executor, {line_, sample_},
                          DemHitsOut{XyzOut{x_, y_, z_}, mapX_, mapY_, height_}, status_);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t p = points_[k];
      hits.bodyM.x[p] = x_[k];
      hits.bodyM.y[p] = y_[k];
      hits.bodyM.z[p] = z_[k];
      hits.mapX[p] = mapX_[k];
      hits.mapY[p] = mapY_[k];
      hits.heightM[p] = height_[k];
      status[p] = status_[k];
    }
    points_.clear();
  }

 private:
  std::vector<std::size_t> points_;
  std::vector<double> line_, sample_, x_, y_, z_, mapX_, mapY_, height_;
  std::vector<PointStatus> status_;
};

/// The nine checks of a cell, as (row, column) of points strictly inside or on its sides,
/// not its corners; fewer when the cell is thin (duplicates removed).
std::vector<std::array<int, 2>> checksOf(const Cell& c) {
  const auto at = [](int a, int b, double f) { return a + static_cast<int>(std::lround(f * (b - a))); };
  std::vector<std::array<int, 2>> out;
  constexpr double kFractions[9][2] = {{0.5, 0.5},  {0.25, 0.25}, {0.25, 0.75},
                                       {0.75, 0.25}, {0.75, 0.75}, {0.0, 0.5},
                                       {1.0, 0.5},  {0.5, 0.0},   {0.5, 1.0}};
  for (const auto& f : kFractions) {
    const std::array<int, 2> p{at(c.r0, c.r1, f[0]), at(c.c0, c.c1, f[1])};
    const bool corner = (p[0] == c.r0 || p[0] == c.r1) && (p[1] == c.c0 || p[1] == c.c1);
    if (!corner && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

/// Bilinear map coordinates of a cell's point from its four exact corners, and the error of
/// another map point against them in image pixels (the cell's Jacobian inverted).
struct CellBlend {
  double x[4], y[4];  // corners (r0, c0), (r0, c1), (r1, c0), (r1, c1)
  Cell cell;
  double inverse[2][2];  // d(column, row) / d(map x, map y), points per map unit
  bool invertible = false;

  CellBlend(const Cell& c, std::span<const double> mapX, std::span<const double> mapY,
            int columns)
      : cell(c) {
    const std::size_t idx[4] = {index(c.r0, c.c0, columns), index(c.r0, c.c1, columns),
                                index(c.r1, c.c0, columns), index(c.r1, c.c1, columns)};
    for (int k = 0; k < 4; ++k) {
      x[k] = mapX[idx[k]];
      y[k] = mapY[idx[k]];
    }
    // The mean slopes along the cell's columns and rows, per point.
    const double dc = c.c1 - c.c0, dr = c.r1 - c.r0;
    const double xc = 0.5 * ((x[1] - x[0]) + (x[3] - x[2])) / dc;
    const double yc = 0.5 * ((y[1] - y[0]) + (y[3] - y[2])) / dc;
    const double xr = 0.5 * ((x[2] - x[0]) + (x[3] - x[1])) / dr;
    const double yr = 0.5 * ((y[2] - y[0]) + (y[3] - y[1])) / dr;
    const double det = xc * yr - xr * yc;
    if (std::isfinite(det) && det != 0.0) {
      invertible = true;
      inverse[0][0] = yr / det;
      inverse[0][1] = -xr / det;
      inverse[1][0] = -yc / det;
      inverse[1][1] = xc / det;
    }
  }

  static std::size_t index(int r, int c, int columns) {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) +
           static_cast<std::size_t>(c);
  }

  void at(int r, int c, double& outX, double& outY) const {
    const double v = static_cast<double>(r - cell.r0) / (cell.r1 - cell.r0);
    const double u = static_cast<double>(c - cell.c0) / (cell.c1 - cell.c0);
    const auto blend = [&](const double* q) {
      const double top = q[0] + u * (q[1] - q[0]);
      const double bottom = q[2] + u * (q[3] - q[2]);
      return top + v * (bottom - top);
    };
    outX = blend(x);
    outY = blend(y);
  }

  /// The difference of (dx, dy) map units in image pixels (the larger of its column and row
  /// parts), `step` pixels a point.
  double errorPx(double dx, double dy, int step) const {
    const double dColumn = inverse[0][0] * dx + inverse[0][1] * dy;
    const double dRow = inverse[1][0] * dx + inverse[1][1] * dy;
    return std::max(std::abs(dColumn), std::abs(dRow)) * step;
  }
};

}  // namespace

BatchSummary approximateBand(const DemIntersector& intersector, const DemSurface& dem,
                             Executor& executor, int rows, int columns, int step,
                             double thresholdPx, LineSampleIn pixels, DemHitsOut hits,
                             std::span<PointStatus> status, GeolocationApproxCounters& counters) {
  const auto index = [columns](int r, int c) { return CellBlend::index(r, c, columns); };
  std::vector<Cell> cells;
  // Cells share their sides; the last ones end at the band's last row and column.
  for (int r0 = 0; r0 == 0 || r0 < rows - 1; r0 += kCellPoints) {
    for (int c0 = 0; c0 == 0 || c0 < columns - 1; c0 += kCellPoints) {
      cells.push_back({r0, std::min(r0 + kCellPoints, rows - 1), c0,
                       std::min(c0 + kCellPoints, columns - 1)});
    }
  }
  // 1. Every cell's corners (shared corners once).
  std::vector<unsigned char> solved(static_cast<std::size_t>(rows) * columns, 0);
  ExactBatch batch;
  const auto need = [&](int r, int c) {
    const std::size_t p = index(r, c);
    if (solved[p]) return;
    solved[p] = 1;
    batch.add(p);
  };
  for (const Cell& c : cells) {
    for (int r : {c.r0, c.r1}) {
      for (int col : {c.c0, c.c1}) need(r, col);
    }
  }
  const auto runBatch = [&] {
    if (batch.empty()) return;
    batch.run(intersector, executor, pixels, hits, status);
  };
  runBatch();

  const auto cornersHit = [&](const Cell& c) {
    for (int r : {c.r0, c.r1}) {
      for (int col : {c.c0, c.c1}) {
        if (status[index(r, col)] != PointStatus::ok) return false;
      }
    }
    return true;
  };
  // 2. Level by level: the checks of the cells whose corners all hit and that have room for
  // them; a rejected cell split in four (their corners solved) while it is at least twice the
  // smallest, else intersected point by point.
  std::vector<Cell> acceptedCells, rejected;
  std::vector<Cell> pending = cells;
  double largest = 0.0;
  while (!pending.empty()) {
    std::vector<Cell> candidates;
    for (const Cell& c : pending) {
      if (c.r1 - c.r0 < 2 || c.c1 - c.c0 < 2 || !cornersHit(c)) {
        rejected.push_back(c);
        continue;
      }
      candidates.push_back(c);
      for (const auto& p : checksOf(c)) need(p[0], p[1]);
    }
    runBatch();
    pending.clear();
    for (const Cell& c : candidates) {
      const CellBlend blend(c, hits.mapX, hits.mapY, columns);
      double worst = blend.invertible ? 0.0 : kNaN;
      for (const auto& p : checksOf(c)) {
        const std::size_t i = index(p[0], p[1]);
        if (status[i] != PointStatus::ok) {
          worst = kNaN;
          break;
        }
        double x, y;
        blend.at(p[0], p[1], x, y);
        worst = std::max(worst, blend.errorPx(x - hits.mapX[i], y - hits.mapY[i], step));
      }
      if (worst <= 0.5 * thresholdPx) {
        acceptedCells.push_back(c);
        largest = std::max(largest, worst);
      } else if (c.r1 - c.r0 >= 2 * kSmallestCellPoints &&
                 c.c1 - c.c0 >= 2 * kSmallestCellPoints) {
        const int rm = (c.r0 + c.r1) / 2, cm = (c.c0 + c.c1) / 2;
        for (const Cell& q : {Cell{c.r0, rm, c.c0, cm}, Cell{c.r0, rm, cm, c.c1},
                              Cell{rm, c.r1, c.c0, cm}, Cell{rm, c.r1, cm, c.c1}}) {
          pending.push_back(q);
          for (int r : {q.r0, q.r1}) {
            for (int col : {q.c0, q.c1}) need(r, col);
          }
        }
      } else {
        rejected.push_back(c);
      }
    }
    runBatch();
  }
  // 3. Interpolated points, their heights from the DEM; a cell over a hole of the DEM is
  // rejected after all. A cell writes its points but its last row and column, which are the
  // next cell's, unless they are the band's: each point is one cell's.
  std::vector<unsigned char> holed(acceptedCells.size(), 0);
  executor.forEachSlice(acceptedCells.size(), [&](std::size_t begin, std::size_t end) {
    DemSurface::Sampler heights = dem.sampler();
    for (std::size_t k = begin; k < end; ++k) {
      const Cell& c = acceptedCells[k];
      const CellBlend blend(c, hits.mapX, hits.mapY, columns);
      const int lastRow = c.r1 == rows - 1 ? c.r1 : c.r1 - 1;
      const int lastColumn = c.c1 == columns - 1 ? c.c1 : c.c1 - 1;
      for (int r = c.r0; r <= lastRow && !holed[k]; ++r) {
        for (int col = c.c0; col <= lastColumn; ++col) {
          const std::size_t i = index(r, col);
          if (solved[i]) continue;  // a corner or a check
          double x, y;
          blend.at(r, col, x, y);
          const double h = heights.heightAt(x, y);
          if (std::isnan(h)) {
            holed[k] = 1;
            break;
          }
          hits.mapX[i] = x;
          hits.mapY[i] = y;
          hits.heightM[i] = h;
          hits.bodyM.x[i] = hits.bodyM.y[i] = hits.bodyM.z[i] = kNaN;
          status[i] = PointStatus::ok;
        }
      }
    }
  });
  for (std::size_t k = 0; k < acceptedCells.size(); ++k) {
    if (holed[k]) rejected.push_back(acceptedCells[k]);
  }
  // 4. Every point of a rejected cell, sides included, intersected one by one.
  for (const Cell& c : rejected) {
    for (int r = c.r0; r <= c.r1; ++r) {
      for (int col = c.c0; col <= c.c1; ++col) need(r, col);
    }
  }
  runBatch();
  const std::size_t intersected =
      static_cast<std::size_t>(std::count(solved.begin(), solved.end(), 1));
  counters.intersected += intersected;
  counters.interpolated += solved.size() - intersected;
  counters.largestCheckedErrorPx = std::max(counters.largestCheckedErrorPx, largest);
  return BatchSummary::of(status);
}

}  // namespace swath::pipelines
