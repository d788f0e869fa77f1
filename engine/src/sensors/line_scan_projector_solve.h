#pragma once
// The per-point templates of LineScanProjector, included at the end of line_scan_projector.h
// (the equations and the acceptance rule are in its file comment).

#include "line_scan_model_point.h"

#include <swath/detector_curve.h>
#include <swath/distortion/model_support.h>
#include <swath/focal_plane.h>
#include <swath/line_projection.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace swath::line_scan {

template <class F>
decltype(auto) LineScanProjector::withDistortion(F&& f) const {
  return model_.distortion().visit([&](const auto& bound) -> decltype(auto) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    return f(std::type_identity<M>{}, bound.params);
  });
}

namespace projector_detail {

/// False when x is not on the imaged side of the camera (LineScanModel::Tables::viewSide):
/// kernels' projectAlongLine for one point.
inline bool project(const PoseTable::Pose& pose, const double x[3], double viewSide,
                    double focalScale, Projection& out) {
  const LineProjectionOf<double> p =
      projectAlongLine<double>(pose.c, pose.r, pose.q, pose.dc, pose.dq, x, viewSide,
                               focalScale);
  out = {{p.p[0], p.p[1]}, {p.dp[0], p.dp[1]}};
  return p.seen;
}

}  // namespace projector_detail

template <class M>
void LineScanProjector::curveAt(const typename M::Params& params, double s,
                                projector_detail::DetectorPoint& curve) const {
  if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
    const DetectorCurveOf<double> c = detectorCurveOf<M>(params, model_.focalPlane(), s);
    curve.s = s;
    curve.u[0] = c.u[0];
    curve.u[1] = c.u[1];
    curve.du[0] = c.du[0];
    curve.du[1] = c.du[1];
  }
}

inline double LineScanProjector::sampleStart(const NewtonState& st,
                                             const projector_detail::Projection& pr) const {
  // A cold start from the detector's table: within a few thousandths of a pixel.
  const LineScanModel::Tables& t = model_.tables();
  return std::isfinite(st.sample)
             ? st.sample
             : coldSampleOf(t, pr.p[0], pr.p[1]);
}

inline double LineScanProjector::coldTrustRegion() const {
  // As groundToImage's.
  return 0.05 * model_.state().lines + 16.0;
}

template <class M>
void LineScanProjector::beginNewton(const typename M::Params& params, bool cold,
                                    NewtonState& s) const {
  s.cap = cold ? coldTrustRegion() : std::numeric_limits<double>::infinity();
  s.line = std::clamp(s.line, poses_.firstLine(), poses_.lastLine());
  // The detector curve at the current sample: computed before the pose (it does not depend on
  // it, so the processor works on both at once), and after each sample step for the next.
  if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
    if (std::isfinite(s.sample)) curveAt<M>(params, s.sample, s.curve);
  }
}

inline void LineScanProjector::exactSlope(NewtonState& s, PoseTable::Pose& pose) const {
  locateExact(s);
  slopeAtLocated(s, pose);
}

inline void LineScanProjector::locateExact(NewtonState& s) const {
  s.piece = poses_.locate(s.line, s.piece);
}

inline void LineScanProjector::slopeAtLocated(const NewtonState& s,
                                              PoseTable::Pose& pose) const {
  if (s.line == poses_.firstLine()) {
    pose = poses_.firstPose();
  } else if (s.line == poses_.lastLine()) {
    pose = poses_.lastPose();
  } else {
    poses_.evaluateSlope(s.piece, s.line, pose);
  }
}

template <class M>
LineScanProjector::Outcome LineScanProjector::newtonStep(const typename M::Params& params,
                                                         const double p[3],
                                                         const PoseTable::Pose& pose,
                                                         double acceptStep,
                                                         NewtonState& st) const {
  projector_detail::Projection pr;
  const bool seen = projector_detail::project(pose, p, model_.tables().viewSide, focalScale_, pr);
  return newtonStepFrom<M>(params, seen, pr, acceptStep, st);
}

