#pragma once
// A fast groundToImage for the line scanner, for pipelines that project millions of
// neighbouring points (dem2image): the same root as LineScanModel::groundToImage, to the
// rounding of the model's own arithmetic, at a fraction of the cost of its exact residual.
// Internal to the engine (engine/src).
//
// Where the exact residual spends its time, and what replaces it:
//  - The pose. The model interpolates position and quaternion with an order-8 Lagrange
//    stencil that depends on trunc((t - t0) / dt) only (line_scan_model_point.h, stencilAt):
//    between two node times, and within one row of the line-rate table, the pose is therefore
//    one polynomial of degree <= 7 in the image line. PoseTable cuts the lines into those
//    pieces (knots at every node time of both grids and every rate-table row start, so no
//    piece straddles a change of stencil) and stores each piece's polynomial, fitted through
//    8 Chebyshev points of the exact poseAt: it reproduces the model's pose to the rounding of
//    the values (positions about 1e-9 m), with derivatives, by Estrin's scheme. The rotation is
//    formed from the interpolated quaternion by the model's own matrixFromQuat.
//  - The distortion. The model's residual applies the distortion, iteratively for models
//    whose closed form is the removal (RADIAL and most others). The projector solves in the
//    plane where the closed form lives. With a closed-form removal U, the unknowns are the
//    line L and the sample s, and the equations the undistorted point of the ground point at
//    L equal to the undistorted image of detector pixel (0, s):
//        F(L, s) = p(L) - U(d(s)) = 0,  p = f zDirection (v_x, v_y) / v_z,  v = R^T (X - c),
//    d(s) = focalFromPixel(0, s); Newton on (L, s) with the analytic Jacobian. With a
//    closed-form application D the line's residual is the model's own (the line offset of
//    D(p(L)), zero on the detector line) and the sample follows from D(p(L)) by the affine
//    map; Newton on L alone.
// Both find the point where the model's residual vanishes: the model's iterative
// application inverts U to 1e-13 mm (distortionSolveOptions), about 1e-11 px.
//
// Convergence is decided without a further evaluation: after a Newton step of size |delta|
// from a point in the same piece, the error left is K |delta|^2 with K the relative curvature
// of the residual. Measured (one exact Newton step from 1e-3 to 0.3 lines off the root): K =
// 3e-5 per line on CTX, 6e-5 on Kaguya TC, 3e-4 to 5e-4 on LRO NAC; along the sample the
// distortion's own curvature, 2e-5 per pixel for CTX's radial. With a bound of
// kCurvatureBound = 1e-3, a last step of at most kAcceptStepPx = 1e-4 px leaves less than
// 1e-11 px. The cold search on the model's own pose (solveExact) takes the larger of that
// bound and twice the curvature measured once per model (LineScanModel::exactCurvature:
// USGSCSM's synthetic orbits curve up to 1.4e-2 per line in parts). A step that would cross
// into another piece is not accepted (the pose's slope jumps there): the next evaluation is
// in the piece of the root. Along s the curvature costs no pose: the sample is re-solved on
// the line-linearised equations until its own step is at most kAcceptStepPx (inner
// iterations, a few flops each), from the detector's tabulated sample
// (Tables::detectorSample) on a cold start: one inner iteration an evaluation.
//
// Every point is computed from its own guess, whatever thread runs it: a pipeline that keeps
// its chain of guesses per tile gets the same output for any thread count.

#include <swath/pose_pieces.h>
#include <swath/sensors/line_scan_model.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace swath::line_scan {

/// The model's pose as piecewise polynomials of the image line (see the file comment).
class PoseTable {
 public:
  /// Degree of every piece's polynomial (the model's Lagrange order 8, less one).
  static constexpr int kDegree = PosePiece::kDegree;
  /// Position x, y, z; quaternion x, y, z, w.
  static constexpr int kComponents = PosePiece::kComponents;
  /// Stored per coefficient: the components and a zero, a row of one cache line.
  static constexpr int kStride = PosePiece::kStride;
  /// The lines [firstLine, lastLine] cut at every change of the model's stencil.
  PoseTable(const LineScanModel& model, double firstLine, double lastLine);

