#pragma once
/// Both directions of any model, W points at once: the one place that decides, at compile
/// time, whether a direction is the model's closed form, the model's own inverse, or the
/// generic Newton solver. The scalar face runs it with W = 1, the batch face with W > 1; the
/// per-lane arithmetic is the same, so their results are identical bit for bit.
///
/// Every point leaves with a status: `invalidInput` for a NaN or infinite input, `outOfDomain`
/// where a closed form is not finite or a model's own inverse has no solution, the solver's
/// status otherwise. Points that are neither `ok` nor `singular` get NaN coordinates; a
/// `singular` point keeps the latest iterate (QUIRKS D8).

#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/point_status.h>

#include <array>
#include <cmath>
#include <limits>

namespace swath::distortion {

namespace detail {

/// Finite inputs stay; others become 0 (a harmless value to compute on) and are remembered.
template <int W>
std::array<bool, W> takeFinite(Lanes<W>& x, Lanes<W>& y) {
  std::array<bool, W> invalid;
  for (int k = 0; k < W; ++k) {
    invalid[k] = !(std::isfinite(x(k)) && std::isfinite(y(k)));
    if (invalid[k]) {
      x(k) = 0.0;
      y(k) = 0.0;
    }
  }
  return invalid;
}

template <int W>
void fromClosedForm(const Point2<Lanes<W>>& p, LaneSolution<W>& out) {
  out.x = p.x;
  out.y = p.y;
  out.residual.setZero();
  out.iterations.fill(0);
  for (int k = 0; k < W; ++k) {
    out.status[k] = (std::isfinite(p.x(k)) && std::isfinite(p.y(k))) ? PointStatus::ok
                                                                       : PointStatus::outOfDomain;
  }
}

template <int W>
void finish(const std::array<bool, W>& invalid, LaneSolution<W>& out) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < W; ++k) {
    if (invalid[k]) {
      out.status[k] = PointStatus::invalidInput;
      out.iterations[k] = 0;
    }
    if (out.status[k] != PointStatus::ok && out.status[k] != PointStatus::singular) {
      out.x(k) = kNaN;
      out.y(k) = kNaN;
      out.residual(k) = kNaN;
    }
  }
}

}  // namespace detail

/// Distorted (dx, dy) -> undistorted, W points.
template <class M, int W>
void removeLanes(const typename M::Params& p, Lanes<W> dx, Lanes<W> dy,
                 const SolveOptions& options, LaneSolution<W>& out) {
  const auto invalid = detail::takeFinite<W>(dx, dy);
  if constexpr (M::kClosedForm == ClosedForm::remove) {
    detail::fromClosedForm<W>(M::undistort(p, dx, dy), out);
  } else if constexpr (requires { M::template undistortLanes<W>(p, dx, dy, options, out); }) {
    M::template undistortLanes<W>(p, dx, dy, options, out);
  } else {
    auto eval = [&p](const Lanes<W>& x, const Lanes<W>& y, Point2<Lanes<W>>& f,
                     Jacobian2<Lanes<W>>& j) {
      f = M::distort(p, x, y);
      j = M::distortJacobian(p, x, y);
    };
    solveNewton2d<W>(eval, dx, dy, dx, dy, options, out);
  }
  detail::finish<W>(invalid, out);
}

/// Undistorted (ux, uy) -> distorted, W points.
template <class M, int W>
void applyLanes(const typename M::Params& p, Lanes<W> ux, Lanes<W> uy,
                const SolveOptions& options, LaneSolution<W>& out) {
  const auto invalid = detail::takeFinite<W>(ux, uy);
  if constexpr (M::kClosedForm == ClosedForm::apply) {
    detail::fromClosedForm<W>(M::distort(p, ux, uy), out);
  } else if constexpr (requires { M::template distortLanes<W>(p, ux, uy, options, out); }) {
    M::template distortLanes<W>(p, ux, uy, options, out);
  } else {
    auto eval = [&p](const Lanes<W>& x, const Lanes<W>& y, Point2<Lanes<W>>& f,
                     Jacobian2<Lanes<W>>& j) {
      f = M::undistort(p, x, y);
      j = M::undistortJacobian(p, x, y);
    };
    solveNewton2d<W>(eval, ux, uy, ux, uy, options, out);
  }
  detail::finish<W>(invalid, out);
}

}  // namespace swath::distortion
