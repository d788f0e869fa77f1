#pragma once
/// The inverse of an odd radial polynomial on its principal branch, shared by the models whose
/// iterative direction is one-dimensional (RADIAL and CAHVOR apply, DAWNFC remove, KPLO
/// ShadowCam apply):
///
///     g(s) = s (c0 + c1 s^2 + c2 s^4),  s >= 0,  c0 > 0.
///
/// g rises from g(0) = 0 until its first critical point sMax (the smallest positive root of
/// g'(s) = c0 + 3 c1 s^2 + 5 c2 s^4), or forever when there is none. On [0, sMax] the inverse
/// exists and is unique; beyond g(sMax) there is no solution on this branch (`outOfDomain`:
/// the reference's fixed points there wander off or return their input, QUIRKS D3, D5, D6).
///
/// Newton on s with the analytic derivative, kept inside a bracket [lo, hi] that always holds
/// the root (a step that would leave it bisects instead), so it converges wherever a solution
/// exists. Stops and accepts as newton_solver.h does: a step no longer than `precision`, a
/// residual |g(s) - t| no larger than `tolerance`.

#include <swath/distortion/lanes.h>
#include <swath/distortion/newton_solver.h>

#include <cmath>
#include <limits>

namespace swath::distortion {

/// g and the end of its principal branch, computed once per batch.
struct OddRadialPolynomial {
  double c0 = 1.0;
  double c1 = 0.0;
  double c2 = 0.0;
  double sMax = std::numeric_limits<double>::infinity();  ///< first critical point of g
  double gMax = std::numeric_limits<double>::infinity();  ///< g(sMax): largest reachable value

  template <class T>
  T value(const T& s) const {
    const T s2 = s * s;
    return s * (c0 + s2 * (c1 + s2 * c2));
  }

  template <class T>
  T derivative(const T& s) const {
    const T s2 = s * s;
    return c0 + s2 * (3.0 * c1 + s2 * (5.0 * c2));
  }
};

/// g with its branch end. c0 <= 0 leaves no principal branch at all (gMax = 0).
inline OddRadialPolynomial makeOddRadialPolynomial(double c0, double c1, double c2) {
  OddRadialPolynomial g;
  g.c0 = c0;
  g.c1 = c1;
  g.c2 = c2;
  if (!(c0 > 0.0)) {
    g.sMax = 0.0;
    g.gMax = 0.0;
    return g;
  }
  // g'(s) = 0 as a quadratic in q = s^2: 5 c2 q^2 + 3 c1 q + c0 = 0; the smallest positive q.
  const double a = 5.0 * c2;
  const double b = 3.0 * c1;
  double q = std::numeric_limits<double>::infinity();
  if (a == 0.0) {
    if (b < 0.0) q = -c0 / b;
  } else {
    const double disc = b * b - 4.0 * a * c0;
    if (disc >= 0.0) {
      // The numerically stable pair of roots (no cancellation in either).
      const double m = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      const double r1 = m / a;
      const double r2 = (m != 0.0) ? c0 / m : std::numeric_limits<double>::infinity();
      if (r1 > 0.0) q = r1;
      if (r2 > 0.0 && r2 < q) q = r2;
    }
  }
  if (std::isfinite(q)) {
    g.sMax = std::sqrt(q);
    g.gMax = g.value(g.sMax);
  }
  return g;
}

/// s >= 0 with g(s) = t for t >= 0, W values at once. Statuses: ok, notConverged, outOfDomain
/// (t > gMax). `out.x` receives s; `out.y` is left alone.
template <int W>
void invertOddRadial(const OddRadialPolynomial& g, const Lanes<W>& t, const SolveOptions& options,
                     LaneSolution<W>& out) {
  std::array<bool, W> active;
  int activeCount = 0;
  out.iterations.fill(0);
  for (int k = 0; k < W; ++k) {
    if (t(k) == 0.0) {
      out.status[k] = PointStatus::ok;
      active[k] = false;
    } else if (!(t(k) <= g.gMax)) {
      out.status[k] = PointStatus::outOfDomain;
      active[k] = false;
    } else {
      out.status[k] = PointStatus::notConverged;
      active[k] = true;
      ++activeCount;
    }
  }

  // Start at s = t / c0 (the linear part's inverse), inside the bracket [0, sMax].
  Lanes<W> s = t / g.c0;
  s = select(s > g.sMax, splat<Lanes<W>>(g.sMax), s);
  s = select(t == 0.0, splat<Lanes<W>>(0.0), s);
  Lanes<W> lo = Lanes<W>::Zero();
  Lanes<W> hi = Lanes<W>::Constant(g.sMax);

  for (int iteration = 0; iteration < options.maxIterations && activeCount > 0; ++iteration) {
    const Lanes<W> r = g.value(s) - t;
    const Lanes<W> slope = g.derivative(s);
    lo = select(r < 0.0, s, lo);
    hi = select(r > 0.0, s, hi);
    Lanes<W> next = s - r / slope;
    next = select(next > lo && next < hi, next, Lanes<W>(0.5 * (lo + hi)));
    const Lanes<W> step = (next - s).abs();
    for (int k = 0; k < W; ++k) {
      if (!active[k]) continue;
      ++out.iterations[k];
      if (r(k) == 0.0) {
        out.status[k] = PointStatus::ok;
        active[k] = false;
        --activeCount;
        continue;
      }
      s(k) = next(k);
      if (step(k) <= options.precision || step(k) <= roundingFloor(s(k))) {
        out.status[k] = PointStatus::ok;
        active[k] = false;
        --activeCount;
      }
    }
  }

  out.residual = (g.value(s) - t).abs();
  for (int k = 0; k < W; ++k) {
    if (out.status[k] == PointStatus::ok &&
        !(out.residual(k) <= options.tolerance || out.residual(k) <= roundingFloor(t(k)))) {
      out.status[k] = PointStatus::notConverged;
    }
    if (out.status[k] == PointStatus::outOfDomain) out.residual(k) = 0.0;
  }
  out.x = s;
}

}  // namespace swath::distortion
