#pragma once
/// The one generic 2-D solver of the distortion models: Newton's method with the analytic
/// Jacobian, for the direction of a model that has no closed form. It finds p with F(p) = t,
/// on any lane type (lanes.h): one point with T = double (the scalar face), a SIMD vector of
/// points in the batch face. Every lane stops on its own (per-lane masks).
///
/// Start (startNearIdentity): the distortion models are close to the identity, so the guess
/// p = t is refined by at most kStartSteps fixed-point steps p <- p - (F(p) - t), each one
/// first-order exact in the distortion (p = 2t - F(t) is the one-step closed-form inverse). A
/// lane keeps a step only where it lowers the residual (max norm), and stops once the residual
/// is below a quarter of `precision`, so that most points need one Newton step. A map that is
/// far from the identity (or singular, simpleFramerISD's) keeps its better guess, often t.
///
/// Each Newton step is p <- p - J(p)^-1 (F(p) - t), clamped to at most
/// `maxStepRelative * (1 mm + |t|)` (max norm) so that a far-off first step cannot throw the
/// iterate out of the region where the model means anything. A lane stops ("freezes") at the
/// first step no longer than `precision`; because one Newton step squares the error, the
/// frozen iterate is then far closer than `precision` to the root. Where the model gives a
/// NewtonBound, a lane also stops at a step that Kantorovich's theorem proves to leave the
/// iterate within `precision` of the root: at a precision far below the start's error (the
/// frame camera's 1e-10 mm), the first step instead of a second one that only measures it.
/// It is accepted (`ok`) when its residual |F(p) - t| is at most `tolerance`. A lane whose
/// Jacobian is singular stops at the latest iterate with status `singular` (QUIRKS D8); one
/// that has not stopped after `maxIterations` steps is `notConverged`.
///
/// The singularity test is scale-aware: |det J| <= singularRatio * (|Jxx Jyy| + |Jxy Jyx|), i.e.
/// the determinant has cancelled to (almost) nothing relative to its own terms. An absolute test
/// (the reference's |det| < 1e-6) depends on the unit of the focal plane.
///
/// Frozen lanes are never touched again, so every point takes exactly the steps it would take
/// alone: a vector of points solved together equals the points solved one by one, bit for bit.

#include <swath/distortion/lanes.h>
#include <swath/point_status.h>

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

/// What lets a short Newton step prove itself converged at any precision (Kantorovich's
/// theorem): L, a Lipschitz constant of the Jacobian (max norm) over the square |p| <= reach.
/// For a step of length eta from p0 with beta = |J(p0)^-1| and h = beta L eta <= 1/2, the
/// root lies within r = eta (1 - sqrt(1 - 2 h)) / h <= 2 eta of p0, and the new iterate within
/// r - eta <= 2 h eta of it (r - eta is convex in h, 0 at 0 and eta at 1/2). The square must
/// hold that ball: |p0| + 2 eta <= reach. The default proves nothing. A model whose map is a
/// polynomial bounds its second derivatives in closed form (Transverse::newtonBound).
struct NewtonBound {
  double lipschitz = std::numeric_limits<double>::infinity();
  double reach = 0.0;
};

/// The outcome for the lanes of T. The status and the iteration count are carried as lane
/// values (a PointStatus as its number), so that the same selects update them as the
/// coordinates.
template <class T>
struct Solution {
  T x;
  T y;
  T residual;    ///< |F(p) - t|, max norm, mm (0 for closed-form directions)
  T iterations;  ///< Newton steps taken
  T status;      ///< statusLane(PointStatus)
};

/// A PointStatus as a lane value.
template <class T>
T statusLane(PointStatus s) {
  return splat<T>(static_cast<double>(s));
}

/// How close to a value rounding lets an iterate or a residual get: a step or residual below
/// this cannot be told from zero, so it counts as reaching any requested precision.
template <class T>
T roundingFloor(const T& magnitude) {
  constexpr double kUlps = 8.0;
  return kUlps * std::numeric_limits<double>::epsilon() * (1.0 + magnitude);
}

/// Fixed-point steps before Newton (see the file comment).
inline constexpr int kStartSteps = 3;

/// Refines the guess (x, y) of F(p) = (tx, ty); `f` is F(x, y) on entry and on return.
template <class T, class Map>
void startNearIdentity(const Map& map, const T& tx, const T& ty, T& x, T& y, Point2<T>& f,
                       const SolveOptions& options) {
  T residual = maxAbs(T(f.x - tx), T(f.y - ty));
  const double enough = 0.25 * options.precision;
  auto going = residual > enough;
  for (int step = 0; step < kStartSteps && anyOf(going); ++step) {
    const T nx = x - (f.x - tx);
    const T ny = y - (f.y - ty);
    const Point2<T> nf = map(nx, ny);
    const T nr = maxAbs(T(nf.x - tx), T(nf.y - ty));
    const auto better = going && nr < residual;
    x = select(better, nx, x);
    y = select(better, ny, y);
    f.x = select(better, nf.x, f.x);
    f.y = select(better, nf.y, f.y);
    residual = select(better, nr, residual);
    going = better && nr > enough;
  }
}

