#include <gtest/gtest.h>
#include <swath/brent_root.h>
#include <swath/utilities.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::num;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kUlp = std::numeric_limits<double>::epsilon();

// The reference's test functions, re-created from their formulas (utilities.json
// inputs.function), with the true root of each where it has one.
struct TestFunction {
  std::string formula;
  std::function<double(double)> f;
  std::vector<double> roots;  // empty: none (no sign change, or a pole)
};

const std::map<int, TestFunction>& testFunctions() {
  static const std::map<int, TestFunction> functions = {
      {0,
       {"x^3 - 2*x - 5", [](double x) { return x * x * x - 2 * x - 5; },
        {2.0945514815423265}}},
      {1, {"cos(x) - x", [](double x) { return std::cos(x) - x; }, {0.7390851332151607}}},
      {2, {"exp(x) - 2", [](double x) { return std::exp(x) - 2; }, {std::numbers::ln2}}},
      {3,
       {"x^2 - 2", [](double x) { return x * x - 2; },
        {-std::numbers::sqrt2, std::numbers::sqrt2}}},
      {4,
       {"(x-1)^3  (triple root)", [](double x) { return (x - 1) * (x - 1) * (x - 1); },
        {1.0}}},
      {5, {"tanh(10*(x-0.3))", [](double x) { return std::tanh(10 * (x - 0.3)); }, {0.3}}},
      {6, {"x", [](double x) { return x; }, {0.0}}},
      {7, {"sin(x)", [](double x) { return std::sin(x); }, {std::numbers::pi}}},
      {8, {"x^2 + 1  (no sign change)", [](double x) { return x * x + 1; }, {}}},
      {9, {"x - 1", [](double x) { return x - 1; }, {1.0}}},
      {10,
       {"step: x > 0.5 ? 1 : -1  (discontinuous)", [](double x) { return x > 0.5 ? 1.0 : -1.0; },
        {0.5}}},
      {11,
       {"1/(x-0.5)  (sign change through a pole)", [](double x) { return 1 / (x - 0.5); }, {}}},
      {12,
       {"atan(x - 0.1234567)", [](double x) { return std::atan(x - 0.1234567); },
        {0.1234567}}},
      {13,
       {"x^5 - x - 1", [](double x) { return std::pow(x, 5) - x - 1; },
        {1.1673039782614187}}},
      {14, {"log(x) + x", [](double x) { return std::log(x) + x; }, {0.5671432904097838}}},
  };
  return functions;
}

// swath's stopping rule (QUIRKS U7), checked from outside: |f(r)| < epsilon, or a sign change
// of f within the final bracket width (epsilon plus the resolution of doubles) of r.
::testing::AssertionResult meetsStoppingRule(const std::function<double(double)>& f, double r,
                                             double epsilon) {
  const double fr = f(r);
  if (fr == 0.0 || std::abs(fr) < epsilon) return ::testing::AssertionSuccess();
  const double width = epsilon + 4.0 * kUlp * std::abs(r) + std::numeric_limits<double>::min();
  const double left = f(r - width);
  const double right = f(r + width);
  if ((left <= 0.0) != (right <= 0.0)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "f(" << r << ") = " << fr << ", no sign change within "
                                       << width;
}

TEST(BrentRoot, ReferenceCases) {
  SWATH_REQUIRE_SHARED();
  const auto& cases = test::reference("utilities.json")["functions"]["brentRoot"]["cases"];
  int compared = 0;
  int comparedWithReference = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE("case " + std::to_string(c["id"].get<int>()));
    const auto& in = c["inputs"];
    const TestFunction& tf = testFunctions().at(in["function"]["id"].get<int>());
    ASSERT_EQ(tf.formula, in["function"]["formula"].get<std::string>());
    const double lower = num(in["lowerBound"]);
    const double upper = num(in["upperBound"]);
    const double epsilon = num(in["epsilon"]);
    ++compared;
    if (c.contains("error")) {
      try {
        brentRoot(lower, upper, tf.f, epsilon);
        ADD_FAILURE() << "expected std::invalid_argument";
      } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), c["error"]["message"].get<std::string>());
      }
      continue;
    }
    const double r = brentRoot(lower, upper, tf.f, epsilon);
    EXPECT_TRUE(meetsStoppingRule(tf.f, r, epsilon));
    EXPECT_GE(r, std::min(lower, upper));
    EXPECT_LE(r, std::max(lower, upper));
    double root = kNaN;
    for (const double candidate : tf.roots) {
      if (candidate >= std::min(lower, upper) && candidate <= std::max(lower, upper)) {
        root = candidate;
      }
    }
    if (!std::isnan(root)) {
      // Close to the true root: within the bracket width, or where |f| < epsilon (never
      // further than epsilon / |f'| on these functions, or epsilon^(1/3) for the triple root).
      const double bound = in["function"]["id"].get<int>() == 4 ? 1.01 * std::cbrt(epsilon)
                                                                  : 10.0 * epsilon + 8 * kUlp;
      EXPECT_NEAR(r, root, bound);
    } else {
      // The pole of 1/(x - 0.5): the sign changes there and Brent closes in on it. The
      // reference returned NaN (it evaluated f at the pole and interpolated with infinity).
      EXPECT_NEAR(r, 0.5, epsilon + 4 * kUlp);
    }
    // Where the reference stopped by its own rule (fewer than its 32-evaluation cap) it had
    // converged: agree with it to within epsilon (QUIRKS U7).
    const double referenceRoot = num(c["outputs"]["root"]);
    if (c["outputs"]["function_evaluations"].get<int>() < 32 && std::isfinite(referenceRoot)) {
      EXPECT_NEAR(r, referenceRoot, epsilon + 4 * kUlp * std::abs(r));
      ++comparedWithReference;
    }
  }
  EXPECT_EQ(compared, static_cast<int>(cases.size()));
  EXPECT_GE(comparedWithReference, 10);
}

