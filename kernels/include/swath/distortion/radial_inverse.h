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
/// The solver works on the ratio rho = s / t (the factor a caller multiplies its point by),
/// from q = t^2: rho solves h(rho) = g(rho t) / t = rho (c0 + c1 q rho^2 + c2 q^2 rho^4) = 1,
/// so that neither the start nor the answer waits on sqrt(q) or divides by t; t = sqrt(q) is
/// only needed for the tests in millimetres (step, residual), beside the main chain.
///
/// Start: a closed-form approximate inverse fitted once per model (makeOddRadialPolynomial).
/// Near the centre, where real detectors lie, one polynomial: rho = P(q), P of degree
/// kPolynomialDegree interpolating g^-1(t) / t at Chebyshev nodes of q, over the widest range
/// [0, polynomialEnd) (shrinking by 10 % from the table's end) on which it is within
/// kPolynomialError of g^-1 (checked on a fine sample): no table look-up, a few products.
/// Inside it, an inner polynomial of degree kInnerDegree fitted the same way over its own,
/// smaller range (where the distortion is within about 1 % of the linear term), kept where
/// that range holds a detector (kInnerReachMm): 5 terms instead of 11, fewer live values.
/// Beyond it, where g has a branch end (gMax finite), a second polynomial rho = B(z) in
/// z = sqrt(1 - q / gMax^2), which follows the square-root singularity of g^-1 at gMax (s is
/// analytic in z there), out to gMax (checked out to the table's end). Where neither holds, a cubic Hermite
/// interpolant of g^-1 on kStartIntervals equal intervals of t, from t = 0 to where g's
/// distortion reaches half its linear term or 95 % of sMax, whichever comes first. Each is far
/// closer than the default precision (1e-6 mm) on real detectors, so that most points stop
/// after one Newton step; beyond the table the start is t / c0.
///
/// Newton on rho with the analytic derivative (h'(rho) = g'(rho t)), kept inside a bracket
/// [lo, hi] that always holds the root (a step that would leave it bisects instead), so it
/// converges wherever a solution exists. Stops and accepts as newton_solver.h does, in
/// millimetres of s: a step t |delta rho| no longer than `precision` (or a Newton step short
/// enough that Newton's own error bound puts the new iterate within `precision` of the root:
/// fitQuadraticBound; from the fitted starts at the frame camera's 1e-10 mm, the first step
/// instead of the second), a residual |g(s) - t| = t |h(rho) - 1| no larger than
/// `tolerance`. Lanes stop on their own (masks).
/// The first step is taken without the bracket: a lane whose step goes the right way, stays
/// on the branch and is short enough to stop (nearly every lane, from the fitted starts)
/// stops there, exactly as the bracketed first step would; the others run the bracketed loop
/// from their start, so that every lane takes the same steps as before.
/// A shortcut (provedFirstStep) takes that first step for a whole vector inside the inner (or
/// outer) polynomial's range and proves, from bounds found once per batch, that the loop would
/// stop and accept there: the same bits, statuses and counts, without the loop's square root,
/// masks and residual bookkeeping (DAWNFC remove, CAHVOR apply).

#include <swath/distortion/lanes.h>
#include <swath/distortion/newton_solver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace swath::distortion {

namespace detail {

/// Estrin's levels from `level[0, Count)` up, in place, `power` the square of the previous
/// level's: pairs level[2k] + power level[2k + 1], an odd last entry carried up. Unrolled by
/// the templates (no loop for the compiler to keep or not, whatever the inlining around it).
template <std::size_t Count, class T, std::size_t N>
T estrinLevels(std::array<T, N>& level, const T& power) {
  if constexpr (Count == 1) {
    return level[0];
  } else {
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((level[K] = level[2 * K] + power * level[2 * K + 1]), ...);
    }(std::make_index_sequence<Count / 2>{});
    if constexpr (Count % 2 == 1) level[Count / 2] = level[Count - 1];
    if constexpr ((Count + 1) / 2 == 1) {
      return level[0];
    } else {
      return estrinLevels<(Count + 1) / 2>(level, T(power * power));
    }
  }
}

}  // namespace detail