template <class M>
LineScanProjector::Outcome LineScanProjector::newtonStepFrom(
    const typename M::Params& params, bool seen, const projector_detail::Projection& pr,
    double acceptStep, NewtonState& st) const {
  const double first = poses_.firstLine();
  const double last = poses_.lastLine();
  const double line = st.line;
  ++st.evaluations;
  if (!seen) return Outcome::failed;
  double step = 0.0;
  bool sampleSettled = true;
  if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
    // F(L, s) = p(L) - U(d(s)); the sample solved on the line-linearised system.
    double s = sampleStart(st, pr);
    // At an end of the table only the direction of the root matters (the point is beyond
    // the table, or the next evaluation is inside it): one step.
    const bool atEnd = line == first || line == last;
    sampleSettled = false;
    projector_detail::DetectorPoint& curve = st.curve;
    if (!(curve.s == s)) curveAt<M>(params, s, curve);
    for (int k = 0; k < kMaxSampleSteps; ++k) {
      const double fx0 = pr.p[0] - curve.u[0];
      const double fy0 = pr.p[1] - curve.u[1];
      const double dux = curve.du[0], duy = curve.du[1];
      // [dp  -du] (dL, ds) = -F, by Cramer's rule.
      const double inv = 1.0 / (dux * pr.dp[1] - pr.dp[0] * duy);
      step = (fx0 * duy - dux * fy0) * inv;
      const double ds = (pr.dp[1] * fx0 - pr.dp[0] * fy0) * inv;
      if (!(std::isfinite(step) && std::isfinite(ds))) return Outcome::failed;
      s += ds;
      sampleSettled = std::abs(ds) <= kAcceptStepPx;
      if (sampleSettled || atEnd) break;
      curveAt<M>(params, s, curve);
    }
    if (!sampleSettled && !atEnd) return Outcome::failed;
    st.sample = s;
  } else {
    // The model's own residual: the line offset of D(p(L)); the sample from D(p(L)).
    const distortion::Point2<double> d = M::distort(params, pr.p[0], pr.p[1]);
    const distortion::Jacobian2<double> j = M::distortJacobian(params, pr.p[0], pr.p[1]);
    double offset = 0.0, s = 0.0;
    pixelFromFocal(model_.focalPlane(), d.x, d.y, offset, s);
    const double ddx = j.xx * pr.dp[0] + j.xy * pr.dp[1];
    const double ddy = j.yx * pr.dp[0] + j.yy * pr.dp[1];
    const double slope = lineDx_ * ddx + lineDy_ * ddy;
    step = -offset / slope;
    st.sample = s + (sampleDx_ * ddx + sampleDy_ * ddy) * step;
    if (!(std::isfinite(step) && std::isfinite(st.sample))) return Outcome::failed;
  }
  st.lastStep = step;
  double next = line + step;
  if (std::abs(step) > st.cap) {
    next = line + std::copysign(st.cap, step);
    st.cap *= 2.0;
  }
  if (next < first || next > last) {
    // The root is beyond the table (the residual is monotone along the track): from its
    // end, the point is outside the image; otherwise look from the end first.
    if (line == first || line == last) {
      st.line = next;
      return Outcome::outside;
    }
    next = std::clamp(next, first, last);
  } else if (std::abs(step) <= acceptStep && sampleSettled &&
             next >= poses_.pieceBegin(st.piece) && next <= poses_.pieceEnd(st.piece)) {
    st.line = next;
    return Outcome::converged;
  }
  st.line = next;
  return Outcome::running;
}

template <class M>
LineScanProjector::Outcome LineScanProjector::newton(const typename M::Params& params,
                                                     const double p[3], double& line,
                                                     double& sample, std::size_t& piece,
                                                     int maxEvaluations, bool cold,
                                                     double acceptStep,
                                                     std::size_t& evaluations,
                                                     double& lastStep) const {
  NewtonState s;
  s.line = line;
  s.sample = sample;
  s.piece = piece;
  s.evaluations = evaluations;
  s.lastStep = lastStep;
  beginNewton<M>(params, cold, s);
  Outcome o = Outcome::running;
  for (int e = 0; e < maxEvaluations && o == Outcome::running; ++e) {
    s.piece = poses_.locate(s.line, s.piece);
    PoseTable::Pose evaluated;
    const PoseTable::Pose* pose = &evaluated;
    if (s.line == poses_.firstLine()) {
      pose = &poses_.firstPose();
    } else if (s.line == poses_.lastLine()) {
      pose = &poses_.lastPose();
    } else {
      poses_.evaluate(s.piece, s.line, evaluated);
    }
    o = newtonStep<M>(params, p, *pose, acceptStep, s);
  }
  line = s.line;
  sample = s.sample;
  piece = s.piece;
  evaluations = s.evaluations;
  lastStep = s.lastStep;
  return o == Outcome::running ? Outcome::failed : o;
}