  /// A piece's coefficients (kernels' pose_pieces.h, whose lanes evaluate its slopes).
  using Piece = PosePiece;

  /// The pose and its line derivatives at one line.
  struct Pose {
    double c[3];
    double q[4];
    double r[9];   ///< body from sensor, row-major (matrixFromQuat)
    double dc[3];  ///< d c / d line, m per line
    double dq[4];  ///< d q / d line
  };

  double firstLine() const { return first_; }
  double lastLine() const { return last_; }
  std::size_t pieceCount() const { return pieces_.size(); }
  const Piece& piece(std::size_t i) const { return pieces_[i]; }
  /// Every piece, contiguous (poseSlopesBatch's table).
  const Piece* pieces() const { return pieces_.data(); }
  double pieceBegin(std::size_t i) const { return begins_[i]; }
  /// The first line after piece i (the next piece's begin, or lastLine()).
  double pieceEnd(std::size_t i) const {
    return i + 1 < begins_.size() ? begins_[i + 1] : last_;
  }

  /// The piece holding `line` (clamped to the table): `hint` (the previous point's piece)
  /// if it holds it, else from the bucket index (locatePiece). The same piece whatever the
  /// hint.
  std::size_t locate(double line, std::size_t hint) const {
    // Inline: the hint holds the line for nearly every call of a warm search.
    const std::size_t n = begins_.size();
    if (hint < n && !(line < begins_[hint]) && (hint + 1 == n || line < begins_[hint + 1])) {
      return hint;
    }
    return locatePiece(index(), line);
  }
  /// The bucket index (locatePiece's, locatePiecesBatch's).
  PosePieceIndex index() const {
    return {begins_.data(), begins_.size(), bucketPiece_.data(), bucketPiece_.size(), first_,
            bucketsPerLine_};
  }

  /// Evaluates piece `i` at `line` (value, rotation, derivatives).
  void evaluate(std::size_t i, double line, Pose& out) const;
  /// The derivatives alone (dc, dq of `out`; the rest untouched): all the cold search, which
  /// takes the value from the model's own pose, needs.
  void evaluateSlope(std::size_t i, double line, Pose& out) const;
  /// Asks the processor for what evaluateSlope(i, ...) reads (a hint, no effect on values):
  /// a batch of points then waits for the pieces' rows once, not once a point.
  void prefetchSlope(std::size_t i) const {
    const Piece& p = pieces_[i];
    __builtin_prefetch(&p.centre);
    for (int k = 0; k < kDegree; ++k) __builtin_prefetch(p.slope[k]);
  }

  /// The pose at firstLine() and at lastLine(), evaluated once: where every point beyond
  /// the table is classified.
  const Pose& firstPose() const { return firstPose_; }
  const Pose& lastPose() const { return lastPose_; }

 private:
  double first_ = 0.0;
  double last_ = 0.0;
  std::vector<Piece> pieces_;
  /// pieces_[i].begin, contiguous: locate's search reads one cache line, not one per piece.
  std::vector<double> begins_;
  /// Uniform buckets of lines over the table, each the piece holding its first line: locate's
  /// start for a cold point (the pieces are not equally long: rate-table rows, two grids).
  std::vector<std::size_t> bucketPiece_;
  double bucketsPerLine_ = 0.0;
  Pose firstPose_{};
  Pose lastPose_{};
};

namespace projector_detail {

/// The undistorted focal-plane point of a ground point and its derivative in the line.
struct Projection {
  double p[2];
  double dp[2];
};

/// The undistorted image of detector pixel (0, s) and its derivative in s.
struct DetectorPoint {
  double s = std::numeric_limits<double>::quiet_NaN();
  double u[2] = {0.0, 0.0};
  double du[2] = {0.0, 0.0};
};

}  // namespace projector_detail

/// What one solve did.
struct ProjectorCounters {
  std::size_t evaluations = 0;  ///< pose evaluations (the fast residual)
  std::size_t fallbacks = 0;    ///< points handed to the model's exact groundToImage
};