/// sum_k c[k] x^k by Estrin's scheme (pairs, then pairs of pairs): the same products and sums
/// as Horner's rule but a chain of log2 of the degree steps instead of the degree, which is
/// what a latency-bound solver waits on.
template <class T, std::size_t M>
T polynomialAt(const std::array<double, M>& c, const T& x) {
  static_assert(M >= 1 && M <= 16);
  constexpr std::size_t kFirst = (M + 1) / 2;
  // Every entry is written before it is read (no zeroing: once inlined three times over,
  // g++ zeroed it with a rep stos whose stores the vector loads then waited on).
  std::array<T, kFirst> level;
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    ((level[K] = c[2 * K] + x * c[2 * K + 1]), ...);
  }(std::make_index_sequence<M / 2>{});
  if constexpr (M % 2 == 1) level[M / 2] = splat<T>(c[M - 1]);
  if constexpr (kFirst == 1) {
    return level[0];
  } else {
    return detail::estrinLevels<kFirst>(level, T(x * x));
  }
}

/// g, the end of its principal branch and the start table, computed once per model.
struct OddRadialPolynomial {
  static constexpr int kStartIntervals = 128;
  static constexpr int kPolynomialDegree = 10;
  /// The inner polynomial's degree: 5 terms, which reach where the distortion is about 1 % of
  /// the linear term (DAWNFC 38 mm, KPLO ShadowCam 26 mm; CAHVOR's strong synthetic set 6.9
  /// mm, below kInnerReachMm: none).
  static constexpr int kInnerDegree = 4;
  /// The least range (mm) of the inner polynomial: a detector's half-diagonal. One that
  /// covers less runs through most vectors of a detector's points, which then evaluate it
  /// beside the outer one and cost more than the inner ones save (CAHVOR's strong synthetic
  /// set, 6.9 mm of its 17 mm, took 20 % more instructions; CTX's 13.9 mm, its line 17.5).
  static constexpr double kInnerReachMm = 20.0;
  static constexpr int kBranchDegree = 12;
  /// The polynomial start's largest error in s (mm): a hundredth of the default precision, so
  /// that the first Newton step (about that long) proves convergence, and leaves the iterate
  /// exact to rounding (its error is then about the square of the start's).
  static constexpr double kPolynomialError = 1e-8;

  double c0 = 1.0;
  double c1 = 0.0;
  double c2 = 0.0;
  double threeC1 = 0.0;  ///< 3 c1 and 5 c2: g''s coefficients, once per model
  double fiveC2 = 0.0;
  bool cubic = true;  ///< c2 = 0
  double sMax = std::numeric_limits<double>::infinity();  ///< first critical point of g
  double gMax = std::numeric_limits<double>::infinity();  ///< g(sMax): largest reachable value
  double startStep = 0.0;     ///< interval of the start table in t (0: no table)
  double startInvStep = 0.0;  ///< 1 / startStep
  double startEnd = 0.0;      ///< the table covers t < startEnd
  /// Per interval i, s = a + u (b + u (c + u d)) with u = t - i startStep.
  std::array<double, kStartIntervals> startA{}, startB{}, startC{}, startD{};
  double invC0 = 1.0;          ///< 1 / c0, the start beyond the table
  double polynomialEnd = 0.0;  ///< the polynomial start covers t < polynomialEnd (0: none)
  double polynomialEndSquared = 0.0;
  /// P(q) = sum_k polynomial[k] q^k, q = t^2: rho = s / t.
  std::array<double, kPolynomialDegree + 1> polynomial{};
  /// The inner polynomial start covers q = t^2 < innerEndSquared (0: none), inside the outer.
  double innerEndSquared = 0.0;
  /// I(q) = sum_k inner[k] q^k: rho = s / t, where q < innerEndSquared.
  std::array<double, kInnerDegree + 1> inner{};
  bool branchFitted = false;  ///< B covers polynomialEnd <= t <= gMax
  double invGMaxSquared = 0.0;  ///< 1 / gMax^2
  /// B(z) = sum_k branch[k] z^k, z = sqrt(1 - q / gMax^2): rho = s / t.
  std::array<double, kBranchDegree + 1> branch{};