template <class M>
ImageResult LineScanProjector::solve(const typename M::Params& params, double x, double y,
                                     double z, ProjectorGuess& guess,
                                     ProjectorCounters& counters) const {
  ImageResult out;
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return out;
  const double p[3] = {x, y, z};
  std::size_t evaluations = 0;
  double line = guess.line;
  double sample = guess.sample;
  std::size_t piece = guess.piece;
  double lastStep = 0.0;
  Outcome o = Outcome::failed;
  if (std::isfinite(line)) {
    o = newton<M>(params, p, line, sample, piece, kMaxWarmEvaluations, false, kAcceptStepPx,
                  evaluations, lastStep);
  }
  if (o == Outcome::failed) {
    double slope = 0.0;
    if (!tableRoot(model_.tables(), p, line, slope)) line = 0.5 * model_.state().lines;
    sample = std::numeric_limits<double>::quiet_NaN();
    o = newton<M>(params, p, line, sample, piece, kMaxColdEvaluations, true, kAcceptStepPx,
                  evaluations, lastStep);
  }
  counters.evaluations += evaluations;
  if (o == Outcome::failed) {
    ++counters.fallbacks;
    out = model_.groundToImage(x, y, z);
    if (out.status == PointStatus::ok) {
      guess.line = out.line;
      guess.sample = out.sample;
    }
    return out;
  }
  out.line = line;
  out.sample = sample;
  // Converged: the second-order error left by the last step; outside: the last step itself
  // (the line is an estimate).
  out.achievedPrecisionPx = o == Outcome::converged ? kCurvatureBound * lastStep * lastStep
                                                    : std::abs(lastStep);
  out.iterations = static_cast<int>(evaluations);
  out.status = PointStatus::ok;
  guess.line = line;
  guess.sample = sample;
  guess.piece = piece;
  return out;
}

template <class M>
bool LineScanProjector::startExact(const typename M::Params& params, const double p[3],
                                   NewtonState& s) const {
  double line = 0.0, slope = 0.0;
  if (!tableRoot(model_.tables(), p, line, slope, kTableAcceptStep)) return false;
  beginExact<M>(params, line, s);
  return true;
}

template <class M>
void LineScanProjector::beginExact(const typename M::Params& params, double tableLine,
                                   NewtonState& s) const {
  s = NewtonState{};
  s.line = exactSearchStart(model_.tables(), tableLine);
  beginNewton<M>(params, true, s);
}

template <class M>
LineScanProjector::Outcome LineScanProjector::exactEvaluation(const typename M::Params& params,
                                                              const double p[3],
                                                              double acceptStep,
                                                              NewtonState& s) const {
  PoseTable::Pose pose;
  exactSlope(s, pose);
  Pose exact;
  poseAt(model_, lineTime(model_.state(), s.line), exact);
  std::copy(exact.c, exact.c + 3, pose.c);
  std::copy(exact.q, exact.q + 4, pose.q);
  std::copy(exact.r, exact.r + 9, pose.r);
  return newtonStep<M>(params, p, pose, acceptStep, s);
}

inline ImageResult LineScanProjector::exactResult(const NewtonState& s) const {
  ImageResult out;
  out.line = s.line;
  out.sample = s.sample;
  out.achievedPrecisionPx = exactCurvature_ * s.lastStep * s.lastStep;
  out.iterations = static_cast<int>(s.evaluations);
  out.status = PointStatus::ok;
  return out;
}

template <class M>
bool LineScanProjector::solveExact(const typename M::Params& params, const double p[3],
                                   int maxEvaluations, double tolerancePx,
                                   ImageResult& out) const {
  NewtonState s;
  if (!startExact<M>(params, p, s)) return false;
  const double acceptStep = acceptStepFor(tolerancePx);
  Outcome o = Outcome::running;
  for (int e = 0; e < std::min(maxEvaluations, kMaxColdEvaluations) && o == Outcome::running;
       ++e) {
    o = exactEvaluation<M>(params, p, acceptStep, s);
  }
  if (o != Outcome::converged) return false;
  out = exactResult(s);
  return true;
}

}  // namespace swath::line_scan
