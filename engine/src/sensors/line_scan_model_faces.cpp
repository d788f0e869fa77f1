// The line scanner's scalar and batch faces. The scalar faces resolve the distortion model
// once per call and run the per-point templates of line_scan_model_point.h and
// line_scan_projector.h; the batch faces resolve it once per batch and run SoA passes over
// chunks of points with the same per-point formulas (imageToGroundBatch over the SIMD
// kernels; groundToImageBatch the table's roots and the search's starts by the table lanes,
// then one Newton evaluation a pass over the search states kept as arrays: the poses, the
// pose table's slopes, the projection, the sample's starts, the detector curve and, for
// remove-closed models, the step by their lanes; the rest per point). The lanes run
// the scalar face's own formulas (line_table.h, line_projection.h, detector_curve.h,
// pose_interpolation.h, pose_pieces.h; line_newton.h is newtonStepFrom's arithmetic in its
// order) with no FMA: either way a batch equals the scalar calls bit for bit.
#include "line_scan_model_point.h"
#include "line_scan_projector.h"
#include "sensors/batch_slices.h"

#include <swath/detector_curve.h>
#include <swath/distortion_batch.h>
#include <swath/error.h>
#include <swath/focal_plane_batch.h>
#include <swath/line_newton.h>
#include <swath/line_projection.h>
#include <swath/line_table_batch.h>
#include <swath/line_time_batch.h>
#include <swath/pose_batch.h>
#include <swath/pose_pieces.h>
#include <swath/ray_intersection_batch.h>
#include <swath/execution/executor.h>
#include <swath/sensors/line_scan_model.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <type_traits>

