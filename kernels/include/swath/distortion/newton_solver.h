#pragma once
/// The one generic 2-D solver of the distortion models: Newton's method with the analytic
/// Jacobian, for the direction of a model that has no closed form. It finds p with F(p) = t,
/// starting from a guess, W points at once (W = 1 for the scalar face).
///
/// Each step is p <- p - J(p)^-1 (F(p) - t), clamped to at most
/// `maxStepRelative * (1 mm + |t|)` (max norm) so that a far-off first step cannot throw the
/// iterate out of the region where the model means anything. A point stops ("freezes") at the
/// first step no longer than `precision`; because one Newton step squares the error, the frozen
/// iterate is then far closer than `precision` to the root. It is accepted (`ok`) when its
/// residual |F(p) - t| is at most `tolerance`. A point whose Jacobian is singular stops at the
/// latest iterate with status `singular` (QUIRKS D8); one that has not stopped after
/// `maxIterations` steps is `notConverged`.
///
/// The singularity test is scale-aware: |det J| <= singularRatio * (|Jxx Jyy| + |Jxy Jyx|), i.e.
/// the determinant has cancelled to (almost) nothing relative to its own terms. An absolute test
/// (the reference's |det| < 1e-6) depends on the unit of the focal plane.
///
/// Frozen points are never touched again, so every point takes exactly the steps it would take
/// alone: W points solved together equal W points solved one by one, bit for bit. The W lanes
/// are one loop of selects (no branch on a lane's state), which g++ vectorises; the group stops
/// when no lane is left iterating.

#include <swath/distortion/lanes.h>
#include <swath/point_status.h>

#include <cmath>
#include <limits>

namespace swath::distortion {

/// How far an iterative direction goes. Units are focal-plane millimetres (QUIRKS D2, D7).
struct SolveOptions {
  /// Convergence criterion: stop once a step (max norm) is no longer than this.
  double precision = 1.0e-6;
  /// The largest residual |F(p) - t| (max norm) accepted as converged.
  double tolerance = 1.0e-6;
  int maxIterations = 50;
  /// Step clamp, relative to 1 mm + |t|.
  double maxStepRelative = 0.5;
  /// Scale-aware singularity threshold of the 2x2 Jacobian (see the file comment).
  double singularRatio = 1.0e-12;
};

/// The outcome for W points.
template <int W>
struct LaneSolution {
  Lanes<W> x;
  Lanes<W> y;
  Lanes<W> residual;    ///< |F(p) - t|, max norm, mm (0 for closed-form directions)
  Lanes<W> status;      ///< statusCode(PointStatus)
  Lanes<W> iterations;  ///< solver steps (0 for a closed form)
};

/// A PointStatus as a lane value (lanes.h says why a double).
inline constexpr double statusCode(PointStatus s) { return static_cast<double>(s); }

/// The PointStatus of a lane value.
inline PointStatus statusOf(double code) { return static_cast<PointStatus>(static_cast<int>(code)); }

/// How close to a value rounding lets an iterate or a residual get: a step or residual below
/// this cannot be told from zero, so it counts as reaching any requested precision.
inline double roundingFloor(double magnitude) {
  constexpr double kUlps = 8.0;
  return kUlps * std::numeric_limits<double>::epsilon() * (1.0 + magnitude);
}

/// Solve F(p) = (tx, ty) from (x, y). `map(x, y)` returns F (a Point2<double>),
/// `jacobian(x, y)` its Jacobian2<double>. Every lane is solved; callers put a harmless value (0)
/// in lanes they will discard.
namespace detail {

/// What the 2-D solver carries from one iteration to the next, W lanes.
template <int W>
struct NewtonState {
  Lanes<W> x;
  Lanes<W> y;
  Lanes<W> status;
  Lanes<W> iterations;
  Lanes<W> active;  ///< 1 while the lane iterates, 0 once it has stopped
};

}  // namespace detail

template <int W, class Map, class Jacobian>
void solveNewton2d(const Map& map, const Jacobian& jacobian, const Lanes<W>& tx,
                   const Lanes<W>& ty, const Lanes<W>& x0, const Lanes<W>& y0,
                   const SolveOptions& options, LaneSolution<W>& out) {
  constexpr double kOk = statusCode(PointStatus::ok);
  constexpr double kSingular = statusCode(PointStatus::singular);
  // Each iteration reads `cur` and writes every lane of `next` (lanes.h: no select may store
  // back the value it read, or the loop stops vectorising).
  detail::NewtonState<W> cur;
  Lanes<W> clamp;
  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    cur.x[k] = x0[k];
    cur.y[k] = y0[k];
    cur.status[k] = statusCode(PointStatus::notConverged);
    cur.iterations[k] = 0.0;
    cur.active[k] = 1.0;
    clamp[k] = options.maxStepRelative * (1.0 + maxAbs(tx[k], ty[k]));
  }
  const double precision = options.precision;
  const double singularRatio = options.singularRatio;

