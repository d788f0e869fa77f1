#include <gtest/gtest.h>
#include <swath/polynomial.h>
#include <swath/utilities.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

template <typename F>
void expectInvalidArgument(F&& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected \"" << message << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(Polynomial, ReferenceValuesAndDerivatives) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const char* function : {"evaluatePolynomial", "evaluatePolynomialDerivative"}) {
    const bool derivative = std::string(function) == "evaluatePolynomialDerivative";
    for (const auto& c : referenceCases(function)) {
      const std::vector<double> coeffs = nums(c["inputs"]["coeffs"]);
      const double x = num(c["inputs"]["x"]);
      auto call = [&] {
        return derivative ? evaluatePolynomialDerivative(coeffs, x) : evaluatePolynomial(coeffs, x);
      };
      if (c.contains("error")) {
        EXPECT_EQ(c["error"]["kind"], "std::invalid_argument");
        expectInvalidArgument(call, c["error"]["message"].get<std::string>());
      } else {
        EXPECT_TRUE(closeRel(num(c["outputs"]["value"]), call(), 1e-12)) << function << c["id"];
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 142);
}

TEST(Polynomial, ReferenceRoots) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases("polynomialRoot")) {
    const auto& in = c["inputs"];
    const std::vector<double> coeffs = nums(in["coeffs"]);
    const double guess = num(in["guess"]), threshold = num(in["threshold"]);
    const int maxIterations = in["maxIterations"].get<int>();
    auto call = [&] { return polynomialRoot(coeffs, guess, threshold, maxIterations); };
    if (c.contains("error")) {
      EXPECT_EQ(c["error"]["kind"], "std::invalid_argument");
      expectInvalidArgument(call, c["error"]["message"].get<std::string>());
    } else {
      const double root = call();
      // The same Newton iterates: the same root, and |p(root)| below the threshold passed.
      EXPECT_TRUE(closeRel(num(c["outputs"]["root"]), root, 1e-12)) << c["id"];
      EXPECT_LT(std::abs(evaluatePolynomial(coeffs, root)), threshold) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 30);
}

TEST(Polynomial, HandValues) {
  const std::vector<double> p = {1.0, 2.0, 3.0};  // 1 + 2x + 3x^2
  EXPECT_EQ(evaluatePolynomial(p, 2.0), 17.0);
  EXPECT_EQ(evaluatePolynomialDerivative(p, 2.0), 14.0);
  EXPECT_EQ(evaluatePolynomialDerivative({5.0}, 3.0), 0.0);
  expectInvalidArgument([] { evaluatePolynomialDerivative({}, 1.0); },
                        "Polynomial coeffs must be non-empty.");
  expectInvalidArgument([] { polynomialRoot({}, 1.0); }, "Polynomial coeffs must be non-empty.");
}

TEST(Polynomial, DerivativeMatchesCentralDifferences) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> coeffs(1 + trial % 7);
    for (double& c : coeffs) c = unit(rng);
    const double x = 2.0 * unit(rng), h = 1e-6;
    const double numeric =
        (evaluatePolynomial(coeffs, x + h) - evaluatePolynomial(coeffs, x - h)) / (2 * h);
    const double analytic = evaluatePolynomialDerivative(coeffs, x);
    // Truncation h^2 p'''/6 plus rounding eps |p| / h: well under 1e-7 relative here.
    EXPECT_NEAR(analytic, numeric, 1e-7 * (1.0 + std::abs(analytic))) << trial;
  }
}

TEST(Polynomial, KnownRoots) {
  // (x - 1)(x - 2)(x - 3) = -6 + 11x - 6x^2 + x^3: each root from a guess near it.
  const std::vector<double> cubic = {-6.0, 11.0, -6.0, 1.0};
  EXPECT_NEAR(polynomialRoot(cubic, 0.8), 1.0, 1e-10);
  EXPECT_NEAR(polynomialRoot(cubic, 2.1), 2.0, 1e-10);
  EXPECT_NEAR(polynomialRoot(cubic, 3.4), 3.0, 1e-10);
  EXPECT_NEAR(polynomialRoot({-2.0, 0.0, 1.0}, 1.0, 1e-14), std::sqrt(2.0), 1e-15);
  EXPECT_EQ(polynomialRoot({3.0, 1.0}, 123.0), -3.0);
  // A root at the guess takes no step.
  const PolynomialRootResult r = polynomialNewtonRoot(cubic, 2.0, 1e-10, 30);
  EXPECT_EQ(r.status, PointStatus::ok);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.root, 2.0);
}

TEST(Polynomial, AtMostMaxIterationsSteps) {
  // From 1, Newton on x^2 - 2 needs 4 steps to reach |p| < 1e-10 (1.5, 1.4167, 1.4142157,
  // 1.41421356237469). QUIRKS U9: maxIterations = 3 is not enough in swath (the reference
  // takes a 4th step); 4 is.
  const std::vector<double> p = {-2.0, 0.0, 1.0};
  const PolynomialRootResult four = polynomialNewtonRoot(p, 1.0, 1e-10, 4);
  EXPECT_EQ(four.status, PointStatus::ok);
  EXPECT_EQ(four.iterations, 4);
  const PolynomialRootResult three = polynomialNewtonRoot(p, 1.0, 1e-10, 3);
  EXPECT_EQ(three.status, PointStatus::notConverged);
  EXPECT_EQ(three.iterations, 3);
  expectInvalidArgument([&] { polynomialRoot(p, 1.0, 1e-10, 3); },
                        "Root finder did not converge after 3 iterations");
  expectInvalidArgument([&] { polynomialRoot(p, 1.0, 1e-10, 0); },
                        "Root finder did not converge after 0 iterations");
}

TEST(Polynomial, DocumentedThrows) {
  // A flat start: the message quotes the original guess.
  expectInvalidArgument([] { polynomialRoot({-2.0, 0.0, 1.0}, 0.0); },
                        "Derivative at guess (0.000000) is too close to 0.");
  // x^3 - 3x + 3 from 1: p'(1) = 0 straight away.
  expectInvalidArgument([] { polynomialRoot({3.0, -3.0, 0.0, 1.0}, 1.0); },
                        "Derivative at guess (1.000000) is too close to 0.");
  // No real root.
  expectInvalidArgument([] { polynomialRoot({1.0, 0.0, 1.0}, 0.5); },
                        "Root finder did not converge after 30 iterations");
  EXPECT_EQ(polynomialNewtonRoot(std::vector<double>{1.0, 0.0, 1.0}, 0.5, 1e-10, 30).status,
            PointStatus::notConverged);
}

}  // namespace
}  // namespace swath
