// Kantorovich's proof of a short Newton step (newton_solver.h, NewtonBound), as TRANSVERSE's
// removal uses it: the bound is a true Lipschitz constant of the Jacobian, and at the frame
// camera's 1e-10 mm the removal stops after its first step, within 1e-10 mm of the root.
#include "distortion_test_cameras.h"

#include <swath/distortion/transverse.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace swath::distortion {
namespace {

Transverse::Params mdis() {
  return Transverse::params(test::Camera<Transverse>::coeffs(),
                            test::Camera<Transverse>::kFocalLengthMm);
}

double rowNorm(const Jacobian2<double>& a) {
  return std::max(std::abs(a.xx) + std::abs(a.xy), std::abs(a.yx) + std::abs(a.yy));
}

TEST(NewtonBound, TransverseLipschitzHoldsOverItsSquare) {
  // MDIS's cubic and a made-up one with every term, each over random pairs in the square.
  Transverse::Params full{};
  for (std::size_t i = 0; i < 10; ++i) {
    full.cx[i] = (i == 1 ? 1.0 : 0.0) + 1e-4 * std::cos(1.0 + i);
    full.cy[i] = (i == 2 ? 1.0 : 0.0) + 1e-4 * std::sin(2.0 + i);
  }
  full.newton = Transverse::newtonBound(full);
  for (const Transverse::Params& p : {mdis(), full}) {
    const double r = p.newton.reach;
    ASSERT_GT(r, 100.0);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> in(-r, r);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double px = in(random), py = in(random), qx = in(random), qy = in(random);
      const Jacobian2<double> a = Transverse::hornerJacobian(p, px, py);
      const Jacobian2<double> b = Transverse::hornerJacobian(p, qx, qy);
      const Jacobian2<double> d{a.xx - b.xx, a.xy - b.xy, a.yx - b.yx, a.yy - b.yy};
      worst = std::max(worst, rowNorm(d) / std::max(std::abs(px - qx), std::abs(py - qy)));
    }
    EXPECT_LE(worst, p.newton.lipschitz * (1.0 + 1e-9));
    // Not a loose bound either: within a factor 4 of what the samples reach.
    EXPECT_GE(worst, 0.25 * p.newton.lipschitz);
  }
}

TEST(NewtonBound, OneStepAtATenthOfANanometreOverMdisDetector) {
  const Transverse::Params bounded = mdis();
  Transverse::Params unbounded = bounded;
  unbounded.newton = NewtonBound{};
  SolveOptions frame;
  frame.precision = 1e-10;
  SolveOptions exact;
  exact.precision = 1e-15;
  const double half = test::Camera<Transverse>::kHalfExtentMm;
  int points = 0, stepsWith = 0, stepsWithout = 0;
  for (double x = -half; x <= half; x += half / 17.0) {
    for (double y = -half; y <= half; y += half / 19.0) {
      const Solution<double> a = Transverse::undistortLanes<double>(bounded, x, y, frame);
      const Solution<double> b = Transverse::undistortLanes<double>(unbounded, x, y, frame);
      const Solution<double> e = Transverse::undistortLanes<double>(unbounded, x, y, exact);
      ASSERT_EQ(a.status, static_cast<double>(PointStatus::ok)) << x << ", " << y;
      EXPECT_NEAR(a.x, e.x, 1e-10) << x << ", " << y;
      EXPECT_NEAR(a.y, e.y, 1e-10) << x << ", " << y;
      EXPECT_LE(a.iterations, b.iterations) << x << ", " << y;
      ++points;
      stepsWith += static_cast<int>(a.iterations);
      stepsWithout += static_cast<int>(b.iterations);
    }
  }
  EXPECT_EQ(stepsWith, points);  // one Newton step each
  EXPECT_GT(stepsWithout, points + points / 2);  // where, without, most took two
}

TEST(NewtonBound, NoProofOutsideTheSquare) {
  // One Newton step allowed: at the detector's corner it is proved (ok) while the square
  // holds the step's ball, and not when the square is narrowed to 1 mm (the same step, not
  // short enough by itself: notConverged).
  const Transverse::Params p = mdis();
  SolveOptions frame;
  frame.precision = 1e-10;
  frame.maxIterations = 1;
  const double corner = test::Camera<Transverse>::kHalfExtentMm;
  Transverse::Params narrow = p;
  narrow.newton.reach = 1.0;  // the square no longer holds the corner's ball
  const Solution<double> inside = Transverse::undistortLanes<double>(p, corner, corner, frame);
  const Solution<double> outside =
      Transverse::undistortLanes<double>(narrow, corner, corner, frame);
  EXPECT_EQ(inside.status, static_cast<double>(PointStatus::ok));
  EXPECT_EQ(outside.status, static_cast<double>(PointStatus::notConverged));
}

}  // namespace
}  // namespace swath::distortion