  bool anyActive = true;
  for (int iteration = 0; iteration < options.maxIterations && anyActive; ++iteration) {
    detail::NewtonState<W> next;
    double stillActive = 0.0;
    SWATH_LANE_LOOP
    for (int k = 0; k < W; ++k) {
      const double xk = cur.x[k];
      const double yk = cur.y[k];
      const double statusK = cur.status[k];
      const double iterationsK = cur.iterations[k];
      const double clampK = clamp[k];
      const bool live = cur.active[k] != 0.0;
      const Point2<double> f = map(xk, yk);
      const Jacobian2<double> j = jacobian(xk, yk);
      const double rx = f.x - tx[k];
      const double ry = f.y - ty[k];
      const double det = j.xx * j.yy - j.xy * j.yx;
      const double scale = std::abs(j.xx * j.yy) + std::abs(j.xy * j.yx);
      double sx = (j.yy * rx - j.xy * ry) / det;
      double sy = (j.xx * ry - j.yx * rx) / det;
      const double length = maxAbs(sx, sy);
      const double clamped = clampK / length;
      const double shrink = select(length > clampK, clamped, 1.0);
      sx *= shrink;
      sy *= shrink;
      const double nx = xk - sx;
      const double ny = yk - sy;
      const double step = length * shrink;
      // `!(a > b)` so that a NaN determinant counts as singular. Bitwise & and | (not && and
      // ||): no branch inside the lane loop.
      const bool singular = !(std::abs(det) > singularRatio * scale);
      const bool converged =
          (step <= precision) | (step <= roundingFloor(std::abs(nx) + std::abs(ny)));
      const bool moves = live & !singular;
      const double reached = singular ? kSingular : kOk;
      const double stays = moves & !converged ? 1.0 : 0.0;
      next.x[k] = moves ? nx : xk;
      next.y[k] = moves ? ny : yk;
      next.iterations[k] = iterationsK + (live ? 1.0 : 0.0);
      next.status[k] = pickState(live & (singular | converged), reached, statusK);
      next.active[k] = stays;
      stillActive += stays;
    }
    cur = next;
    anyActive = stillActive != 0.0;
  }

  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const double xk = cur.x[k];
    const double yk = cur.y[k];
    const double statusK = cur.status[k];
    const Point2<double> f = map(xk, yk);
    const double residual = maxAbs(f.x - tx[k], f.y - ty[k]);
    const bool accepted = (residual <= options.tolerance) |
                          (residual <= roundingFloor(std::abs(tx[k]) + std::abs(ty[k])));
    out.status[k] =
        pickState((statusK == kOk) & !accepted, statusCode(PointStatus::notConverged), statusK);
    out.iterations[k] = cur.iterations[k];
    out.residual[k] = residual;
    out.x[k] = xk;
    out.y[k] = yk;
  }
}

}  // namespace swath::distortion
