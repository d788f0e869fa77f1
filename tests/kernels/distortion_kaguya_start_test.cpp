// KAGUYALISM apply starts from its closed-form approximate inverse (kaguya_lism.h,
// distortStart): close enough to the root that Newton stops after one step, used only where
// the model says it holds, and the generic start beyond.
#include "distortion_test_cameras.h"
#include "simd_targets.h"

#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace swath {
namespace {

using distortion::KaguyaLism;

const KaguyaLism::Params& paramsOf(const DistortionModel& model) {
  return std::get<BoundDistortion<KaguyaLism>>(model.bound()).params;
}

/// The start's largest distance (max norm) from the exact apply (1e-13 mm) over an n x n grid
/// of undistorted points in [-r, r]^2; every point must be covered by the start.
double worstStartError(const DistortionModel& model, double r, int n) {
  SolveOptions exact;
  exact.precision = 1e-13;
  exact.tolerance = 1e-12;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double ux = -r + 2.0 * r * i / (n - 1);
      const double uy = -r + 2.0 * r * j / (n - 1);
      double x = 0.0;
      double y = 0.0;
      EXPECT_TRUE(KaguyaLism::distortStart(paramsOf(model), ux, uy, x, y)) << ux << ", " << uy;
      const DistortionPoint d = applyDistortionPoint(model, ux, uy, exact);
      EXPECT_EQ(d.status, PointStatus::ok) << ux << ", " << uy;
      worst = std::max({worst, std::abs(x - d.x), std::abs(y - d.y)});
    }
  }
  return worst;
}

TEST(KaguyaLismStart, IsWithinATenthOfANanometreOnTheDetector) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  const double worst = worstStartError(model, test::Camera<KaguyaLism>::kHalfExtentMm, 61);
  EXPECT_LE(worst, 1e-10);
  RecordProperty("worst_start_error_mm", std::to_string(worst));
}

// The bench's square (distortion_bench_sets.cpp) reaches 31.2 mm from the start's centre at
// its corners.
TEST(KaguyaLismStart, IsWithin1e8MmOverTheBenchSquare) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  const double worst = worstStartError(model, 22.0, 61);
  EXPECT_LE(worst, 1e-8);
  RecordProperty("worst_start_error_mm", std::to_string(worst));
}

// startRadiusMm is where kappa first reaches kStartSlope: below it on radii inside, at it on
// the edge.
TEST(KaguyaLismStart, RadiusIsWhereTheSlopeBoundIsFirstReached) {
  const KaguyaLism::Params p = paramsOf(test::cameraModel<KaguyaLism>());
  ASSERT_GT(p.startRadiusMm, 31.2);
  for (int k = 0; k <= 1000; ++k) {
    const double r = p.startRadiusMm * k / 1000.0;
    EXPECT_LE(KaguyaLism::startSlope(p, r), KaguyaLism::kStartSlope) << r;
  }
  EXPECT_GT(KaguyaLism::startSlope(p, p.startRadiusMm * (1.0 + 1e-5)), KaguyaLism::kStartSlope);

  // Coefficients whose slope already exceeds the bound at the centre: no start at all.
  std::vector<double> steep = test::Camera<KaguyaLism>::coeffs();
  steep[2] = 0.05;  // a1
  const DistortionModel steepModel(KAGUYALISM, steep, 72.45);
  EXPECT_EQ(paramsOf(steepModel).startRadiusMm, 0.0);
}

// Beyond the start's radius points take the generic start: still ok and exact there, and a
// batch that mixes both kinds in one vector gives the one-point face's bits.
TEST(KaguyaLismStart, PointsBeyondItTakeTheGenericStart) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  const double edge = paramsOf(model).startRadiusMm;
  std::vector<double> ux, uy;
  for (int k = 0; k < 64; ++k) {
    const double radius = (k % 2 == 0 ? 0.5 : 1.05 + 0.01 * k) * edge;
    const double angle = 0.7 * k;
    ux.push_back(radius * std::cos(angle));
    uy.push_back(radius * std::sin(angle));
  }
  std::vector<double> dx(ux.size()), dy(ux.size());
  std::vector<PointStatus> status(ux.size());
  applyDistortionBatch(model, XyIn{ux, uy}, XyOut{dx, dy}, status);
  for (std::size_t i = 0; i < ux.size(); ++i) {
    double x = 0.0;
    double y = 0.0;
    EXPECT_EQ(KaguyaLism::distortStart(paramsOf(model), ux[i], uy[i], x, y), i % 2 == 0) << i;
    const DistortionPoint one = applyDistortionPoint(model, ux[i], uy[i]);
    ASSERT_EQ(one.status, PointStatus::ok) << ux[i] << ", " << uy[i];
    EXPECT_EQ(status[i], one.status);
    EXPECT_EQ(dx[i], one.x);
    EXPECT_EQ(dy[i], one.y);
    const DistortionPoint back = removeDistortionPoint(model, one.x, one.y);
    EXPECT_NEAR(back.x, ux[i], 1e-9);
    EXPECT_NEAR(back.y, uy[i], 1e-9);
  }
}