  /// Newton's own error bound, which lets a short step prove convergence at any precision:
  /// for iterates and roots in [0, quadraticReach], a Newton step of length d leaves the new
  /// iterate within quadraticBound d^2 of the root (fitQuadraticBound). 0 and 0: none.
  double quadraticBound = 0.0;
  double quadraticReach = 0.0;

  /// The proved first step (provedFirstStep): it covers q = t^2 < firstStepEndSquared (0:
  /// none), on the start polynomial that holds there (I where fitted, else P). Every bound
  /// below is taken at T = sqrt(firstStepEndSquared) as rounded, which bounds every t of the
  /// range (a rounded square root is monotone), and shrunk by kFirstStepMargin ulps so that
  /// a lane test on the ratio proves the millimetre test the loop makes (see the function).
  static constexpr double kFirstStepMargin = 16.0 * std::numeric_limits<double>::epsilon();
  double firstStepEndSquared = 0.0;
  bool firstStepOnInner = false;
  double firstStepInvEnd = 0.0;  ///< (1 - margin) / T
  /// The largest ratio whose s = rho t stays within sMax for every t of the range.
  double firstStepRatioLimit = std::numeric_limits<double>::infinity();
  /// sqrt(1 / quadraticBound) / T shrunk, where the quadratic reach holds the range's roots
  /// with room (0: Newton's bound is not used by the first step).
  double firstStepProofScale = 0.0;
  double firstStepReachRatio = 0.0;  ///< quadraticReach / T shrunk

  /// Whether a Newton step of length `step` (mm of s) to nextS proves the new iterate within
  /// `precision` of the root: both ends, and the root within the step, inside the reach, and
  /// the bound on the error left no larger than the precision.
  template <class T>
  auto provenWithin(const T& step, const T& nextS, double precision) const {
    return T(nextS + 2.0 * step) <= quadraticReach &&
           T(quadraticBound * (step * step)) <= precision;
  }

  template <class T>
  T value(const T& s) const {
    const T s2 = s * s;
    return s * (c0 + s2 * (c1 + s2 * c2));
  }

  /// h(rho) - 1 = g(s) / t - 1 from rho and s2 = s^2 = q rho^2, and h'(rho) = g'(s) from s2.
  /// Where c2 = 0 (the cubic models: KPLO ShadowCam, DAWNFC, RADTAN with k1 alone) its terms
  /// are left out: c1 + s2 0 is c1 to the bit for any finite s2, so the values are the same.
  template <class T>
  T ratioResidual(const T& rho, const T& s2) const {
    if (cubic) return rho * (c0 + s2 * c1) - 1.0;
    return rho * (c0 + s2 * (c1 + s2 * c2)) - 1.0;
  }
  template <class T>
  T slope(const T& s2) const {
    if (cubic) return c0 + s2 * threeC1;
    return c0 + s2 * (threeC1 + s2 * fiveC2);
  }

  template <class T>
  T derivative(const T& s) const {
    const T s2 = s * s;
    return c0 + s2 * (3.0 * c1 + s2 * (5.0 * c2));
  }

  /// The start of rho = s / t for g(s) = t, 0 < t = sqrt(q) finite (s inside [0, sMax]).
  /// A lane inside the inner polynomial's range takes I(q), any other the outer starts (P,
  /// then B or the table); each is evaluated only for vectors with a lane that takes it, and
  /// a lane's start depends on its own q alone, so the batch gives the one-point face's bits.
  template <class T>
  T ratioStart(const T& q, const T& t) const {
    if (!(innerEndSquared > 0.0)) return outerStartsOf(q, t);
    const auto inInner = q < innerEndSquared;
    if (allOf(inInner)) return polynomialAt(inner, q);
    T rho = outerStartsOf(q, t);
    if (anyOf(inInner)) rho = select(inInner, T(polynomialAt(inner, q)), rho);
    return rho;
  }

