#include <gtest/gtest.h>
#include <swath/look_vector.h>
#include <swath/utilities.h>

#include <cmath>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

TEST(LookVector, Reference) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c :
       test::reference("utilities.json")["functions"]["createCameraLookVector"]["cases"]) {
    const auto& in = c["inputs"];
    double look[3];
    createCameraLookVector(num(in["undistortedFocalPlaneX"]), num(in["undistortedFocalPlaneY"]),
                           num(in["zDirection"]), num(in["focalLength"]), look);
    const auto expected = nums(c["outputs"]["cameraLook"]);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(closeRel(expected[i], look[i], 1e-12)) << c["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 40);
}

TEST(LookVector, HandComputed) {
  double look[3];
  // (-3, -4, -12) / 13.
  createCameraLookVector(3.0, 4.0, 1.0, 12.0, look);
  EXPECT_DOUBLE_EQ(look[0], -3.0 / 13.0);
  EXPECT_DOUBLE_EQ(look[1], -4.0 / 13.0);
  EXPECT_DOUBLE_EQ(look[2], -12.0 / 13.0);
  // QUIRKS U3: zDirection -1 flips x and y only.
  createCameraLookVector(3.0, 4.0, -1.0, 12.0, look);
  EXPECT_DOUBLE_EQ(look[0], 3.0 / 13.0);
  EXPECT_DOUBLE_EQ(look[1], 4.0 / 13.0);
  EXPECT_DOUBLE_EQ(look[2], -12.0 / 13.0);
  // The zero vector has no direction.
  createCameraLookVector(0.0, 0.0, 1.0, 0.0, look);
  for (double v : look) EXPECT_TRUE(std::isnan(v));
}

TEST(LookVector, UnitAndAlongTheRay) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double x = 30.0 * unit(rng), y = 30.0 * unit(rng);
    const double zDirection = trial % 2 ? 1.0 : -1.0;
    const double f = 100.0 + 3000.0 * std::abs(unit(rng));
    double look[3];
    createCameraLookVector(x, y, zDirection, f, look);
    EXPECT_NEAR(look[0] * look[0] + look[1] * look[1] + look[2] * look[2], 1.0, 1e-15);
    // Parallel to (-x zDirection, -y zDirection, -f): the ratios agree.
    EXPECT_NEAR(look[0] / look[2], x * zDirection / f, 1e-15);
    EXPECT_NEAR(look[1] / look[2], y * zDirection / f, 1e-15);
    EXPECT_LT(look[2], 0.0);
  }
}

}  // namespace
}  // namespace swath