/// A point's starting guess: a line and a sample (NaN: none, the projector starts from the
/// model's own look-up table).
struct ProjectorGuess {
  double line = std::numeric_limits<double>::quiet_NaN();
  double sample = std::numeric_limits<double>::quiet_NaN();
  std::size_t piece = 0;  ///< where to start looking for the line's piece
};

class LineScanProjector {
 public:
  /// Accepted once the last Newton step is at most this (pixels; see the file comment).
  static constexpr double kAcceptStepPx = 1.0e-4;
  /// The bound K (per pixel) of the relative curvature of the residual the file comment
  /// assumes: the error left by a last step delta is at most K delta^2.
  static constexpr double kCurvatureBound = 1.0e-3;
  /// The largest last step accepted at a loose tolerance (acceptStepFor): the curvature
  /// bound was measured for steps of up to 0.3 lines.
  static constexpr double kMaxAcceptStepPx = 0.3;
  /// Pose evaluations a warm point may take before the cold search takes over.
  static constexpr int kMaxWarmEvaluations = 6;
  /// Pose evaluations of the cold search before the model's exact groundToImage takes over.
  static constexpr int kMaxColdEvaluations = 40;
  /// Solves of the sample on one linearised line equation (remove-closed models).
  static constexpr int kMaxSampleSteps = 8;

  explicit LineScanProjector(const LineScanModel& model);

  const LineScanModel& model() const { return model_; }
  const PoseTable& poses() const { return poses_; }
  /// f zDirection: the projection's scale.
  double focalScale() const { return focalScale_; }

  /// f(type_identity<M>, params) with the model's distortion M: one dispatch for many points.
  template <class F>
  decltype(auto) withDistortion(F&& f) const;

  /// The pixel of body-fixed point (x, y, z), from `guess` (on success, set to the solution).
  /// A root beyond the table's ends (the image and a margin of a quarter of its lines) is
  /// reported as an estimated line there with status ok: the point is outside the image,
  /// which is all a lookup table needs to know. A point the fast search does not settle is
  /// solved by the model's groundToImage. Not on the imaged side of the camera anywhere near
  /// the guess, non-finite: as groundToImage says.
  template <class M>
  ImageResult solve(const typename M::Params& params, double x, double y, double z,
                    ProjectorGuess& guess, ProjectorCounters& counters) const;

  /// solve() with the distortion dispatched for this one point (tests, tools).
  ImageResult solve(double x, double y, double z, ProjectorGuess& guess,
                    ProjectorCounters& counters) const;

  /// LineScanModel::groundToImage's cold search (no initial line): from the look-up table's
  /// root, the same Newton as solve() but on the model's own pose (its Lagrange
  /// interpolation, poseAt) at every evaluation, the table giving only the derivatives. The
  /// root is then the model's to the second-order remainder of the last step, not to the
  /// table's rounding (up to 6e-9 px). The last step is accepted once that remainder,
  /// exactCurvature() step^2, is within a tenth of tolerancePx (acceptStepFor): a step of
  /// kAcceptStepPx, a remainder of at most 1e-11 px, at the default 1e-10 px, as before; at
  /// the reference's 0.001 px a step of up to kMaxAcceptStepPx, so that most points take one
  /// evaluation. False where that search does
  /// not converge inside the table within maxEvaluations (a root beyond it, the point behind
  /// the camera, a singular step): the caller runs the model's exact secant.
  template <class M>
  bool solveExact(const typename M::Params& params, const double p[3], int maxEvaluations,
                  double tolerancePx, ImageResult& out) const;

  /// The largest last step whose remainder exactCurvature() step^2 is within a tenth of
  /// tolerancePx: at least the step of tolerance 1e-10 px (kAcceptStepPx at kCurvatureBound),
  /// at most kMaxAcceptStepPx (the range of steps over which the curvature bound was
  /// measured).
  double acceptStepFor(double tolerancePx) const;
  /// The cold search's curvature bound: kCurvatureBound, or the model's measured curvature
  /// where larger (LineScanModel::exactCurvature).
  double exactCurvature() const { return exactCurvature_; }

