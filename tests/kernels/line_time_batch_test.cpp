// Line times under one rate (line_time_batch.h) under every SIMD target: lineTimeOf's bits,
// and whether every line was finite, wherever a NaN or an infinity lies.
#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/line_time_batch.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

TEST(LineTimeBatch, GivesTheScalarBitsAndFindsNonFiniteLinesUnderEveryTarget) {
  // CTX's rate (a 1.877 ms line) and a backwards scan from line 12.5.
  const LineRate rates[] = {{0.5, -10.57126396894455, 0.001877}, {12.5, 3.25, -0.0137}};
  test::forEachSimdTarget([&](const std::string&) {
    for (const LineRate& rate : rates) {
      for (std::size_t n : {0, 1, 3, 4, 5, 8, 9, 17, 130}) {
        SCOPED_TRACE(n);
        const std::vector<double> lines = test::uniform(n, -100.0, 11364.0, n + 1);
        std::vector<double> times(n, 7.0);
        EXPECT_TRUE(lineTimesBatch(rate, lines, times));
        for (std::size_t k = 0; k < n; ++k) {
          ASSERT_TRUE(test::sameBits(lineTimeOf(rate, lines[k]), times[k])) << "line " << k;
        }
        // One non-finite line anywhere (the first, a middle and the last: a partial vector's)
        // is found; its time is lineTimeOf's NaN or infinity all the same.
        for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
          for (std::size_t at : {std::size_t{0}, n / 2, n - 1}) {
            if (at >= n) continue;
            std::vector<double> withBad = lines;
            withBad[at] = bad;
            EXPECT_FALSE(lineTimesBatch(rate, withBad, times)) << "at " << at;
            ASSERT_TRUE(test::sameBits(lineTimeOf(rate, bad), times[at]));
          }
        }
      }
    }
  });
}

TEST(LineTimeBatch, RefusesSpansOfDifferentLengths) {
  std::vector<double> lines(4, 1.0), times(3);
  EXPECT_THROW(lineTimesBatch({}, lines, times), Error);
}

}  // namespace
}  // namespace swath