  /// The start beyond the inner polynomial: P, then B or the table.
  template <class T>
  T outerStartsOf(const T& q, const T& t) const {
    if (polynomialEnd > 0.0) {
      const T rho = polynomialAt(polynomial, q);
      const auto inPolynomial = q < polynomialEndSquared;
      // The others only where some lane needs them; a lane's start depends on its q alone.
      if (!anyOf(!inPolynomial)) return rho;
      return select(inPolynomial, rho, outerRatioStart(q, t));
    }
    return outerRatioStart(q, t);
  }

  /// Beyond the polynomial: B where it was fitted (up to gMax), else the table.
  template <class T>
  T outerRatioStart(const T& q, const T& t) const {
    if (branchFitted) {
      T v = 1.0 - q * invGMaxSquared;
      v = select(v > 0.0, v, splat<T>(0.0));
      return polynomialAt(branch, sqrtOf(v));
    }
    return tableStart(t) / t;
  }

  /// The table's start (or t / c0 beyond it), clamped to [0, sMax].
  template <class T>
  T tableStart(const T& t) const {
    const auto inTable = t < startEnd;
    T index = truncOf(T(select(inTable, t, splat<T>(0.0)) * startInvStep));
    const double last = kStartIntervals - 1;
    index = select(index > last, splat<T>(last), index);
    const T u = t - index * startStep;
    const T fitted = gatherOf(startA.data(), index) +
                     u * (gatherOf(startB.data(), index) +
                          u * (gatherOf(startC.data(), index) + u * gatherOf(startD.data(), index)));
    T s = select(inTable, fitted, T(t * invC0));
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
  if (g.c1 == 0.0 && g.c2 == 0.0) return;  // g is linear: t / c0 is the root (to an ulp)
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

/// Solves the (d+1) x (d+1) system a x = b in place (Gaussian elimination, partial pivoting).
template <std::size_t M>
void solveSmallSystem(std::array<std::array<double, M>, M>& a, std::array<double, M>& b) {
  for (std::size_t c = 0; c < M; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < M; ++r) {
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    }
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < M; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < M; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = M; c-- > 0;) {
    double v = b[c];
    for (std::size_t k = c + 1; k < M; ++k) v -= a[c][k] * b[k];
    b[c] = v / a[c][c];
  }
}

/// Fits P of the file comment on [0, end): interpolation of g^-1(t) / t at Chebyshev nodes of
/// z = t^2 / end^2 in [0, 1]; returns its largest error in s on a fine sample of t, or
/// infinity when the fit failed.
template <std::size_t m>
double fitPolynomial(const OddRadialPolynomial& g, double end, std::array<double, m>& out) {
  const double qEnd = end * end;
  std::array<std::array<double, m>, m> a{};
  std::array<double, m> b{};
  for (std::size_t j = 0; j < m; ++j) {
    const double z = 0.5 - 0.5 * std::cos(std::numbers::pi * (j + 0.5) / m);
    const double t = end * std::sqrt(z);
    b[j] = invertExactly(g, t) / t;
    double zk = 1.0;
    for (std::size_t k = 0; k < m; ++k, zk *= z) a[j][k] = zk;
  }
  solveSmallSystem(a, b);
  double scale = 1.0;
  for (std::size_t k = 0; k < m; ++k, scale /= qEnd) out[k] = b[k] * scale;
  constexpr int kSamples = 256;
  double worst = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const double t = end * i / kSamples;
    const double e = std::abs(t * polynomialAt(out, t * t) - invertExactly(g, t));
    if (!(e <= worst)) worst = e;  // a NaN error counts as the worst
  }
  return worst;
}

/// The polynomial start over the widest range, shrinking by 10 % from the table's end, that
/// meets kPolynomialError (none when not even 0.9^40, 1.5 %, of it does).
inline void fitPolynomialStart(OddRadialPolynomial& g) {
  if (!(g.startEnd > 0.0)) return;
  std::array<double, OddRadialPolynomial::kPolynomialDegree + 1> p{};
  double end = g.startEnd;
  for (int k = 0; k <= 40; ++k, end *= 0.9) {
    if (fitPolynomial(g, end, p) <= OddRadialPolynomial::kPolynomialError) {
      g.polynomial = p;
      g.polynomialEnd = end;
      g.polynomialEndSquared = end * end;
      return;
    }
  }
}

