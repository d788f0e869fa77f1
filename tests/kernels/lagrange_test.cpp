#include <gtest/gtest.h>
#include <swath/lagrange.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

bool hasTagContaining(const nlohmann::json& c, const std::string& word) {
  if (!c.contains("tags")) return false;
  for (const auto& t : c["tags"]) {
    if (t.get<std::string>().find(word) != std::string::npos) return true;
  }
  return false;
}

const nlohmann::json& referenceCases() {
  return test::reference("utilities.json")["functions"]["lagrangeInterp"]["cases"];
}

std::vector<double> interp(const nlohmann::json& in, int order) {
  const std::vector<double> values = nums(in["valueArray"]);
  const int vectorLength = in["vectorLength"].get<int>();
  std::vector<double> out(vectorLength, std::numeric_limits<double>::quiet_NaN());
  lagrangeInterp(in["numTime"].get<int>(), values.data(), num(in["startTime"]),
                 num(in["delTime"]), num(in["time"]), vectorLength, order, out.data());
  return out;
}

TEST(LagrangeInterp, ReferenceCases) {
  SWATH_REQUIRE_SHARED();
  int compared = 0;
  int departures = 0;
  for (const auto& c : referenceCases()) {
    SCOPED_TRACE("case " + std::to_string(c["id"].get<int>()));
    const auto& in = c["inputs"];
    if (hasTagContaining(c, "undefined")) continue;  // the reference read uninitialised weights
    if (c.contains("error")) {
      const std::vector<double> values = nums(in.value("valueArray", nlohmann::json::array()));
      std::vector<double> out(in["vectorLength"].get<int>());
      try {
        lagrangeInterp(in["numTime"].get<int>(), values.data(), num(in["startTime"]),
                       num(in["delTime"]), num(in["time"]), in["vectorLength"].get<int>(),
                       in["i_order"].get<int>(), out.data());
        ADD_FAILURE() << "expected an Error";
      } catch (const Error& e) {
        EXPECT_EQ(static_cast<int>(e.getError()), c["error"]["csm_error_type"].get<int>());
        EXPECT_EQ(e.getMessage(), c["error"]["message"].get<std::string>());
        EXPECT_EQ(e.getFunction(), c["error"]["function"].get<std::string>());
      }
      ++compared;
      continue;
    }
    const int order = in["i_order"].get<int>();
    if (order < 2) {
      // QUIRKS U6: the reference returns zeros for i_order <= 0; swath refuses the order.
      EXPECT_THROW(interp(in, order), Error);
      ++departures;
      continue;
    }
    const std::vector<double> expected = nums(c["outputs"]["valueVector"]);
    const std::vector<double> got = interp(in, order);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_TRUE(closeRel(expected[k], got[k], 1e-12)) << "component " << k;
    }
    // The stencil is the reference's: the same effective order and the same first sample.
    const LagrangeStencil s =
        lagrangeStencil(in["numTime"].get<int>(), num(in["startTime"]), num(in["delTime"]),
                        num(in["time"]), lagrangeOrderLimit(order));
    const int effective = c["outputs"]["effective_order"].get<int>();
    EXPECT_EQ(s.order, effective);
    EXPECT_EQ(s.first, c["outputs"]["index"].get<int>() - effective / 2 + 1);
    ++compared;
  }
  EXPECT_GE(compared, 120);
  EXPECT_EQ(departures, 1);
}