/// Solve F(p) = (tx, ty) from (x, y), where f = F(x, y). `map(x, y)` gives F as a Point2<T>,
/// `jacobian(x, y)` its Jacobian2<T>. Every lane is solved; callers put a harmless value (0)
/// in lanes they will discard.
template <class T, class Map, class Jacobian>
Solution<T> solveNewton2d(const Map& map, const Jacobian& jacobian, const T& tx, const T& ty,
                          T x, T y, Point2<T> f, const SolveOptions& options,
                          const NewtonBound& bound = {}) {
  const bool bounded =
      bound.reach > 0.0 && bound.lipschitz < std::numeric_limits<double>::infinity();
  const T ok = statusLane<T>(PointStatus::ok);
  T status = statusLane<T>(PointStatus::notConverged);
  T iterations = splat<T>(0.0);
  auto active = everyLane<T>();
  const T clamp = options.maxStepRelative * (1.0 + maxAbs(tx, ty));

  for (int iteration = 0; iteration < options.maxIterations && anyOf(active); ++iteration) {
    const Jacobian2<T> j = jacobian(x, y);
    const T rx = f.x - tx;
    const T ry = f.y - ty;
    const T det = j.xx * j.yy - j.xy * j.yx;
    const T scale = absOf(j.xx * j.yy) + absOf(j.xy * j.yx);
    // One division a step: the reciprocal of det, then two products (a few ulps from two
    // divisions, far inside any tolerance; the one-point face computes the same).
    const T invDet = 1.0 / det;
    T sx = (j.yy * rx - j.xy * ry) * invDet;
    T sy = (j.xx * ry - j.yx * rx) * invDet;
    T length = maxAbs(sx, sy);
    const auto far = length > clamp;
    if (anyOf(far)) {  // the division only where some lane needs it; others keep their bits
      const T shrink = select(far, T(clamp / length), splat<T>(1.0));
      sx = sx * shrink;
      sy = sy * shrink;
      length = length * shrink;
    }
    iterations = select(active, T(iterations + 1.0), iterations);
    // `!(a > b)` so that a NaN determinant counts as singular.
    const auto singular = active && !(absOf(det) > options.singularRatio * scale);
    status = select(singular, statusLane<T>(PointStatus::singular), status);
    const auto moving = active && !singular;
    const T fromX = x;
    const T fromY = y;
    x = select(moving, T(x - sx), x);
    y = select(moving, T(y - sy), y);
    auto converged = moving && (length <= options.precision ||
                                length <= roundingFloor(T(absOf(x) + absOf(y))));
    // Kantorovich's proof of an unclamped step (NewtonBound), from the iterate before it;
    // only where a lane needs it (the default precision rarely does).
    if (bounded && anyOf(moving && !converged)) {
      const T rowX = absOf(j.yy) + absOf(j.xy);
      const T rowY = absOf(j.yx) + absOf(j.xx);
      const T beta = select(rowX > rowY, rowX, rowY) * absOf(invDet);
      const T h = beta * bound.lipschitz * length;
      converged = converged || (moving && !far && h <= 0.5 &&
                                T(2.0 * h * length) <= options.precision &&
                                T(maxAbs(fromX, fromY) + 2.0 * length) <= bound.reach);
    }
    status = select(converged, ok, status);
    active = moving && !converged;
    f = map(x, y);
  }

  const T residual = maxAbs(T(f.x - tx), T(f.y - ty));
  const auto rejected = status == ok && !(residual <= options.tolerance ||
                                          residual <= roundingFloor(T(absOf(tx) + absOf(ty))));
  status = select(rejected, statusLane<T>(PointStatus::notConverged), status);
  return {x, y, residual, iterations, status};
}

/// Newton from t, refined by startNearIdentity, for F(p) = t: the generic direction of a model
/// without a closed form or its own inverse.
template <class T, class Map, class Jacobian>
Solution<T> solveFromIdentity(const Map& map, const Jacobian& jacobian, const T& tx,
                              const T& ty, const SolveOptions& options,
                              const NewtonBound& bound = {}) {
  T x = tx;
  T y = ty;
  Point2<T> f = map(x, y);
  startNearIdentity(map, tx, ty, x, y, f, options);
  return solveNewton2d(map, jacobian, tx, ty, x, y, f, options, bound);
}

/// Newton for F(p) = t from an approximate inverse `start(tx, ty, x, y)` (a model's own, or
/// a fitted one: fitted_inverse_2d.h), which returns the lanes it covers; the others start
/// as solveFromIdentity does. Each lane's start depends on its own t alone (the generic start
/// runs only for vectors that need it).
template <class T, class Map, class Jacobian, class Start>
Solution<T> solveFromStart(const Map& map, const Jacobian& jacobian, const Start& start,
                           const T& tx, const T& ty, const SolveOptions& options,
                           const NewtonBound& bound = {}) {
  T x;
  T y;
  const auto covered = start(tx, ty, x, y);
  if (anyOf(!covered)) {
    T ix = tx;
    T iy = ty;
    Point2<T> f = map(ix, iy);
    startNearIdentity(map, tx, ty, ix, iy, f, options);
    if (!anyOf(covered)) return solveNewton2d(map, jacobian, tx, ty, ix, iy, f, options, bound);
    x = select(covered, x, ix);
    y = select(covered, y, iy);
  }
  return solveNewton2d(map, jacobian, tx, ty, x, y, map(x, y), options, bound);
}

}  // namespace swath::distortion
