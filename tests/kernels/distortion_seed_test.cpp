// The seed-compatible face: usgscsm's signatures and fall-backs, minus its silent failures.
#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

namespace swath {
namespace {

// The seed's newtonRaphson takes these two as std::function arguments.
static_assert(std::is_convertible_v<
              decltype(&computeTransverseDistortion),
              std::function<void(double, double, double&, double&, std::vector<double> const&)>>);
static_assert(std::is_convertible_v<
              decltype(&radTanDistortionJacobian),
              std::function<void(double, double, double*, std::vector<double> const&)>>);

std::vector<double> simpleFramerCoeffs() {
  // simpleFramerISD.json: x and y both [0, 1, 0, ...]: dy = ux, singular everywhere.
  std::vector<double> c(20, 0.0);
  c[1] = 1.0;
  c[11] = 1.0;
  return c;
}

// D8: the seed face returns the latest iterate (here the input), as the seed documents; the
// own face says `singular`.
TEST(DistortionSeed, SingularTransverseReturnsLatestIterate) {
  double ux = 0, uy = 0;
  removeDistortion(0.3, -0.2, ux, uy, simpleFramerCoeffs(), 50.0, TRANSVERSE);
  EXPECT_EQ(ux, 0.3);
  EXPECT_EQ(uy, -0.2);
  const DistortionModel model(TRANSVERSE, simpleFramerCoeffs(), 50.0);
  const DistortionPoint p = removeDistortionPoint(model, 0.3, -0.2);
  EXPECT_EQ(p.status, PointStatus::singular);
  EXPECT_EQ(p.x, 0.3);
  EXPECT_EQ(p.y, -0.2);
  EXPECT_EQ(p.iterations, 1);
}

// The scale-aware singularity test: scaling the map's units (coefficients of degree n by
// s^(1-n)) must not change whether it is singular. A well-conditioned but tiny Jacobian
// (det 1e-8, below the reference's absolute 1e-6) still converges.
TEST(DistortionSeed, SingularityTestIsScaleAware) {
  std::vector<double> c(20, 0.0);
  c[1] = 1e-4;   // dx = 1e-4 ux
  c[12] = 1e-4;  // dy = 1e-4 uy
  const DistortionModel model(TRANSVERSE, c, 50.0);
  const DistortionPoint p = removeDistortionPoint(model, 2e-4, -1e-4);
  EXPECT_EQ(p.status, PointStatus::ok);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, -1.0, 1e-12);
}

TEST(DistortionSeed, TransverseFunctionsAreTheCubic) {
  std::vector<double> c(20);
  for (int i = 0; i < 20; ++i) c[i] = 0.1 * (i + 1) * (i % 3 == 0 ? -1 : 1);
  const double x = 0.7, y = -1.3;
  const double m[10] = {1, x, y, x * x, x * y, y * y, x * x * x, x * x * y, x * y * y, y * y * y};
  double ex = 0, ey = 0;
  for (int i = 0; i < 10; ++i) {
    ex += c[i] * m[i];
    ey += c[10 + i] * m[i];
  }
  double dx, dy;
  computeTransverseDistortion(x, y, dx, dy, c);
  EXPECT_NEAR(dx, ex, 1e-14);
  EXPECT_NEAR(dy, ey, 1e-14);
  double j[4];
  transverseDistortionJacobian(x, y, j, c);
  // d/dx of the x cubic by hand.
  EXPECT_NEAR(j[0], c[1] + 2 * c[3] * x + c[4] * y + 3 * c[6] * x * x + 2 * c[7] * x * y +
                        c[8] * y * y, 1e-14);
  EXPECT_NEAR(j[3], c[12] + c[14] * x + 2 * c[15] * y + c[17] * x * x + 2 * c[18] * x * y +
                        3 * c[19] * y * y, 1e-14);
  EXPECT_THROW(computeTransverseDistortion(x, y, dx, dy, std::vector<double>(10)), Error);
}

TEST(DistortionSeed, RadTanFunctionsAreOpenCvsModel) {
  const std::vector<double> c{0.1, 0.0, 0.0, 0.0, 0.0};  // k1 only: d = x (1 + k1 r^2)
  double dx, dy;
  computeRadTanDistortion(0.3, 0.4, dx, dy, c);
  EXPECT_NEAR(dx, 0.3 * 1.025, 1e-15);
  EXPECT_NEAR(dy, 0.4 * 1.025, 1e-15);
  const std::vector<double> tangential{0.0, 0.0, 0.01, 0.02, 0.0};
  computeRadTanDistortion(0.3, 0.4, dx, dy, tangential);
  // x + 2 p1 x y + p2 (r2 + 2 x^2), y + p1 (r2 + 2 y^2) + 2 p2 x y
  EXPECT_NEAR(dx, 0.3 + 2 * 0.01 * 0.12 + 0.02 * (0.25 + 0.18), 1e-15);
  EXPECT_NEAR(dy, 0.4 + 0.01 * (0.25 + 0.32) + 2 * 0.02 * 0.12, 1e-15);
  double j[4];
  radTanDistortionJacobian(0.0, 0.0, j, c);
  EXPECT_EQ(j[0], 1.0);
  EXPECT_EQ(j[1], 0.0);
  EXPECT_EQ(j[2], 0.0);
  EXPECT_EQ(j[3], 1.0);
  try {
    computeRadTanDistortion(0, 0, dx, dy, {1.0, 2.0});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.getFunction(), "computeRadTanDistortion");
  }
}