TEST(LagrangeInterp, OddOrderIsTheEvenOrderBelow) {
  // QUIRKS U6. The reference's odd-order cases are undefined; swath gives the even order's.
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases()) {
    if (!hasTagContaining(c, "undefined")) continue;
    const auto& in = c["inputs"];
    const int order = in["i_order"].get<int>();
    ASSERT_EQ(order % 2, 1);
    if (order == 1) {
      EXPECT_THROW(interp(in, order), Error);
    } else {
      EXPECT_EQ(interp(in, order), interp(in, order - 1));
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// p_k(t) for component k: a polynomial of degree `degree` with coefficients that differ per
// component, evaluated by Horner.
double polynomial(int degree, int component, double t) {
  double value = 0.0;
  for (int d = degree; d >= 0; --d) value = value * t + (1.0 + 0.37 * d - 0.11 * component);
  return value;
}

TEST(LagrangeInterp, ExactOnPolynomialsOfDegreeBelowTheOrderUsed) {
  const int numTime = 14;
  const double startTime = -3.0;
  const double delTime = 0.5;
  const int vectorLength = 3;
  for (int degree = 0; degree <= 7; ++degree) {
    std::vector<double> values(numTime * vectorLength);
    for (int i = 0; i < numTime; ++i) {
      for (int k = 0; k < vectorLength; ++k) {
        values[i * vectorLength + k] = polynomial(degree, k, startTime + i * delTime);
      }
    }
    for (int requested = 2; requested <= 9; ++requested) {
      // Times inside every interval, on every sample, and beyond both ends.
      for (double f = -2.0; f <= numTime + 1.0; f += 0.125) {
        const double time = startTime + f * delTime;
        const LagrangeStencil s = lagrangeStencil(numTime, startTime, delTime, time,
                                                  lagrangeOrderLimit(requested));
        if (degree >= s.order) continue;
        double out[vectorLength];
        lagrangeInterp(numTime, values.data(), startTime, delTime, time, vectorLength,
                       requested, out);
        for (int k = 0; k < vectorLength; ++k) {
          const double expected = polynomial(degree, k, time);
          EXPECT_TRUE(closeRel(expected, out[k], 1e-12))
              << "degree " << degree << " order " << s.order << " time " << time;
        }
      }
    }
  }
}

TEST(LagrangeInterp, NotExactOnADegreeTheOrderCannotReach) {
  // The converse, so that the test above cannot pass by accident: degree == order fails.
  const int numTime = 14;
  std::vector<double> values(numTime);
  for (int i = 0; i < numTime; ++i) values[i] = std::pow(static_cast<double>(i), 4);
  double out = 0.0;
  lagrangeInterp(numTime, values.data(), 0.0, 1.0, 6.5, 1, 4, &out);
  EXPECT_GT(std::abs(out - std::pow(6.5, 4)), 1e-3);
}

TEST(LagrangeInterp, SamplesAreReproducedAtBothEndsAndEverywhere) {
  const int numTime = 9;
  std::vector<double> values(numTime);
  for (int i = 0; i < numTime; ++i) values[i] = std::exp(0.3 * i) - 0.5 * i;
  for (int i = 0; i < numTime; ++i) {
    for (int order = 2; order <= 8; order += 2) {
      double out = std::numeric_limits<double>::quiet_NaN();
      lagrangeInterp(numTime, values.data(), 10.0, 2.0, 10.0 + 2.0 * i, 1, order, &out);
      EXPECT_NEAR(out, values[i], 1e-14 * std::abs(values[i])) << "sample " << i;
    }
  }
}

TEST(LagrangeInterp, BeyondBothEndsExtrapolatesTheEndLines) {
  const int numTime = 6;
  const std::vector<double> values = {1.0, 4.0, 2.0, 8.0, -3.0, 5.0};
  for (const double f : {-0.5, -1.0, -7.25, -1e6}) {
    double out = 0.0;
    lagrangeInterp(numTime, values.data(), 0.0, 1.0, f, 1, 8, &out);
    EXPECT_TRUE(closeRel(values[0] + f * (values[1] - values[0]), out, 1e-12)) << f;
  }
  for (const double f : {5.0, 5.5, 6.0, 17.75, 1e6}) {
    double out = 0.0;
    lagrangeInterp(numTime, values.data(), 0.0, 1.0, f, 1, 8, &out);
    const double tau = f - 4.0;
    EXPECT_TRUE(closeRel(values[4] + tau * (values[5] - values[4]), out, 1e-12)) << f;
  }
}

TEST(LagrangeInterp, NeverReadsOutsideTheData) {
  // The data sits between NaN guards: a single read of a guard (even with a zero weight, as
  // 0 * NaN is NaN) would make the result NaN.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int numTime = 2; numTime <= 12; ++numTime) {
    for (int vectorLength = 1; vectorLength <= 3; ++vectorLength) {
      const int guard = 16 * vectorLength;
      std::vector<double> buffer(guard + numTime * vectorLength + guard, nan);
      for (int i = 0; i < numTime * vectorLength; ++i) buffer[guard + i] = 1.0 + 0.25 * i;
      const double* values = buffer.data() + guard;
      for (int order = 2; order <= 9; ++order) {
        std::vector<double> fractionalIndices = {-1e3, -57.5, numTime + 41.0, numTime + 1e3};
        for (double f = -3.0; f <= numTime + 3.0; f += 0.0625) fractionalIndices.push_back(f);
        for (const double f : fractionalIndices) {
          std::vector<double> out(vectorLength, nan);
          lagrangeInterp(numTime, values, 0.0, 1.0, f, vectorLength, order, out.data());
          for (double v : out) {
            ASSERT_TRUE(std::isfinite(v)) << "numTime " << numTime << " f " << f;
          }
        }
      }
    }
  }
}

TEST(LagrangeInterp, TooFewPointsThrows) {
  const double one = 1.0;
  double out = 0.0;
  for (const int numTime : {-1, 0, 1}) {
    try {
      lagrangeInterp(numTime, numTime > 0 ? &one : nullptr, 0.0, 1.0, 0.0, 1, 8, &out);
      ADD_FAILURE() << "numTime " << numTime;
    } catch (const Error& e) {
      EXPECT_EQ(e.getError(), Error::INDEX_OUT_OF_RANGE);
      EXPECT_EQ(e.getMessage(),
                "At least 2 points are required to perform Lagrange interpolation.");
    }
  }
}

TEST(LagrangeInterp, BadOrderStepOrLengthThrows) {
  const std::vector<double> values = {1.0, 2.0, 3.0, 4.0};
  double out[2] = {0.0, 0.0};
  for (const int order : {-3, 0, 1}) {
    EXPECT_THROW(lagrangeInterp(4, values.data(), 0.0, 1.0, 1.5, 1, order, out), Error);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const double step : {0.0, inf, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(lagrangeInterp(4, values.data(), 0.0, step, 1.5, 1, 4, out), Error);
  }
  EXPECT_THROW(lagrangeInterp(4, values.data(), 0.0, 1.0, 1.5, 0, 4, out), Error);
}

TEST(LagrangeInterp, NanTimeGivesNan) {
  const std::vector<double> values = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  double out[2] = {0.0, 0.0};
  lagrangeInterp(3, values.data(), 0.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 2, 4,
                 out);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_TRUE(std::isnan(out[1]));
}

TEST(LagrangeInterp, NegativeStepRunsBackwards) {
  // Samples at 10, 9, 8, ...: the same line as with the reversed array and a positive step.
  const std::vector<double> values = {10.0, 9.0, 8.0, 7.0, 6.0};
  double out = 0.0;
  lagrangeInterp(5, values.data(), 10.0, -1.0, 7.25, 1, 4, &out);
  EXPECT_NEAR(out, 7.25, 1e-14);
}

}  // namespace
}  // namespace swath
