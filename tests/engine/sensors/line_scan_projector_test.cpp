// The fast line-scanner projector of dem2image (engine/src/sensors/line_scan_projector.h)
// against the exact model on the real and USGSCSM line-scan ISDs: its pose table reproduces poseAt and
// its derivatives, the projection's line derivative matches central differences (the
// attitude-rate formula), and its solutions, cold and warm, are the model's cold-started
// groundToImage to 1e-8 px over the whole image and beyond its edges, at heights from -3 to
// +5 km; also for a closed-form-apply distortion (TRANSVERSE) put on the CTX camera.

#include "sensors/line_scan_projector.h"
#include "line_scan_test_models.h"
#include "reference.h"
#include "simd_targets.h"

#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/sensor_model.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace swath {
namespace {

using line_scan::LineScanProjector;
using line_scan::PoseTable;
using line_scan::ProjectorCounters;
using line_scan::ProjectorGuess;

LineScanModel modelOf(const std::string& isd) { return test::lineScanModelOf(isd); }

/// The CTX camera with a TRANSVERSE distortion near the identity (a closed-form apply).
LineScanModel ctxTransverse() { return test::ctxWithTransverse(); }

class Projector : public ::testing::TestWithParam<std::string> {
 protected:
  LineScanModel model() const {
    if (GetParam() == "ctx_transverse") return ctxTransverse();
    return modelOf(GetParam());
  }
};

TEST_P(Projector, PoseTableReproducesTheModelsPose) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const PoseTable& t = projector.poses();
  ASSERT_GT(t.pieceCount(), 0u);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(t.firstLine(), t.lastLine());
  double worstC = 0.0, worstR = 0.0, worstDc = 0.0, worstDq = 0.0, speed = 0.0;
  double worstMarginC = 0.0;
  const double lines = m.state().lines;
  std::size_t piece = 0;
  for (int i = 0; i < 4000; ++i) {
    const double line = u(rng);
    const bool inImage = line >= -1.0 && line <= lines + 1.0;
    piece = t.locate(line, piece);
    ASSERT_LE(t.piece(piece).begin, line);
    ASSERT_GE(t.pieceEnd(piece), line);
    PoseTable::Pose p;
    t.evaluate(piece, line, p);
    const LineScanPose e = m.poseAt(m.lineTime(line));
    for (int k = 0; k < 3; ++k) {
      double& worst = inImage ? worstC : worstMarginC;
      worst = std::max(worst, std::abs(p.c[k] - e.positionM[k]));
    }
    for (int k = 0; k < 9; ++k) worstR = std::max(worstR, std::abs(p.r[k] - e.bodyFromSensor[k]));
    // Derivatives against central differences inside the piece (the model's pose is only
    // piecewise smooth).
    const double h = 1e-3 * (t.pieceEnd(piece) - t.piece(piece).begin);
    if (line - h < t.piece(piece).begin || line + h > t.pieceEnd(piece)) continue;
    const LineScanPose a = m.poseAt(m.lineTime(line - h));
    const LineScanPose b = m.poseAt(m.lineTime(line + h));
    for (int k = 0; k < 3; ++k) {
      const double d = (b.positionM[k] - a.positionM[k]) / (2 * h);
      speed = std::max(speed, std::abs(d));
      worstDc = std::max(worstDc, std::abs(p.dc[k] - d));
    }
    for (int k = 0; k < 4; ++k) {
      worstDq = std::max(worstDq, std::abs(p.dq[k] - (b.quatXyzw[k] - a.quatXyzw[k]) / (2 * h)));
    }
  }
  std::printf("%s: %zu pieces, pose table vs poseAt: position %.1e m "
              "(margins, extrapolated: %.1e m), matrix %.1e, dc/dL %.1e m/line (speed %.1f "
              "m/line), dq/dL %.1e\n",
              GetParam().c_str(), t.pieceCount(), worstC, worstMarginC,
              worstR, worstDc, speed, worstDq);
  // The model's own Lagrange sums round to a few ulps of the position (5e-10 m at 3.5e6 m);
  // beyond the image the model extrapolates its polynomial, and rounds more.
  EXPECT_LE(worstC, 2e-8);
  EXPECT_LE(worstMarginC, 1e-6);
  EXPECT_LE(worstR, 2e-13);
  EXPECT_LE(worstDc, 1e-6 * std::max(1.0, speed));
  EXPECT_LE(worstDq, 1e-9);
}