// RADTAN's focal length: d = f radtan(u / f).
TEST(DistortionSeed, RadTanScalesByFocalLength) {
  const std::vector<double> c{0.1, 0.0, 0.0, 0.0, 0.0};
  double dx, dy;
  applyDistortion(30.0, 40.0, dx, dy, c, 100.0, RADTAN);
  EXPECT_NEAR(dx, 30.0 * 1.025, 1e-13);
  EXPECT_NEAR(dy, 40.0 * 1.025, 1e-13);
  double ux, uy;
  removeDistortion(dx, dy, ux, uy, c, 100.0, RADTAN);
  EXPECT_NEAR(ux, 30.0, 1e-12);
  EXPECT_NEAR(uy, 40.0, 1e-12);
}

// D3: one to three RADIAL coefficients, the missing ones zero; four is an error.
TEST(DistortionSeed, RadialTakesOneToThreeCoefficients) {
  double ux, uy;
  removeDistortion(3.0, 4.0, ux, uy, {0.01}, 1.0, RADIAL);
  EXPECT_NEAR(ux, 3.0 * 0.99, 1e-15);
  EXPECT_NEAR(uy, 4.0 * 0.99, 1e-15);
  removeDistortion(3.0, 4.0, ux, uy, {0.01, 1e-3}, 1.0, RADIAL);
  EXPECT_NEAR(ux, 3.0 * (1 - 0.01 - 25e-3), 1e-15);
  EXPECT_THROW(removeDistortion(3.0, 4.0, ux, uy, {0.0, 0.0, 0.0, 0.0}, 1.0, RADIAL), Error);
  EXPECT_THROW(applyDistortion(3.0, 4.0, ux, uy, {}, 1.0, RADIAL), Error);
}

// A point with no solution gives NaN in the seed face and `outOfDomain` in swath's own, never
// the input (QUIRKS rule 2): RADIAL apply beyond the maximum of |u|(|d|).
TEST(DistortionSeed, NoSolutionIsNaNNotTheInput) {
  // k1 = 1e-3: |u| = s (1 - 1e-3 s^2) peaks at s = sqrt(1000 / 3), |u| = 12.17 mm.
  const std::vector<double> c{0.0, 1e-3, 0.0};
  double dx, dy;
  applyDistortion(20.0, 0.0, dx, dy, c, 1.0, RADIAL);
  EXPECT_TRUE(std::isnan(dx) && std::isnan(dy));
  applyDistortion(12.0, 0.0, dx, dy, c, 1.0, RADIAL);
  EXPECT_NEAR(dx * (1 - 1e-3 * dx * dx), 12.0, 1e-12);
  EXPECT_EQ(dy, 0.0);
  const DistortionModel model(RADIAL, c, 1.0);
  EXPECT_EQ(applyDistortionPoint(model, 20.0, 0.0).status, PointStatus::outOfDomain);
  EXPECT_EQ(applyDistortionPoint(model, 0.0, -12.1).status, PointStatus::ok);
}

