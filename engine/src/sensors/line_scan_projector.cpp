// The line scanner's fast groundToImage (line_scan_projector.h): the pose table and the
// projector's set-up.
#include "line_scan_projector.h"

#include "line_scan_model_point.h"

#include <swath/error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swath::line_scan {
namespace {

constexpr int kPoints = PoseTable::kDegree + 1;

/// The Chebyshev points of the first kind on [-1, 1] and the inverse of their Vandermonde
/// matrix: monomial coefficients = inverse * values. Well conditioned at degree 7 (the
/// interpolant's values, which are what is evaluated, are exact to a few ulps).
struct ChebyshevFit {
  double x[kPoints];
  Eigen::Matrix<double, kPoints, kPoints> inverse;
  ChebyshevFit() {
    Eigen::Matrix<double, kPoints, kPoints> v;
    for (int i = 0; i < kPoints; ++i) {
      x[i] = std::cos(std::numbers::pi * (2 * i + 1) / (2.0 * kPoints));
      double power = 1.0;
      for (int k = 0; k < kPoints; ++k) {
        v(i, k) = power;
        power *= x[i];
      }
    }
    inverse = v.fullPivLu().inverse();
  }
};

/// Lines in (a, b) where the stencil of grid g changes (its interval index trunc(f) moves
/// on, f = (t - t0) / dt, for f in [1, nodes - 2]), within a row of the rate table with
/// t(L) = t0Row + dtRow (L - L0Row + 0.5).
void addStencilKnots(const LineScanModel::Grid& g, double a, double b, double t0Row,
                     double dtRow, double l0Row, std::vector<double>& knots) {
  if (g.nodes < 3 || dtRow == 0.0) return;
  const auto fOf = [&](double line) {
    return (t0Row + dtRow * (line - l0Row + 0.5) - g.t0) / g.dt;
  };
  const double fa = fOf(a), fb = fOf(b);
  const double lo = std::max(1.0, std::ceil(std::min(fa, fb)));
  const double hi = std::min(static_cast<double>(g.nodes - 2), std::floor(std::max(fa, fb)));
  for (double k = lo; k <= hi; k += 1.0) {
    const double line = l0Row - 0.5 + (g.t0 + k * g.dt - t0Row) / dtRow;
    if (line > a && line < b) knots.push_back(line);
  }
}

void poseValues(const LineScanModel& m, double line, double out[PoseTable::kComponents]) {
  Pose p;
  poseAt(m, lineTime(m.state(), line), p);
  std::copy(p.c, p.c + 3, out);
  std::copy(p.q, p.q + 4, out + 3);
}

}  // namespace

PoseTable::PoseTable(const LineScanModel& model, double firstLine, double lastLine)
    : first_(firstLine), last_(lastLine) {
  const LineScanState& st = model.state();
  std::vector<double> knots{firstLine, lastLine};
  const auto& rate = st.lineScanRate;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    // Row i holds the lines from its start to the next row's (row 0 also those before it).
    const double rowBegin = i == 0 ? -std::numeric_limits<double>::infinity() : rate[i].startLine;
    const double rowEnd =
        i + 1 < rate.size() ? rate[i + 1].startLine : std::numeric_limits<double>::infinity();
    const double a = std::max(rowBegin, firstLine), b = std::min(rowEnd, lastLine);
    if (!(a < b)) continue;
    if (a > firstLine) knots.push_back(a);
    const LineScanRate& row = rate[i];
    addStencilKnots(model.positionGrid(), a, b, row.startTimeS, row.integrationTimeS,
                    row.startLine, knots);
    if (!model.sharedStencil()) {
      addStencilKnots(model.quatGrid(), a, b, row.startTimeS, row.integrationTimeS,
                      row.startLine, knots);
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());

  static const ChebyshevFit fit;
  pieces_.resize(knots.size() - 1);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    Piece& piece = pieces_[i];
    const double a = knots[i], b = knots[i + 1];
    piece.begin = a;
    piece.centre = 0.5 * (a + b);
    const double half = 0.5 * (b - a);
    piece.invHalf = 1.0 / half;
    // Fitted to the values less the centre's, so that the coefficients of the small part
    // carry no rounding of the large one (positions of thousands of km, moving metres).
    double centre[kComponents];
    poseValues(model, piece.centre, centre);
    Eigen::Matrix<double, kPoints, kComponents> values;
    for (int j = 0; j < kPoints; ++j) {
      double v[kComponents];
      poseValues(model, piece.centre + half * fit.x[j], v);
      for (int c = 0; c < kComponents; ++c) values(j, c) = v[c] - centre[c];
    }
    const Eigen::Matrix<double, kPoints, kComponents> coefficients = fit.inverse * values;
    for (int k = 0; k < kPoints; ++k) {
      for (int c = 0; c < kStride; ++c) {
        piece.coefficient[k][c] = c < kComponents ? coefficients(k, c) : 0.0;
      }
    }
    for (int c = 0; c < kComponents; ++c) piece.coefficient[0][c] += centre[c];
    // Trailing coefficients below a tenth of an ulp of every component's value dropped.
    for (int k = 0; k < kDegree; ++k) {
      for (int c = 0; c < kStride; ++c) {
        piece.slope[k][c] = (k + 1) * piece.coefficient[k + 1][c] * piece.invHalf;
      }
    }
  }
  begins_.reserve(pieces_.size());
  for (const Piece& piece : pieces_) begins_.push_back(piece.begin);
  // Four buckets a piece on average: locate walks from a bucket's piece over about one.
  const std::size_t buckets = 4 * pieces_.size();
  const double bucketWidth = (lastLine - firstLine) / static_cast<double>(buckets);
  bucketsPerLine_ = bucketWidth > 0.0 ? 1.0 / bucketWidth : 0.0;
  bucketPiece_.resize(buckets);
  std::size_t piece = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    const double line = firstLine + static_cast<double>(b) * bucketWidth;
    while (piece + 1 < begins_.size() && !(line < begins_[piece + 1])) ++piece;
    bucketPiece_[b] = piece;
  }
  evaluate(0, firstLine, firstPose_);
  evaluate(pieces_.size() - 1, lastLine, lastPose_);
}

