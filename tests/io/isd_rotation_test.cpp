// applyRotationToQuatVec and applyRotationTranslationToXyzVec: quaternions stored x, y, z, w,
// checked against rotations worked out by hand.

#include <swath/isd.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace swath {
namespace {

constexpr double kHalfSqrt2 = 0.70710678118654752440;

// 90 degrees about z: x -> y, y -> -x.
Rotation quarterTurnZ() { return Rotation(kHalfSqrt2, 0.0, 0.0, kHalfSqrt2); }

TEST(ApplyRotationToQuatVec, ComposesOnTheLeftKeepingScalarLast) {
  // The identity, then 90 degrees about z, stored x, y, z, w.
  std::vector<double> quats{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, kHalfSqrt2, kHalfSqrt2};
  applyRotationToQuatVec(quarterTurnZ(), quats);
  // r * identity = r; r * r = 180 degrees about z = (0, 0, 1, 0).
  const std::vector<double> expected{0.0, 0.0, kHalfSqrt2, kHalfSqrt2, 0.0, 0.0, 1.0, 0.0};
  ASSERT_EQ(quats.size(), expected.size());
  for (std::size_t i = 0; i < quats.size(); ++i) EXPECT_NEAR(quats[i], expected[i], 1e-15) << i;
}

TEST(ApplyRotationToQuatVec, OrderIsRotationThenQuaternion) {
  // q = 90 degrees about x takes z to -y; r = 90 degrees about z then takes -y to x. The other
  // order (q after r) would give -y.
  std::vector<double> quats{kHalfSqrt2, 0.0, 0.0, kHalfSqrt2};
  applyRotationToQuatVec(quarterTurnZ(), quats);
  const Rotation composed(quats[3], quats[0], quats[1], quats[2]);
  const Vec3d got = composed(Vec3d(0.0, 0.0, 1.0));
  EXPECT_NEAR(got.x, 1.0, 1e-15);
  EXPECT_NEAR(got.y, 0.0, 1e-15);
  EXPECT_NEAR(got.z, 0.0, 1e-15);
}

TEST(ApplyRotationToQuatVec, TrailingPartialQuaternionUntouched) {
  std::vector<double> quats{0.0, 0.0, 0.0, 1.0, 9.0, 8.0};
  applyRotationToQuatVec(quarterTurnZ(), quats);
  EXPECT_EQ(quats[4], 9.0);
  EXPECT_EQ(quats[5], 8.0);
  std::vector<double> none;
  applyRotationToQuatVec(quarterTurnZ(), none);
  EXPECT_TRUE(none.empty());
}

TEST(ApplyRotationTranslationToXyzVec, RotatesThenTranslates) {
  std::vector<double> xyz{1.0, 0.0, 0.0, 0.0, 2.0, 3.0, 7.0};
  applyRotationTranslationToXyzVec(quarterTurnZ(), Vec3d(10.0, 20.0, 30.0), xyz);
  const std::vector<double> expected{10.0, 21.0, 30.0, 8.0, 20.0, 33.0, 7.0};
  for (std::size_t i = 0; i < xyz.size(); ++i) EXPECT_NEAR(xyz[i], expected[i], 1e-14) << i;
}

}  // namespace
}  // namespace swath
