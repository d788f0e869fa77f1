// The points ortho resamples (solved_points.h).
#include "pipelines/solved_points.h"

#include <algorithm>
#include <limits>

namespace swath::pipelines {

std::size_t keepSolvedPoints(std::span<const double> heights,
                             std::span<const PointStatus> status, std::span<double> line,
                             int x0, int y0, int width, std::size_t rasterWidth,
                             BatchSummary& summary) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = heights.size();
  const double* const h = heights.data();
  const PointStatus* const st = status.data();
  double* const l = line.data();
  // Counts in registers, no branch a point: a counter in memory bumped at every point is a
  // chain of dependent loads and stores. The failures, rare, are tallied apart.
  std::size_t noHeight = 0, ok = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool missing = h[i] != h[i];
    const bool good = !missing && st[i] == PointStatus::ok;
    noHeight += missing ? 1 : 0;
    ok += good ? 1 : 0;
    l[i] = good ? l[i] : kNaN;
  }
  summary.counts[static_cast<std::size_t>(PointStatus::ok)] += ok;
  const auto w = static_cast<std::size_t>(width);
  for (std::size_t i = 0; ok + noHeight < n && i < n; ++i) {
    if (h[i] != h[i] || st[i] == PointStatus::ok) continue;
    ++summary.counts[static_cast<std::size_t>(st[i])];
    if (summary.firstFailureIndex == BatchSummary::kNoFailure) {
      summary.firstFailureIndex = (static_cast<std::size_t>(y0) + i / w) * rasterWidth +
                                  static_cast<std::size_t>(x0) + i % w;
      summary.firstFailureStatus = st[i];
    }
  }
  return noHeight;
}

ImageBox imageBoxOf(std::span<const double> line, std::span<const double> sample, double lines,
                    double samples) {
  // Four points at a time, each its own running bounds: the bounds of one chain would wait
  // on each other's minsd and maxsd. The points are finite, so the order does not matter.
  constexpr std::size_t kWays = 4;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo[kWays], hi[kWays], slo[kWays], shi[kWays];
  for (std::size_t k = 0; k < kWays; ++k) {
    lo[k] = slo[k] = kInf;
    hi[k] = shi[k] = -kInf;
  }
  const auto take = [&](std::size_t k, double l, double sm) {
    const bool in = l >= 0.0 && l <= lines && sm >= 0.0 && sm <= samples;
    lo[k] = in && l < lo[k] ? l : lo[k];
    hi[k] = in && l > hi[k] ? l : hi[k];
    slo[k] = in && sm < slo[k] ? sm : slo[k];
    shi[k] = in && sm > shi[k] ? sm : shi[k];
  };
  const std::size_t n = line.size();
  const double* const l = line.data();
  const double* const sm = sample.data();
  std::size_t i = 0;
  for (; i + kWays <= n; i += kWays) {
    for (std::size_t k = 0; k < kWays; ++k) take(k, l[i + k], sm[i + k]);
  }
  for (; i < n; ++i) take(0, l[i], sm[i]);
  ImageBox b{kInf, -kInf, kInf, -kInf};
  for (std::size_t k = 0; k < kWays; ++k) {
    b.lineMin = std::min(b.lineMin, lo[k]);
    b.lineMax = std::max(b.lineMax, hi[k]);
    b.sampleMin = std::min(b.sampleMin, slo[k]);
    b.sampleMax = std::max(b.sampleMax, shi[k]);
  }
  return b;
}

}  // namespace swath::pipelines
