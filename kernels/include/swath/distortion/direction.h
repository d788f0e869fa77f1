#pragma once
/// Both directions of any model, on any lane type (lanes.h): the one place that decides, at
/// compile time, whether a direction is the model's closed form, the model's own inverse, or
/// the generic Newton solver. The scalar face runs it with T = double, the batch face with a
/// SIMD vector per instruction set (kernels/src/simd/distortion_lanes.cpp); the per-lane
/// arithmetic is the same, so their results are identical bit for bit.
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

/// Distorted (dx, dy) -> undistorted, on the lanes of T.
template <class M, class T>
Solution<T> removeLanes(const typename M::Params& p, T dx, T dy, const SolveOptions& options) {
  // A model's own shortcut for vectors it settles whole (finite inputs, every lane ok, the
  // same bits as the steps below): none of the checks.
  if constexpr (requires(Solution<T>& s) { M::undistortAtStart(p, dx, dy, options, s); }) {
    Solution<T> out;
    if (M::undistortAtStart(p, dx, dy, options, out)) return out;
  }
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

/// Undistorted (ux, uy) -> distorted, on the lanes of T.
template <class M, class T>
Solution<T> applyLanes(const typename M::Params& p, T ux, T uy, const SolveOptions& options) {
  if constexpr (requires(Solution<T>& s) { M::distortAtStart(p, ux, uy, options, s); }) {
    Solution<T> out;
    if (M::distortAtStart(p, ux, uy, options, out)) return out;
  }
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

}  // namespace swath::distortion
