#include <gtest/gtest.h>
#include <swath/batch_status.h>
#include <swath/rotate_batch.h>
#include <swath/utilities.h>

#include <algorithm>
#include <cmath>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

TEST(RotateBatch, QuaternionAndMatrixFacesAgreeWithTheSeedMatrix) {
  const std::array<double, 4> q = {0.1, -0.7, 0.3, 0.6};
  double qCopy[4] = {q[0], q[1], q[2], q[3]};
  double r[9];
  calculateRotationMatrixFromQuaternions(qCopy, r);
  std::array<double, 9> matrix;
  std::copy(r, r + 9, matrix.begin());

  const std::size_t n = 1000;
  const auto x = test::uniform(n, -1e6, 1e6, 7), y = test::uniform(n, -1e6, 1e6, 8),
             z = test::uniform(n, -1e6, 1e6, 9);
  std::vector<double> ax(n), ay(n), az(n), bx(n), by(n), bz(n);
  std::vector<PointStatus> st(n);
  EXPECT_TRUE(rotateVectorsBatch(matrix, {x, y, z}, {ax, ay, az}, st).allOk());
  EXPECT_TRUE(rotateVectorsByQuatBatch(q, {x, y, z}, {bx, by, bz}, st).allOk());
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(test::sameBits(ax[i], bx[i]));
    ASSERT_TRUE(test::sameBits(az[i], bz[i]));
    EXPECT_NEAR(std::hypot(ax[i], ay[i], az[i]), std::hypot(x[i], y[i], z[i]), 1e-8);
    EXPECT_NEAR(ax[i], r[0] * x[i] + r[1] * y[i] + r[2] * z[i], 1e-8);
  }
}

TEST(RotateBatch, ZeroQuaternionGivesNaNAndOutOfDomain) {
  std::vector<double> x = {1.0}, y = {2.0}, z = {3.0};
  std::vector<PointStatus> st(1);
  rotateVectorsByQuatBatch({0.0, 0.0, 0.0, 0.0}, {x, y, z}, {x, y, z}, st);
  EXPECT_EQ(st[0], PointStatus::outOfDomain);
  EXPECT_TRUE(std::isnan(x[0]));
}

TEST(RotateBatch, GivesTheScalarBitsAndStatusesUnderEveryTarget) {
  const std::array<double, 9> r = {0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6};
  const double specials[] = {std::nan(""), INFINITY, -INFINITY, 1e308, -0.0};
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 2, 3, 5, 8, 9, 17, 513, 1500}) {
      SCOPED_TRACE(n);
      auto x = test::uniform(n, -3e6, 3e6, n + 1), y = test::uniform(n, -3e6, 3e6, n + 2),
           z = test::uniform(n, -3e6, 3e6, n + 3);
      for (std::size_t i = 0; i < n; i += 5) (i % 3 == 0 ? x : i % 3 == 1 ? y : z)[i] = specials[(i / 5) % 5];
      for (bool inPlace : {false, true}) {
        std::vector<double> ox = x, oy = y, oz = z;
        std::vector<PointStatus> st(n, PointStatus::singular);
        if (inPlace) {
          rotateVectorsBatch(r, {ox, oy, oz}, {ox, oy, oz}, st);
        } else {
          std::fill(ox.begin(), ox.end(), 7.0);
          rotateVectorsBatch(r, {x, y, z}, {ox, oy, oz}, st);
        }
        for (std::size_t i = 0; i < n; ++i) {
          const double ex = r[0] * x[i] + r[1] * y[i] + r[2] * z[i];
          const double ey = r[3] * x[i] + r[4] * y[i] + r[5] * z[i];
          const double ez = r[6] * x[i] + r[7] * y[i] + r[8] * z[i];
          ASSERT_TRUE(test::sameBits(ex, ox[i])) << "vector " << i;
          ASSERT_TRUE(test::sameBits(ey, oy[i])) << "vector " << i;
          ASSERT_TRUE(test::sameBits(ez, oz[i])) << "vector " << i;
          ASSERT_EQ(closedFormStatus(finite3(x[i], y[i], z[i]), finite3(ex, ey, ez)), st[i])
              << "vector " << i << (inPlace ? " in place" : "");
        }
      }
    }
  });
}

}  // namespace
}  // namespace swath
