// The power-form table (power_form_table.h): each interval's polynomial in powers of tau, the
// seed's Lagrange interpolation to rounding over the whole grid (its lower orders near the
// ends included), for three and four values a node; refused intervals; the rows' alignment.
#include <gtest/gtest.h>
#include <swath/lagrange.h>
#include <swath/power_form_table.h>
#include <swath/utilities.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace swath {
namespace {

std::vector<double> smoothSamples(int nodes, int components) {
  std::vector<double> v;
  for (int k = 0; k < nodes; ++k) {
    for (int c = 0; c < components; ++c) {
      v.push_back((c + 1) * 1e6 * std::cos(0.05 * k + c) + 3e3 * k * (c - 1));
    }
  }
  return v;
}

TEST(PowerFormTable, EveryIntervalIsTheSeedsLagrangeValueToRounding) {
  for (int components : {3, 4}) {
    for (int orderLimit : {2, 4, 6, 8}) {
      for (int nodes : {2, 3, 5, 9, 30}) {
        const std::vector<double> values = smoothSamples(nodes, components);
        const PowerFormTable table(nodes, values.data(), components, orderLimit, 0, nodes - 1);
        ASSERT_TRUE(table.wholeAndUsable());
        ASSERT_EQ(reinterpret_cast<std::uintptr_t>(table.data()) % 64, 0u);  // a cache line
        for (int k = 0; k < nodes - 1; ++k) {
          ASSERT_EQ(table.at(k), table.data() + kPowerFormDoubles * k);
          for (double tau : {0.0, 0.125, 0.5, 0.7, 1.0}) {
            double got[4];
            evaluatePowerForm(table.at(k), tau, got);
            double expected[4];
            lagrangeInterp(nodes, values.data(), 0.0, 1.0, k + tau, components, orderLimit,
                           expected);
            for (int c = 0; c < components; ++c) {
              ASSERT_NEAR(got[c], expected[c], 1e-15 * 4e6)
                  << components << " values, order " << orderLimit << ", " << nodes
                  << " nodes, interval " << k << ", tau " << tau << ", column " << c;
            }
            // A three-valued sample's fourth column is zero.
            if (components == 3) {
              ASSERT_EQ(got[3], 0.0);
            }
          }
        }
      }
    }
  }
}

TEST(PowerFormTable, IntervalsWithANonFiniteOrHugeSampleAreRefused) {
  std::vector<double> values = smoothSamples(20, 3);
  values[3 * 10 + 1] = std::numeric_limits<double>::quiet_NaN();
  values[3 * 2 + 0] = 1e300;
  const PowerFormTable table(20, values.data(), 3, 8, 0, 19);
  EXPECT_FALSE(table.wholeAndUsable());
  for (int k = 0; k < 19; ++k) {
    // Order 8 takes nodes k - 3 ... k + 4 (fewer near the ends).
    const int order = lagrangeOrderAt(20, k, 8);
    const int first = k - order / 2 + 1, last = first + order - 1;
    const bool touches = (first <= 10 && 10 <= last) || (first <= 2 && 2 <= last);
    EXPECT_EQ(table.at(k) == nullptr, touches) << k;
  }
}

TEST(PowerFormTable, APartOfTheIntervalsIsNotWhole) {
  const std::vector<double> values = smoothSamples(12, 4);
  const PowerFormTable part(12, values.data(), 4, 8, 3, 5);
  EXPECT_FALSE(part.wholeAndUsable());
  const PowerFormTable whole(12, values.data(), 4, 8, 0, 11);
  for (int k = 3; k < 8; ++k) {
    ASSERT_TRUE(std::equal(part.at(k), part.at(k) + kPowerFormDoubles, whole.at(k))) << k;
  }
  EXPECT_EQ(PowerFormTable().data(), nullptr);
}

}  // namespace
}  // namespace swath
