#pragma once
/// Both directions of any model, on any lane type (lanes.h): the one place that decides, at
/// compile time, whether a direction is the model's closed form, the model's own inverse, or
/// the generic Newton solver. The scalar face runs it with T = double, the batch face with a
/// SIMD vector per instruction set (kernels/src/simd/distortion_lanes.cpp); the per-lane
/// arithmetic is the same, so their results are identical bit for bit. A model may add a
/// shortcut for the vectors whose every lane it settles with the full direction's bits
/// (settledLanes: DAWNFC remove, CAHVOR apply); both faces take it.
///
/// Every point leaves with a status: `invalidInput` for a NaN or infinite input, `outOfDomain`
/// where a closed form is not finite or a model's own inverse has no solution, the solver's
/// status otherwise. Points that are neither `ok` nor `singular` get NaN coordinates; a
/// `singular` point keeps the latest iterate (QUIRKS D8).

#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/point_status.h>

#include <limits>

namespace swath::distortion {

namespace detail {

/// Lanes whose value is finite (NaN and infinities fail |v| <= max).
template <class T>
MaskOf<T> finiteLanes(const T& v) {
  return absOf(v) <= std::numeric_limits<double>::max();
}

template <class T>
Solution<T> fromClosedForm(const Point2<T>& p) {
  const auto finite = finiteLanes(p.x) && finiteLanes(p.y);
  return {p.x, p.y, splat<T>(0.0), splat<T>(0.0),
          select(finite, statusLane<T>(PointStatus::ok), statusLane<T>(PointStatus::outOfDomain))};
}

/// `invalid` lanes become invalidInput; lanes neither ok nor singular become NaN.
template <class T>
void finish(const MaskOf<T>& invalid, Solution<T>& out) {
  // Most vectors: finite inputs, every lane ok; nothing to change (one test, no selects).
  if (!anyOf(invalid) && allOf(out.status == statusLane<T>(PointStatus::ok))) return;
  const T nan = splat<T>(std::numeric_limits<double>::quiet_NaN());
  out.status = select(invalid, statusLane<T>(PointStatus::invalidInput), out.status);
  out.iterations = select(invalid, splat<T>(0.0), out.iterations);
  const auto keep =
      out.status == statusLane<T>(PointStatus::ok) || out.status == statusLane<T>(PointStatus::singular);
  out.x = select(keep, out.x, nan);
  out.y = select(keep, out.y, nan);
  out.residual = select(keep, out.residual, nan);
}

}  // namespace detail

/// removeLanes without the shortcut.
template <class M, class T>
Solution<T> removeInFull(const typename M::Params& p, T dx, T dy, const SolveOptions& options) {
  const auto invalid = !(detail::finiteLanes(dx) && detail::finiteLanes(dy));
  // Non-finite inputs become 0, a harmless value to compute on, and are remembered.
  if (anyOf(invalid)) {
    dx = select(invalid, splat<T>(0.0), dx);
    dy = select(invalid, splat<T>(0.0), dy);
  }
  Solution<T> out;
  if constexpr (M::kClosedForm == ClosedForm::remove) {
    out = detail::fromClosedForm(M::undistort(p, dx, dy));
  } else if constexpr (requires { M::undistortLanes(p, dx, dy, options); }) {
    out = M::undistortLanes(p, dx, dy, options);
  } else {
    out = solveFromIdentity(
        [&p](const T& x, const T& y) { return M::distort(p, x, y); },
        [&p](const T& x, const T& y) { return M::distortJacobian(p, x, y); }, dx, dy, options);
  }
  detail::finish(invalid, out);
  return out;
}

/// applyLanes without the shortcut.
template <class M, class T>
Solution<T> applyInFull(const typename M::Params& p, T ux, T uy, const SolveOptions& options) {
  const auto invalid = !(detail::finiteLanes(ux) && detail::finiteLanes(uy));
  if (anyOf(invalid)) {
    ux = select(invalid, splat<T>(0.0), ux);
    uy = select(invalid, splat<T>(0.0), uy);
  }
  Solution<T> out;
  if constexpr (M::kClosedForm == ClosedForm::apply) {
    out = detail::fromClosedForm(M::distort(p, ux, uy));
  } else if constexpr (requires { M::distortLanes(p, ux, uy, options); }) {
    out = M::distortLanes(p, ux, uy, options);
  } else if constexpr (requires(T& x) { M::distortStart(p, ux, uy, x, x); }) {
    out = solveFromStart(
        [&p](const T& x, const T& y) { return M::undistort(p, x, y); },
        [&p](const T& x, const T& y) { return M::undistortJacobian(p, x, y); },
        [&p](const T& tx, const T& ty, T& x, T& y) { return M::distortStart(p, tx, ty, x, y); },
        ux, uy, options);
  } else {
    out = solveFromIdentity(
        [&p](const T& x, const T& y) { return M::undistort(p, x, y); },
        [&p](const T& x, const T& y) { return M::undistortJacobian(p, x, y); }, ux, uy, options);
  }
  detail::finish(invalid, out);
  return out;
}

/// A model's shortcut one way (kRemove: distorted -> undistorted), for vectors it settles
/// whole: a model may give `undistortAtStart` / `distortAtStart` with the `shortcutLimits` it
/// needs, found once per batch; where it returns true, `out` is the direction's full answer
/// for every lane (finite inputs, every lane ok, the same bits), so that none of the full
/// direction's checks run. Models without one: no limits, never settled.
template <class M, bool kRemove>
auto shortcutLimits(const typename M::Params& p, const SolveOptions& options) {
  // The shortcut is the iterative direction's: a closed form needs none.
  constexpr ClosedForm kClosed = kRemove ? ClosedForm::remove : ClosedForm::apply;
  if constexpr (M::kClosedForm != kClosed && requires { M::shortcutLimits(p, options); }) {
    return M::shortcutLimits(p, options);
  } else {
    return 0;
  }
}

template <class M, bool kRemove, class T, class Limits>
bool settledLanes(const typename M::Params& p, const Limits& limits, const T& x, const T& y,
                  Solution<T>& out) {
  if constexpr (kRemove && requires { M::undistortAtStart(p, limits, x, y, out); }) {
    return M::undistortAtStart(p, limits, x, y, out);
  } else if constexpr (!kRemove && requires { M::distortAtStart(p, limits, x, y, out); }) {
    return M::distortAtStart(p, limits, x, y, out);
  } else {
    return false;
  }
}

/// Distorted (dx, dy) -> undistorted, on the lanes of T: the shortcut where it settles the
/// vector, else the full direction.
template <class M, class T>
Solution<T> removeLanes(const typename M::Params& p, T dx, T dy, const SolveOptions& options) {
  Solution<T> out;
  if (settledLanes<M, true>(p, shortcutLimits<M, true>(p, options), dx, dy, out)) return out;
  return removeInFull<M>(p, dx, dy, options);
}

/// Undistorted (ux, uy) -> distorted, on the lanes of T.
template <class M, class T>
Solution<T> applyLanes(const typename M::Params& p, T ux, T uy, const SolveOptions& options) {
  Solution<T> out;
  if (settledLanes<M, false>(p, shortcutLimits<M, false>(p, options), ux, uy, out)) return out;
  return applyInFull<M>(p, ux, uy, options);
}

}  // namespace swath::distortion
