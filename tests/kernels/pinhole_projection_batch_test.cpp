// The pinhole projection's batch face (pinhole_projection_batch.h) under every SIMD target: the
// one-point function's bits and statuses, for points in front of, beside and behind the
// camera, non-finite ones, and batches that end inside a vector or a status block.
#include <gtest/gtest.h>
#include <swath/pinhole_projection_batch.h>
#include <swath/rotation_matrix.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(PinholeProjectionBatch, EveryTargetGivesTheOnePointBitsAndStatuses) {
  // A camera 1,000 km above a Mars-sized body on its +x axis, looking down at it (camera z
  // along body -x), turned a few degrees about an oblique axis.
  const double c[3] = {4.4e6, 1.0e5, -2.0e5};
  const double down[9] = {0, 1, 0, 0, 0, -1, -1, 0, 0};
  double q[4] = {0.03, -0.05, 0.02, 1.0};
  ASSERT_TRUE(normalizeQuatXyzw(q));
  double tilt[9];
  rotationMatrixFromQuatXyzw(q, tilt);
  std::array<double, 9> bodyToCamera{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      for (int k = 0; k < 3; ++k) {
        bodyToCamera[3 * row + col] += tilt[3 * row + k] * down[3 * k + col];
      }
    }
  }
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 3, 4, 5, 9, 17, 511, 512, 513, 1500}) {
      SCOPED_TRACE(n);
      auto x = test::uniform(n, 3.2e6, 3.5e6, n + 1);
      auto y = test::uniform(n, -4e5, 4e5, n + 2);
      auto z = test::uniform(n, -4e5, 4e5, n + 3);
      // Behind the camera, beside it (the plane v_z = 0 through it), on it, and non-finite.
      if (n > 2) x[2] = 6.0e6;
      if (n > 4) {
        x[4] = c[0];
        y[4] = c[1];
        z[4] = c[2];
      }
      if (n > 7) y[7] = kNaN;
      if (n > 600) z[600] = kInf;
      if (n > 1000) {
        x[1000] = 1e308;
        y[1000] = -1e308;
      }
      std::vector<double> fx(n, 7.0), fy(n, 7.0);
      std::vector<PointStatus> st(n, PointStatus::singular);
      pinholeProjectBatch(c, bodyToCamera, 352.9, {x, y, z}, {fx, fy}, st);
      int seen = 0;
      for (std::size_t i = 0; i < n; ++i) {
        double ex = 0.0, ey = 0.0;
        const PointStatus es = pinholeProject(c, bodyToCamera, 352.9, x[i], y[i], z[i], ex, ey);
        ASSERT_EQ(es, st[i]) << "point " << i;
        ASSERT_TRUE(sameBits(ex, fx[i])) << "point " << i;
        ASSERT_TRUE(sameBits(ey, fy[i])) << "point " << i;
        seen += es == PointStatus::ok;
      }
      if (n > 4) {
        EXPECT_EQ(st[2], PointStatus::outOfDomain);
        EXPECT_EQ(st[4], PointStatus::outOfDomain);
        EXPECT_EQ(fx[2], 0.0);
        EXPECT_GT(seen, static_cast<int>(n) / 2);
      }
      if (n > 7) {
        EXPECT_EQ(st[7], PointStatus::invalidInput);
      }
      if (n > 600) {
        EXPECT_EQ(st[600], PointStatus::invalidInput);
      }
    }
  });
}

TEST(PinholeProjectionBatch, APointOnTheAxisProjectsToTheCentreAndOffAxisByTheFocalLength) {
  const double c[3] = {0.0, 0.0, 0.0};
  const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double fx = 1.0, fy = 1.0;
  EXPECT_EQ(pinholeProject(c, identity, 100.0, 0.0, 0.0, 5.0, fx, fy), PointStatus::ok);
  EXPECT_EQ(fx, 0.0);
  EXPECT_EQ(fy, 0.0);
  // 1 m across at 10 m: a tenth of the focal length.
  EXPECT_EQ(pinholeProject(c, identity, 100.0, 1.0, -2.0, 10.0, fx, fy), PointStatus::ok);
  EXPECT_DOUBLE_EQ(fx, 10.0);
  EXPECT_DOUBLE_EQ(fy, -20.0);
}

}  // namespace
}  // namespace swath
