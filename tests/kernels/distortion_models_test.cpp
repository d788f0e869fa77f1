// Typed tests over the model list: every model in DistortionModels, with the camera of
// distortion_test_cameras.h, must invert itself over its whole detector, have the Jacobian its
// closed form implies, give the same bits in batch and one by one, reject wrong coefficient
// counts and flag non-finite input.
#include "distortion_test_cameras.h"

#include <swath/distortion_batch.h>
#include <swath/distortion_catalog.h>
#include <swath/distortion_models.h>
#include <swath/error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace swath {
namespace {

using distortion::ClosedForm;
using distortion::Jacobian2;
using distortion::Point2;

template <class List>
struct AsGTestTypes;

template <class... Models>
struct AsGTestTypes<ModelList<Models...>> {
  using type = ::testing::Types<Models...>;
};

using AllModels = AsGTestTypes<DistortionModels>::type;

struct ModelName {
  template <class Model>
  static std::string GetName(int) {
    return std::string(Model::kIsdKey);
  }
};

/// n x n points over [-r, r]^2, corners included.
std::vector<Point2<double>> grid(double r, int n) {
  std::vector<Point2<double>> out;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      out.push_back({-r + 2.0 * r * i / (n - 1), -r + 2.0 * r * j / (n - 1)});
    }
  }
  return out;
}

template <class Model>
class DistortionModelTest : public ::testing::Test {
 protected:
  DistortionModel model_ = test::cameraModel<Model>();
  double r_ = test::Camera<Model>::kHalfExtentMm;
};

TYPED_TEST_SUITE(DistortionModelTest, AllModels, ModelName);

TYPED_TEST(DistortionModelTest, CatalogEntryComesFromTheModel) {
  const DistortionInfo& info = distortionInfo(TypeParam::kType);
  EXPECT_EQ(info.isdKey, TypeParam::kIsdKey);
  EXPECT_EQ(info.displayName, TypeParam::kDisplayName);
  EXPECT_EQ(info.minCoefficients, TypeParam::kMinCoefficients);
  EXPECT_EQ(info.maxCoefficients, TypeParam::kMaxCoefficients);
  EXPECT_EQ(distortionTypeFromIsdKey(TypeParam::kIsdKey), TypeParam::kType);
}

// apply(remove(d)) = d and remove(apply(u)) = u to 1e-10 mm over a 41 x 41 grid out to the
// detector corners, every point `ok`, at the reference's default tolerances (1e-6 mm).
TYPED_TEST(DistortionModelTest, InverseUndoesForwardOverTheDetector) {
  const SolveOptions options;  // precision and tolerance 1e-6 mm
  double worst = 0.0;
  for (const auto& p : grid(this->r_, 41)) {
    const DistortionPoint u = removeDistortionPoint(this->model_, p.x, p.y, options);
    ASSERT_EQ(u.status, PointStatus::ok) << "remove at " << p.x << ", " << p.y;
    const DistortionPoint d = applyDistortionPoint(this->model_, u.x, u.y, options);
    ASSERT_EQ(d.status, PointStatus::ok) << "apply at " << u.x << ", " << u.y;
    worst = std::max({worst, std::abs(d.x - p.x), std::abs(d.y - p.y)});

    const DistortionPoint d2 = applyDistortionPoint(this->model_, p.x, p.y, options);
    ASSERT_EQ(d2.status, PointStatus::ok) << "apply at " << p.x << ", " << p.y;
    const DistortionPoint u2 = removeDistortionPoint(this->model_, d2.x, d2.y, options);
    ASSERT_EQ(u2.status, PointStatus::ok) << "remove at " << d2.x << ", " << d2.y;
    worst = std::max({worst, std::abs(u2.x - p.x), std::abs(u2.y - p.y)});
  }
  EXPECT_LE(worst, 1e-10);
  std::ostringstream text;
  text << std::scientific << worst;
  this->RecordProperty("worst_roundtrip_mm", text.str());
}

/// The share of the detector's points whose iterative direction stops after one Newton step.
/// RADTAN's test camera is strongly distorted (9 % radially at its corners, where the
/// fixed-point start of newton_solver.h contracts by only about 0.27 a step): 10 % there.
/// TRANSVERSE's fitted start (fitted_inverse_2d.h) covers MDIS's whole detector: every point.
template <class M>
constexpr double kOneStepShare = std::is_same_v<M, distortion::RadTan>       ? 0.10
                                 : std::is_same_v<M, distortion::Transverse> ? 1.0
                                                                             : 0.95;

