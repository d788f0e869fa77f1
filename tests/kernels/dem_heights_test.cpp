// A DEM tile's missing heights and height range (dem_heights.h) under every SIMD target: the
// missing ones (NaN, or equal to the nodata value, -0 equal to 0) marked and made NaN, the rest
// untouched bit for bit; the range over the heights that are not NaN, folded into the one given.
#include <gtest/gtest.h>
#include <swath/dem_heights.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> heightsWithHoles(std::size_t n, double nodata, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> height(-4000.0, 9000.0);
  std::vector<double> h(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto pick = random() % 10;
    h[k] = pick == 0 ? kNaN : pick == 1 ? nodata : pick == 2 ? -nodata : height(random);
  }
  return h;
}

TEST(DemHeights, MissingHeightsAreMarkedAndMadeNanTheOthersKept) {
  for (const double nodata : {-32768.0, 0.0, kNaN}) {
    test::forEachSimdTarget([&](const std::string& target) {
      for (const std::size_t n :
           {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
        const std::vector<double> before = heightsWithHoles(n, nodata, n + 3);
        std::vector<double> h = before;
        std::vector<unsigned char> missing(n, 9);
        const std::size_t count = markMissingHeights(h.data(), missing.data(), n, nodata);
        std::size_t expected = 0;
        for (std::size_t k = 0; k < n; ++k) {
          const bool gone = std::isnan(before[k]) || before[k] == nodata;
          expected += gone ? 1 : 0;
          ASSERT_EQ(missing[k], gone ? 1 : 0) << target << " " << k;
          if (gone) {
            ASSERT_TRUE(std::isnan(h[k])) << target << " " << k;
          } else {
            ASSERT_TRUE(test::sameBits(h[k], before[k])) << target << " " << k;
          }
        }
        EXPECT_EQ(count, expected) << target;
      }
    });
  }
}

TEST(DemHeights, RangeIsOverTheHeightsThatAreNotNan) {
  test::forEachSimdTarget([&](const std::string& target) {
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{9},
                                std::size_t{999}}) {
      std::vector<double> h = heightsWithHoles(n, kNaN, 2 * n + 1);
      double low = kInf, high = -kInf;
      foldHeightRange(h.data(), n, low, high);
      double wantLow = kInf, wantHigh = -kInf;
      for (const double v : h) {
        if (std::isnan(v)) continue;
        wantLow = std::min(wantLow, v);
        wantHigh = std::max(wantHigh, v);
      }
      EXPECT_EQ(low, wantLow) << target << " " << n;
      EXPECT_EQ(high, wantHigh) << target << " " << n;
    }
    // Folded into the range given; every height NaN leaves it alone.
    const std::vector<double> some = {5.0, kNaN, -2.0, 7.0, kNaN};
    double low = 0.0, high = 6.0;
    foldHeightRange(some.data(), some.size(), low, high);
    EXPECT_EQ(low, -2.0) << target;
    EXPECT_EQ(high, 7.0) << target;
    const std::vector<double> none(11, kNaN);
    low = kInf;
    high = -kInf;
    foldHeightRange(none.data(), none.size(), low, high);
    EXPECT_EQ(low, kInf) << target;
    EXPECT_EQ(high, -kInf) << target;
  });
}

}  // namespace
}  // namespace swath
