// The 2-D Newton directions (TRANSVERSE and RADTAN remove, LUNARORBITER apply) start from an
// approximate inverse fitted once per model (fitted_inverse_2d.h): within a hundredth of the
// default precision of the exact inverse over its square, so that a point there stops after
// one Newton step; points beyond it take the generic start, and the batch still gives the
// one-point face's bits and statuses under every SIMD target.
#include "distortion_batch_bits.h"
#include "distortion_test_cameras.h"

#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace swath {
namespace {

using distortion::FitLimits;
using distortion::LunarOrbiter;
using distortion::RadTan;
using distortion::Transverse;

template <class M>
const auto& fitOf(const DistortionModel& model) {
  return std::get<BoundDistortion<M>>(model.bound()).params.inverse;
}

/// The direction the fit starts: remove for TRANSVERSE and RADTAN, apply for LUNARORBITER.
template <class M>
DistortionPoint solve(const DistortionModel& model, double x, double y,
                      const SolveOptions& options = {}) {
  if constexpr (M::kClosedForm == distortion::ClosedForm::apply) {
    return removeDistortionPoint(model, x, y, options);
  } else {
    return applyDistortionPoint(model, x, y, options);
  }
}

template <class M>
class FittedStartTest : public ::testing::Test {
 protected:
  DistortionModel model_ = test::cameraModel<M>();
  const auto& fit() const { return fitOf<M>(model_); }
  /// n x n points of the fitted square scaled by `scale` about its centre.
  std::vector<std::pair<double, double>> square(double scale, int n) const {
    std::vector<std::pair<double, double>> out;
    const double h = scale * fit().halfWidth;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        out.emplace_back(fit().centerX - h + 2.0 * h * i / (n - 1),
                         fit().centerY - h + 2.0 * h * j / (n - 1));
      }
    }
    return out;
  }
};

using FittedModels = ::testing::Types<Transverse, LunarOrbiter, RadTan>;
struct FittedName {
  template <class M>
  static std::string GetName(int) {
    return std::string(M::kIsdKey);
  }
};
TYPED_TEST_SUITE(FittedStartTest, FittedModels, FittedName);

// Within kFitError of the exact inverse (1e-13 mm) on a grid three times as dense as the
// fit's own check, and on random points of its square.
TYPED_TEST(FittedStartTest, IsWithinAHundredthOfThePrecisionOverItsSquare) {
  using M = TypeParam;
  ASSERT_TRUE(this->fit().fitted);
  SolveOptions exact;
  exact.precision = 1e-13;
  exact.tolerance = 1e-12;
  auto points = this->square(1.0, 73);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    points.emplace_back(this->fit().centerX + this->fit().halfWidth * u(rng),
                        this->fit().centerY + this->fit().halfWidth * u(rng));
  }
  double worst = 0.0;
  for (const auto& [tx, ty] : points) {
    double x = 0.0;
    double y = 0.0;
    ASSERT_TRUE(this->fit().start(tx, ty, x, y)) << tx << ", " << ty;
    const DistortionPoint p = solve<M>(this->model_, tx, ty, exact);
    ASSERT_EQ(p.status, PointStatus::ok) << tx << ", " << ty;
    worst = std::max({worst, std::abs(x - p.x), std::abs(y - p.y)});
  }
  EXPECT_LE(worst, FitLimits::kFitError);
  std::ostringstream text;
  text << std::scientific << worst;
  this->RecordProperty("half_width_mm", std::to_string(this->fit().halfWidth));
  this->RecordProperty("worst_start_error_mm", text.str());
}

// Inside the square every point stops after the one Newton step that proves convergence;
// just beyond it the start is the generic one (not covered).
TYPED_TEST(FittedStartTest, PointsInsideTakeOneNewtonStepAndBeyondItTheGenericStart) {
  using M = TypeParam;
  for (const auto& [tx, ty] : this->square(1.0, 41)) {
    const DistortionPoint p = solve<M>(this->model_, tx, ty);
    ASSERT_EQ(p.status, PointStatus::ok) << tx << ", " << ty;
    EXPECT_EQ(p.iterations, 1) << tx << ", " << ty;
  }
  int covered = 0;
  const auto ring = this->square(1.001, 41);
  for (const auto& [tx, ty] : ring) {
    double x = 0.0;
    double y = 0.0;
    covered += this->fit().start(tx, ty, x, y) ? 1 : 0;
  }
  EXPECT_EQ(covered, (39 * 39)) << "only the inner points of the 1.001 grid are inside";
}

// The batch against the one-point face, bit for bit, statuses too, for points inside and
// outside the fitted square in one batch (the square's edge runs through the vectors), at the
// default tolerances, the tight ones and capped at one and two Newton steps (where the two
// starts would show as different steps), under every SIMD target.
TYPED_TEST(FittedStartTest, BatchAcrossTheSquaresEdgeGivesTheScalarBits) {
  using M = TypeParam;
  std::vector<double> x, y;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  for (int i = 0; i < 1001; ++i) {
    x.push_back(this->fit().centerX + this->fit().halfWidth * u(rng));
    y.push_back(this->fit().centerY + this->fit().halfWidth * u(rng));
  }
  test::expectBatchGivesTheOnePointBits(
      this->model_, M::kClosedForm == distortion::ClosedForm::apply, x, y);
}

// MESSENGER MDIS's detector lies inside TRANSVERSE's fitted square: one step everywhere.
TEST(FittedStart, CoversMdisDetector) {
  const DistortionModel model = test::cameraModel<Transverse>();
  const auto& fit = fitOf<Transverse>(model);
  EXPECT_GE(fit.halfWidth - std::max(std::abs(fit.centerX), std::abs(fit.centerY)),
            test::Camera<Transverse>::kHalfExtentMm);
}

// A map singular at its centre (simpleFramerISD's TRANSVERSE, cx = cy = m_1) has no inverse to
// fit: remove keeps its guess, the input, with status singular (QUIRKS D8).
TEST(FittedStart, SingularMapIsNotFittedAndReturnsItsInput) {
  std::vector<double> c(20, 0.0);
  c[1] = 1.0;
  c[11] = 1.0;
  const DistortionModel model(TRANSVERSE, c, 50.0);
  EXPECT_FALSE(fitOf<Transverse>(model).fitted);
  const DistortionPoint p = removeDistortionPoint(model, 0.3, -0.2);
  EXPECT_EQ(p.status, PointStatus::singular);
  EXPECT_EQ(p.x, 0.3);
  EXPECT_EQ(p.y, -0.2);
}

// RADTAN without tangential terms and k3 is removed by the radial inverse: nothing to fit.
TEST(FittedStart, RadialRadtanFitsNothing) {
  const DistortionModel model(RADTAN, std::vector<double>{8.4e-06, 0.0, 0.0, 0.0, 0.0}, 150.07);
  EXPECT_FALSE(fitOf<RadTan>(model).fitted);
}

}  // namespace
}  // namespace swath