/// The most Newton steps a point of the detector takes.
template <class M>
constexpr int kMostSteps = std::is_same_v<M, distortion::RadTan>       ? 3
                           : std::is_same_v<M, distortion::Transverse> ? 1
                                                                       : 2;

// The iterative direction starts where points converge at once (issue 12: a closed-form
// approximate inverse as the start): over the detector at the default tolerances, every point
// stops after at most three Newton steps (two but for RADTAN), most after one.
TYPED_TEST(DistortionModelTest, IterativeDirectionConvergesInOneOrTwoSteps) {
  using M = TypeParam;
  const bool removeIterates = M::kClosedForm == ClosedForm::apply;
  int points = 0, oneStep = 0, worst = 0;
  for (const auto& p : grid(this->r_, 41)) {
    const DistortionPoint s = removeIterates ? removeDistortionPoint(this->model_, p.x, p.y)
                                             : applyDistortionPoint(this->model_, p.x, p.y);
    ASSERT_EQ(s.status, PointStatus::ok) << p.x << ", " << p.y;
    ++points;
    oneStep += s.iterations <= 1 ? 1 : 0;
    worst = std::max(worst, s.iterations);
  }
  EXPECT_LE(worst, kMostSteps<M>);
  EXPECT_GE(oneStep, kOneStepShare<M> * points) << oneStep << " of " << points << " in one step";
  this->RecordProperty("one_step_fraction", std::to_string(double(oneStep) / points));
  this->RecordProperty("worst_iterations", std::to_string(worst));
}

// The same with the reference's "tight" arguments (1e-12 mm).
TYPED_TEST(DistortionModelTest, InverseUndoesForwardAtTightTolerance) {
  SolveOptions options;
  options.precision = 1e-12;
  options.tolerance = 1e-12;
  for (const auto& p : grid(this->r_, 21)) {
    const DistortionPoint d = applyDistortionPoint(this->model_, p.x, p.y, options);
    ASSERT_EQ(d.status, PointStatus::ok) << p.x << ", " << p.y;
    const DistortionPoint u = removeDistortionPoint(this->model_, d.x, d.y, options);
    ASSERT_EQ(u.status, PointStatus::ok) << d.x << ", " << d.y;
    EXPECT_NEAR(u.x, p.x, 1e-11);
    EXPECT_NEAR(u.y, p.y, 1e-11);
  }
}