TEST(BrentRoot, KnownRootsOnManyBrackets) {
  const auto cubic = [](double x) { return (x - 0.25) * (x + 1.5) * (x - 3.0); };
  for (const double eps : {1e-4, 1e-8, 1e-12}) {
    EXPECT_NEAR(brentRoot(0.0, 1.0, cubic, eps), 0.25, eps);
    EXPECT_NEAR(brentRoot(-3.0, -1.0, cubic, eps), -1.5, eps);
    EXPECT_NEAR(brentRoot(2.0, 7.0, cubic, eps), 3.0, eps);
    EXPECT_NEAR(brentRoot(7.0, 2.0, cubic, eps), 3.0, eps);  // bounds in either order
    EXPECT_NEAR(brentRoot(1.0, 2.0, [](double x) { return x * x - 2; }, eps),
                std::numbers::sqrt2, eps);
    EXPECT_NEAR(brentRoot(0.0, 10.0, [](double x) { return std::exp(-x) - 0.1; }, eps),
                std::log(10.0), eps);
  }
}

TEST(BrentRoot, FasterThanBisectionOnSmoothFunctions) {
  // Bisection needs log2(2 / 1e-10) = 35 halvings for x^2 - 2 on [0, 2]; the reference, which
  // degenerates to it, stopped after 30 steps 2.3e-10 off (QUIRKS U7).
  const RootResult r = brentSolve(0.0, 2.0, [](double x) { return x * x - 2; }, 1e-10);
  EXPECT_EQ(r.status, PointStatus::ok);
  EXPECT_NEAR(r.root, std::numbers::sqrt2, 1e-10);
  EXPECT_LT(r.evaluations, 16);
}

TEST(BrentRoot, ZeroEpsilonConvergesToTheResolutionOfDoubles) {
  const RootResult r = brentSolve(0.0, 2.0, [](double x) { return x * x - 2; }, 0.0);
  EXPECT_EQ(r.status, PointStatus::ok);
  EXPECT_NEAR(r.root, std::numbers::sqrt2, 4 * kUlp * std::numbers::sqrt2);
  EXPECT_LE(r.evaluations, kBrentMaxIterations + 2);
}

TEST(BrentRoot, ExactRootAtAnEndIsAccepted) {
  const auto f = [](double x) { return x - 1.0; };
  EXPECT_EQ(brentRoot(1.0, 5.0, f), 1.0);
  EXPECT_EQ(brentRoot(-5.0, 1.0, f), 1.0);
  const RootResult r = brentSolve(1.0, 5.0, f, 1e-10);
  EXPECT_EQ(r.evaluations, 2);
  EXPECT_EQ(r.status, PointStatus::ok);
}

TEST(BrentRoot, SameSignAtBothEndsThrows) {
  const auto f = [](double x) { return x * x + 1; };
  try {
    brentRoot(-1.0, 1.0, f);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Function values at the boundaries have the same sign [brentRoot].");
  }
  // Two roots inside, the same sign at the ends: also refused.
  EXPECT_THROW(brentRoot(-2.0, 2.0, [](double x) { return x * x - 1; }), std::invalid_argument);
  EXPECT_EQ(brentSolve(-1.0, 1.0, f, 1e-10).status, PointStatus::outOfDomain);
}

TEST(BrentRoot, NanAtAnEndOrABadBoundThrows) {
  const auto f = [](double x) { return std::log(x); };  // NaN for x < 0
  EXPECT_THROW(brentRoot(-1.0, 2.0, f), std::invalid_argument);
  EXPECT_THROW(brentRoot(kNaN, 2.0, f), std::invalid_argument);
  EXPECT_THROW(brentRoot(0.5, std::numeric_limits<double>::infinity(), f),
               std::invalid_argument);
}

TEST(BrentRoot, NanInsideTheBracketGivesNan) {
  const auto f = [](double x) { return x < 0.7 && x > 0.3 ? kNaN : x - 0.5; };
  const RootResult r = brentSolve(0.0, 1.0, f, 1e-12);
  EXPECT_EQ(r.status, PointStatus::invalidInput);
  EXPECT_TRUE(std::isnan(brentRoot(0.0, 1.0, f, 1e-12)));
}

TEST(BrentRoot, IterationLimitReturnsTheBestPoint) {
  const auto f = [](double x) { return std::atan(x - 0.1234567); };
  const RootResult r = brentSolve(-1e6, 1e6, f, 1e-14, 3);
  EXPECT_EQ(r.status, PointStatus::notConverged);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(r.value, f(r.root));
  // The best end of the bracket so far: better than either starting end.
  EXPECT_LE(std::abs(r.value), std::abs(f(-1e6)));
  EXPECT_LE(std::abs(r.value), std::abs(f(1e6)));
  // With the default limit it converges (the reference ended 1.5e-4 off here).
  EXPECT_NEAR(brentRoot(-1e6, 1e6, f, 1e-10), 0.1234567, 1e-10);
}

}  // namespace
}  // namespace swath
