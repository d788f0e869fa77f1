#include <gtest/gtest.h>
#include <swath/rotate_batch.h>
#include <swath/utilities.h>

#include <cmath>

#include "bitwise.h"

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

}  // namespace
}  // namespace swath
