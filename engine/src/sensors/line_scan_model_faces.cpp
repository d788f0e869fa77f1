// The line scanner's scalar and batch faces. The scalar faces resolve the distortion model
// once per call and run the per-point templates of line_scan_model_point.h and
// line_scan_projector.h; the batch faces resolve it once per batch and run SoA passes over
// chunks of points with the same per-point formulas (imageToGroundBatch over the SIMD
// kernels; groundToImageBatch the table's roots by the table lanes, then one Newton
// evaluation a pass: the poses, the pose table's slopes, the projection, the detector curve
// and, for remove-closed models, the step by their lanes; the rest per point). The lanes run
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

/// groundToImageAny of points [first, first + count): the cold search as passes across the
/// chunk's points, one Newton evaluation a pass for the points still searching (compacted
/// after each pass): the table's root of every point by the table lanes (tableRootsBatch:
/// tableRoot's bits; beginExact corrects it as exactSearchStart), then per pass the line
/// times and the pose table's pieces, the model's poses by the pose lanes
/// (interpolatePosesBatch: poseAt's bits), the pose table's slopes by the slope lanes
/// (poseSlopesBatch: slopeAtLocated's bits), the projection through them by the projection
/// lanes (projectAlongLinesBatch: project's bits), the detector curve at the starting samples
/// by the curve lanes (detectorCurvesBatch: curveAt's bits) and the rest of newtonStep
/// (newtonStepFrom; for remove-closed models the step lanes, lineNewtonStepsBatch, wherever
/// the sample settles in one inner step), each exactly as solveExact runs them for one point;
/// the points it does not settle go through the secant (groundToImagePoint) as in
/// groundToImageAny. The same operations in the same order: the scalar face's bits.
/// `states`: kChunk search states, the caller's.
template <class M>
void groundToImageChunk(const line_scan::LineScanProjector& projector, const LineScanModel& m,
                        const typename M::Params& params, XyzIn ground, std::size_t first,
                        std::size_t count, LineSampleOut pixels, std::span<double> precision,
                        std::span<PointStatus> status, std::span<int> iterations,
                        const GroundToImageOptions& o,
                        line_scan::LineScanProjector::NewtonState* states,
                        BatchSummary& summary) {
  using Projector = line_scan::LineScanProjector;
  Projector::Outcome outcome[kChunk];
  std::uint16_t active[kChunk];
  const bool cold = std::isnan(o.initialLine);
  // The table's roots (tableRoot with kTableAcceptStep, as startExact) by the table lanes:
  // NaN where it has none (a non-finite point among them).
  double tableLine[kChunk];
  if (cold) {
    line_scan::tableRootsBatch(m.tables(), ground.subview(first, count),
                               line_scan::kTableAcceptStep, {tableLine, count});
  }
  std::size_t searching = 0;
  for (std::size_t k = 0; k < count; ++k) {
    outcome[k] = Projector::Outcome::failed;
    if (!cold || std::isnan(tableLine[k])) continue;
    outcome[k] = Projector::Outcome::running;
    projector.beginExact<M>(params, tableLine[k], states[k]);
    active[searching++] = static_cast<std::uint16_t>(k);
  }
  const int evaluations = std::min({o.maxIterations, kMaxFastEvaluations,
                                    Projector::kMaxColdEvaluations});
  const double acceptStep = projector.acceptStepFor(o.tolerancePx);
  const LineScanState& st = m.state();
  double lineAt[kChunk];
  std::size_t pieceOf[kChunk];
  double times[kChunk];
  double c[3][kChunk];
  double q[4][kChunk];
  double r[9][kChunk];
  double dc[3][kChunk];
  double dq[4][kChunk];
  double x[3][kChunk];
  double u[2][kChunk];
  double du[2][kChunk];
  bool seen[kChunk];
  std::uint16_t curveOf[kChunk];
  double curveSample[kChunk];
  double curve[4][kChunk];
  // The step lanes' SoA: the states and the curves at the starting samples, and what the
  // step left.
  double sampleAt[kChunk];
  double capAt[kChunk];
  double pieceBegin[kChunk];
  double pieceEnd[kChunk];
  double curveAt[4][kChunk];
  double nextLine[kChunk];
  double nextSample[kChunk];
  double stepOf[kChunk];
  double nextCap[kChunk];
  line_scan::LineNewtonOutcome stepOutcome[kChunk];
  const line_scan::LineNewtonLimits limits{projector.poses().firstLine(),
                                           projector.poses().lastLine(), acceptStep,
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
    // The lines' pieces of the pose table first, their rows fetched while the pose lanes run
    // the model's exact poses; then the pose table's slopes there (exactSlope's halves).
    for (std::size_t a = 0; a < searching; ++a) {
      const std::size_t k = active[a];
      lineAt[a] = states[k].line;
      x[0][a] = ground.x[first + k];
      x[1][a] = ground.y[first + k];
      x[2][a] = ground.z[first + k];
    }
    // locateExact's pieces by the index's lanes (the same piece whatever the hint).
    line_scan::locatePiecesBatch(projector.poses().index(), lineAt, pieceOf, searching);
    for (std::size_t a = 0; a < searching; ++a) {
      states[active[a]].piece = pieceOf[a];
      projector.poses().prefetchSlope(pieceOf[a]);
    }
    line_scan::lineTimes(st, lineAt, times, searching);
    interpolatePosesBatch(m.poseEphemeris(), {times, searching}, poses);
    // slopeAtLocated's slopes by the slope lanes: at the table's ends too, where its
    // firstPose and lastPose are evaluate's at the ends' pieces, whose slopes are these.
    line_scan::poseSlopesBatch(projector.poses().pieces(), pieceOf, lineAt,
                               {{dc[0], dc[1], dc[2]}, {dq[0], dq[1], dq[2], dq[3]}},
                               searching);
    line_scan::projectAlongLinesBatch(moving, x[0], x[1], x[2], m.tables().viewSide,
                                      projector.focalScale(), projections, searching);
    std::size_t still = 0;
    if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
      // The detector curve at each seen point's starting sample by the curve lanes, where its
      // state does not hold it (newtonStepFrom then finds it there); the states' lines, trust
      // regions and pieces beside it, for the step lanes.
      std::size_t curves = 0;
      for (std::size_t a = 0; a < searching; ++a) {
        const Projector::NewtonState& s = states[active[a]];
        const double start = projector.sampleStart(s, {{u[0][a], u[1][a]}, {du[0][a], du[1][a]}});
        sampleAt[a] = start;
        capAt[a] = s.cap;
        pieceBegin[a] = projector.poses().pieceBegin(pieceOf[a]);
        pieceEnd[a] = projector.poses().pieceEnd(pieceOf[a]);
        if (seen[a] && !(s.curve.s == start)) {
          curveOf[curves] = static_cast<std::uint16_t>(a);
          curveSample[curves++] = start;
        } else {
          for (int j = 0; j < 2; ++j) {
            curveAt[j][a] = s.curve.u[j];
            curveAt[2 + j][a] = s.curve.du[j];
          }
        }
      }
      line_scan::detectorCurvesBatch(m.distortion(), m.focalPlane(), curveSample, curve[0],
                                     curve[1], curve[2], curve[3], curves);
      for (std::size_t j = 0; j < curves; ++j) {
        const std::size_t a = curveOf[j];
        line_scan::projector_detail::DetectorPoint& point = states[active[a]].curve;
        point.s = curveSample[j];
        point.u[0] = curveAt[0][a] = curve[0][j];
        point.u[1] = curveAt[1][a] = curve[1][j];
        point.du[0] = curveAt[2][a] = curve[2][j];
        point.du[1] = curveAt[3][a] = curve[3][j];
      }
      // newtonStepFrom's arithmetic by the step lanes; the rare lanes whose sample needs
      // more inner steps by newtonStepFrom itself (their states not yet touched).
      line_scan::lineNewtonStepsBatch(
          {{u[0], u[1]}, {du[0], du[1]}, {curveAt[0], curveAt[1]}, {curveAt[2], curveAt[3]},
           sampleAt, lineAt, capAt, pieceBegin, pieceEnd},
          limits, {nextLine, nextSample, stepOf, nextCap, stepOutcome}, searching);
      for (std::size_t a = 0; a < searching; ++a) {
        const std::size_t k = active[a];
        Projector::NewtonState& s = states[k];
        const line_scan::LineNewtonOutcome lane = stepOutcome[a];
        if (seen[a] && lane == line_scan::LineNewtonOutcome::inner) {
          const line_scan::projector_detail::Projection pr{{u[0][a], u[1][a]},
                                                           {du[0][a], du[1][a]}};
          outcome[k] = projector.newtonStepFrom<M>(params, true, pr, acceptStep, s);
        } else {
          ++s.evaluations;
          outcome[k] = seen[a] ? outcomeOf(lane) : Projector::Outcome::failed;
          s.line = nextLine[a];
          s.sample = nextSample[a];
          s.lastStep = stepOf[a];
          s.cap = nextCap[a];
        }
        if (outcome[k] == Projector::Outcome::running) {
          active[still++] = static_cast<std::uint16_t>(k);
        }
      }
    } else {
      for (std::size_t a = 0; a < searching; ++a) {
        const std::size_t k = active[a];
        const line_scan::projector_detail::Projection pr{{u[0][a], u[1][a]},
                                                         {du[0][a], du[1][a]}};
        outcome[k] = projector.newtonStepFrom<M>(params, seen[a], pr, acceptStep, states[k]);
        if (outcome[k] == Projector::Outcome::running) {
          active[still++] = static_cast<std::uint16_t>(k);
        }
      }
    }
    searching = still;
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = first + k;
    if (outcome[k] == Projector::Outcome::converged) {
      const ImageResult r = projector.exactResult(states[k]);
      if (r.achievedPrecisionPx <= o.tolerancePx) {
        store(i, r, pixels, precision, status, iterations, summary);
        continue;
      }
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
  // The chunks' search states, once a batch (beginExact sets each point's before its search):
  // not initialised again a chunk.
  line_scan::LineScanProjector::NewtonState states[kChunk];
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
