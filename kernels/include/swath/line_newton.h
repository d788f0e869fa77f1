#pragma once
/// One Newton evaluation of the line scanner's cold groundToImage after its projection, for a
/// distortion model whose removal is closed form (the engine's
/// LineScanProjector::newtonStepFrom, line_scan_projector_solve.h): the step on (line, sample)
/// by Cramer's rule from the projection p(L), dp/dL and the detector curve u(s), du/ds, the
/// trust region, the table's ends and the acceptance rule. A template on the lane type
/// (double for one point, a SIMD vector for many: distortion/lanes.h), in newtonStepFrom's
/// order of operations, so that lineNewtonStepsBatch's lanes give its bits.
///
/// Only the common path: the sample's first inner step. Where that step does not settle the
/// sample (|ds| above sampleAcceptStep) away from the table's ends, newtonStepFrom takes
/// further inner steps, each with the curve at the new sample; such a lane is marked `inner`
/// and its outputs mean nothing: the caller runs the scalar step for it.

#include <swath/distortion/lanes.h>

#include <cstddef>
#include <cstdint>

namespace swath::line_scan {

/// The search's constants: the pose table's lines [firstLine, lastLine], the largest last
/// line step accepted, the largest sample step that settles the sample.
struct LineNewtonLimits {
  double firstLine;
  double lastLine;
  double acceptStep;
  double sampleAcceptStep;
};

template <class T>
struct LineNewtonStepOf {
  T line;    ///< where the next evaluation is (or the estimate, outside)
  T sample;  ///< s + ds
  T step;    ///< the line step solved (before the trust region)
  T cap;     ///< the trust region for the next evaluation
  distortion::MaskOf<T> failed;     ///< a step or sample step not finite
  distortion::MaskOf<T> inner;      ///< the sample not settled: the scalar step's case
  distortion::MaskOf<T> outside;    ///< the root beyond the table, seen from its end
  distortion::MaskOf<T> converged;  ///< the step accepted
};

/// From the state at `line` (trust region `cap`, in the pose table's piece [pieceBegin,
/// pieceEnd]) with the projection p, dp there and the detector curve u, du at sample s.
/// Lanes neither failed nor inner nor outside nor converged go on (running).
template <class T>
LineNewtonStepOf<T> lineNewtonStepOf(const T p[2], const T dp[2], const T u[2], const T du[2],
                                     const T& s, const T& line, const T& cap,
                                     const T& pieceBegin, const T& pieceEnd,
                                     const LineNewtonLimits& limits) {
  using distortion::absOf;
  using distortion::select;
  const T first = distortion::splat<T>(limits.firstLine);
  const T last = distortion::splat<T>(limits.lastLine);
  const auto atEnd = line == first || line == last;
  const T fx0 = p[0] - u[0];
  const T fy0 = p[1] - u[1];
  // [dp  -du] (dL, ds) = -F, by Cramer's rule.
  const T inv = 1.0 / (du[0] * dp[1] - dp[0] * du[1]);
  LineNewtonStepOf<T> out;
  out.step = (fx0 * du[1] - du[0] * fy0) * inv;
  const T ds = (dp[1] * fx0 - dp[0] * fy0) * inv;
  // Finite: v - v is zero (not NaN) for finite v alone.
  out.failed = !((out.step - out.step == 0.0) && (ds - ds == 0.0));
  out.sample = s + ds;
  const auto settled = absOf(ds) <= limits.sampleAcceptStep;
  out.inner = !out.failed && !settled && !atEnd;
  // The trust region doubles with every step it cuts: |step| > cap > 0, so the step's sign
  // is its comparison with zero (std::copysign's).
  const auto cut = absOf(out.step) > cap;
  const T cutStep = select(out.step < 0.0, -cap, cap);
  const T next = line + select(cut, cutStep, out.step);
  out.cap = select(cut, cap * 2.0, cap);
  // Beyond the table: from its end the point is outside the image, else the next evaluation
  // is at the end (std::clamp's selections).
  const auto beyond = next < first || next > last;
  out.outside = beyond && atEnd;
  const T clamped = select(next < first, first, select(last < next, last, next));
  out.line = select(beyond, clamped, next);
  out.line = select(out.outside, next, out.line);
  out.converged = !beyond && absOf(out.step) <= limits.acceptStep && settled &&
                  next >= pieceBegin && next <= pieceEnd;
  return out;
}

/// What a point's evaluation left (LineNewtonStepOf's masks, the first that holds in this
/// order): failed, inner, outside, converged, else running.
enum class LineNewtonOutcome : std::uint8_t { running, converged, outside, failed, inner };

/// Inputs of n points, SoA: the projections (LineProjectionsOut's p, dp), the curves at the
/// samples, the states.
struct LineNewtonIn {
  const double* p[2];
  const double* dp[2];
  const double* u[2];
  const double* du[2];
  const double* sample;
  const double* line;
  const double* cap;
  const double* pieceBegin;
  const double* pieceEnd;
};

/// LineNewtonStepOf's values of n points, SoA, and each point's outcome.
struct LineNewtonOut {
  double* line;
  double* sample;
  double* step;
  double* cap;
  LineNewtonOutcome* outcome;
};

/// lineNewtonStepOf for points k < n: every array of `in` and `out` holds n values.
void lineNewtonStepsBatch(const LineNewtonIn& in, const LineNewtonLimits& limits,
                          const LineNewtonOut& out, std::size_t n);

}  // namespace swath::line_scan
