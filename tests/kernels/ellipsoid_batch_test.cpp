#include <gtest/gtest.h>
#include <swath/ellipsoid_batch.h>
#include <swath/utilities.h>

#include <cmath>

#include "bitwise.h"

namespace swath {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EllipsoidBatch, GeodeticToBodyAndBackOnMarsAndTheMoon) {
  for (const Ellipsoid e : {Ellipsoid{3396190.0, 3376200.0}, Ellipsoid{1737400.0, 1737400.0}}) {
    const std::size_t n = 2000;
    auto lat = test::uniform(n, -kPi / 2, kPi / 2, 14);
    lat[0] = kPi / 2;  // both poles
    lat[1] = -kPi / 2;
    const auto lon = test::uniform(n, -kPi, kPi, 15);
    const auto h = test::uniform(n, -8000.0, 21000.0, 16);
    std::vector<double> x(n), y(n), z(n), height(n), achieved(n);
    std::vector<PointStatus> st(n);
    EXPECT_TRUE(bodyFromGeodeticBatch(e, lat, lon, h, {x, y, z}, st).allOk());
    EXPECT_TRUE(ellipsoidHeightBatch(e, {x, y, z}, 1e-6, height, achieved, st).allOk());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(height[i], h[i], 1e-6) << i;
      EXPECT_GE(achieved[i], 0.0);
      double seedAchieved = 0.0;
      const double seed =
          computeEllipsoidElevation(x[i], y[i], z[i], e.semiMajorM, e.semiMinorM, 1e-6, &seedAchieved);
      ASSERT_TRUE(test::sameBits(seed, height[i]));
      ASSERT_TRUE(test::sameBits(seedAchieved, achieved[i]));
    }
  }
}

TEST(EllipsoidBatch, BadAxesAreAnErrorAndNaNPointsInvalid) {
  std::vector<double> x = {1.0, NAN}, y = {0.0, 0.0}, z = {0.0, 0.0}, h(2);
  std::vector<PointStatus> st(2);
  EXPECT_THROW(ellipsoidHeightBatch({0.0, 1.0}, {x, y, z}, 1e-3, h, {}, st), Error);
  EXPECT_THROW(bodyFromGeodeticBatch({1.0, -1.0}, x, y, z, {h, h, h}, st), Error);
  ellipsoidHeightBatch({10.0, 10.0}, {x, y, z}, 1e-3, h, {}, st);
  EXPECT_EQ(st[0], PointStatus::ok);
  EXPECT_NEAR(h[0], -9.0, 1e-12);
  EXPECT_EQ(st[1], PointStatus::invalidInput);
}

}  // namespace
}  // namespace swath
