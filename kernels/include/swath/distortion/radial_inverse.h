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
/// (t > gMax). `out.x` receives s; `out.y` is left alone. As in newton_solver.h, every lane is
/// one pass of selects per iteration, and a lane that has stopped is never touched again.
namespace detail {

/// What the radial solver carries from one iteration to the next, W lanes.
template <int W>
struct RadialState {
  Lanes<W> s;
  Lanes<W> lo;  ///< bracket: g(lo) <= t <= g(hi)
  Lanes<W> hi;
  Lanes<W> status;
  Lanes<W> iterations;
  Lanes<W> active;  ///< 1 while the lane iterates, 0 once it has stopped
};

}  // namespace detail

template <int W>
void invertOddRadial(const OddRadialPolynomial& g, const Lanes<W>& t, const SolveOptions& options,
                     LaneSolution<W>& out) {
  constexpr double kOk = statusCode(PointStatus::ok);
  // Each iteration reads `cur` and writes every lane of `next` (lanes.h).
  detail::RadialState<W> cur;
  double anyActive = 0.0;
  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const double tk = t[k];
    const bool zero = tk == 0.0;
    const bool reachable = tk <= g.gMax;
    cur.status[k] = zero        ? kOk
                    : reachable ? statusCode(PointStatus::notConverged)
                                : statusCode(PointStatus::outOfDomain);
    const double live = !zero & reachable ? 1.0 : 0.0;
    cur.active[k] = live;
    anyActive += live;
    cur.iterations[k] = 0.0;
    // Start at s = t / c0 (the linear part's inverse), inside the bracket [0, sMax].
    const double start = tk / g.c0;
    const double inside = start > g.sMax ? g.sMax : start;
    cur.s[k] = zero ? 0.0 : inside;
    cur.lo[k] = 0.0;
    cur.hi[k] = g.sMax;
  }

  const double precision = options.precision;
  for (int iteration = 0; iteration < options.maxIterations && anyActive != 0.0; ++iteration) {
    detail::RadialState<W> next;
    anyActive = 0.0;
    SWATH_LANE_LOOP
    for (int k = 0; k < W; ++k) {
      const double sk = cur.s[k];
      const double loK = cur.lo[k];
      const double hiK = cur.hi[k];
      const double statusK = cur.status[k];
      const double iterationsK = cur.iterations[k];
      const bool live = cur.active[k] != 0.0;
      const double r = g.value(sk) - t[k];
      const double slope = g.derivative(sk);
      const double l = r < 0.0 ? sk : loK;
      const double h = r > 0.0 ? sk : hiK;
      const double newton = sk - r / slope;
      const double mid = 0.5 * (l + h);
      const double candidate = (newton > l) & (newton < h) ? newton : mid;
      const double step = std::abs(candidate - sk);
      const bool exact = r == 0.0;
      // Bitwise & and | (not && and ||): no branch inside the lane loop.
      const bool converged = (step <= precision) | (step <= roundingFloor(candidate));
      const bool moves = live & !exact;
      const double stays = moves & !converged ? 1.0 : 0.0;
      next.lo[k] = l;
      next.hi[k] = h;
      next.s[k] = moves ? candidate : sk;
      next.iterations[k] = iterationsK + (live ? 1.0 : 0.0);
      next.status[k] = pickState(live & (exact | converged), kOk, statusK);
      next.active[k] = stays;
      anyActive += stays;
    }
    cur = next;
  }

  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const double sk = cur.s[k];
    const double st = cur.status[k];
    const double residual = std::abs(g.value(sk) - t[k]);
    const bool accepted = (residual <= options.tolerance) | (residual <= roundingFloor(t[k]));
    out.status[k] = pickState((st == kOk) & !accepted, statusCode(PointStatus::notConverged), st);
    out.iterations[k] = cur.iterations[k];
    out.residual[k] = st == statusCode(PointStatus::outOfDomain) ? 0.0 : residual;
    out.x[k] = sk;
  }
}

}  // namespace swath::distortion
