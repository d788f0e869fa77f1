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
/// Start: a closed-form approximate inverse fitted once per model (makeOddRadialPolynomial), a
/// cubic Hermite interpolant of g^-1 on kStartIntervals equal intervals of t, from t = 0 to
/// where g's distortion reaches half its linear term or 95 % of sMax, whichever comes first.
/// Its error is far below the default precision (1e-6 mm) on real detectors, so that most
/// points stop after one Newton step; beyond the table the start is t / c0.
///
/// Newton on s with the analytic derivative, kept inside a bracket [lo, hi] that always holds
/// the root (a step that would leave it bisects instead), so it converges wherever a solution
/// exists. Stops and accepts as newton_solver.h does: a step no longer than `precision`, a
/// residual |g(s) - t| no larger than `tolerance`. Lanes stop on their own (masks).

#include <swath/distortion/lanes.h>
#include <swath/distortion/newton_solver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swath::distortion {

/// g, the end of its principal branch and the start table, computed once per model.
struct OddRadialPolynomial {
  static constexpr int kStartIntervals = 128;

  double c0 = 1.0;
  double c1 = 0.0;
  double c2 = 0.0;
  double sMax = std::numeric_limits<double>::infinity();  ///< first critical point of g
  double gMax = std::numeric_limits<double>::infinity();  ///< g(sMax): largest reachable value
  double startStep = 0.0;     ///< interval of the start table in t (0: no table)
  double startInvStep = 0.0;  ///< 1 / startStep
  double startEnd = 0.0;      ///< the table covers t < startEnd
  /// Per interval i, s = a + u (b + u (c + u d)) with u = t - i startStep.
  std::array<double, kStartIntervals> startA{}, startB{}, startC{}, startD{};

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

  /// The start for g(s) = t, t >= 0 finite: inside [0, sMax].
  template <class T>
  T start(const T& t) const {
    const auto inTable = t < startEnd;
    T index = truncOf(T(select(inTable, t, splat<T>(0.0)) * startInvStep));
    const double last = kStartIntervals - 1;
    index = select(index > last, splat<T>(last), index);
    const T u = t - index * startStep;
    const T fitted = gatherOf(startA.data(), index) +
                     u * (gatherOf(startB.data(), index) +
                          u * (gatherOf(startC.data(), index) + u * gatherOf(startD.data(), index)));
    T s = select(inTable, fitted, T(t / c0));
    s = select(s > sMax, splat<T>(sMax), s);
    return select(s < 0.0, splat<T>(0.0), s);
  }
};

namespace detail {

/// g(s) = t to the last bit, by safeguarded Newton (setup only, one value at a time).
inline double invertExactly(const OddRadialPolynomial& g, double t) {
  double lo = 0.0;
  double hi = std::isfinite(g.sMax) ? g.sMax : std::max(1.0, 2.0 * t / g.c0);
  while (std::isinf(g.sMax) && g.value(hi) < t) hi *= 2.0;
  double s = std::min(t / g.c0, hi);
  for (int i = 0; i < 200; ++i) {
    const double r = g.value(s) - t;
    if (r == 0.0) break;
    if (r < 0.0) lo = s; else hi = s;
    double next = s - r / g.derivative(s);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == s) break;
    s = next;
  }
  return s;
}

/// Fills g's start table (see the file comment).
inline void fitStart(OddRadialPolynomial& g) {
  if (g.c1 == 0.0 && g.c2 == 0.0) return;  // g is linear: t / c0 is exact
  // Where the distortion reaches half the linear term: |c1 s^2 + c2 s^4| = c0 / 2.
  auto tooFar = [&g](double s) {
    const double q = s * s;
    return std::abs(q * (g.c1 + q * g.c2)) > 0.5 * g.c0;
  };
  double sEnd = 1.0;
  while (!tooFar(sEnd) && sEnd < 1e9) sEnd *= 2.0;
  if (tooFar(sEnd)) {
    double lo = 0.0, hi = sEnd;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (tooFar(mid) ? hi : lo) = mid;
    }
    sEnd = lo;
  }
  if (std::isfinite(g.sMax)) sEnd = std::min(sEnd, 0.95 * g.sMax);
  const double tEnd = g.value(sEnd);
  if (!(tEnd > 0.0) || !std::isfinite(tEnd)) return;
  constexpr int n = OddRadialPolynomial::kStartIntervals;
  const double h = tEnd / n;
  double s0 = 0.0;
  double m0 = 1.0 / g.derivative(0.0);
  for (int i = 0; i < n; ++i) {
    const double s1 = invertExactly(g, (i + 1) * h);
    const double m1 = 1.0 / g.derivative(s1);
    const double secant = (s1 - s0) / h;
    g.startA[i] = s0;
    g.startB[i] = m0;
    g.startC[i] = (3.0 * secant - 2.0 * m0 - m1) / h;
    g.startD[i] = (m0 + m1 - 2.0 * secant) / (h * h);
    s0 = s1;
    m0 = m1;
  }
  g.startStep = h;
  g.startInvStep = 1.0 / h;
  g.startEnd = n * h;
}

}  // namespace detail

/// g with its branch end and start table. c0 <= 0 leaves no principal branch at all
/// (gMax = 0).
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
  detail::fitStart(g);
  return g;
}

/// s >= 0 with g(s) = t for t >= 0 finite, on the lanes of T. Statuses: ok, notConverged,
/// outOfDomain (t > gMax). `x` of the solution is s; `y` is left at 0.
template <class T>
Solution<T> invertOddRadial(const OddRadialPolynomial& g, const T& t,
                            const SolveOptions& options) {
  const T ok = statusLane<T>(PointStatus::ok);
  const T outOfDomain = statusLane<T>(PointStatus::outOfDomain);
  const auto zero = t == 0.0;
  const auto outside = !(t <= g.gMax);
  T status = select(zero, ok, select(outside, outOfDomain,
                                     statusLane<T>(PointStatus::notConverged)));
  auto active = !(zero || outside);
  T iterations = splat<T>(0.0);

  T s = select(zero, splat<T>(0.0), g.start(t));
  T lo = splat<T>(0.0);
  T hi = splat<T>(g.sMax);

  for (int iteration = 0; iteration < options.maxIterations && anyOf(active); ++iteration) {
    const T r = g.value(s) - t;
    const T slope = g.derivative(s);
    lo = select(r < 0.0, s, lo);
    hi = select(r > 0.0, s, hi);
    T next = s - r / slope;
    next = select(next > lo && next < hi, next, T(0.5 * (lo + hi)));
    const T step = absOf(T(next - s));
    iterations = select(active, T(iterations + 1.0), iterations);
    const auto exact = active && r == 0.0;
    status = select(exact, ok, status);
    const auto moving = active && !exact;
    s = select(moving, next, s);
    const auto converged =
        moving && (step <= options.precision || step <= roundingFloor(s));
    status = select(converged, ok, status);
    active = moving && !converged;
  }

  T residual = absOf(T(g.value(s) - t));
  const auto rejected = status == ok && !(residual <= options.tolerance ||
                                          residual <= roundingFloor(t));
  status = select(rejected, statusLane<T>(PointStatus::notConverged), status);
  residual = select(status == outOfDomain, splat<T>(0.0), residual);
  return {s, splat<T>(0.0), residual, iterations, status};
}

}  // namespace swath::distortion