namespace swath {
namespace {

template <class F>
decltype(auto) withModel(const LineScanModel& m, F&& f) {
  return m.distortion().visit([&](const auto& bound) -> decltype(auto) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    return f(std::type_identity<M>{}, bound.params);
  });
}

void count(BatchSummary& s, std::size_t i, PointStatus st) {
  ++s.counts[static_cast<std::size_t>(st)];
  if (st != PointStatus::ok && s.firstFailureIndex == BatchSummary::kNoFailure) {
    s.firstFailureIndex = i;
    s.firstFailureStatus = st;
  }
}

/// Whether any of n values is NaN or infinite, by a loop that g++ vectorises on the baseline
/// target (no 64-bit comparison there): v - v is +0, all bits clear, only where v is finite.
bool anyNonFinite(const double* values, std::size_t n) {
  std::uint64_t any = 0;
  for (std::size_t k = 0; k < n; ++k) any |= std::bit_cast<std::uint64_t>(values[k] - values[k]);
  return any != 0;
}

/// Whether any of n statuses is not ok, by a loop without a branch a status.
bool anyNotOk(const PointStatus* statuses, std::size_t n) {
  static_assert(static_cast<int>(PointStatus::ok) == 0);
  std::uint8_t any = 0;
  for (std::size_t k = 0; k < n; ++k) any |= static_cast<std::uint8_t>(statuses[k]);
  return any != 0;
}

/// Points imageToGroundBatch stages at a time: the chunk's SoA arrays (times, focal plane,
/// positions, looks) stay in L1, and each kernel still gets whole lane groups.
constexpr std::size_t kChunk = 128;

/// imageToGround of points [first, first + count) as SoA passes over SIMD kernels, each the
/// scalar face's per-point operations (the same bits): line times, the focal plane, the
/// distortion's removal, the pose at each time with the look through it, the line's crossing.
void imageToGroundChunk(const LineScanModel& m, const RaySurface& surface, std::size_t first,
                        std::size_t count, LineSampleIn pixels, std::span<const double> heights,
                        XyzOut ground, std::span<double> precision,
                        std::span<PointStatus> status) {
  static constexpr double kZeros[kChunk] = {};
  const LineScanState& st = m.state();
  double times[kChunk];
  const double* lines = pixels.line.data() + first;
  bool linesFinite = false;
  if (st.lineScanRate.size() == 1) {
    const LineScanRate& row = st.lineScanRate.front();
    linesFinite = lineTimesBatch(LineRate{row.startLine, row.startTimeS, row.integrationTimeS},
                                 {lines, count}, {times, count});
  } else {
    line_scan::lineTimes(st, lines, times, count);
    linesFinite = !anyNonFinite(lines, count);
  }
  double fx[kChunk];
  double fy[kChunk];
  PointStatus distortionStatus[kChunk];
  focalFromPixelBatch(m.focalPlane(),
                      LineSampleIn{{kZeros, count}, pixels.sample.subspan(first, count)},
                      XyOut{{fx, count}, {fy, count}}, {distortionStatus, count});
  double ux[kChunk];
  double uy[kChunk];
  removeDistortionBatch(m.distortion(), XyIn{{fx, count}, {fy, count}},
                        XyOut{{ux, count}, {uy, count}}, {distortionStatus, count},
                        line_scan::distortionSolveOptions());
  double c[3][kChunk];
  double dir[3][kChunk];
  interpolatePoseLooksBatch(m.poseEphemeris(), {times, count}, st.zDirection,
                            st.interior.focalLengthMm, {ux, count}, {uy, count},
                            PoseLooksOut{{c[0], c[1], c[2]}, {dir[0], dir[1], dir[2]}});
  const bool oneHeight = heights.size() == 1;
  const std::span<double> chunkPrecision =
      precision.empty() ? precision : precision.subspan(first, count);
  intersectLinesAtHeightBatch(
      surface, XyzIn{{c[0], count}, {c[1], count}, {c[2], count}},
      XyzIn{{dir[0], count}, {dir[1], count}, {dir[2], count}},
      oneHeight ? heights : heights.subspan(first, count), ground.subview(first, count),
      chunkPrecision, status.subspan(first, count));
  // The scalar face's answers where it stops before the intersection (most chunks have none).
  // A sample that is not finite needs no test of its own: its focal-plane point is not finite
  // either, which the distortion's removal calls invalidInput (direction.h).
  if (linesFinite &&
      !anyNonFinite(oneHeight ? heights.data() : heights.data() + first, oneHeight ? 1 : count) &&
      !anyNotOk(distortionStatus, count)) {
    return;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    PointStatus failed = PointStatus::ok;
    if (!(std::isfinite(pixels.line[i]) && std::isfinite(pixels.sample[i]) &&
          std::isfinite(heights[oneHeight ? 0 : i]))) {
      failed = PointStatus::invalidInput;
    } else if (distortionStatus[k] != PointStatus::ok) {
      failed = PointStatus::outOfDomain;
    }
    if (failed == PointStatus::ok) continue;
    ground.x[i] = line_scan::kNaN;
    ground.y[i] = line_scan::kNaN;
    ground.z[i] = line_scan::kNaN;
    if (!chunkPrecision.empty()) chunkPrecision[k] = line_scan::kNaN;
    status[i] = failed;
  }
}

BatchSummary imageToGroundChunks(const LineScanModel& m, LineSampleIn pixels,
                                 std::span<const double> heights, XyzOut ground,
                                 std::span<double> precision, std::span<PointStatus> status,
                                 const ImageToGroundOptions& o) {
  RaySurface surface;
  surface.semiMajorM = m.state().ellipsoid.semiMajorM;
  surface.semiMinorM = m.state().ellipsoid.semiMinorM;
  surface.desiredPrecisionM = o.precisionM;
  surface.maxIterations = o.maxIterations;
  const std::size_t n = status.size();
  for (std::size_t first = 0; first < n; first += kChunk) {
    // The next chunk's pixels on their way while this one runs (their first touch had cost
    // the two passes that read them as much as a pass over L1).
    for (std::size_t k = first + kChunk; k < std::min(first + 2 * kChunk, n); k += 8) {
      __builtin_prefetch(pixels.line.data() + k);
      __builtin_prefetch(pixels.sample.data() + k);
    }
    imageToGroundChunk(m, surface, first, std::min(kChunk, n - first), pixels, heights, ground,
                       precision, status);
  }
  return BatchSummary::of(status);
}

/// Evaluations the cold search may take before the secant takes over: real ISDs need one or two
/// (LineScanProjector's tests); where more are needed the start was poor, and the secant's
/// bracket is the safer search.
constexpr int kMaxFastEvaluations = 4;

/// groundToImage of one point. Without an initial line: the projector's Newton on the model's
/// pose (LineScanProjector::solveExact), which converges from the look-up table's root in one
/// or two evaluations; the safeguarded secant on the exact residual where it does not settle,
/// or where it is given a start.
template <class M>
inline ImageResult groundToImageAny(const line_scan::LineScanProjector& projector,
                                    const LineScanModel& m, const typename M::Params& params,
                                    double x, double y, double z,
                                    const GroundToImageOptions& o) {
  if (std::isnan(o.initialLine) && std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) {
    const double p[3] = {x, y, z};
    ImageResult r;
    if (projector.solveExact<M>(params, p, std::min(o.maxIterations, kMaxFastEvaluations),
                                o.tolerancePx, r) &&
        r.achievedPrecisionPx <= o.tolerancePx) {
      return r;
    }
  }
  return line_scan::groundToImagePoint<M>(m, params, x, y, z, o);
}

/// The projector's outcome of a step lane that ended without the scalar step.
line_scan::LineScanProjector::Outcome outcomeOf(line_scan::LineNewtonOutcome o) {
  using Outcome = line_scan::LineScanProjector::Outcome;
  switch (o) {
    case line_scan::LineNewtonOutcome::running:
      return Outcome::running;
    case line_scan::LineNewtonOutcome::converged:
      return Outcome::converged;
    case line_scan::LineNewtonOutcome::outside:
      return Outcome::outside;
    default:
      return Outcome::failed;
  }
}

/// Writes point i's result into the batch's outputs.
void store(std::size_t i, const ImageResult& r, LineSampleOut pixels, std::span<double> precision,
           std::span<PointStatus> status, std::span<int> iterations, BatchSummary& summary) {
  pixels.line[i] = r.line;
  pixels.sample[i] = r.sample;
  if (!precision.empty()) precision[i] = r.achievedPrecisionPx;
  if (!iterations.empty()) iterations[i] = r.iterations;
  status[i] = r.status;
  count(summary, i, r.status);
}

/// The cold search's states of a chunk's points still searching (LineScanProjector's
/// NewtonState), SoA at their places among them, compacted after each pass, so that the lanes
/// read and write them directly. Not kept: the evaluations (every point searching has had the
/// passes'), the piece (located again each pass) and the last step (taken from the pass).
struct SearchStates {
  std::uint16_t point[kChunk];  ///< the chunk's point
  double x[3][kChunk];          ///< its ground point
  double line[kChunk];
  double sample[kChunk];
  double cap[kChunk];
  /// Remove-closed models: the detector curve u, du at sample curveS.
  double curveS[kChunk];
  double curveU[2][kChunk];
  double curveDu[2][kChunk];
};

/// groundToImageAny of points [first, first + count): the cold search as passes across the
/// chunk's points, one Newton evaluation a pass for the points still searching (their states
/// SoA, compacted after each pass): the table's root of every point by the table lanes
/// (tableRootsBatch: tableRoot's bits) and beginExact's start there by the start lanes
/// (exactSearchStartsBatch: exactSearchStart's), then per pass the pose table's pieces by the
/// index lanes (locatePiecesBatch), the line times, the model's poses by the pose lanes
/// (interpolatePosesBatch: poseAt's bits), the pose table's slopes by the slope lanes
/// (poseSlopesBatch: slopeAtLocated's bits), the projection through them by the projection
/// lanes (projectAlongLinesBatch: project's bits) and the rest of newtonStep: for
/// remove-closed models the sample's starts (sampleStartsBatch: sampleStart's), the detector
/// curve there by the curve lanes (detectorCurvesBatch: curveAt's bits) and the step by the
/// step lanes (lineNewtonStepsBatch) wherever the sample settles in one inner step, else
/// newtonStepFrom itself; each exactly as solveExact runs them for one point. The points it
/// does not settle go through the secant (groundToImagePoint) as in groundToImageAny. The
/// same operations in the same order: the scalar face's bits. `s`: the caller's scratch.
template <class M>
void groundToImageChunk(const line_scan::LineScanProjector& projector, const LineScanModel& m,
                        const typename M::Params& params, XyzIn ground, std::size_t first,
                        std::size_t count, LineSampleOut pixels, std::span<double> precision,
                        std::span<PointStatus> status, std::span<int> iterations,
                        const GroundToImageOptions& o, SearchStates& s,
                        BatchSummary& summary) {
  using Projector = line_scan::LineScanProjector;
  using Outcome = Projector::Outcome;
  const line_scan::LineTable& tables = m.tables();
  const double firstLine = projector.poses().firstLine();
  const double lastLine = projector.poses().lastLine();
  // Each converged point's result (exactResult's values), NaN precision elsewhere: a point
  // whose precision is not within the tolerance goes to the secant.
  double doneLine[kChunk];
  double doneSample[kChunk];
  double donePrecision[kChunk];
  int doneIterations[kChunk];
  std::fill_n(donePrecision, count, line_scan::kNaN);
  std::size_t accepted = 0;  // converged within the tolerance
  std::size_t searching = 0;
  if (std::isnan(o.initialLine)) {
    // The table's roots (tableRoot with kTableAcceptStep, as startExact), NaN where it has
    // none (a non-finite point among them); beginExact's states there.
    double tableLine[kChunk];
    double startLine[kChunk];
    line_scan::tableRootsBatch(tables, ground.subview(first, count),
                               line_scan::kTableAcceptStep, {tableLine, count});
    line_scan::exactSearchStartsBatch(tables, tableLine, startLine, count);
    for (std::size_t k = 0; k < count; ++k) {
      if (std::isnan(tableLine[k])) continue;
      s.point[searching] = static_cast<std::uint16_t>(k);
      s.line[searching++] = std::clamp(startLine[k], firstLine, lastLine);
    }
    // Their ground points: most chunks search every point, whose points are then copied whole.
    const double* const in[3] = {ground.x.data() + first, ground.y.data() + first,
                                 ground.z.data() + first};
    for (int c = 0; c < 3; ++c) {
      if (searching == count) {
        std::copy_n(in[c], count, s.x[c]);
      } else {
        for (std::size_t a = 0; a < searching; ++a) s.x[c][a] = in[c][s.point[a]];
      }
    }
    const line_scan::projector_detail::DetectorPoint none;
    const double cap = projector.coldTrustRegion();
    for (std::size_t a = 0; a < searching; ++a) {
      s.sample[a] = line_scan::kNaN;
      s.cap[a] = cap;
      s.curveS[a] = none.s;
      for (int j = 0; j < 2; ++j) {
        s.curveU[j][a] = none.u[j];
        s.curveDu[j][a] = none.du[j];
      }
    }
  }
  const int evaluations = std::min({o.maxIterations, kMaxFastEvaluations,
                                    Projector::kMaxColdEvaluations});
  const double acceptStep = projector.acceptStepFor(o.tolerancePx);
  const LineScanState& st = m.state();
  std::size_t pieceOf[kChunk];
  double times[kChunk];
  double c[3][kChunk];
  double q[4][kChunk];
  double r[9][kChunk];
  double dc[3][kChunk];
  double dq[4][kChunk];
  double u[2][kChunk];
  double du[2][kChunk];
  bool seen[kChunk];
  std::uint16_t curveOf[kChunk];
  double curveSample[kChunk];
  double curve[4][kChunk];
  // The step lanes' SoA beside the states: where the sample search starts, the pieces'
  // ends, and what the step left.
  double sampleAt[kChunk];
  double pieceBegin[kChunk];
  double pieceEnd[kChunk];
  double nextLine[kChunk];
  double nextSample[kChunk];
  double stepOf[kChunk];
  double nextCap[kChunk];
  line_scan::LineNewtonOutcome stepOutcome[kChunk];
  const line_scan::LineNewtonLimits limits{firstLine, lastLine, acceptStep,
                                           Projector::kAcceptStepPx};
  const PosesOut poses{{c[0], c[1], c[2]},
                       {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]},
                       {q[0], q[1], q[2], q[3]}};
  const line_scan::LinePosesIn moving{{c[0], c[1], c[2]},
                                      {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]},
                                      {q[0], q[1], q[2], q[3]},
                                      {dc[0], dc[1], dc[2]},
                                      {dq[0], dq[1], dq[2], dq[3]}};
  const line_scan::LineProjectionsOut projections{{u[0], u[1]}, {du[0], du[1]}, seen};
  for (int e = 0; e < evaluations && searching > 0; ++e) {
    // locateExact's pieces by the index's lanes (the same piece whatever the hint), their
    // rows fetched while the pose lanes run the model's exact poses; then the pose table's
    // slopes there (exactSlope's halves).
    line_scan::locatePiecesBatch(projector.poses().index(), s.line, pieceOf, searching);
    for (std::size_t a = 0; a < searching; ++a) projector.poses().prefetchSlope(pieceOf[a]);
    line_scan::lineTimes(st, s.line, times, searching);
    interpolatePosesBatch(m.poseEphemeris(), {times, searching}, poses);
    // slopeAtLocated's slopes by the slope lanes: at the table's ends too, where its
    // firstPose and lastPose are evaluate's at the ends' pieces, whose slopes are these.
    line_scan::poseSlopesBatch(projector.poses().pieces(), pieceOf, s.line,
                               {{dc[0], dc[1], dc[2]}, {dq[0], dq[1], dq[2], dq[3]}},
                               searching);
    line_scan::projectAlongLinesBatch(moving, s.x[0], s.x[1], s.x[2], tables.viewSide,
                                      projector.focalScale(), projections, searching);
    // What point a's evaluation left: its result where it converged, its state at the next
    // place among those still searching where it goes on (a place at most a: every state
    // still to be read stays where it is).
    std::size_t still = 0;
    const auto settle = [&](std::size_t a, Outcome outcome, double line, double sample,
                            double cap, double lastStep) {
      const std::size_t k = s.point[a];
      if (outcome == Outcome::converged) {
        doneLine[k] = line;
        doneSample[k] = sample;
        donePrecision[k] = projector.exactCurvature() * lastStep * lastStep;
        doneIterations[k] = e + 1;
        accepted += donePrecision[k] <= o.tolerancePx;
      } else if (outcome == Outcome::running) {
        s.point[still] = s.point[a];
        for (int j = 0; j < 3; ++j) s.x[j][still] = s.x[j][a];
        s.line[still] = line;
        s.sample[still] = sample;
        s.cap[still] = cap;
        s.curveS[still] = s.curveS[a];
        for (int j = 0; j < 2; ++j) {
          s.curveU[j][still] = s.curveU[j][a];
          s.curveDu[j][still] = s.curveDu[j][a];
        }
        ++still;
      }
    };
    // Point a's NewtonState, for newtonStepFrom itself.
    const auto stateOf = [&](std::size_t a) {
      Projector::NewtonState state;
      state.line = s.line[a];
      state.sample = s.sample[a];
      state.piece = pieceOf[a];
      state.cap = s.cap[a];
      state.curve.s = s.curveS[a];
      for (int j = 0; j < 2; ++j) {
        state.curve.u[j] = s.curveU[j][a];
        state.curve.du[j] = s.curveDu[j][a];
      }
      state.evaluations = static_cast<std::size_t>(e);
      return state;
    };
    if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
      // The detector curve at each seen point's starting sample by the curve lanes, where its
      // state does not hold it (newtonStepFrom then finds it there): at every point on the
      // first pass.
      line_scan::sampleStartsBatch(tables, u[0], u[1], s.sample, sampleAt, searching);
      std::size_t curves = 0;
      for (std::size_t a = 0; a < searching; ++a) {
        pieceBegin[a] = projector.poses().pieceBegin(pieceOf[a]);
        pieceEnd[a] = projector.poses().pieceEnd(pieceOf[a]);
        if (seen[a] && !(s.curveS[a] == sampleAt[a])) {
          curveOf[curves++] = static_cast<std::uint16_t>(a);
        }
      }
      if (curves == searching) {
        line_scan::detectorCurvesBatch(m.distortion(), m.focalPlane(), sampleAt, s.curveU[0],
                                       s.curveU[1], s.curveDu[0], s.curveDu[1], curves);
        std::copy_n(sampleAt, curves, s.curveS);
      } else {
        for (std::size_t j = 0; j < curves; ++j) curveSample[j] = sampleAt[curveOf[j]];
        line_scan::detectorCurvesBatch(m.distortion(), m.focalPlane(), curveSample, curve[0],
                                       curve[1], curve[2], curve[3], curves);
        for (std::size_t j = 0; j < curves; ++j) {
          const std::size_t a = curveOf[j];
          s.curveS[a] = curveSample[j];
          s.curveU[0][a] = curve[0][j];
          s.curveU[1][a] = curve[1][j];
          s.curveDu[0][a] = curve[2][j];
          s.curveDu[1][a] = curve[3][j];
        }
      }
      // newtonStepFrom's arithmetic by the step lanes; the rare lanes whose sample needs
      // more inner steps by newtonStepFrom itself (their states not yet touched).
      line_scan::lineNewtonStepsBatch(
          {{u[0], u[1]}, {du[0], du[1]}, {s.curveU[0], s.curveU[1]},
           {s.curveDu[0], s.curveDu[1]}, sampleAt, s.line, s.cap, pieceBegin, pieceEnd},
          limits, {nextLine, nextSample, stepOf, nextCap, stepOutcome}, searching);
      for (std::size_t a = 0; a < searching; ++a) {
        const line_scan::LineNewtonOutcome lane = stepOutcome[a];
        if (seen[a] && lane == line_scan::LineNewtonOutcome::inner) {
          Projector::NewtonState state = stateOf(a);
          const line_scan::projector_detail::Projection pr{{u[0][a], u[1][a]},
                                                           {du[0][a], du[1][a]}};
          const Outcome outcome = projector.newtonStepFrom<M>(params, true, pr, acceptStep, state);
          // Its curve moved with its sample.
          s.curveS[a] = state.curve.s;
          for (int j = 0; j < 2; ++j) {
            s.curveU[j][a] = state.curve.u[j];
            s.curveDu[j][a] = state.curve.du[j];
          }
          settle(a, outcome, state.line, state.sample, state.cap, state.lastStep);
        } else {
          settle(a, seen[a] ? outcomeOf(lane) : Outcome::failed, nextLine[a], nextSample[a],
                 nextCap[a], stepOf[a]);
        }
      }
    } else {
      for (std::size_t a = 0; a < searching; ++a) {
        Projector::NewtonState state = stateOf(a);
        const line_scan::projector_detail::Projection pr{{u[0][a], u[1][a]},
                                                         {du[0][a], du[1][a]}};
        const Outcome outcome = projector.newtonStepFrom<M>(params, seen[a], pr, acceptStep,
                                                            state);
        settle(a, outcome, state.line, state.sample, state.cap, state.lastStep);
      }
    }
    searching = still;
  }
  // Most chunks converge whole within the tolerance: their results by loops g++ vectorises.
  if (accepted == count) {
    std::copy_n(doneLine, count, pixels.line.data() + first);
    std::copy_n(doneSample, count, pixels.sample.data() + first);
    if (!precision.empty()) std::copy_n(donePrecision, count, precision.data() + first);
    if (!iterations.empty()) std::copy_n(doneIterations, count, iterations.data() + first);
    std::fill_n(status.data() + first, count, PointStatus::ok);
    summary.counts[static_cast<std::size_t>(PointStatus::ok)] += count;
    return;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    if (donePrecision[k] <= o.tolerancePx) {
      ImageResult r;
      r.line = doneLine[k];
      r.sample = doneSample[k];
      r.achievedPrecisionPx = donePrecision[k];
      r.iterations = doneIterations[k];
      r.status = PointStatus::ok;
      store(i, r, pixels, precision, status, iterations, summary);
      continue;
    }
    store(i, line_scan::groundToImagePoint<M>(m, params, ground.x[i], ground.y[i], ground.z[i], o),
          pixels, precision, status, iterations, summary);
  }
}

