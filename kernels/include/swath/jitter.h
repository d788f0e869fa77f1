#pragma once
/// Line and sample jitter of a rolling-shutter or line-scan image: the per-point formulas behind
/// the seed's removeJitter and addJitter, shared with the batch face.
///
/// The jitter of a pixel is a polynomial in the exposure time t of its line, with no constant
/// term, coefficients highest power first (USGSCSM's convention): {c0, c1, c2} means
/// c0 t^3 + c1 t^2 + c2 t. The exposure time of a (fractional) line is that of the image line
/// nearest to it, clamped to the image: lineTimes[clamp(round(line), 1, N) - 1] (QUIRKS U4,
/// as the reference; std::round rounds halves away from zero).
///   removeJitter: (line, sample) - jitter(t(line)), closed form.
///   addJitter: its inverse, by the reference's fixed-point iteration.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace swath {

/// One image's jitter: views into the caller's coefficient and exposure-time arrays.
/// The seed-compatible functions and the batch face check once that the two coefficient lists
/// have the same length and that lineTimes is not empty; the per-point functions below stay
/// in bounds whatever the views hold.
struct JitterParams {
  std::span<const double> lineCoeffs;    ///< line jitter, pixels; highest power first
  std::span<const double> sampleCoeffs;  ///< sample jitter, pixels; highest power first
  std::span<const double> lineTimes;     ///< exposure time of each image line
};

/// Exposure time of `line`: that of the nearest image line, clamped to the first and last.
/// NaN for a NaN line (it has no nearest line) and for an empty table.
inline double lineExposureTime(std::span<const double> lineTimes, double line) {
  if (lineTimes.empty() || std::isnan(line)) return std::numeric_limits<double>::quiet_NaN();
  // Clamp in floating point before converting, so that huge or infinite lines are in range.
  const double nearest =
      std::clamp(std::round(line), 1.0, static_cast<double>(lineTimes.size()));
  return lineTimes[static_cast<std::size_t>(nearest) - 1];
}

/// sum_{n=1..N} coeffs[N - n] * t^n. Powers are accumulated upwards, in the reference's order,
/// so that results (and addJitter's iterates) agree with it to the last bit.
inline double jitterPolynomial(std::span<const double> coeffs, double t) {
  double value = 0.0;
  double power = t;
  for (std::size_t n = 1; n <= coeffs.size(); ++n) {
    value += coeffs[coeffs.size() - n] * power;
    power *= t;
  }
  return value;
}

/// The dejittered position of jittered image point (line, sample).
inline void removeJitterPoint(const JitterParams& p, double line, double sample,
                              double& dejitteredLine, double& dejitteredSample) {
  const double t = lineExposureTime(p.lineTimes, line);
  dejitteredLine = line - jitterPolynomial(p.lineCoeffs, t);
  dejitteredSample = sample - jitterPolynomial(p.sampleCoeffs, t);
}

/// The jittered position of image point (line, sample): the fixed point of
/// j <- (line, sample) + j - removeJitter(j), started at (line, sample). Each iteration first
/// tests the current iterate: when removeJitter of it is within `tolerance` of (line, sample)
/// in both coordinates (strictly), it is the result and the function returns true. After
/// `maxIts` iterations without that, the latest iterate is the result and it returns false
/// (QUIRKS U5: the same values as the reference, which gives no sign of non-convergence; the
/// batch face reports notConverged). maxIts <= 0 returns (line, sample) and false.
inline bool addJitterPoint(const JitterParams& p, double line, double sample, double tolerance,
                           int maxIts, double& jitteredLine, double& jitteredSample) {
  double currentLine = line;
  double currentSample = sample;
  bool converged = false;
  for (int iteration = 0; iteration < maxIts; ++iteration) {
    double dejitteredLine = 0.0;
    double dejitteredSample = 0.0;
    removeJitterPoint(p, currentLine, currentSample, dejitteredLine, dejitteredSample);
    if (std::abs(dejitteredLine - line) < tolerance &&
        std::abs(dejitteredSample - sample) < tolerance) {
      converged = true;
      break;
    }
    currentLine = line + currentLine - dejitteredLine;
    currentSample = sample + currentSample - dejitteredSample;
  }
  jitteredLine = currentLine;
  jitteredSample = currentSample;
  return converged;
}

}  // namespace swath