void PoseTable::evaluate(std::size_t i, double line, Pose& out) const {
  // The formulas posesBatch's lanes share (pose_pieces.h), so that both give the same bits.
  alignas(16) double value[kStride], slope[kStride];
  poseValueOf(pieces_[i], line, value);
  poseSlopeOf(pieces_[i], line, slope);
  for (int c = 0; c < 3; ++c) {
    out.c[c] = value[c];
    out.dc[c] = slope[c];
  }
  for (int c = 0; c < 4; ++c) {
    out.q[c] = value[3 + c];
    out.dq[c] = slope[3 + c];
  }
  matrixFromQuat(out.q, out.r);
}

void PoseTable::evaluateSlope(std::size_t i, double line, Pose& out) const {
  // evaluate's slope, term for term (the same bits).
  alignas(16) double slope[kStride];
  poseSlopeOf(pieces_[i], line, slope);
  for (int c = 0; c < 3; ++c) out.dc[c] = slope[c];
  for (int c = 0; c < 4; ++c) out.dq[c] = slope[3 + c];
}

double LineScanProjector::acceptStepFor(double tolerancePx) const {
  // The remainder within a tenth of the tolerance: a margin for the curvature bound.
  const double step = std::sqrt(0.1 * std::max(tolerancePx, 0.0) / exactCurvature_);
  // NaN (a NaN tolerance) compares false: the tight step.
  return step > tightAcceptStep_ ? std::min(step, kMaxAcceptStepPx) : tightAcceptStep_;
}

LineScanProjector::LineScanProjector(const LineScanModel& model)
    : model_(model),
      poses_(model.poseTable()),
      exactCurvature_(std::max(kCurvatureBound, model.exactCurvature())),
      // kAcceptStepPx at the file comment's bound (sqrt(1) is 1 exactly), less where the
      // model curves more.
      tightAcceptStep_(kAcceptStepPx * std::sqrt(kCurvatureBound / exactCurvature_)) {
  const LineScanState& st = model.state();
  focalScale_ = st.interior.focalLengthMm * st.zDirection;
  const FocalPlaneAffine& a = model.focalPlane();
  lineDx_ = a.detector.iTransL[1] / a.lineDivisor;
  lineDy_ = a.detector.iTransL[2] / a.lineDivisor;
  sampleDx_ = a.detector.iTransS[1] / a.sampleDivisor;
  sampleDy_ = a.detector.iTransS[2] / a.sampleDivisor;
}

ImageResult LineScanProjector::solve(double x, double y, double z, ProjectorGuess& guess,
                                     ProjectorCounters& counters) const {
  return withDistortion([&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return solve<M>(params, x, y, z, guess, counters);
  });
}

}  // namespace swath::line_scan