template <class M>
[[gnu::flatten]] BatchSummary groundToImageChunks(const LineScanModel& m,
                                                  const typename M::Params& params,
                                                  XyzIn ground, LineSampleOut pixels,
                                                  std::span<double> precision,
                                                  std::span<PointStatus> status,
                                                  std::span<int> iterations,
                                                  const GroundToImageOptions& o) {
  BatchSummary summary;
  const line_scan::LineScanProjector projector(m);
  // The chunks' search states, once a batch (each chunk sets those it searches).
  SearchStates states;
  const std::size_t n = ground.size();
  for (std::size_t first = 0; first < n; first += kChunk) {
    groundToImageChunk<M>(projector, m, params, ground, first, std::min(kChunk, n - first),
                          pixels, precision, status, iterations, o, states, summary);
  }
  return summary;
}

template <class M>
[[gnu::flatten]] GroundResult imageToGroundOne(const LineScanModel& m,
                                               const typename M::Params& params, double line,
                                               double sample, double h,
                                               const ImageToGroundOptions& o) {
  return line_scan::imageToGroundPoint<M>(m, params, line, sample, h, o);
}

template <class M>
[[gnu::flatten]] ImageResult groundToImageOne(const LineScanModel& m,
                                              const typename M::Params& params, double x,
                                              double y, double z,
                                              const GroundToImageOptions& o) {
  return groundToImageAny<M>(line_scan::LineScanProjector(m), m, params, x, y, z, o);
}