TEST_P(Projector, ProjectionDerivativeMatchesCentralDifferences) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const PoseTable& t = projector.poses();
  const LineScanState& st = m.state();
  const double focalScale = st.interior.focalLengthMm * st.zDirection;
  double worst = 0.0;
  int checked = 0;
  for (int i = 1; i < 40; ++i) {
    const double line = st.lines * (i + 0.37) / 40.0;
    const GroundResult g = m.imageToGround(line, st.samples * (i % 7) / 6.0, 250.0);
    ASSERT_EQ(g.status, PointStatus::ok);
    const std::size_t piece = t.locate(line, 0);
    const double h = 1e-3 * (t.pieceEnd(piece) - t.piece(piece).begin);
    if (line - h < t.piece(piece).begin || line + h > t.pieceEnd(piece)) continue;
    line_scan::projector_detail::Projection p, a, b;
    PoseTable::Pose pose;
    t.evaluate(piece, line, pose);
    ASSERT_TRUE(line_scan::projector_detail::project(pose, g.xyzM.data(), m.tables().viewSide,
                                                     focalScale, p));
    t.evaluate(piece, line - h, pose);
    ASSERT_TRUE(line_scan::projector_detail::project(pose, g.xyzM.data(), m.tables().viewSide,
                                                     focalScale, a));
    t.evaluate(piece, line + h, pose);
    ASSERT_TRUE(line_scan::projector_detail::project(pose, g.xyzM.data(), m.tables().viewSide,
                                                     focalScale, b));
    for (int k = 0; k < 2; ++k) {
      const double d = (b.p[k] - a.p[k]) / (2 * h);
      worst = std::max(worst, std::abs(p.dp[k] - d) / std::max(std::abs(p.dp[0]), std::abs(p.dp[1])));
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_LE(worst, 1e-5) << GetParam();
}

/// Ground points of image pixels over the image and a little beyond, at heights from -3 to
/// +5 km.
struct GroundPoint {
  double x[3];
  double line, sample;  ///< the pixel it is the ground point of
};

std::vector<GroundPoint> groundGrid(const LineScanModel& m, int n) {
  std::vector<GroundPoint> out;
  const LineScanState& st = m.state();
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double line = -0.05 * st.lines + 1.1 * st.lines * i / n;
      const double sample = -0.05 * st.samples + 1.1 * st.samples * j / n;
      const double h = -3000.0 + 8000.0 * ((i * 7 + j * 3) % 11) / 10.0;
      const GroundResult g = m.imageToGround(line, sample, h);
      if (g.status == PointStatus::ok) {
        out.push_back({{g.xyzM[0], g.xyzM[1], g.xyzM[2]}, line, sample});
      }
    }
  }
  return out;
}

TEST_P(Projector, ColdAndWarmSolutionsAreTheModels) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const std::vector<GroundPoint> points = groundGrid(m, 60);
  ASSERT_GT(points.size(), 3000u);
  ProjectorCounters cold, warm;
  ProjectorGuess chain;
  double worstCold = 0.0, worstWarm = 0.0;
  for (const GroundPoint& p : points) {
    const ImageResult e = m.groundToImage(p.x[0], p.x[1], p.x[2]);
    ASSERT_EQ(e.status, PointStatus::ok);
    ProjectorGuess none;
    const ImageResult c = projector.solve(p.x[0], p.x[1], p.x[2], none, cold);
    // Warm: from the previous point of the grid (a neighbour, or the start of the next row).
    const ImageResult w = projector.solve(p.x[0], p.x[1], p.x[2], chain, warm);
    ASSERT_EQ(c.status, PointStatus::ok);
    ASSERT_EQ(w.status, PointStatus::ok);
    worstCold = std::max({worstCold, std::abs(c.line - e.line), std::abs(c.sample - e.sample)});
    worstWarm = std::max({worstWarm, std::abs(w.line - e.line), std::abs(w.sample - e.sample)});
  }
  std::printf("%s: %zu points, max |fast - exact|: cold %.2e px, warm %.2e px; evaluations a "
              "point: cold %.2f, warm %.2f; fallbacks %zu, %zu\n",
              GetParam().c_str(), points.size(), worstCold, worstWarm,
              static_cast<double>(cold.evaluations) / points.size(),
              static_cast<double>(warm.evaluations) / points.size(), cold.fallbacks,
              warm.fallbacks);
  EXPECT_LE(worstCold, 1e-8);
  EXPECT_LE(worstWarm, 1e-8);
  EXPECT_EQ(cold.fallbacks, 0u);
  EXPECT_EQ(warm.fallbacks, 0u);
}