/// The inner polynomial start (degree kInnerDegree) over the widest range, shrinking by 10 %
/// from the outer polynomial's end, that meets kPolynomialError; none when that range is
/// below kInnerReachMm (or the outer covers nothing).
inline void fitInnerStart(OddRadialPolynomial& g) {
  if (!(g.polynomialEnd >= OddRadialPolynomial::kInnerReachMm)) return;
  std::array<double, OddRadialPolynomial::kInnerDegree + 1> p{};
  for (double end = g.polynomialEnd; end >= OddRadialPolynomial::kInnerReachMm; end *= 0.9) {
    if (fitPolynomial(g, end, p) <= OddRadialPolynomial::kPolynomialError) {
      g.inner = p;
      g.innerEndSquared = end * end;
      return;
    }
  }
}

/// Fits B of the file comment (g with a branch end only): interpolation of g^-1(t) / t at
/// Chebyshev nodes of z in [0, z(from)], kept when it is within kPolynomialError of g^-1 on a
/// fine sample of t from `from` to the table's end (beyond it, near gMax, g^-1 itself is
/// ill-conditioned: a start there only needs to be closer than the table's t / c0).
inline void fitBranchStart(OddRadialPolynomial& g) {
  if (!std::isfinite(g.gMax) || !(g.gMax > 0.0) || !(g.startEnd > 0.0)) return;
  const double from = g.polynomialEnd;
  const double invGMaxSquared = 1.0 / (g.gMax * g.gMax);
  auto zOf = [invGMaxSquared](double t) { return std::sqrt(std::max(0.0, 1.0 - t * t * invGMaxSquared)); };
  const double zEnd = zOf(from);
  if (!(zEnd > 0.0)) return;
  constexpr std::size_t m = OddRadialPolynomial::kBranchDegree + 1;
  std::array<std::array<double, m>, m> a{};
  std::array<double, m> b{};
  for (std::size_t j = 0; j < m; ++j) {
    const double x = 0.5 - 0.5 * std::cos(std::numbers::pi * (j + 0.5) / m);
    const double t = g.gMax * std::sqrt(1.0 - (zEnd * x) * (zEnd * x));
    b[j] = invertExactly(g, t) / t;
    double xk = 1.0;
    for (std::size_t k = 0; k < m; ++k, xk *= x) a[j][k] = xk;
  }
  solveSmallSystem(a, b);
  std::array<double, m> branch{};
  double scale = 1.0;
  for (std::size_t k = 0; k < m; ++k, scale /= zEnd) branch[k] = b[k] * scale;
  constexpr int kSamples = 256;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = from + (g.startEnd - from) * i / kSamples;
    if (!(t > 0.0)) continue;
    const double e = std::abs(t * polynomialAt(branch, zOf(t)) - invertExactly(g, t));
    if (!(e <= OddRadialPolynomial::kPolynomialError)) return;
  }
  g.branch = branch;
  g.invGMaxSquared = invGMaxSquared;
  g.branchFitted = true;
}

