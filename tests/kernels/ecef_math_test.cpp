#include <gtest/gtest.h>
#include <swath/ecef_math.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

constexpr double kInf = std::numeric_limits<double>::infinity();

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

EcefVector vec(const nlohmann::json& j) { return {num(j[0]), num(j[1]), num(j[2])}; }

::testing::AssertionResult closeVec(const EcefVector& expected, const EcefVector& actual,
                                    double tol) {
  for (auto member : {&EcefVector::x, &EcefVector::y, &EcefVector::z}) {
    auto r = closeRel(expected.*member, actual.*member, tol);
    if (!r) return r;
  }
  return ::testing::AssertionSuccess();
}

bool allNaN(const EcefVector& v) { return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z); }

TEST(EcefMath, ReferenceDotCrossNorm) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases("dot")) {
    EXPECT_TRUE(closeRel(num(c["outputs"]["value"]),
                         dot(vec(c["inputs"]["v1"]), vec(c["inputs"]["v2"])), 1e-12));
    ++checked;
  }
  for (const auto& c : referenceCases("cross")) {
    EXPECT_TRUE(closeVec(vec(c["outputs"]["value"]),
                         cross(vec(c["inputs"]["v1"]), vec(c["inputs"]["v2"])), 1e-12));
    ++checked;
  }
  for (const auto& c : referenceCases("norm")) {
    // Includes (1e-200, 0, 0): the reference's 0 and swath's 1e-200 agree to 1e-12 absolute.
    EXPECT_TRUE(closeRel(num(c["outputs"]["value"]), norm(vec(c["inputs"]["v"])), 1e-12));
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 28);
}

TEST(EcefMath, ReferenceNormalized) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, departures = 0;
  for (const auto& c : referenceCases("normalized")) {
    const EcefVector v = vec(c["inputs"]["v"]);
    const EcefVector expected = vec(c["outputs"]["value"]);
    const EcefVector n = normalized(v);
    if (v.x == 1e300 && v.y == 1e300 && v.z == 1e300) {
      // QUIRKS rule 2: the reference's norm overflows and it returns (0, 0, 0); the direction
      // exists and swath returns it.
      EXPECT_EQ(expected.x, 0.0);
      const double third = 1.0 / std::sqrt(3.0);
      EXPECT_TRUE(closeVec({third, third, third}, n, 1e-15));
      ++departures;
    } else {
      // Includes the zero vector: NaN in both.
      EXPECT_TRUE(closeVec(expected, n, 1e-12)) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 28);
  EXPECT_EQ(departures, 1);
}

