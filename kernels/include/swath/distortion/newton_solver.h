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
/// alone: W points solved together equal W points solved one by one, bit for bit.

#include <swath/distortion/lanes.h>
#include <swath/point_status.h>

#include <array>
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
  Lanes<W> residual;  ///< |F(p) - t|, max norm, mm (0 for closed-form directions)
  std::array<PointStatus, W> status;
  std::array<int, W> iterations;
};

/// How close to a value rounding lets an iterate or a residual get: a step or residual below
/// this cannot be told from zero, so it counts as reaching any requested precision.
inline double roundingFloor(double magnitude) {
  constexpr double kUlps = 8.0;
  return kUlps * std::numeric_limits<double>::epsilon() * (1.0 + magnitude);
}

/// Solve F(p) = (tx, ty) from (x, y). `eval(x, y, f, j)` writes F and its Jacobian at (x, y)
/// (both Lanes<W>). Every lane is solved; callers put a harmless value (0) in lanes they will
/// discard.
template <int W, class Eval>
void solveNewton2d(Eval&& eval, const Lanes<W>& tx, const Lanes<W>& ty, Lanes<W> x, Lanes<W> y,
                   const SolveOptions& options, LaneSolution<W>& out) {
  std::array<bool, W> active;
  active.fill(true);
  out.status.fill(PointStatus::notConverged);
  out.iterations.fill(0);
  int activeCount = W;

  Point2<Lanes<W>> f;
  Jacobian2<Lanes<W>> j;
  const Lanes<W> clamp = options.maxStepRelative * (1.0 + maxAbs(tx, ty));

  for (int iteration = 0; iteration < options.maxIterations && activeCount > 0; ++iteration) {
    eval(x, y, f, j);
    const Lanes<W> rx = f.x - tx;
    const Lanes<W> ry = f.y - ty;
    const Lanes<W> det = j.xx * j.yy - j.xy * j.yx;
    const Lanes<W> scale = (j.xx * j.yy).abs() + (j.xy * j.yx).abs();
    Lanes<W> sx = (j.yy * rx - j.xy * ry) / det;
    Lanes<W> sy = (j.xx * ry - j.yx * rx) / det;
    const Lanes<W> length = maxAbs(sx, sy);
    const Lanes<W> shrink = select(length > clamp, Lanes<W>(clamp / length), splat<Lanes<W>>(1.0));
    sx *= shrink;
    sy *= shrink;

    for (int k = 0; k < W; ++k) {
      if (!active[k]) continue;
      ++out.iterations[k];
      // `!(a > b)` so that a NaN determinant counts as singular.
      if (!(std::abs(det(k)) > options.singularRatio * scale(k))) {
        out.status[k] = PointStatus::singular;
        active[k] = false;
        --activeCount;
        continue;
      }
      x(k) -= sx(k);
      y(k) -= sy(k);
      const double step = length(k) * shrink(k);
      if (step <= options.precision ||
          step <= roundingFloor(std::abs(x(k)) + std::abs(y(k)))) {
        out.status[k] = PointStatus::ok;
        active[k] = false;
        --activeCount;
      }
    }
  }

  eval(x, y, f, j);
  out.residual = maxAbs(Lanes<W>(f.x - tx), Lanes<W>(f.y - ty));
  for (int k = 0; k < W; ++k) {
    if (out.status[k] == PointStatus::ok &&
        !(out.residual(k) <= options.tolerance ||
          out.residual(k) <= roundingFloor(std::abs(tx(k)) + std::abs(ty(k))))) {
      out.status[k] = PointStatus::notConverged;
    }
  }
  out.x = x;
  out.y = y;
}

}  // namespace swath::distortion
