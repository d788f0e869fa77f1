// Tiles no pixel of the image sees (outside_tile.h).
#include "pipelines/outside_tile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace swath::pipelines {
namespace {

/// Points from (r0, c0) towards (r1, c1), every `step` pixels, the end excluded.
void appendEdge(int r0, int c0, int r1, int c1, int step, std::vector<int>& rows,
                std::vector<int>& columns) {
  const int length = std::max(std::abs(r1 - r0), std::abs(c1 - c0));
  const int dr = (r1 > r0) - (r1 < r0);
  const int dc = (c1 > c0) - (c1 < c0);
  for (int k = 0; k < length; k += step) {
    rows.push_back(r0 + k * dr);
    columns.push_back(c0 + k * dc);
  }
}

struct Box {
  double lineMin, lineMax, sampleMin, sampleMax;
};

struct ImagePoint {
  double line, sample;
};

/// Whether the segment from a to b has a point in the box (Liang and Barsky's clipping).
bool segmentMeetsBox(ImagePoint a, ImagePoint b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  // The part of the segment where p t <= q, intersected with [t0, t1]; false when empty.
  const auto clip = [&](double p, double q) {
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
    return true;
  };
  const double dLine = b.line - a.line, dSample = b.sample - a.sample;
  return clip(-dLine, a.line - box.lineMin) && clip(dLine, box.lineMax - a.line) &&
         clip(-dSample, a.sample - box.sampleMin) && clip(dSample, box.sampleMax - a.sample);
}

/// Whether `p` is inside the closed curve through `curve`'s points (even-odd).
bool insideCurve(const std::vector<ImagePoint>& curve, std::size_t begin, std::size_t n,
                 ImagePoint p) {
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const ImagePoint a = curve[begin + i], b = curve[begin + j];
    if ((a.sample > p.sample) != (b.sample > p.sample) &&
        p.line < a.line + (b.line - a.line) * (p.sample - a.sample) / (b.sample - a.sample)) {
      inside = !inside;
    }
  }
  return inside;
}

double distance(ImagePoint a, ImagePoint b) {
  return std::hypot(b.line - a.line, b.sample - a.sample);
}

}  // namespace

void settleMarkedPixels(std::span<unsigned char> noHeight, std::span<PointStatus> status,
                        std::span<double> line) {
  for (std::size_t i = 0; i < noHeight.size(); ++i) {
    if (noHeight[i] != kOutsideImage) continue;
    noHeight[i] = 0;
    status[i] = PointStatus::ok;
    line[i] = std::numeric_limits<double>::quiet_NaN();
  }
}

void tileBoundary(int x0, int y0, int width, int height, int step, std::vector<int>& rows,
                  std::vector<int>& columns) {
  rows.clear();
  columns.clear();
  const int x1 = x0 + width - 1, y1 = y0 + height - 1;
  if (width == 1 || height == 1) {  // a line of pixels: its two ends and every step between
    appendEdge(y0, x0, y1, x1, step, rows, columns);
    rows.push_back(y1);
    columns.push_back(x1);
    return;
  }
  appendEdge(y0, x0, y0, x1, step, rows, columns);  // top, left to right
  appendEdge(y0, x1, y1, x1, step, rows, columns);  // right, downwards
  appendEdge(y1, x1, y1, x0, step, rows, columns);  // bottom, right to left
  appendEdge(y1, x0, y0, x0, step, rows, columns);  // left, upwards
}

BoundaryVerdict classifyBoundary(LineSampleIn low, std::span<const PointStatus> lowStatus,
                                 LineSampleIn high, std::span<const PointStatus> highStatus,
                                 double lines, double samples) {
  const std::size_t n = low.size();
  if (n == 0 || high.size() != n || lowStatus.size() != n || highStatus.size() != n) {
    return BoundaryVerdict::undecided;
  }
  // Clamped to the image and a quarter of it around: a line scanner's pixel beyond the ends
  // of its pose table is only an estimate, on the right side (line_scan_projector.h). The
  // clamp is continuous and moves no point into the image, so the argument holds on the
  // clamped curves, whose chords no longer carry the estimates' scatter.
  std::vector<ImagePoint> points(2 * n);  // the low curve, then the high one
  bool allSeen = true;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const bool isLow = k < n;
    const std::size_t i = isLow ? k : k - n;
    const LineSampleIn& v = isLow ? low : high;
    const PointStatus st = isLow ? lowStatus[i] : highStatus[i];
    const double line = v.line[i], sample = v.sample[i];
    if (st != PointStatus::ok || !std::isfinite(line) || !std::isfinite(sample)) {
      return BoundaryVerdict::undecided;
    }
    allSeen = allSeen && line >= 0.0 && line <= lines && sample >= 0.0 && sample <= samples;
    points[k] = {std::clamp(line, -0.25 * lines, 1.25 * lines),
                 std::clamp(sample, -0.25 * samples, 1.25 * samples)};
  }
  if (allSeen) return BoundaryVerdict::inside;
  double longest = 0.0, parallax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double connector = distance(points[i], points[n + i]);
    parallax = std::max(parallax, connector);
    longest = std::max({longest, connector, distance(points[i], points[j]),
                        distance(points[n + i], points[n + j])});
  }
  if (parallax > 0.25 * std::min(lines, samples)) return BoundaryVerdict::undecided;
  const double margin = kMarginPx + 0.25 * longest;
  const Box box{-margin, lines + margin, -margin, samples + margin};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (segmentMeetsBox(points[i], points[j], box) ||
        segmentMeetsBox(points[n + i], points[n + j], box) ||
        segmentMeetsBox(points[i], points[n + i], box)) {
      return BoundaryVerdict::undecided;
    }
  }
  const ImagePoint centre{0.5 * lines, 0.5 * samples};
  if (insideCurve(points, 0, n, centre) || insideCurve(points, n, n, centre)) {
    return BoundaryVerdict::undecided;
  }
  return BoundaryVerdict::outside;
}

}  // namespace swath::pipelines
