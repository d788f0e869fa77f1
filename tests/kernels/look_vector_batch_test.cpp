#include <gtest/gtest.h>
#include <swath/look_vector_batch.h>
#include <swath/utilities.h>

#include <cmath>

#include "bitwise.h"

namespace swath {
namespace {

TEST(LookVectorBatch, EqualsTheSeedFunctionBitForBitAndIsUnit) {
  const std::size_t n = 1500;
  const auto x = test::uniform(n, -20.0, 20.0, 5), y = test::uniform(n, -20.0, 20.0, 6);
  std::vector<double> lx(n), ly(n), lz(n);
  std::vector<PointStatus> st(n);
  EXPECT_TRUE(lookFromFocalPlaneBatch({x, y}, -1.0, 352.9, {lx, ly, lz}, st).allOk());
  for (std::size_t i = 0; i < n; ++i) {
    double e[3];
    createCameraLookVector(x[i], y[i], -1.0, 352.9, e);
    ASSERT_TRUE(test::sameBits(e[0], lx[i]));
    ASSERT_TRUE(test::sameBits(e[1], ly[i]));
    ASSERT_TRUE(test::sameBits(e[2], lz[i]));
    EXPECT_NEAR(std::hypot(lx[i], ly[i], lz[i]), 1.0, 1e-15);
  }
}

TEST(LookVectorBatch, ZeroFocalLengthAtTheCentreHasNoDirection) {
  std::vector<double> x = {0.0}, y = {0.0}, lx(1), ly(1), lz(1);
  std::vector<PointStatus> st(1);
  lookFromFocalPlaneBatch({x, y}, 1.0, 0.0, {lx, ly, lz}, st);
  EXPECT_EQ(st[0], PointStatus::outOfDomain);
  EXPECT_TRUE(std::isnan(lz[0]));
}

}  // namespace
}  // namespace swath
