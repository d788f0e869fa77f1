#include <gtest/gtest.h>
#include <swath/look_vector_batch.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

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

// The lanes under every target the machine has: the seed function's bits and statuses for
// batches that end inside a vector, NaN and infinite coordinates, and huge ones whose look
// overflows.
TEST(LookVectorBatch, EveryTargetGivesTheSeedFunctionsBitsAndStatuses) {
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 3, 5, 8, 9, 17, 515, 1500}) {
      SCOPED_TRACE(n);
      auto x = test::uniform(n, -20.0, 20.0, n + 5);
      auto y = test::uniform(n, -20.0, 20.0, n + 6);
      if (n > 2) x[2] = std::numeric_limits<double>::quiet_NaN();
      if (n > 8) y[8] = std::numeric_limits<double>::infinity();
      if (n > 600) x[600] = 1e200;
      for (double zDirection : {1.0, -1.0}) {
        std::vector<double> lx(n, 7.0), ly(n, 7.0), lz(n, 7.0);
        std::vector<PointStatus> st(n);
        lookFromFocalPlaneBatch({x, y}, zDirection, 352.9, {lx, ly, lz}, st);
        for (std::size_t i = 0; i < n; ++i) {
          double e[3];
          createCameraLookVector(x[i], y[i], zDirection, 352.9, e);
          ASSERT_TRUE(test::sameBits(e[0], lx[i])) << "point " << i;
          ASSERT_TRUE(test::sameBits(e[1], ly[i])) << "point " << i;
          ASSERT_TRUE(test::sameBits(e[2], lz[i])) << "point " << i;
          const bool finiteIn = std::isfinite(x[i]) && std::isfinite(y[i]);
          const bool finiteOut =
              std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2]);
          ASSERT_EQ(st[i], finiteOut  ? PointStatus::ok
                           : finiteIn ? PointStatus::outOfDomain
                                      : PointStatus::invalidInput)
              << "point " << i;
        }
      }
    }
  });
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
