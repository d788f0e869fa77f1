// swath's own sine and cosine (sin_cos.h), which the SIMD lanes repeat: within an ulp of the C
// library's over the angles the ellipsoid meets and far beyond, accurate next to multiples of
// pi/2, and the library's own values outside the polynomial's range.
#include <gtest/gtest.h>
#include <swath/sin_cos.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "bitwise.h"

namespace swath {
namespace {

/// Units in the last place between two doubles of the same sign (or both zero).
double ulpsApart(double a, double b) {
  if (a == b) return 0.0;
  const double scale = std::max(std::abs(a), std::abs(b));
  return std::abs(a - b) / (std::nextafter(scale, std::numeric_limits<double>::infinity()) - scale);
}

void expectNearLibrary(double x) {
  double s = 0.0, c = 0.0;
  sinCos(x, s, c);
  EXPECT_LE(ulpsApart(s, std::sin(x)), 1.0) << "sin " << x;
  EXPECT_LE(ulpsApart(c, std::cos(x)), 1.0) << "cos " << x;
}

TEST(SinCos, WithinAnUlpOfTheLibraryOverLatitudesLongitudesAndBeyond) {
  for (const double range : {std::numbers::pi / 4, std::numbers::pi, 100.0, kSinCosPolynomialRange}) {
    for (const double x : test::uniform(20000, -range, range, 31)) expectNearLibrary(x);
  }
  for (const double x : {0.0, -0.0, 1e-300, -1e-20, 1e-8, 0.5, 0.7853981633974483}) {
    expectNearLibrary(x);
  }
}

TEST(SinCos, KeepsItsDigitsNextToMultiplesOfHalfPi) {
  // The double nearest k pi/2 and its neighbours: cos(pi/2) is 6.1e-17, all of it reduction.
  for (int k = -64; k <= 64; ++k) {
    double x = k * (std::numbers::pi / 2);
    for (int step = 0; step < 4; ++step) x = std::nextafter(x, -1e300);
    for (int step = 0; step < 9; ++step) {
      expectNearLibrary(x);
      x = std::nextafter(x, 1e300);
    }
  }
  double s = 0.0, c = 0.0;
  sinCos(std::numbers::pi / 2, s, c);
  EXPECT_EQ(s, 1.0);
  EXPECT_NEAR(c, 6.123233995736766e-17, 1e-32);
}

TEST(SinCos, BeyondItsRangeAndForNonFiniteAnglesIsTheLibrary) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double x : {std::nextafter(kSinCosPolynomialRange, inf), 1e6, -3e8, 1e300}) {
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    EXPECT_TRUE(test::sameBits(std::sin(x), s)) << x;
    EXPECT_TRUE(test::sameBits(std::cos(x), c)) << x;
  }
  for (const double x : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
}

}  // namespace
}  // namespace swath
