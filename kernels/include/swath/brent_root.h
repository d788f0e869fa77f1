#pragma once
/// Brent's root finder on a bracket: the algorithm behind the seed's brentRoot, as a template on
/// the callable, without exceptions, so that sensor models can call it with a lambda.
///
/// R. P. Brent, "Algorithms for Minimization without Derivatives" (Prentice-Hall, 1973),
/// chapter 4 ("zero"): keep a bracket [b, c] with f(b) and f(c) of opposite signs and |f(b)| <=
/// |f(c)| (b is the best point so far, a the previous b); step by inverse quadratic
/// interpolation through a, b, c (the secant when a == c), and fall back to bisection whenever
/// the interpolated step would leave the bracket, is not at least halving faster than the step
/// before last, or the bracket ends carry non-finite values. The bracket never grows, so the
/// method converges wherever bisection does (Brent bounds it by about the square of
/// bisection's step count; on smooth functions it is superlinear and far faster).
///
/// Stops (QUIRKS U7) as soon as |f(b)| < epsilon or f(b) == 0, or the bracket is no wider than
/// epsilon + 4 * DBL_EPSILON * |b| (the resolution of doubles near b, so that epsilon = 0 still
/// terminates), or after maxIterations evaluations inside the bracket; it always returns the
/// best point b.

#include <swath/point_status.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath {

/// The reference stops after 30 steps; swath allows more (QUIRKS U7).
inline constexpr int kBrentMaxIterations = 100;

/// The outcome of a bracketed root search.
struct RootResult {
  double root = std::numeric_limits<double>::quiet_NaN();   ///< the best point found
  double value = std::numeric_limits<double>::quiet_NaN();  ///< f(root)
  int evaluations = 0;  ///< calls of f, the two bracket ends included
  /// ok; notConverged (maxIterations reached, root is still the best point); outOfDomain (f
  /// has the same sign at both ends); invalidInput (a non-finite bound, a NaN epsilon, or f
  /// returned NaN: root is NaN).
  PointStatus status = PointStatus::invalidInput;
};

/// A root of `func` between lowerBound and upperBound (in either order). An end where f is
/// exactly 0 is accepted as the root. epsilon <= 0 means: to the resolution of doubles.
template <class Function>
RootResult brentSolve(double lowerBound, double upperBound, Function&& func, double epsilon,
                      int maxIterations = kBrentMaxIterations) {
  RootResult result;
  if (!std::isfinite(lowerBound) || !std::isfinite(upperBound) || std::isnan(epsilon)) {
    return result;
  }
  const double tolerance = epsilon > 0.0 ? epsilon : 0.0;

  double a = lowerBound;
  double b = upperBound;
  double fa = func(a);
  double fb = func(b);
  result.evaluations = 2;
  if (std::isnan(fa) || std::isnan(fb)) return result;
  if (fa == 0.0 || fb == 0.0) {
    const bool atLower = fa == 0.0;
    result.root = atLower ? a : b;
    result.value = 0.0;
    result.status = PointStatus::ok;
    return result;
  }
  if ((fa > 0.0) == (fb > 0.0)) {
    result.status = PointStatus::outOfDomain;
    return result;
  }

  double c = a;
  double fc = fa;
  double step = b - a;      // the latest step
  double lastStep = step;   // the step before it
  for (int iteration = 0;; ++iteration) {
    if (std::abs(fc) < std::abs(fb)) {
      // Keep the best point in b; a becomes the old b, c stays across the root from b.
      a = b;
      fa = fb;
      b = c;
      fb = fc;
      c = a;
      fc = fa;
    }
    const double resolution = 2.0 * std::numeric_limits<double>::epsilon() * std::abs(b) +
                              0.5 * tolerance;
    const double half = 0.5 * (c - b);
    if (fb == 0.0 || std::abs(fb) < tolerance || std::abs(half) <= resolution) {
      result.status = PointStatus::ok;
      break;
    }
    if (iteration >= maxIterations) {
      result.status = PointStatus::notConverged;
      break;
    }

    const bool finiteEnds = std::isfinite(fa) && std::isfinite(fb) && std::isfinite(fc);
    if (finiteEnds && std::abs(lastStep) >= resolution && std::abs(fa) > std::abs(fb)) {
      // Interpolate: p / q is the proposed step from b.
      const double s = fb / fa;
      double p = 0.0;
      double q = 0.0;
      if (a == c) {
        p = 2.0 * half * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * half * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      // Accept only a step that stays well inside the bracket and shrinks faster than
      // halving the step before last; otherwise bisect.
      if (2.0 * p < std::min(3.0 * half * q - std::abs(resolution * q), std::abs(lastStep * q))) {
        lastStep = step;
        step = p / q;
      } else {
        step = half;
        lastStep = half;
      }
    } else {
      step = half;
      lastStep = half;
    }

    a = b;
    fa = fb;
    // Never step by less than the resolution, so that the bracket keeps shrinking.
    if (std::abs(step) > resolution) {
      b += step;
    } else {
      b += half > 0.0 ? resolution : -resolution;
    }
    fb = func(b);
    ++result.evaluations;
    if (std::isnan(fb)) {
      result.root = std::numeric_limits<double>::quiet_NaN();
      result.value = fb;
      result.status = PointStatus::invalidInput;
      return result;
    }
    if ((fb > 0.0) == (fc > 0.0)) {
      // The root is now between a and b: a becomes the far end of the bracket.
      c = a;
      fc = fa;
      step = b - a;
      lastStep = step;
    }
  }
  result.root = b;
  result.value = fb;
  return result;
}

}  // namespace swath
