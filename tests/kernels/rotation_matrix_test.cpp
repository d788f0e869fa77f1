#include <gtest/gtest.h>
#include <swath/rotation_matrix.h>
#include <swath/utilities.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

Eigen::Matrix3d rowMajor(const double r[9]) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
}

void expectProperRotation(const double r[9]) {
  const Eigen::Matrix3d m = rowMajor(r);
  EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-14);
}

TEST(RotationMatrix, ReferenceQuaternions) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, departures = 0;
  for (const auto& c : referenceCases("calculateRotationMatrixFromQuaternions")) {
    std::vector<double> q = nums(c["inputs"]["q"]);
    double r[9];
    calculateRotationMatrixFromQuaternions(q.data(), r);
    const auto expected = nums(c["outputs"]["R"]);
    const auto qAfter = nums(c["outputs"]["q_after_call"]);
    if (c["inputs"]["q"] == nlohmann::json::array({1e-200, 0.0, 0.0, 1e-200})) {
      // QUIRKS rule 2: the reference's norm underflows to 0 (NaN matrix, infinite q). The
      // quaternion is a quarter turn about X, and swath returns it.
      EXPECT_TRUE(std::isnan(expected[0]));
      const double h = std::sqrt(0.5);
      const double want[9] = {1, 0, 0, 0, 0, -1, 0, 1, 0};
      for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], want[i], 1e-15) << i;
      EXPECT_NEAR(q[0], h, 1e-15);
      EXPECT_NEAR(q[3], h, 1e-15);
      ++departures;
      ++checked;
      continue;
    }
    for (int i = 0; i < 9; ++i) EXPECT_TRUE(closeRel(expected[i], r[i], 1e-12)) << c["id"];
    // Normalised in place (QUIRKS U1); the zero quaternion becomes NaN, as in the reference.
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(closeRel(qAfter[i], q[i], 1e-12)) << c["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 45);
  EXPECT_EQ(departures, 1);
}

TEST(RotationMatrix, ReferenceEuler) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases("calculateRotationMatrixFromEuler")) {
    std::vector<double> e = nums(c["inputs"]["euler"]);
    double r[9];
    calculateRotationMatrixFromEuler(e.data(), r);
    const auto expected = nums(c["outputs"]["R"]);
    for (int i = 0; i < 9; ++i) EXPECT_TRUE(closeRel(expected[i], r[i], 1e-12)) << c["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 42);
}

TEST(RotationMatrix, QuaternionIsScalarLast) {
  // QUIRKS U1: the reference's own test case.
  const double h = 1.0 / std::sqrt(2.0);
  double q[4] = {0.0, -h, 0.0, h};
  double r[9];
  calculateRotationMatrixFromQuaternions(q, r);
  const double expected[9] = {0, 0, -1, 0, 1, 0, 1, 0, 0};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r[i], expected[i], 1e-15) << i;
}

TEST(RotationMatrix, QuaternionNormalisedInPlaceAndZeroIsNaN) {
  double q[4] = {0.0, 0.0, 3.0, 4.0};
  double r[9];
  calculateRotationMatrixFromQuaternions(q, r);
  EXPECT_DOUBLE_EQ(q[2], 0.6);
  EXPECT_DOUBLE_EQ(q[3], 0.8);
  expectProperRotation(r);

  double zero[4] = {0.0, 0.0, 0.0, 0.0};
  calculateRotationMatrixFromQuaternions(zero, r);
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(std::isnan(r[i]));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isnan(zero[i]));

  double infinite[4] = {std::numeric_limits<double>::infinity(), 0.0, 0.0, 1.0};
  calculateRotationMatrixFromQuaternions(infinite, r);
  for (int i = 0; i < 9; ++i) EXPECT_TRUE(std::isnan(r[i]));

  // Huge but finite: normalised correctly, no overflow.
  double huge[4] = {0.0, 0.0, 3e200, 4e200};
  calculateRotationMatrixFromQuaternions(huge, r);
  EXPECT_DOUBLE_EQ(huge[2], 0.6);
  EXPECT_DOUBLE_EQ(huge[3], 0.8);
  expectProperRotation(r);
}

TEST(RotationMatrix, RandomQuaternionsGiveEigensProperRotation) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 2.0);
  for (int trial = 0; trial < 500; ++trial) {
    double q[4] = {g(rng), g(rng), g(rng), g(rng)};
    const Eigen::Matrix3d eigen = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized()
                                      .toRotationMatrix();
    double r[9];
    calculateRotationMatrixFromQuaternions(q, r);
    expectProperRotation(r);
    EXPECT_LT((rowMajor(r) - eigen).cwiseAbs().maxCoeff(), 1e-14) << trial;
  }
}

TEST(RotationMatrix, RandomEulerAnglesGiveRzRyRx) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  for (int trial = 0; trial < 500; ++trial) {
    double e[3] = {angle(rng), angle(rng), angle(rng)};
    const Eigen::Matrix3d eigen =
        (Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    double r[9];
    calculateRotationMatrixFromEuler(e, r);
    expectProperRotation(r);
    EXPECT_LT((rowMajor(r) - eigen).cwiseAbs().maxCoeff(), 1e-14) << trial;
  }
}

TEST(RotationMatrix, EulerFirstAngleTurnsAboutX) {
  // QUIRKS U2: euler[0] alone is a right-handed turn about X: y goes to z.
  double e[3] = {std::acos(-1.0) / 2, 0.0, 0.0};
  double r[9];
  calculateRotationMatrixFromEuler(e, r);
  const Eigen::Vector3d y = rowMajor(r) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(y.x(), 0.0, 1e-15);
  EXPECT_NEAR(y.y(), 0.0, 1e-15);
  EXPECT_NEAR(y.z(), 1.0, 1e-15);
}

}  // namespace
}  // namespace swath