// LineScanModel::groundToImage's cold search (solveExact: the projector's Newton on the model's
// own pose) against the safeguarded secant on the exact residual it replaced (groundToImagePoint,
// from the same look-up table's root, at its default 1e-10 px), both measured against the pixel
// each ground point was made from (itself rounded: imageToGround's ground point carries a few
// ulps): the cold search is as close to it (to 10 % and 1e-10 px), and the two agree to the
// secant's own error (the residual's rounding noise: up to 6e-9 px on LRO
// NAC's half-metre pixels); the batch face gives the scalar's bits.
TEST_P(Projector, ColdSearchOnTheModelsPoseIsTheExactSecantsRoot) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const std::vector<GroundPoint> points = groundGrid(m, 60);
  ASSERT_GT(points.size(), 3000u);
  std::vector<double> x, y, z;
  double worstApart = 0.0, worstFast = 0.0, worstSecant = 0.0, worstPrecision = 0.0;
  for (const GroundPoint& p : points) {
    const ImageResult fast = m.groundToImage(p.x[0], p.x[1], p.x[2]);
    const ImageResult exact = projector.withDistortion([&](auto model, const auto& params) {
      using M = typename decltype(model)::type;
      return line_scan::groundToImagePoint<M>(m, params, p.x[0], p.x[1], p.x[2], {});
    });
    ASSERT_EQ(fast.status, PointStatus::ok);
    ASSERT_EQ(exact.status, PointStatus::ok);
    worstApart = std::max({worstApart, std::abs(fast.line - exact.line),
                           std::abs(fast.sample - exact.sample)});
    worstFast = std::max({worstFast, std::abs(fast.line - p.line),
                          std::abs(fast.sample - p.sample)});
    worstSecant = std::max({worstSecant, std::abs(exact.line - p.line),
                            std::abs(exact.sample - p.sample)});
    worstPrecision = std::max(worstPrecision, fast.achievedPrecisionPx);
    x.push_back(p.x[0]);
    y.push_back(p.x[1]);
    z.push_back(p.x[2]);
  }
  std::printf("%s: %zu points, round trip: cold search %.2e px, exact secant %.2e px; apart "
              "%.2e px; achieved precision up to %.1e px\n",
              GetParam().c_str(), points.size(), worstFast, worstSecant, worstApart,
              worstPrecision);
  // Both at the rounding level of the ground points: the cold search no worse than the
  // secant but for 2e-10 px; apart by at most the secant's own error (2.3e-8 px on LRO NAC's
  // half-metre pixels since the quadratic first guess moved its start, 3.6e-9 px before).
  EXPECT_LE(worstFast, 1.1 * worstSecant + 2e-10);
  EXPECT_LE(worstApart, 3e-8);
  EXPECT_LE(worstPrecision, 1e-10);
  // Cost, for the record (no timing is asserted): the cold search against the secant, the
  // same points one after the other.
  using Clock = std::chrono::steady_clock;
  double sink = 0.0;
  const auto t0 = Clock::now();
  for (const GroundPoint& p : points) sink += m.groundToImage(p.x[0], p.x[1], p.x[2]).line;
  const auto t1 = Clock::now();
  projector.withDistortion([&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    for (const GroundPoint& p : points) {
      sink += line_scan::groundToImagePoint<M>(m, params, p.x[0], p.x[1], p.x[2], {}).line;
    }
  });
  const auto t2 = Clock::now();
  const double perPoint = 1.0 / static_cast<double>(points.size());
  std::printf("%s: cold search %.0f ns a point, exact secant %.0f ns (%g)\n", GetParam().c_str(),
              std::chrono::duration<double, std::nano>(t1 - t0).count() * perPoint,
              std::chrono::duration<double, std::nano>(t2 - t1).count() * perPoint, sink);
  // The batch face: the scalar's bits.
  const std::size_t n = x.size();
  std::vector<double> line(n), sample(n), precision(n);
  std::vector<PointStatus> status(n);
  m.groundToImageBatch(XyzIn{x, y, z}, LineSampleOut{line, sample}, precision, status);
  for (std::size_t i = 0; i < n; ++i) {
    const ImageResult one = m.groundToImage(x[i], y[i], z[i]);
    ASSERT_EQ(std::memcmp(&one.line, &line[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&one.sample, &sample[i], sizeof(double)), 0) << i;
    ASSERT_EQ(one.status, status[i]) << i;
  }
}

