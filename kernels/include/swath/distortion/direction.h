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

#include <limits>

namespace swath::distortion {

namespace detail {

/// Finite inputs stay; others become 0 (a harmless value to compute on) and are remembered.
template <int W>
void takeFinite(const double* inX, const double* inY, Lanes<W>& x, Lanes<W>& y,
                Lanes<W>& invalid) {
  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const double xk = inX[k];
    const double yk = inY[k];
    const bool bad = !(finite(xk) & finite(yk));
    invalid[k] = bad ? 1.0 : 0.0;
    x[k] = bad ? 0.0 : xk;
    y[k] = bad ? 0.0 : yk;
  }
}

/// `out` from `solved`: invalid inputs marked, failed points NaN. A separate output, so that
/// every lane of it is written (lanes.h).
template <int W>
void finish(const Lanes<W>& invalid, const LaneSolution<W>& solved, LaneSolution<W>& out) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const bool bad = invalid[k] != 0.0;
    const double statusK = solved.status[k];
    const double iterations = solved.iterations[k];
    const double x = solved.x[k];
    const double y = solved.y[k];
    const double residual = solved.residual[k];
    const double st = pickState(bad, statusCode(PointStatus::invalidInput), statusK);
    const bool keep =
        (st == statusCode(PointStatus::ok)) | (st == statusCode(PointStatus::singular));
    out.status[k] = st;
    out.iterations[k] = pickState(bad, 0.0, iterations);
    out.x[k] = keep ? x : kNaN;
    out.y[k] = keep ? y : kNaN;
    out.residual[k] = keep ? residual : kNaN;
  }
}

/// A closed form over W lanes: `f(x, y)` returns the Point2<double> of one lane.
template <int W, class F>
void closedForm(const F& f, const Lanes<W>& x, const Lanes<W>& y, LaneSolution<W>& out) {
  SWATH_LANE_LOOP
  for (int k = 0; k < W; ++k) {
    const Point2<double> p = f(x[k], y[k]);
    out.x[k] = p.x;
    out.y[k] = p.y;
    out.residual[k] = 0.0;
    out.iterations[k] = 0.0;
    out.status[k] = finite(p.x) & finite(p.y) ? statusCode(PointStatus::ok)
                                               : statusCode(PointStatus::outOfDomain);
  }
}

}  // namespace detail

/// Distorted (dx, dy) -> undistorted, W points read from dx[0..W), dy[0..W).
template <class M, int W>
void removeLanes(const typename M::Params& p, const double* dx, const double* dy,
                 const SolveOptions& options, LaneSolution<W>& out) {
  Lanes<W> x;
  Lanes<W> y;
  Lanes<W> invalid;
  LaneSolution<W> solved;
  detail::takeFinite<W>(dx, dy, x, y, invalid);
  if constexpr (M::kClosedForm == ClosedForm::remove) {
    detail::closedForm<W>([&p](double a, double b) { return M::undistort(p, a, b); }, x, y,
                          solved);
  } else if constexpr (requires { M::template undistortLanes<W>(p, x, y, options, solved); }) {
    M::template undistortLanes<W>(p, x, y, options, solved);
  } else {
    solveNewton2d<W>([&p](double a, double b) { return M::distort(p, a, b); },
                     [&p](double a, double b) { return M::distortJacobian(p, a, b); }, x, y, x,
                     y, options, solved);
  }
  detail::finish<W>(invalid, solved, out);
}

/// Undistorted (ux, uy) -> distorted, W points read from ux[0..W), uy[0..W).
template <class M, int W>
void applyLanes(const typename M::Params& p, const double* ux, const double* uy,
                const SolveOptions& options, LaneSolution<W>& out) {
  Lanes<W> x;
  Lanes<W> y;
  Lanes<W> invalid;
  LaneSolution<W> solved;
  detail::takeFinite<W>(ux, uy, x, y, invalid);
  if constexpr (M::kClosedForm == ClosedForm::apply) {
    detail::closedForm<W>([&p](double a, double b) { return M::distort(p, a, b); }, x, y,
                          solved);
  } else if constexpr (requires { M::template distortLanes<W>(p, x, y, options, solved); }) {
    M::template distortLanes<W>(p, x, y, options, solved);
  } else {
    solveNewton2d<W>([&p](double a, double b) { return M::undistort(p, a, b); },
                     [&p](double a, double b) { return M::undistortJacobian(p, a, b); }, x, y,
                     x, y, options, solved);
  }
  detail::finish<W>(invalid, solved, out);
}

}  // namespace swath::distortion