constexpr const char* kImageToGround = "LineScanModel::imageToGroundBatch";
constexpr const char* kGroundToImage = "LineScanModel::groundToImageBatch";

void checkGroundToImage(std::size_t n, XyzIn ground, LineSampleOut pixels,
                        std::span<double> precision, std::span<int> iterations) {
  checkBatchSizes(kGroundToImage, n, ground, pixels);
  batch_slices::checkOptional(kGroundToImage, n, precision.size(), "precision");
  batch_slices::checkOptional(kGroundToImage, n, iterations.size(), "iterations");
}

}  // namespace

GroundResult LineScanModel::imageToGround(double line, double sample, double heightM,
                                          const ImageToGroundOptions& options) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return imageToGroundOne<M>(*this, params, line, sample, heightM, options);
  });
}

ImageResult LineScanModel::groundToImage(double x, double y, double z,
                                         const GroundToImageOptions& options) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return groundToImageOne<M>(*this, params, x, y, z, options);
  });
}

ImageRay LineScanModel::imageRay(double line, double sample) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    ImageRay ray;
    if (!(std::isfinite(line) && std::isfinite(sample))) return ray;
    line_scan::Pose pose;
    double dir[3];
    if (!line_scan::rayOf<M>(*this, params, line, sample, pose, dir)) {
      ray.status = PointStatus::outOfDomain;
      return ray;
    }
    ray.originM = {pose.c[0], pose.c[1], pose.c[2]};
    ray.direction = {dir[0], dir[1], dir[2]};
    ray.status = PointStatus::ok;
    return ray;
  });
}