// The table search's first guess (Tables::fitQuadratic, a quadratic of the ground point) is
// within a few lines of the root over the image and beyond its edges at heights from -3 to
// +5 km (3.2 lines on the tough LRO NAC, under 1 on the others), so that the table's Newton
// takes one or two steps; and at the reference's desiredPrecision (0.001 px) the cold search
// accepts a longer last step: no more evaluations than at 1e-10 px, one a point on most ISDs
// (a step that would leave its pose piece still takes another), within the tolerance of the
// tight search's answer, its achieved precision honest (at most the tolerance).
TEST_P(Projector, FittedFirstGuessAndLooseToleranceTakeOneEvaluation) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const std::vector<GroundPoint> points = groundGrid(m, 60);
  ASSERT_GT(points.size(), 3000u);
  GroundToImageOptions loose;
  loose.tolerancePx = 1.0e-3;
  double worstGuess = 0.0, worstApart = 0.0, worstPrecision = 0.0;
  std::size_t tightEvaluations = 0, looseEvaluations = 0;
  for (const GroundPoint& p : points) {
    worstGuess = std::max(worstGuess, std::abs(line_scan::lineFirstGuess(m.tables(), p.x) - p.line));
    const ImageResult tight = m.groundToImage(p.x[0], p.x[1], p.x[2]);
    const ImageResult r = m.groundToImage(p.x[0], p.x[1], p.x[2], loose);
    ASSERT_EQ(tight.status, PointStatus::ok);
    ASSERT_EQ(r.status, PointStatus::ok);
    worstApart = std::max({worstApart, std::abs(r.line - tight.line),
                           std::abs(r.sample - tight.sample)});
    worstPrecision = std::max(worstPrecision, r.achievedPrecisionPx);
    tightEvaluations += static_cast<std::size_t>(tight.iterations);
    looseEvaluations += static_cast<std::size_t>(r.iterations);
  }
  const double n = static_cast<double>(points.size());
  std::printf("%s: first guess within %.3f lines; at 0.001 px within %.1e px of the 1e-10 px "
              "answer, achieved precision up to %.1e px; evaluations a point %.3f (1e-10 px: "
              "%.3f)\n",
              GetParam().c_str(), worstGuess, worstApart, worstPrecision, looseEvaluations / n,
              tightEvaluations / n);
  EXPECT_LE(worstGuess, 4.0);
  EXPECT_LE(worstPrecision, loose.tolerancePx);
  EXPECT_LE(worstApart, loose.tolerancePx);
  EXPECT_LE(looseEvaluations / n, 1.5);
  EXPECT_LE(looseEvaluations, tightEvaluations);
}

// The cold search's start (LineTable::rootCorrection, measured once per model) is closer to
// the exact root than the table's own root: within the tight acceptance step (1e-4 lines) for
// at least as many points, and where the table is off by more than 1e-3 lines (CTX's 2049
// nodes 8 lines apart, the synthetic orbits) by at most a third as much at worst. The
// curvature the model measures for its acceptance rule (exactCurvature) is what keeps the
// answers from the closer start within the secant's
// (ColdSearchOnTheModelsPoseIsTheExactSecantsRoot: on the synthetic orbits, whose residual
// curves 14 times the projector's bound in parts, a first step of 1e-4 lines left 2.7e-10 px
// with the bound alone).
TEST_P(Projector, CorrectedStartIsCloserToTheRootThanTheTables) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const std::vector<GroundPoint> points = groundGrid(m, 60);
  ASSERT_GT(points.size(), 3000u);
  ASSERT_EQ(m.tables().rootCorrection.size(), m.tables().nodes.size() - 1);
  double worstTable = 0.0, worstStart = 0.0;
  std::size_t tableWithin = 0, startWithin = 0, compared = 0;
  for (const GroundPoint& p : points) {
    double root = 0.0, slope = 0.0;
    if (!line_scan::tableRoot(m.tables(), p.x, root, slope, line_scan::kTableAcceptStep)) {
      continue;
    }
    const ImageResult exact = m.groundToImage(p.x[0], p.x[1], p.x[2]);
    ASSERT_EQ(exact.status, PointStatus::ok);
    // Points whose root is beyond the table are not the start's concern.
    if (exact.line < line_scan::tableFirstLine(m.tables()) ||
        exact.line > line_scan::tableLastLine(m.tables())) {
      continue;
    }
    ++compared;
    const double start = line_scan::exactSearchStart(m.tables(), root);
    worstTable = std::max(worstTable, std::abs(root - exact.line));
    worstStart = std::max(worstStart, std::abs(start - exact.line));
    tableWithin += std::abs(root - exact.line) <= LineScanProjector::kAcceptStepPx;
    startWithin += std::abs(start - exact.line) <= LineScanProjector::kAcceptStepPx;
  }
  std::printf("%s: %zu points; start within %.2e lines of the root (table %.2e), within 1e-4 "
              "for %zu (table %zu); measured curvature %.2e per line (bound %.0e)\n",
              GetParam().c_str(), compared, worstStart, worstTable, startWithin, tableWithin,
              m.exactCurvature(), LineScanProjector::kCurvatureBound);
  ASSERT_GT(compared, 2000u);
  EXPECT_GE(startWithin, tableWithin);
  if (worstTable > 1.0e-3) {
    EXPECT_LE(worstStart, worstTable / 3.0);
  }
  EXPECT_GT(m.exactCurvature(), 0.0);
  EXPECT_GE(projector.exactCurvature(), m.exactCurvature());
}

