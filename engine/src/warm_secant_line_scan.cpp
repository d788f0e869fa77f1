// The warm-started secant on the line scanner's exact residual (warm_secant_line_scan.h).
#include "warm_secant_line_scan.h"

#include <algorithm>
#include <cmath>

namespace swath::dem_to_image {
namespace {

/// Exact evaluations one warm point may take before it is handed to the cold start.
constexpr int kMaxEvaluations = 6;
/// Bounds on the relative error of the slope a correction is computed with. The previous
/// point's slope: 1 %, because the residual's slope jumps where the Lagrange stencil of the
/// ephemeris moves on (at every node, a line apart for CTX), so a neighbour's slope may be off
/// by the jump; in practice this means a point is never accepted on its first evaluation
/// unless it is already within 1e-7 line. A fresh secant over a step of at most a few
/// hundredths of a line: 0.1 %, two orders of magnitude more than orbital images show
/// (measured: CTX's LUT entries are within 2e-10 px of the model's cold-started solution).
constexpr double kNeighbourSlopeError = 1.0e-2;
constexpr double kSecantSlopeError = 1.0e-3;
/// A point whose root lies more than this beyond the first or last image line is classified
/// outside the image from the residual at that line alone.
constexpr double kOutsideMarginLines = 0.5;
/// The line step of the two evaluations that measure the slope after a cold start.
constexpr double kSlopeProbeLines = 1.0e-2;

}  // namespace

ImageResult WarmLineScan::cold(const double p[3], WarmCounters& counters) {
  ++counters.coldStarts;
  const ImageResult r = model_.groundToImage(p[0], p[1], p[2]);
  if (r.status != PointStatus::ok) return r;
  // The slope and sample rate at the root, for the next point.
  const LineResidual a = model_.lineResidual(p[0], p[1], p[2], r.line);
  const LineResidual b = model_.lineResidual(p[0], p[1], p[2], r.line + kSlopeProbeLines);
  counters.evaluations += 2;
  const double slope = (b.offset - a.offset) / kSlopeProbeLines;
  const double rate = (b.sample - a.sample) / kSlopeProbeLines;
  chain_.line2 = kNaN;
  if (std::isfinite(slope) && slope != 0.0 && std::isfinite(rate)) {
    chain_.slope = slope;
    chain_.sampleRate = rate;
    chain_.line1 = r.line;
  } else {
    chain_ = Chain{};
  }
  return r;
}

void WarmLineScan::accept(double line, double slope, double rate) {
  chain_.slope = slope;
  chain_.sampleRate = rate;
  chain_.line2 = chain_.line1;
  chain_.line1 = line;
}

ImageResult WarmLineScan::solve(double x, double y, double z, WarmCounters& counters) {
  ImageResult out;
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return out;
  const double p[3] = {x, y, z};
  if (!std::isfinite(chain_.line1) || !std::isfinite(chain_.slope)) return cold(p, counters);

  const double guess =
      std::isfinite(chain_.line2) ? 2.0 * chain_.line1 - chain_.line2 : chain_.line1;
  // A guess beyond the image starts at the image's nearest end line instead.
  const double lastLine = model_.state().lines;
  double line = std::clamp(guess, 0.0, lastLine);
  LineResidual r = model_.lineResidual(x, y, z, line);
  ++counters.evaluations;
  if (!(r.imagedSide && std::isfinite(r.offset) && std::isfinite(r.sample))) {
    return cold(p, counters);
  }
  double slope = chain_.slope;
  double rate = chain_.sampleRate;
  if (line != guess) {
    // The residual is monotone along the track (the one root that groundToImage brackets):
    // its sign at the end line says on which side the root is. Beyond it by more than the
    // margin, the point is outside the image and its line is only estimated (the pipeline
    // needs no more); otherwise the secant goes on from here.
    const double beyond = (line == 0.0 ? 1.0 : -1.0) * r.offset / slope;
    if (beyond > kOutsideMarginLines) {
      const double correction = -r.offset / slope;
      out.line = line + correction;
      out.sample = r.sample + rate * correction;
      out.achievedPrecisionPx = std::abs(correction) * kNeighbourSlopeError;
      out.iterations = 1;
      out.status = PointStatus::ok;
      chain_.line2 = chain_.line1;
      chain_.line1 = out.line;
      return out;
    }
  }
  // Relative error of the slope, absolute error of the rate, as they stand.
  double slopeError = kNeighbourSlopeError;
  double rateError = kNeighbourSlopeError * std::max(1.0, std::abs(rate));
  for (int evaluations = 1;; ++evaluations) {
    const double correction = -r.offset / slope;
    // The correction's own error, in line (|c| e) and in sample (|c| rate error).
    if (std::abs(correction) * (slopeError + rateError) <= tolerancePx_) {
      out.line = line + correction;
      out.sample = r.sample + rate * correction;
      out.achievedPrecisionPx = std::abs(correction) * std::max(slopeError, rateError);
      out.iterations = evaluations;
      out.status = PointStatus::ok;
      accept(out.line, slope, rate);
      return out;
    }
    if (evaluations >= kMaxEvaluations) break;
    const double next = line + correction;
    const LineResidual rn = model_.lineResidual(x, y, z, next);
    ++counters.evaluations;
    if (!(rn.imagedSide && std::isfinite(rn.offset) && std::isfinite(rn.sample))) break;
    const double step = next - line;
    const double secant = (rn.offset - r.offset) / step;
    if (!(std::isfinite(secant) && secant != 0.0 && (secant > 0.0) == (slope > 0.0))) break;
    slope = secant;
    rate = (rn.sample - r.sample) / step;
    slopeError = kSecantSlopeError;
    rateError = kSecantSlopeError * std::max(1.0, std::abs(rate));
    line = next;
    r = rn;
  }
  return cold(p, counters);
}

}  // namespace swath::dem_to_image