TEST(EcefMath, ReferenceProjectionAndRejection) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, departures = 0;
  for (const char* function : {"projection", "rejection"}) {
    for (const auto& c : referenceCases(function)) {
      const EcefVector v1 = vec(c["inputs"]["v1"]), v2 = vec(c["inputs"]["v2"]);
      const EcefVector expected = vec(c["outputs"]["value"]);
      const EcefVector got =
          std::string(function) == "projection" ? projection(v1, v2) : rejection(v1, v2);
      if (v2.x == 1e-200 && v2.y == 1e-200 && v2.z == 0.0) {
        // QUIRKS rule 2: v2.v2 underflows to 0 in the reference (NaN); the projection of
        // (1e-200, 0, 0) onto (1, 1, 0) * 1e-200 is (5e-201, 5e-201, 0).
        EXPECT_TRUE(allNaN(expected));
        const EcefVector p = {5e-201, 5e-201, 0.0};
        const EcefVector want = std::string(function) == "projection" ? p : v1 - p;
        EXPECT_NEAR(got.x / 1e-201, want.x / 1e-201, 1e-14);
        EXPECT_NEAR(got.y / 1e-201, want.y / 1e-201, 1e-14);
        EXPECT_EQ(got.z, 0.0);
        ++departures;
      } else {
        // Includes projection onto the zero vector: NaN in both.
        EXPECT_TRUE(closeVec(expected, got, 1e-12)) << function << " " << c["id"];
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 56);
  EXPECT_EQ(departures, 1);
}

TEST(EcefMath, ReferenceOperators) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, departures = 0;
  for (const auto& c : referenceCases("EcefVector_operators")) {
    const EcefVector v1 = vec(c["inputs"]["v1"]), v2 = vec(c["inputs"]["v2"]);
    const double s = num(c["inputs"]["s"]);
    const auto& out = c["outputs"];
    EXPECT_TRUE(closeVec(vec(out["s*v1"]), s * v1, 1e-12)) << c["id"];
    EXPECT_TRUE(closeVec(vec(out["v1*s"]), v1 * s, 1e-12)) << c["id"];
    EXPECT_TRUE(closeVec(vec(out["v1+v2"]), v1 + v2, 1e-12)) << c["id"];
    EXPECT_TRUE(closeVec(vec(out["v1-v2"]), v1 - v2, 1e-12)) << c["id"];
    const EcefVector q = v1 / s;
    if (std::isfinite(1.0 / s) && s != 0.0) {
      EXPECT_TRUE(closeVec(vec(out["v1/s"]), q, 1e-12)) << c["id"];
    } else {
      // QUIRKS U11: the reference's (1/s) * v overflows for s = 1e-310 (and gives NaN for 0 / s);
      // swath divides each component. Where 1/s is infinite because s is zero, both agree.
      const EcefVector ref = vec(out["v1/s"]);
      if (s == 0.0) {
        EXPECT_TRUE(closeVec(ref, q, 0.0)) << c["id"];
      } else {
        ++departures;
      }
      EXPECT_TRUE(closeRel(v1.x / s, q.x, 0.0));
      EXPECT_TRUE(closeRel(v1.y / s, q.y, 0.0));
      EXPECT_TRUE(closeRel(v1.z / s, q.z, 0.0));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 21);
  EXPECT_GT(departures, 0);
}

TEST(EcefMath, DivisionIsComponentWise) {
  // QUIRKS U11, by hand: 1e-200 / 1e-310 = 1e110 and 0 / 1e-310 = 0 (the reference: inf, NaN).
  const EcefVector q = EcefVector{1e-200, 0.0, -3.0} / 1e-310;
  // 1e-310 is subnormal (about 44 significant bits), hence the tolerance.
  EXPECT_TRUE(closeRel(1e110, q.x, 1e-13));
  EXPECT_EQ(q.y, 0.0);
  EXPECT_EQ(q.z, -kInf);
  // 3 / 2.5 is 1.2 correctly rounded; 3 * (1 / 2.5) is not.
  EXPECT_EQ((EcefVector{1.0, 2.0, 3.0} / 2.5).z, 1.2);
}

TEST(EcefMath, NormWithoutOverflowOrUnderflow) {
  EXPECT_EQ(norm({3.0, 4.0, 12.0}), 13.0);
  EXPECT_TRUE(closeRel(5e300, norm({3e300, 4e300, 0.0}), 1e-15));
  EXPECT_NEAR(norm({3e-300, -4e-300, 0.0}) / 1e-300, 5.0, 1e-15);
  EXPECT_EQ(norm({0.0, 0.0, 0.0}), 0.0);
  EXPECT_EQ(norm({kInf, 1.0, 0.0}), kInf);
  EXPECT_TRUE(std::isnan(norm({std::nan(""), kInf, 0.0})));
}

TEST(EcefMath, NormalizedZeroAndNonFiniteAreNaN) {
  EXPECT_TRUE(allNaN(normalized({0.0, 0.0, 0.0})));
  EXPECT_TRUE(allNaN(normalized({kInf, 0.0, 0.0})));
  EXPECT_TRUE(allNaN(normalized({std::nan(""), 1.0, 0.0})));
  const EcefVector tiny = normalized({0.0, 3e-320, 4e-320});
  EXPECT_NEAR(tiny.y, 0.6, 1e-4);  // subnormal inputs carry only a few digits
  EXPECT_NEAR(tiny.z, 0.8, 1e-4);
}

TEST(EcefMath, ProjectionPlusRejectionIsTheVector) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double scale1 = std::pow(10.0, 8 * unit(rng)), scale2 = std::pow(10.0, 8 * unit(rng));
    const EcefVector v1{scale1 * unit(rng), scale1 * unit(rng), scale1 * unit(rng)};
    const EcefVector v2{scale2 * unit(rng), scale2 * unit(rng), scale2 * unit(rng)};
    const EcefVector p = projection(v1, v2), r = rejection(v1, v2);
    const double n1 = norm(v1);
    const EcefVector sum = p + r;
    EXPECT_NEAR(sum.x, v1.x, 1e-15 * n1);
    EXPECT_NEAR(sum.y, v1.y, 1e-15 * n1);
    EXPECT_NEAR(sum.z, v1.z, 1e-15 * n1);
    // The rejection is orthogonal to v2, the projection parallel to it.
    EXPECT_NEAR(dot(r, normalized(v2)), 0.0, 1e-14 * n1);
    const EcefVector c = cross(p, normalized(v2));
    EXPECT_NEAR(norm(c), 0.0, 1e-14 * n1);
    EXPECT_NEAR(norm(normalized(v1)), 1.0, 1e-15);
  }
}

TEST(EcefMath, CrossIsOrthogonalAndRightHanded) {
  const EcefVector z = cross({1.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
  EXPECT_EQ(z.x, 0.0);
  EXPECT_EQ(z.y, 0.0);
  EXPECT_EQ(z.z, 1.0);
  const EcefVector a{1.0, 2.0, 3.0}, b{-4.0, 0.5, 2.0};
  const EcefVector c = cross(a, b);
  EXPECT_EQ(dot(c, a), 0.0);
  EXPECT_EQ(dot(c, b), 0.0);
  EXPECT_EQ(dot(a, b), -4.0 + 1.0 + 6.0);
}

}  // namespace
}  // namespace swath