/// Newton's error after a step from s0 is e1 = |g''(xi)| / (2 g'(s0)) e0^2 (xi between s0
/// and the root, e0 = |s0 - root|). On [0, S], |g''(s)| = |6 c1 s + 20 c2 s^3| is at most
/// 6 |c1| S + 20 |c2| S^3 and g'(s) at least c0 - 3 |c1| S^2 - 5 |c2| S^4: their ratio, K,
/// bounds the factor. Where 4 K S <= 1, any e0 <= S gives e1 <= e0 / 4, so that the step
/// d = |s0 - s1| is at least 3 e0 / 4 and e1 <= (16 / 9) K d^2: the bound is 2 K. S starts
/// at the start table's reach (g^-1 of its end; the polynomial start's range lies within
/// it) and shrinks by a fifth until 4 K S <= 1. A linear g needs no bound: Newton's step is
/// exact.
inline void fitQuadraticBound(OddRadialPolynomial& g) {
  if (g.c1 == 0.0 && g.c2 == 0.0) {
    g.quadraticReach = std::numeric_limits<double>::infinity();
    return;
  }
  if (!(g.startEnd > 0.0)) return;
  double reach = invertExactly(g, g.startEnd);
  if (std::isfinite(g.sMax)) reach = std::min(reach, g.sMax);
  for (int k = 0; k < 100 && reach > 0.0; ++k, reach *= 0.8) {
    const double r2 = reach * reach;
    const double curvature = 6.0 * std::abs(g.c1) * reach + 20.0 * std::abs(g.c2) * reach * r2;
    const double leastSlope = g.c0 - 3.0 * std::abs(g.c1) * r2 - 5.0 * std::abs(g.c2) * r2 * r2;
    if (!(leastSlope > 0.0)) continue;
    const double factor = curvature / (2.0 * leastSlope);
    if (4.0 * factor * reach <= 1.0) {
      g.quadraticBound = 2.0 * factor;
      g.quadraticReach = reach;
      return;
    }
  }
}

/// The range and bounds of the proved first step (provedFirstStep): the inner polynomial's
/// range where it was fitted, else the outer one's, kept where t never passes gMax.
inline void fitFirstStep(OddRadialPolynomial& g) {
  const bool inner = g.innerEndSquared > 0.0;
  const double endSquared = inner ? g.innerEndSquared : g.polynomialEndSquared;
  if (!(endSquared > 0.0)) return;
  const double end = std::sqrt(endSquared);
  if (!(end <= g.gMax) || !(end > 0.0)) return;
  const double shrink = 1.0 - OddRadialPolynomial::kFirstStepMargin;
  g.firstStepEndSquared = endSquared;
  g.firstStepOnInner = inner;
  g.firstStepInvEnd = shrink / end;
  g.firstStepRatioLimit = g.sMax / end * shrink;  // infinite where g has no branch end
  // Newton's bound holds for iterates and roots in [0, quadraticReach]: used only where that
  // reach holds the range's largest root with 1 % to spare (a lane test keeps each within it).
  if (g.quadraticBound > 0.0 && g.quadraticReach >= 1.01 * invertExactly(g, end)) {
    g.firstStepProofScale = std::sqrt(1.0 / g.quadraticBound) / end * shrink;
    g.firstStepReachRatio = g.quadraticReach / end * shrink;
  }
}

}  // namespace detail

/// g with its branch end and start table. c0 <= 0 leaves no principal branch at all
/// (gMax = 0).
inline OddRadialPolynomial makeOddRadialPolynomial(double c0, double c1, double c2) {
  OddRadialPolynomial g;
  g.c0 = c0;
  g.c1 = c1;
  g.c2 = c2;
  g.threeC1 = 3.0 * c1;
  g.fiveC2 = 5.0 * c2;
  g.cubic = c2 == 0.0;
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
  g.invC0 = 1.0 / c0;
  detail::fitStart(g);
  detail::fitPolynomialStart(g);
  detail::fitInnerStart(g);
  detail::fitBranchStart(g);
  detail::fitQuadraticBound(g);
  detail::fitFirstStep(g);
  return g;
}

/// What provedFirstStep needs of g and the options, found once per batch (firstStepLimits).
struct FirstStepLimits {
  double endSquared = 0.0;  ///< the range, q < endSquared (0: no shortcut for these options)
  bool onInner = false;     ///< the start there: I, else P
  double step = 0.0;        ///< the largest |delta rho| that settles
  double ratio = 0.0;       ///< the largest rho after the step
  double residual = 0.0;    ///< the largest |h(rho) - 1| accepted
  /// g' >= c0 > 0 wherever s2 >= 0 (c1, c2 >= 0): the step's slope needs no test.
  bool rising = false;
  /// No branch end: the ratio needs no test (a NaN ratio fails the step's test).
  bool unbounded = false;
};