// D6: LRO NAC and KPLO apply solve properly beyond |y| = 40 mm, NaN only with no real root.
TEST(DistortionSeed, LineCamerasSolveBeyondFortyMillimetres) {
  double dx, dy;
  applyDistortion(1.0, 45.0, dx, dy, {1.81e-5}, 699.62, LROLROCNAC);
  EXPECT_EQ(dx, 1.0);
  EXPECT_NEAR(dy / (1 + 1.81e-5 * dy * dy), 45.0, 1e-12);
  applyDistortion(1.0, 120.0, dx, dy, {1.81e-5}, 699.62, LROLROCNAC);  // 4 k y^2 > 1
  EXPECT_TRUE(std::isnan(dx) && std::isnan(dy));
  applyDistortion(1.0, -45.0, dx, dy, {-1.741e-5}, 699.275, KPLOSHADOWCAM);
  EXPECT_NEAR(dy * (1 - 1.741e-5 * dy * dy), -45.0, 1e-12);
  // g(s) = s (1 + k s^2) peaks at 2 / (3 sqrt(-3 k)) = 92.3 mm.
  applyDistortion(1.0, 93.0, dx, dy, {-1.741e-5}, 699.275, KPLOSHADOWCAM);
  EXPECT_TRUE(std::isnan(dx) && std::isnan(dy));
}

TEST(DistortionSeed, LunarOrbiterTakesFourOrSix) {
  double ux, uy;
  EXPECT_THROW(removeDistortion(1, 1, ux, uy, {0, 0, 0, 0, 0}, 1.0, LUNARORBITER), Error);
  // With k0, k1: u = pc - (k0 + k1 r2) e, pc = d f, e = pc - c (D1), by hand at d = (10, 20).
  const std::vector<double> c{-3e-6, 8e-7, -1.11, 0.3, 2.7963e-4, -2.869e-8};
  removeDistortion(10.0, 20.0, ux, uy, c, 609.28, LUNARORBITER);
  const double f = 1 - 3e-5 + 1.6e-5;
  const double ex = 10 * f + 1.11, ey = 20 * f - 0.3;
  const double s = 2.7963e-4 - 2.869e-8 * (ex * ex + ey * ey);
  EXPECT_NEAR(ux, 10 * f - s * ex, 1e-13);
  EXPECT_NEAR(uy, 20 * f - s * ey, 1e-13);
}

TEST(DistortionSeed, NaNInGivesNaNOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double ux = 0, uy = 0;
  removeDistortion(nan, 1.0, ux, uy, {9.2e-6}, 150.0, DAWNFC);
  EXPECT_TRUE(std::isnan(ux) && std::isnan(uy));
  applyDistortion(1.0, nan, ux, uy, {1.81e-5}, 699.0, LROLROCNAC);
  EXPECT_TRUE(std::isnan(ux) && std::isnan(uy));
}

// D2: desiredPrecision and tolerance are read; an impossible tolerance with too few
// iterations is reported, not passed off as converged.
TEST(DistortionSeed, OwnFaceReportsNotConverged) {
  const DistortionModel model(KAGUYALISM,
                              std::vector<double>{-0.0725, -0.00096499, 0.00098441, 8.5773e-06,
                                                  -3.7438e-06, 0.0214, -0.0013796, 1.3502e-05,
                                                  2.7251e-06, -6.1938e-06},
                              72.45);
  // One step from the fitted start reaches 1e-6 mm (the default) but not 1e-14 mm.
  SolveOptions options;
  options.precision = 1e-14;
  options.tolerance = 1e-14;
  options.maxIterations = 1;
  const DistortionPoint p = applyDistortionPoint(model, 10.0, -12.0, options);
  EXPECT_EQ(p.status, PointStatus::notConverged);
  EXPECT_TRUE(std::isnan(p.x));
  options.maxIterations = 50;
  const DistortionPoint q = applyDistortionPoint(model, 10.0, -12.0, options);
  EXPECT_EQ(q.status, PointStatus::ok);
  EXPECT_GT(q.iterations, 1);
  EXPECT_LE(q.residual, 1e-12);
}

}  // namespace
}  // namespace swath
