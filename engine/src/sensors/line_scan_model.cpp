// Construction of the line scanner: state checks, interpolation set-up, and the look-up tables
// groundToImage starts from.
#include "line_scan_model_point.h"
#include "line_scan_projector.h"

#include <swath/error.h>
#include <swath/sensors/line_scan_model.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace swath {
namespace {

constexpr const char* kConstructor = "LineScanModel";

[[noreturn]] void badState(const std::string& what) {
  throw Error(Error::INVALID_SENSOR_MODEL_STATE, "Line scanner state: " + what, kConstructor);
}

LineScanModel::Grid makeGrid(std::size_t values, int components, double t0, double dt,
                             const char* name) {
  if (values == 0 || values % static_cast<std::size_t>(components) != 0) {
    badState(std::string(name) + " must hold a whole number (at least one) of " +
             std::to_string(components) + "-vectors, got " + std::to_string(values) +
             " values");
  }
  LineScanModel::Grid g;
  g.nodes = static_cast<int>(values / static_cast<std::size_t>(components));
  g.t0 = t0;
  g.dt = dt;
  if (!std::isfinite(t0) || (g.nodes > 1 && !(std::isfinite(dt) && dt != 0.0))) {
    badState(std::string(name) + ": node times must be finite and distinct");
  }
  return g;
}

const LineScanState& checked(const LineScanState& s) {
  if (s.lines <= 0 || s.samples <= 0) badState("the image must have lines and samples");
  if (s.lineScanRate.empty()) badState("the line scan rate table is empty");
  for (const LineScanRate& row : s.lineScanRate) {
    if (!std::isfinite(row.startLine) || !std::isfinite(row.startTimeS) ||
        !std::isfinite(row.integrationTimeS)) {
      badState("the line scan rate table has a value that is not finite");
    }
  }
  const CameraInterior& in = s.interior;
  if (!(in.focalLengthMm > 0.0)) badState("the focal length must be positive");
  if (!(in.detector.lineSumming > 0.0) || !(in.detector.sampleSumming > 0.0)) {
    badState("detector summing must be positive");
  }
  if (!(s.ellipsoid.semiMajorM > 0.0) || !(s.ellipsoid.semiMinorM > 0.0)) {
    badState("the ellipsoid radii must be positive");
  }
  if (!(s.zDirection == 1.0 || s.zDirection == -1.0)) badState("zDirection must be 1 or -1");
  return s;
}

}  // namespace

LineScanModel::LineScanModel(LineScanState state)
    : state_((checked(state), std::move(state))),
      affine_(makeFocalPlaneAffine(state_.interior.detector)),
      distortion_(state_.interior.distortion, state_.interior.distortionCoefficients,
                  state_.interior.focalLengthMm, kConstructor) {
  positionGrid_ =
      makeGrid(state_.positionsM.size(), 3, state_.t0EphemS, state_.dtEphemS, "positions");
  quatGrid_ = makeGrid(state_.quatsXyzw.size(), 4, state_.t0QuatS, state_.dtQuatS, "quaternions");
  sharedStencil_ = positionGrid_.nodes == quatGrid_.nodes && positionGrid_.t0 == quatGrid_.t0 &&
                   positionGrid_.dt == quatGrid_.dt;
  auto forms = std::make_shared<PoseForms>();
  if (positionGrid_.nodes >= 2 && quatGrid_.nodes >= 2) {
    forms->positions = PowerFormTable(positionGrid_.nodes, state_.positionsM.data(), 3,
                                      positionGrid_.orderLimit, 0, positionGrid_.nodes - 1);
    forms->quats = PowerFormTable(quatGrid_.nodes, state_.quatsXyzw.data(), 4,
                                  quatGrid_.orderLimit, 0, quatGrid_.nodes - 1);
    if (!forms->positions.wholeAndUsable() || !forms->quats.wholeAndUsable()) {
      forms = std::make_shared<PoseForms>();  // both or neither: the Lagrange weights
    }
  }
  poseForms_ = std::move(forms);
  if (!affine_.focalFromPixelDefined) badState("the focal-plane-to-pixel map is singular");
  buildTables();
  poseTable_ = std::make_shared<const line_scan::PoseTable>(
      *this, tables_.lambda0,
      tables_.lambda0 + tables_.lineStep * static_cast<double>(tables_.nodes.size() - 1));
  calibrateExactSearch();
}