  /// What one evaluation of the Newton left: go on, or how it ended.
  enum class Outcome { running, converged, outside, failed };

  /// The Newton's state between evaluations: solve() and solveExact() run it for one point,
  /// the line scanner's groundToImageBatch for many points at once, one evaluation each pass.
  struct NewtonState {
    double line = 0.0;
    double sample = std::numeric_limits<double>::quiet_NaN();
    std::size_t piece = 0;  ///< where locate starts
    double cap = std::numeric_limits<double>::infinity();  ///< the trust region
    projector_detail::DetectorPoint curve;  ///< remove-closed models: the curve at curve.s
    std::size_t evaluations = 0;
    double lastStep = 0.0;
  };

  /// solveExact's start: the table's root (kTableAcceptStep); false where the table has none.
  template <class M>
  bool startExact(const typename M::Params& params, const double p[3], NewtonState& s) const;
  /// The cold search's state at the table's root `tableLine` (startExact's, once the root is
  /// found), moved to exactSearchStart.
  template <class M>
  void beginExact(const typename M::Params& params, double tableLine, NewtonState& s) const;
  /// The cold search's first trust region (NewtonState::cap): it doubles with every step it
  /// cuts.
  double coldTrustRegion() const;
  /// The pose table's derivatives at s.line (s.piece located there), for the model's exact
  /// pose, which the caller writes into c, q and r.
  void exactSlope(NewtonState& s, PoseTable::Pose& pose) const;
  /// exactSlope in two halves, for batches that locate every point's piece first (and fetch
  /// its rows while other work runs): s.piece located at s.line, then the derivatives there.
  void locateExact(NewtonState& s) const;
  void slopeAtLocated(const NewtonState& s, PoseTable::Pose& pose) const;
  /// One Newton evaluation at s.line with the pose there: the projection, the distortion,
  /// the step, the trust region, the table's ends and the acceptance rule.
  template <class M>
  Outcome newtonStep(const typename M::Params& params, const double p[3],
                     const PoseTable::Pose& pose, double acceptStep, NewtonState& s) const;
  /// newtonStep from the projection at s.line (`seen`, `pr`: projector_detail::project's),
  /// for batches that project many points at once (projectAlongLinesBatch).
  template <class M>
  Outcome newtonStepFrom(const typename M::Params& params, bool seen,
                         const projector_detail::Projection& pr, double acceptStep,
                         NewtonState& s) const;
  /// Where newtonStepFrom's sample search starts: the state's sample, or on a cold start the
  /// detector sample the table gives for the projection.
  double sampleStart(const NewtonState& s, const projector_detail::Projection& pr) const;
  /// One evaluation of solveExact at s.line: the pose table's slopes there, the model's own
  /// pose, newtonStep.
  template <class M>
  Outcome exactEvaluation(const typename M::Params& params, const double p[3],
                          double acceptStep, NewtonState& s) const;
  /// solveExact's result of a converged state.
  ImageResult exactResult(const NewtonState& s) const;

 private:
  template <class M>
  Outcome newton(const typename M::Params& params, const double p[3], double& line,
                 double& sample, std::size_t& piece, int maxEvaluations, bool cold,
                 double acceptStep, std::size_t& evaluations, double& lastStep) const;
  template <class M>
  void beginNewton(const typename M::Params& params, bool cold, NewtonState& s) const;
  template <class M>
  void curveAt(const typename M::Params& params, double s,
               projector_detail::DetectorPoint& curve) const;

  const LineScanModel& model_;
  const PoseTable& poses_;  ///< the model's (LineScanModel::poseTable)
  double focalScale_;  ///< f zDirection
  double exactCurvature_;
  double tightAcceptStep_;  ///< acceptStepFor's least step: the tolerance of 1e-10 px
  /// d(image line)/d(distorted focal x, y) and d(sample)/d(...), of pixelFromFocal.
  double lineDx_, lineDy_, sampleDx_, sampleDy_;
};

}  // namespace swath::line_scan

#include "line_scan_projector_solve.h"