// The analytic Jacobian of the closed form against central differences (40 x 40: the grid
// misses the origin, where KAGUYALISM's a1 r term is a cone).
TYPED_TEST(DistortionModelTest, JacobianMatchesCentralDifferences) {
  using M = TypeParam;
  const auto& params = std::get<BoundDistortion<M>>(this->model_.bound()).params;
  auto map = [&](double x, double y) {
    if constexpr (M::kClosedForm == ClosedForm::remove) {
      return M::undistort(params, x, y);
    } else {
      return M::distort(params, x, y);
    }
  };
  auto jac = [&](double x, double y) {
    if constexpr (M::kClosedForm == ClosedForm::remove) {
      return M::undistortJacobian(params, x, y);
    } else {
      return M::distortJacobian(params, x, y);
    }
  };
  const double h = 1e-5 * (1.0 + this->r_);
  for (const auto& p : grid(this->r_, 40)) {
    const Jacobian2<double> j = jac(p.x, p.y);
    const auto xp = map(p.x + h, p.y), xm = map(p.x - h, p.y);
    const auto yp = map(p.x, p.y + h), ym = map(p.x, p.y - h);
    const double tol = 1e-7;
    EXPECT_NEAR(j.xx, (xp.x - xm.x) / (2 * h), tol) << p.x << ", " << p.y;
    EXPECT_NEAR(j.yx, (xp.y - xm.y) / (2 * h), tol) << p.x << ", " << p.y;
    EXPECT_NEAR(j.xy, (yp.x - ym.x) / (2 * h), tol) << p.x << ", " << p.y;
    EXPECT_NEAR(j.yy, (yp.y - ym.y) / (2 * h), tol) << p.x << ", " << p.y;
  }
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Batch equals one by one, bit for bit, for points inside, outside, far away, non-finite, and
// a batch length that is not a multiple of the lane count; in place too.
TYPED_TEST(DistortionModelTest, BatchEqualsScalarBitForBit) {
  std::vector<double> x, y;
  for (const auto& p : grid(this->r_, 23)) {
    x.push_back(p.x);
    y.push_back(p.y);
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> wide(-6.0 * this->r_, 6.0 * this->r_);
  for (int i = 0; i < 301; ++i) {
    x.push_back(wide(rng));
    y.push_back(wide(rng));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  x.insert(x.end(), {0.0, 1e-12, nan, 1.0, inf, 1e6});
  y.insert(y.end(), {0.0, -1e-12, 1.0, nan, 0.0, 1e6});
  const std::size_t n = x.size();
  ASSERT_NE(n % 8, 0u);

  for (const bool remove : {true, false}) {
    std::vector<double> ox(n), oy(n);
    std::vector<PointStatus> st(n);
    const BatchSummary summary =
        remove ? removeDistortionBatch(this->model_, XyIn{x, y}, XyOut{ox, oy}, st)
               : applyDistortionBatch(this->model_, XyIn{x, y}, XyOut{ox, oy}, st);
    EXPECT_EQ(summary.total(), n);
    std::size_t firstFailure = BatchSummary::kNoFailure;
    std::array<std::size_t, kPointStatusCount> counts{};
    for (std::size_t i = 0; i < n; ++i) {
      const DistortionPoint p = remove ? removeDistortionPoint(this->model_, x[i], y[i])
                                       : applyDistortionPoint(this->model_, x[i], y[i]);
      ASSERT_EQ(st[i], p.status) << i;
      ASSERT_TRUE(sameBits(ox[i], p.x)) << i << ": " << ox[i] << " vs " << p.x;
      ASSERT_TRUE(sameBits(oy[i], p.y)) << i << ": " << oy[i] << " vs " << p.y;
      ++counts[static_cast<std::size_t>(p.status)];
      if (p.status != PointStatus::ok && firstFailure == BatchSummary::kNoFailure) {
        firstFailure = i;
      }
    }
    EXPECT_EQ(summary.counts, counts);
    EXPECT_EQ(summary.firstFailureIndex, firstFailure);
    EXPECT_GE(summary.count(PointStatus::invalidInput), 3u);

    std::vector<double> ix = x, iy = y;
    std::vector<PointStatus> ist(n);
    const XyOut inPlace{ix, iy};
    if (remove) {
      removeDistortionBatch(this->model_, inPlace, inPlace, ist);
    } else {
      applyDistortionBatch(this->model_, inPlace, inPlace, ist);
    }
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(sameBits(ix[i], ox[i]) && sameBits(iy[i], oy[i])) << "in place, " << i;
    }
  }
}

TYPED_TEST(DistortionModelTest, NonFiniteInputIsInvalidAndNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [x, y] : {std::pair{nan, 1.0}, std::pair{1.0, nan}, std::pair{inf, 0.0},
                             std::pair{0.0, -inf}}) {
    for (const DistortionPoint& p : {removeDistortionPoint(this->model_, x, y),
                                     applyDistortionPoint(this->model_, x, y)}) {
      EXPECT_EQ(p.status, PointStatus::invalidInput);
      EXPECT_TRUE(std::isnan(p.x));
      EXPECT_TRUE(std::isnan(p.y));
    }
  }
}

// One too few and one too many coefficients: Error naming the model and the count expected.
TYPED_TEST(DistortionModelTest, WrongCoefficientCountThrows) {
  using M = TypeParam;
  for (const std::size_t n : {M::kMinCoefficients - 1, M::kMaxCoefficients + 1}) {
    const std::vector<double> c(n, 0.0);
    try {
      DistortionModel(M::kType, c, 100.0, "here");
      ADD_FAILURE() << n << " coefficients accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.getError(), Error::INDEX_OUT_OF_RANGE);
      EXPECT_EQ(e.getMessage(), std::string(M::kCountMessage) + std::to_string(n));
      EXPECT_NE(e.getMessage().find(M::kDisplayName), std::string::npos);
    }
    EXPECT_FALSE(distortionCoefficientCountValid(M::kType, n));
  }
  EXPECT_TRUE(distortionCoefficientCountValid(M::kType, test::Camera<M>::coeffs().size()));
}

TYPED_TEST(DistortionModelTest, BatchRejectsMismatchedViews) {
  std::vector<double> x(5), y(4), ox(5), oy(5);
  std::vector<PointStatus> st(5);
  EXPECT_THROW(removeDistortionBatch(this->model_, XyIn{x, y}, XyOut{ox, oy}, st), Error);
  y.resize(5);
  std::vector<PointStatus> shortStatus(3);
  EXPECT_THROW(applyDistortionBatch(this->model_, XyIn{x, y}, XyOut{ox, oy}, shortStatus),
               Error);
  const auto empty = applyDistortionBatch(this->model_, XyIn{}, XyOut{}, {});
  EXPECT_EQ(empty.total(), 0u);
  EXPECT_TRUE(empty.allOk());
}

}  // namespace
}  // namespace swath