/// The limits of provedFirstStep for g and `options` (see there); none where the options
/// allow no step or the precision is below the starts' own error.
inline FirstStepLimits firstStepLimits(const OddRadialPolynomial& g, const SolveOptions& options) {
  FirstStepLimits limits;
  if (!(g.firstStepEndSquared > 0.0) || options.maxIterations < 1) return limits;
  limits.step = options.precision * g.firstStepInvEnd;
  limits.ratio = g.firstStepRatioLimit;
  const double proof = std::sqrt(options.precision) * g.firstStepProofScale;
  if (proof > limits.step) {
    limits.step = proof;
    limits.ratio = std::min(limits.ratio, g.firstStepReachRatio - 2.0 * proof);
  }
  if (!(limits.step >= 2.0 * OddRadialPolynomial::kPolynomialError * g.firstStepInvEnd)) {
    return limits;
  }
  limits.endSquared = g.firstStepEndSquared;
  limits.onInner = g.firstStepOnInner;
  limits.residual = options.tolerance * g.firstStepInvEnd;
  limits.rising = g.c1 >= 0.0 && g.c2 >= 0.0;
  limits.unbounded = std::isinf(limits.ratio);
  return limits;
}

/// The first Newton step from the fitted start, for vectors whose every lane it settles:
/// returns true, with `out` what invertOddRadialRatio gives those lanes bit for bit (rho after
/// one step, its residual, one iteration, ok), when every lane is inside the range of
/// fitFirstStep (0 < q < firstStepEndSquared: finite, not at the centre, t <= gMax) and its
/// step both stops and is accepted; false, with `out` undefined, otherwise (the caller then
/// runs invertOddRadialRatio). The same start, step and residual, but no square root in the
/// tests: with t <= T for every t of the range, |delta rho| <= D proves the loop's
/// t |delta rho| <= precision (D = precision / T, shrunk by a few ulps for the roundings) or
/// Newton's bound (D = sqrt(precision / quadraticBound) / T, with rho <= the reach / T - 2 D),
/// |h(rho) - 1| <= tolerance / T its residual test, rho <= sMax / T its branch test. t =
/// sqrt(q) goes into the residual alone, which a batch drops. `limits` are
/// firstStepLimits(g, options) for the options of the loop it stands for.
template <class T>
bool provedFirstStep(const OddRadialPolynomial& g, const FirstStepLimits& limits, const T& q,
                     Solution<T>& out) {
  if (!(limits.endSquared > 0.0)) return false;
  const T rho = limits.onInner ? polynomialAt(g.inner, q) : polynomialAt(g.polynomial, q);
  const T s2 = q * (rho * rho);
  const T r = g.ratioResidual(rho, s2);
  const T slope = g.slope(s2);
  const T next = rho - r / slope;
  const T r1 = g.ratioResidual(next, T(q * (next * next)));
  // One mask test for the vector (a lane out of range has computed in vain, harmlessly).
  auto settled = q > 0.0 && q < limits.endSquared && next >= 0.0 &&
                 absOf(T(next - rho)) <= limits.step && absOf(r1) <= limits.residual;
  if (!limits.rising) settled = settled && slope > 0.0;
  if (!limits.unbounded) settled = settled && next <= limits.ratio;
  if (!allOf(settled)) return false;
  out = {next, splat<T>(0.0), T(absOf(r1) * sqrtOf(q)), splat<T>(1.0),
         statusLane<T>(PointStatus::ok)};
  return true;
}

/// rho = s / t, where s >= 0 and g(s) = t = sqrt(q), for q >= 0 finite, on the lanes of T
/// (1 / c0, the limit, at q = 0). Statuses: ok, notConverged, outOfDomain (t > gMax). `x` of
/// the solution is rho; `y` is left at 0; the residual is |g(s) - t| (mm).
template <class T>
Solution<T> invertOddRadialRatio(const OddRadialPolynomial& g, const T& q,
                                 const SolveOptions& options) {
  return invertOddRadialRatio(g, q, T(sqrtOf(q)), options);
}