double LineScanModel::lineTime(double line) const { return line_scan::lineTime(state_, line); }

LineScanPose LineScanModel::poseAt(double timeS) const {
  line_scan::Pose p;
  line_scan::poseAt(*this, timeS, p);
  LineScanPose out;
  std::copy(p.c, p.c + 3, out.positionM.begin());
  std::copy(p.q, p.q + 4, out.quatXyzw.begin());
  std::copy(p.r, p.r + 9, out.bodyFromSensor.begin());
  return out;
}

void LineScanModel::buildTables() {
  Tables& t = tables_;
  const DetectorParams& d = state_.interior.detector;
  t.lineA = (d.iTransL[0] + d.lineOrigin - d.startingLine) / d.lineSumming;
  t.lineB = d.iTransL[1] / d.lineSumming;
  t.lineC = d.iTransL[2] / d.lineSumming;
  t.sampleA = (d.iTransS[0] + d.sampleOrigin - d.startingSample) / d.sampleSumming;
  t.sampleB = d.iTransS[1] / d.sampleSumming;
  t.sampleC = d.iTransS[2] / d.sampleSumming;
  t.focalScale = state_.interior.focalLengthMm * state_.zDirection;

  // Trajectory and attitude every few lines over the image and a margin. At most 2049 nodes
  // (under 200 KB, L2-resident), at most a line apart: linear interpolation between them is
  // then within about 1e-4 px of the exact model on orbital images.
  const double lines = static_cast<double>(state_.lines);
  const double pad = 0.25 * lines + 16.0;
  const double span = lines + 2.0 * pad;
  const int nodeCount = static_cast<int>(std::min(2049.0, std::max(65.0, std::ceil(span) + 1.0)));
  t.lambda0 = -pad;
  t.lineStep = span / (nodeCount - 1);
  t.invLineStep = 1.0 / t.lineStep;
  t.nodes.resize(static_cast<std::size_t>(nodeCount));
  for (int j = 0; j < nodeCount; ++j) {
    line_scan::Pose p;
    line_scan::poseAt(*this, lineTime(t.lambda0 + j * t.lineStep), p);
    TableNode& node = t.nodes[static_cast<std::size_t>(j)];
    std::copy(p.c, p.c + 3, node.c);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) node.rt[3 * row + col] = p.r[3 * col + row];
    }
  }

  // The bend: the undistorted image of the detector line, as a line offset over the
  // undistorted sample, resampled on equal steps of that sample.
  constexpr int kBendNodes = 2049;
  const double samples = static_cast<double>(state_.samples);
  const double padS = 0.25 * samples + 16.0;
  std::vector<double> sigma, offset, detectorSample;
  distortion_.visit([&](const auto& bound) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    for (int k = 0; k < kBendNodes; ++k) {
      const double s = -padS + (samples + 2.0 * padS) * k / (kBendNodes - 1);
      double fx = 0.0, fy = 0.0, ux = 0.0, uy = 0.0;
      focalFromPixel(affine_, 0.0, s, fx, fy);
      if (!line_scan::removeOne<M>(bound.params, fx, fy, ux, uy)) continue;
      sigma.push_back(t.sampleA + t.sampleB * ux + t.sampleC * uy);
      offset.push_back(t.lineA + t.lineB * ux + t.lineC * uy);
      detectorSample.push_back(s);
    }
  });
  bool monotone = sigma.size() >= 2;
  for (std::size_t k = 1; monotone && k < sigma.size(); ++k) monotone = sigma[k] > sigma[k - 1];
  if (!monotone) {
    // No usable bend (a distortion that folds the detector line): no correction; the exact
    // search then starts a little further from the root.
    t.sigma0 = 0.0;
    t.sampleStep = 1.0;
    t.invSampleStep = 1.0;
    t.bend = {0.0, 0.0};
    t.detectorSample.clear();
  } else {
    t.sigma0 = sigma.front();
    t.sampleStep = (sigma.back() - sigma.front()) / (kBendNodes - 1);
    t.invSampleStep = 1.0 / t.sampleStep;
    t.bend.resize(kBendNodes);
    t.detectorSample.resize(kBendNodes);
    std::size_t k = 0;
    for (int i = 0; i < kBendNodes; ++i) {
      const double s = t.sigma0 + i * t.sampleStep;
      while (k + 2 < sigma.size() && sigma[k + 1] < s) ++k;
      const double u = (s - sigma[k]) / (sigma[k + 1] - sigma[k]);
      t.bend[static_cast<std::size_t>(i)] = offset[k] + u * (offset[k + 1] - offset[k]);
      t.detectorSample[static_cast<std::size_t>(i)] =
          detectorSample[k] + u * (detectorSample[k + 1] - detectorSample[k]);
    }
  }

  // Which side of the camera the imaged ground lies on: that of the image centre's point.
  t.viewSide = -1.0;
  const GroundResult centre = imageToGround(0.5 * lines, 0.5 * samples, 0.0);
  if (centre.status == PointStatus::ok) {
    line_scan::Pose p;
    line_scan::poseAt(*this, lineTime(0.5 * lines), p);
    double vz = 0.0;
    for (int i = 0; i < 3; ++i) vz += p.r[3 * i + 2] * (centre.xyzM[i] - p.c[i]);
    t.viewSide = vz > 0.0 ? 1.0 : -1.0;
  }

  // The first guess of the table search: the line as a quadratic function of the ground
  // point, fitted by least squares to the image's footprint at three heights (the
  // ellipsoid's and a thousandth of its radius above and below, so that the fit has the
  // height's direction too). A quadratic follows the orbit's curvature over the image: the
  // table's Newton then starts within a small fraction of a line (one or two steps) where an
  // affine fit left several lines on long images.
  std::vector<std::array<double, 3>> ground;
  std::vector<double> groundLine;
  const int lineStride = std::max(1, nodeCount / 32);
  const double heightStep = 1.0e-3 * state_.ellipsoid.semiMajorM;
  for (int j = 0; j < nodeCount; j += lineStride) {
    const double line = t.lambda0 + j * t.lineStep;
    for (int k = 0; k <= 8; ++k) {
      for (const double h : {-heightStep, 0.0, heightStep}) {
        const GroundResult g = imageToGround(line, samples * k / 8.0, h);
        if (g.status != PointStatus::ok) continue;
        ground.push_back(g.xyzM);
        groundLine.push_back(line);
      }
    }
  }
  t.fitLine0 = 0.5 * lines;
  t.fitGradient = {0.0, 0.0, 0.0};
  t.fitCentre = {0.0, 0.0, 0.0};
  t.fitScale = 0.0;
  t.fitQuadratic = {};
  if (ground.size() >= 4) {
    for (const auto& g : ground) {
      for (int i = 0; i < 3; ++i) t.fitCentre[i] += g[i] / static_cast<double>(ground.size());
    }
    double spread = 0.0;
    for (const auto& g : ground) {
      for (int i = 0; i < 3; ++i) spread += (g[i] - t.fitCentre[i]) * (g[i] - t.fitCentre[i]);
    }
    spread = std::sqrt(spread / static_cast<double>(ground.size()));
    const double scale = spread > 0.0 ? 1.0 / spread : 1.0;
    // Affine terms only where the points are too few for the quadratic's ten.
    const bool quadratic = ground.size() >= 30;
    const int columns = quadratic ? 10 : 4;
    Eigen::MatrixXd a(static_cast<Eigen::Index>(ground.size()), columns);
    Eigen::VectorXd b(static_cast<Eigen::Index>(ground.size()));
    for (std::size_t i = 0; i < ground.size(); ++i) {
      const auto r = static_cast<Eigen::Index>(i);
      double u[3];
      for (int c = 0; c < 3; ++c) u[c] = (ground[i][c] - t.fitCentre[c]) * scale;
      for (int c = 0; c < 3; ++c) a(r, c) = u[c];
      a(r, 3) = 1.0;
      if (quadratic) {
        const double m[6] = {u[0] * u[0], u[0] * u[1], u[0] * u[2],
                             u[1] * u[1], u[1] * u[2], u[2] * u[2]};
        for (int k = 0; k < 6; ++k) a(r, 4 + k) = m[k];
      }
      b(r) = groundLine[i];
    }
    const Eigen::VectorXd sol = a.completeOrthogonalDecomposition().solve(b);
    if (sol.allFinite()) {
      t.fitGradient = {sol(0) * scale, sol(1) * scale, sol(2) * scale};
      t.fitLine0 = sol(3);
      t.fitScale = scale;
      if (quadratic) {
        for (int k = 0; k < 6; ++k) t.fitQuadratic[static_cast<std::size_t>(k)] = sol(4 + k);
      }
    }
  }
}