/// Points on a square grid of [-r, r]^2 inside the start's radius.
std::vector<std::pair<double, double>> startGrid(const DistortionModel& model, double r, int n) {
  const KaguyaLism::Params& p = paramsOf(model);
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double ux = -r + 2.0 * r * i / (n - 1);
      const double uy = -r + 2.0 * r * j / (n - 1);
      if (std::hypot(ux - (p.a0 + p.bx), uy - (p.b0 + p.by)) < p.startRadiusMm) {
        points.emplace_back(ux, uy);
      }
    }
  }
  return points;
}

// At the default precision the start's own Newton step proves r1 over the whole bench square
// (Kantorovich's bound, provenAtStart): no further step, and within the precision.
TEST(KaguyaLismStart, ItsNewtonStepProvesTheBenchSquareAtTheDefaultPrecision) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  SolveOptions exact;
  exact.precision = 1e-13;
  exact.tolerance = 1e-12;
  double worst = 0.0;
  for (const auto& [ux, uy] : startGrid(model, 22.0, 61)) {
    const DistortionPoint d = applyDistortionPoint(model, ux, uy);
    ASSERT_EQ(d.status, PointStatus::ok) << ux << ", " << uy;
    EXPECT_EQ(d.iterations, 0) << ux << ", " << uy;
    const DistortionPoint e = applyDistortionPoint(model, ux, uy, exact);
    worst = std::max({worst, std::abs(d.x - e.x), std::abs(d.y - e.y)});
  }
  EXPECT_LE(worst, 1e-8);
  RecordProperty("worst_error_mm", std::to_string(worst));
}

// What the proof promises, at every precision: a point that takes no step after r1 has r1
// within the precision of the root, so d = w - r B(r) within kappa <= kStartSlope times
// that (max norm, plus rounding); tighter precisions prove fewer points, and the others step
// on as before.
TEST(KaguyaLismStart, ProvedRadiiAreWithinThePrecision) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  SolveOptions exact;
  exact.precision = 1e-13;
  exact.tolerance = 1e-12;
  const auto points = startGrid(model, 34.0, 81);
  int provedAtDefault = 0;
  int provedAtTightest = 0;
  for (const double precision : {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
    SolveOptions options;
    options.precision = precision;
    int proved = 0;
    for (const auto& [ux, uy] : points) {
      const DistortionPoint d = applyDistortionPoint(model, ux, uy, options);
      ASSERT_EQ(d.status, PointStatus::ok) << ux << ", " << uy << " at " << precision;
      if (d.iterations != 0) continue;
      ++proved;
      const DistortionPoint e = applyDistortionPoint(model, ux, uy, exact);
      EXPECT_LE(std::max(std::abs(d.x - e.x), std::abs(d.y - e.y)),
                KaguyaLism::kStartSlope * precision + 1e-13)
          << ux << ", " << uy << " at " << precision;
    }
    if (precision == 1e-6) provedAtDefault = proved;
    if (precision == 1e-12) provedAtTightest = proved;
  }
  EXPECT_GE(provedAtDefault, static_cast<int>(0.99 * points.size()));
  EXPECT_LT(provedAtTightest, provedAtDefault);
}

// A precision at which lanes of one vector split between proved and stepping: the batch
// still gives the one-point face's bits and statuses under every target.
TEST(KaguyaLismStart, BatchAcrossProvedAndSteppingLanesGivesTheScalarBits) {
  const DistortionModel model = test::cameraModel<KaguyaLism>();
  std::vector<double> ux, uy;
  for (const auto& [x, y] : startGrid(model, 34.0, 41)) {
    ux.push_back(x);
    uy.push_back(y);
  }
  SolveOptions split;
  split.precision = 1e-10;
  int proved = 0;
  for (std::size_t i = 0; i < ux.size(); ++i) {
    proved += applyDistortionPoint(model, ux[i], uy[i], split).iterations == 0 ? 1 : 0;
  }
  ASSERT_GT(proved, 0);
  ASSERT_LT(proved, static_cast<int>(ux.size()));
  test::forEachSimdTarget([&](const std::string& target) {
    std::vector<double> dx(ux.size()), dy(ux.size());
    std::vector<PointStatus> status(ux.size());
    applyDistortionBatch(model, XyIn{ux, uy}, XyOut{dx, dy}, status, split);
    for (std::size_t i = 0; i < ux.size(); ++i) {
      const DistortionPoint one = applyDistortionPoint(model, ux[i], uy[i], split);
      ASSERT_EQ(status[i], one.status) << target << ", point " << i;
      ASSERT_EQ(std::memcmp(&dx[i], &one.x, sizeof one.x), 0) << target << ", point " << i;
      ASSERT_EQ(std::memcmp(&dy[i], &one.y, sizeof one.y), 0) << target << ", point " << i;
    }
  });
}

}  // namespace
}  // namespace swath