LineResidual LineScanModel::lineResidual(double x, double y, double z, double line) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    const double p[3] = {x, y, z};
    const line_scan::Residual r = line_scan::residualAt<M>(*this, params, p, line);
    return LineResidual{r.offset, r.sample, r.imagedSide};
  });
}

BatchSummary LineScanModel::imageToGroundBatch(LineSampleIn pixels,
                                               std::span<const double> heightsM, XyzOut ground,
                                               std::span<double> precisionM,
                                               std::span<PointStatus> status,
                                               const ImageToGroundOptions& options) const {
  batch_slices::checkImageToGround(kImageToGround, status.size(), pixels, heightsM, ground,
                                   precisionM);
  return imageToGroundChunks(*this, pixels, heightsM, ground, precisionM, status, options);
}

BatchSummary LineScanModel::groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                               std::span<double> precisionPx,
                                               std::span<PointStatus> status,
                                               std::span<int> iterations,
                                               const GroundToImageOptions& options) const {
  checkGroundToImage(status.size(), ground, pixels, precisionPx, iterations);
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return groundToImageChunks<M>(*this, params, ground, pixels, precisionPx, status,
                                  iterations, options);
  });
}

BatchSummary LineScanModel::imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                               std::span<const double> heightsM, XyzOut ground,
                                               std::span<double> precisionM,
                                               std::span<PointStatus> status,
                                               const ImageToGroundOptions& options) const {
  batch_slices::checkImageToGround(kImageToGround, status.size(), pixels, heightsM, ground,
                                   precisionM);
  return batch_slices::sliceImageToGround(
      executor, pixels, heightsM, ground, precisionM, status,
      [&](LineSampleIn p, std::span<const double> h, XyzOut g, std::span<double> pr,
          std::span<PointStatus> st) { return imageToGroundBatch(p, h, g, pr, st, options); });
}

BatchSummary LineScanModel::groundToImageBatch(Executor& executor, XyzIn ground,
                                               LineSampleOut pixels,
                                               std::span<double> precisionPx,
                                               std::span<PointStatus> status,
                                               std::span<int> iterations,
                                               const GroundToImageOptions& options) const {
  checkGroundToImage(status.size(), ground, pixels, precisionPx, iterations);
  return batch_slices::sliceGroundToImage(
      executor, ground, pixels, precisionPx, status,
      [&](XyzIn g, LineSampleOut p, std::span<double> pr, std::span<PointStatus> st,
          std::size_t begin, std::size_t count) {
        return groundToImageBatch(g, p, pr, st, batch_slices::sliceOf(iterations, begin, count),
                                  options);
      });
}

}  // namespace swath