/// The same with t = sqrt(q) given by a caller that has it exactly: t = |y| for q = y^2 (a
/// correctly rounded square root of a rounded square gives |y| back, barring overflow and
/// underflow, where q is infinite, subnormal or zero and the point is outside the branch or at
/// its centre either way); no square root.
template <class T>
Solution<T> invertOddRadialRatio(const OddRadialPolynomial& g, const T& q, const T& t,
                                 const SolveOptions& options) {
  const auto zero = q == 0.0;
  const auto outside = !(t <= g.gMax);
  // Lanes still stepping. A lane that stops by itself (exact, or a short step) is ok; one
  // still active after maxIterations is notConverged: the status follows from the masks once,
  // after the loop, instead of a select per step.
  auto active = !(zero || outside);
  T rho = select(zero, splat<T>(g.invC0), g.ratioStart(q, t));
  T iterations = splat<T>(0.0);
  if (options.maxIterations >= 1) {
    // The first step without the bracket, where the start is as close as the fitted ones put
    // it: a lane whose Newton step goes the right way (h' > 0), stays on the branch and is
    // short enough stops here, exactly as the bracketed loop's first step would (its bracket,
    // [rho, inf) below the root or [0, rho] above, holds such a step, and r = 0 gives
    // next = rho). The others start the loop from the same start, as if this had not run.
    const T s2 = q * (rho * rho);
    const T r = g.ratioResidual(rho, s2);  // (g(s) - t) / t
    const T slope = g.slope(s2);           // h'(rho) = g'(s)
    const T next = rho - r / slope;
    const T nextS = next * t;
    const T step = absOf(T(next - rho)) * t;
    const auto admissible = active && slope > 0.0 && next >= 0.0 && nextS <= g.sMax;
    auto done = admissible && (step <= options.precision || step <= roundingFloor(nextS));
    // Newton's bound only where a lane needs it (the default precision rarely does).
    if (anyOf(admissible && !done)) {
      done = done || (admissible && g.provenWithin(step, nextS, options.precision));
    }
    rho = select(done, next, rho);
    iterations = select(done, splat<T>(1.0), iterations);
    active = active && !done;
  }
  if (anyOf(active)) {
    // The bracket in rho; its upper end sMax / t is divided out only where a step needs it.
    T lo = splat<T>(0.0);
    T hi = splat<T>(std::numeric_limits<double>::infinity());
    for (int iteration = 0; iteration < options.maxIterations && anyOf(active); ++iteration) {
      const T s2 = q * (rho * rho);
      const T r = g.ratioResidual(rho, s2);
      const T slope = g.slope(s2);
      lo = select(r < 0.0, rho, lo);
      hi = select(r > 0.0, rho, hi);
      T next = rho - r / slope;
      const auto inside = next >= lo && next <= hi && next * t <= g.sMax;
      if (anyOf(active && !inside)) {
        const T top = select(hi * t < g.sMax, hi, T(g.sMax / t));
        next = select(inside, next, T(0.5 * (lo + top)));
      }
      const T step = absOf(T(next - rho)) * t;
      iterations = select(active, T(iterations + 1.0), iterations);
      const auto exact = r == 0.0;  // stops where it is
      const auto moving = active && !exact;
      rho = select(moving, next, rho);
      const T rhoS = rho * t;
      auto converged = step <= options.precision || step <= roundingFloor(rhoS);
      // Newton's bound holds for Newton's steps only, not for a bisection's.
      if (anyOf(moving && !converged)) {
        converged = converged || (inside && g.provenWithin(step, rhoS, options.precision));
      }
      active = moving && !converged;
    }
  }

  T residual = absOf(g.ratioResidual(rho, T(q * (rho * rho)))) * t;
  const auto accepted = residual <= options.tolerance || residual <= roundingFloor(t);
  const T status =
      select(outside, statusLane<T>(PointStatus::outOfDomain),
             select(active || !accepted, statusLane<T>(PointStatus::notConverged),
                    statusLane<T>(PointStatus::ok)));
  residual = select(outside, splat<T>(0.0), residual);
  return {rho, splat<T>(0.0), residual, iterations, status};
}

}  // namespace swath::distortion