TEST_P(Projector, PointsBeyondTheTableAreOutsideTheImage) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const LineScanState& st = m.state();
  for (const double line : {-0.5 * st.lines - 40.0, 1.5 * st.lines + 40.0}) {
    const GroundResult g = m.imageToGround(line, 0.5 * st.samples, 0.0);
    ASSERT_EQ(g.status, PointStatus::ok);
    ProjectorCounters counters;
    ProjectorGuess guess;
    guess.line = line < 0 ? 0.0 : st.lines;
    guess.sample = 0.5 * st.samples;
    const ImageResult r = projector.solve(g.xyzM[0], g.xyzM[1], g.xyzM[2], guess, counters);
    EXPECT_EQ(r.status, PointStatus::ok);
    EXPECT_TRUE(r.line < projector.poses().firstLine() || r.line > projector.poses().lastLine())
        << GetParam() << ": " << r.line;
    EXPECT_EQ((r.line < 0), (line < 0));
  }
}

TEST_P(Projector, WarmSolvesNeedAboutOneFastResidual) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanProjector projector(m);
  const std::vector<GroundPoint> points = groundGrid(m, 40);
  using Clock = std::chrono::steady_clock;
  // Warm solves along the grid's rows, and one exact residual a point at its solution.
  ProjectorCounters counters;
  ProjectorGuess chain;
  double sink = 0.0;
  const auto t0 = Clock::now();
  for (int repeat = 0; repeat < 5; ++repeat) {
    for (const GroundPoint& p : points) {
      sink += projector.solve(p.x[0], p.x[1], p.x[2], chain, counters).line;
    }
  }
  const auto t1 = Clock::now();
  for (int repeat = 0; repeat < 5; ++repeat) {
    for (const GroundPoint& p : points) {
      sink += m.lineResidual(p.x[0], p.x[1], p.x[2], 0.5 * m.state().lines).sample;
    }
  }
  const auto t2 = Clock::now();
  const double n = 5.0 * points.size();
  const double fastNs = std::chrono::duration<double, std::nano>(t1 - t0).count() / n;
  const double exactNs = std::chrono::duration<double, std::nano>(t2 - t1).count() / n;
  std::printf("%s: warm solve %.1f ns a point (%.2f fast residuals), one exact residual "
              "%.1f ns (%g)\n",
              GetParam().c_str(), fastNs, counters.evaluations / n, exactNs, sink);
  // One fast residual a point, or little more, along the rows.
  EXPECT_LT(counters.evaluations / n, 1.5);
}