void LineScanModel::calibrateExactSearch() {
  // Once per node interval, at its middle line, the detector's centre and height 0 (a ground
  // point whose exact root is that line):
  //  - the start: the table's root is off the exact one by the linear interpolation of the
  //    pose, about tau (1 - tau) times its curvature over the interval (up to 2.5e-3 lines on
  //    CTX with nodes 8 lines apart, where the exact search accepts a last step of 1e-4):
  //    LineTable::rootCorrection;
  //  - the curvature: the error one exact Newton evaluation leaves from kProbeStep off the
  //    root, over kProbeStep^2 (3e-5 per line on CTX, within the projector's bound of 1e-3;
  //    1.4e-2 on parts of USGSCSM's synthetic orbits, which the bound did not hold for).
  constexpr double kProbeStep = 1.0e-2;
  Tables& t = tables_;
  // None while measuring: the probes below must start exactly where beginExact is told.
  t.rootCorrection.clear();
  const std::size_t intervals = t.nodes.size() - 1;
  std::vector<double> correction(intervals, 0.0);
  double curvature = 0.0;
  const double samples = static_cast<double>(state_.samples);
  const line_scan::LineScanProjector projector(*this);
  distortion_.visit([&](const auto& bound) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    for (std::size_t j = 0; j < intervals; ++j) {
      const double middle = t.lambda0 + (static_cast<double>(j) + 0.5) * t.lineStep;
      const GroundResult g = imageToGround(middle, 0.5 * samples, 0.0);
      if (g.status != PointStatus::ok) continue;
      const double* x = g.xyzM.data();
      double root = 0.0, slope = 0.0;
      if (line_scan::tableRoot(t, x, root, slope)) {
        const double tau = (root - t.lambda0) * t.invLineStep - static_cast<double>(j);
        // A root outside the interval: the table is too far from the model there to correct.
        if (tau > 0.0 && tau < 1.0) correction[j] = (middle - root) / (tau * (1.0 - tau));
      }
      line_scan::LineScanProjector::NewtonState s;
      projector.beginExact<M>(bound.params, middle + kProbeStep, s);
      const auto o = projector.exactEvaluation<M>(bound.params, x, 0.0, s);
      const double k = std::abs(s.line - middle) / (kProbeStep * kProbeStep);
      // Across a piece's end the pose's slope jumps, and the search never accepts such a
      // step: no measure of the curvature.
      const bool onePiece = projector.poses().locate(middle, s.piece) == s.piece;
      if (o != line_scan::LineScanProjector::Outcome::failed && onePiece && std::isfinite(k)) {
        curvature = std::max(curvature, k);
      }
    }
  });
  t.rootCorrection = std::move(correction);
  // Twice the largest measured: a margin for the points away from the detector's centre.
  exactCurvature_ = 2.0 * curvature;
}

}  // namespace swath