// groundToImageBatch runs the cold search as passes across chunks of points (one Newton
// evaluation a pass, the poses by the pose lanes): on any points, under every SIMD target, it
// gives the scalar face's bits, precisions, statuses and evaluation counts. The points: over
// the image and beyond its edges at -3 to +5 km (groundGrid), beyond the pose table's ends,
// behind the planet, at its centre, NaN and infinite; at the default 1e-10 px, at the
// reference's 0.001 px, with one or two evaluations allowed (the secant takes the rest), and
// with an initial line (the secant alone).
TEST_P(Projector, BatchGivesTheScalarFacesBitsOnAnyPointsUnderEveryTarget) {
  SWATH_REQUIRE_SHARED();
  const LineScanModel m = model();
  const LineScanState& st = m.state();
  std::vector<double> x, y, z;
  auto add = [&](double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
  };
  for (const GroundPoint& p : groundGrid(m, 30)) add(p.x[0], p.x[1], p.x[2]);
  const std::size_t onGrid = x.size();
  ASSERT_GT(onGrid, 500u);
  for (const double line : {-0.6 * st.lines, 1.7 * st.lines}) {
    for (const double sample : {0.1 * st.samples, 0.9 * st.samples}) {
      const GroundResult g = m.imageToGround(line, sample, 0.0);
      if (g.status == PointStatus::ok) add(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
    }
  }
  for (std::size_t i = 0; i < onGrid; i += 97) add(-x[i], -y[i], -z[i]);  // behind the planet
  add(0.0, 0.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  add(nan, y[0], z[0]);
  add(x[1], nan, z[1]);
  add(x[2], y[2], inf);
  // Interleaved with the rest, so that a chunk mixes every kind of point.
  for (std::size_t i = onGrid, j = 3; i < x.size(); ++i, j += 7) {
    std::swap(x[i], x[j]);
    std::swap(y[i], y[j]);
    std::swap(z[i], z[j]);
  }
  std::vector<GroundToImageOptions> options(5);
  options[1].tolerancePx = 1.0e-3;
  options[2].maxIterations = 1;
  options[3].maxIterations = 2;
  options[3].tolerancePx = 1.0e-3;
  options[4].initialLine = 0.5 * st.lines;
  const std::size_t n = x.size();
  std::size_t failures = 0;
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t k = 0; k < options.size(); ++k) {
      SCOPED_TRACE(k);
      const GroundToImageOptions& o = options[k];
      std::vector<double> line(n), sample(n), precision(n);
      std::vector<PointStatus> status(n);
      std::vector<int> iterations(n);
      const BatchSummary summary = m.groundToImageBatch(
          XyzIn{x, y, z}, LineSampleOut{line, sample}, precision, status, iterations, o);
      EXPECT_EQ(summary.total(), n);
      // The summary counts each status and names the first failure (the chunks that converge
      // whole count theirs at once).
      std::size_t firstFailure = BatchSummary::kNoFailure;
      for (std::size_t i = 0; i < n && firstFailure == BatchSummary::kNoFailure; ++i) {
        if (status[i] != PointStatus::ok) firstFailure = i;
      }
      EXPECT_EQ(summary.firstFailureIndex, firstFailure);
      for (int c = 0; c < kPointStatusCount; ++c) {
        EXPECT_EQ(summary.counts[static_cast<std::size_t>(c)],
                  static_cast<std::size_t>(std::count(status.begin(), status.end(),
                                                      static_cast<PointStatus>(c))))
            << c;
      }
      for (std::size_t i = 0; i < n; ++i) {
        const ImageResult one = m.groundToImage(x[i], y[i], z[i], o);
        ASSERT_EQ(std::memcmp(&one.line, &line[i], sizeof(double)), 0) << i;
        ASSERT_EQ(std::memcmp(&one.sample, &sample[i], sizeof(double)), 0) << i;
        ASSERT_EQ(std::memcmp(&one.achievedPrecisionPx, &precision[i], sizeof(double)), 0) << i;
        ASSERT_EQ(one.status, status[i]) << i;
        ASSERT_EQ(one.iterations, iterations[i]) << i;
        if (one.status != PointStatus::ok) ++failures;
      }
    }
  });
  // The NaN and infinite points at least fail, under every target and option.
  EXPECT_GE(failures, 3u * options.size());
}

INSTANTIATE_TEST_SUITE_P(LineScanIsds, Projector,
                         ::testing::Values("ctx_isd.json", "ctxLineScan.json",
                                           "kaguyatc_isd.json", "lrolroc_isd.json",
                                           "toughLroNacLineScan.json", "orbitalLineScan.json",
                                           "flippedOrbitalLineScan.json",
                                           "synthetic_kplo_shadowcam_from_lrolroc_isd.json",
                                           "ctx_transverse"),
                         [](const auto& info) {
                           std::string s = info.param;
                           s = s.substr(0, s.find('.'));
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

}  // namespace
}  // namespace swath
