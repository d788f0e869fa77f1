#include <gtest/gtest.h>
#include <swath/utilities.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::num;
using test::nums;

// Test-local versions of the two distortion models the reference data was made with (the
// library's models are another file's business). Both map undistorted to distorted.

// TRANSVERSE (ISIS / usgscsm): 20 coefficients, x[10] then y[10], on the terms
// 1, x, y, x^2, xy, y^2, x^3, x^2 y, x y^2, y^3.
void transverse(double x, double y, double& dx, double& dy, const std::vector<double>& c) {
  const std::array<double, 10> t = {1.0,   x,     y,         x * x,     x * y,
                                    y * y, x * x * x, x * x * y, x * y * y, y * y * y};
  dx = 0.0;
  dy = 0.0;
  for (int i = 0; i < 10; ++i) {
    dx += c[i] * t[i];
    dy += c[10 + i] * t[i];
  }
}

void transverseJacobian(double x, double y, double* j, const std::vector<double>& c) {
  const std::array<double, 10> tx = {0.0, 1.0, 0.0, 2 * x, y, 0.0, 3 * x * x, 2 * x * y, y * y,
                                     0.0};
  const std::array<double, 10> ty = {0.0,   0.0, 1.0,       0.0,           x,
                                     2 * y, 0.0, x * x,     2 * x * y,     3 * y * y};
  j[0] = j[1] = j[2] = j[3] = 0.0;
  for (int i = 0; i < 10; ++i) {
    j[0] += c[i] * tx[i];
    j[1] += c[i] * ty[i];
    j[2] += c[10 + i] * tx[i];
    j[3] += c[10 + i] * ty[i];
  }
}

// RADTAN (OpenCV's Brown-Conrady form) on normalised coordinates: k1, k2, p1, p2, k3.
void radtan(double x, double y, double& dx, double& dy, const std::vector<double>& c) {
  const double k1 = c[0], k2 = c[1], p1 = c[2], p2 = c[3], k3 = c[4];
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  dx = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  dy = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
}

void radtanJacobian(double x, double y, double* j, const std::vector<double>& c) {
  const double k1 = c[0], k2 = c[1], p1 = c[2], p2 = c[3], k3 = c[4];
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double dRadialDr2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
  j[0] = radial + 2.0 * x * x * dRadialDr2 + 2.0 * p1 * y + 6.0 * p2 * x;
  j[1] = 2.0 * x * y * dRadialDr2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j[2] = 2.0 * x * y * dRadialDr2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j[3] = radial + 2.0 * y * y * dRadialDr2 + 6.0 * p1 * y + 2.0 * p2 * x;
}

using Distortion = void (*)(double, double, double&, double&, const std::vector<double>&);
using Jacobian = void (*)(double, double, double*, const std::vector<double>&);

double residual(Distortion f, const std::vector<double>& c, double dx, double dy, double ux,
                double uy) {
  double fx = 0.0, fy = 0.0;
  f(ux, uy, fx, fy, c);
  return std::abs(dx - fx) + std::abs(dy - fy);
}

// Synthetic coefficients of the size real cameras have (made up here, not read from an ISD).
const std::vector<double> kTransverse = {0.0,     1.0018, 0.0, 0.0, -5.1e-4, 0.0, 1.0e-5,
                                         0.0,     1.0e-5, 0.0, 0.0, 0.0,     1.0, 9.1e-4,
                                         0.0,     3.6e-4, 0.0, 1.0e-5, 0.0,  1.0e-5};
const std::vector<double> kRadtan = {-0.28, 0.07, 1.2e-4, -3.5e-4, 0.01};

TEST(NewtonRaphsonHelpers, JacobiansMatchCentralDifferences) {
  const double h = 1e-6;
  for (const auto& [f, jac, c, scale] :
       {std::tuple{Distortion(transverse), Jacobian(transverseJacobian), kTransverse, 7.0},
        std::tuple{Distortion(radtan), Jacobian(radtanJacobian), kRadtan, 0.6}}) {
    for (double x = -scale; x <= scale; x += scale / 3) {
      for (double y = -scale; y <= scale; y += scale / 4) {
        double j[4];
        jac(x, y, j, c);
        double fxp, fyp, fxm, fym;
        f(x + h, y, fxp, fyp, c);
        f(x - h, y, fxm, fym, c);
        EXPECT_NEAR(j[0], (fxp - fxm) / (2 * h), 1e-7);
        EXPECT_NEAR(j[2], (fyp - fym) / (2 * h), 1e-7);
        f(x, y + h, fxp, fyp, c);
        f(x, y - h, fxm, fym, c);
        EXPECT_NEAR(j[1], (fxp - fxm) / (2 * h), 1e-7);
        EXPECT_NEAR(j[3], (fyp - fym) / (2 * h), 1e-7);
      }
    }
  }
}

TEST(NewtonRaphson, ReferenceCases) {
  SWATH_REQUIRE_SHARED();
  const auto& cases = test::reference("utilities.json")["functions"]["newtonRaphson"]["cases"];
  int compared = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE("case " + std::to_string(c["id"].get<int>()));
    const auto& in = c["inputs"];
    const bool isTransverse = in["functions"].get<std::string>() == "transverse";
    const Distortion f = isTransverse ? transverse : radtan;
    const Jacobian jac = isTransverse ? transverseJacobian : radtanJacobian;
    const std::vector<double> coeffs = nums(in["opticalDistCoeffs"]);
    ASSERT_EQ(coeffs.size(), isTransverse ? 20u : 5u);
    const double dx = num(in["dx"]);
    const double dy = num(in["dy"]);
    const double tolerance = num(in["tolerance"]);
    double ux = std::numeric_limits<double>::quiet_NaN();
    double uy = ux;
    newtonRaphson(dx, dy, ux, uy, coeffs, isTransverse ? TRANSVERSE : RADTAN, tolerance, f, jac);
    const double refX = num(c["outputs"]["ux"]);
    const double refY = num(c["outputs"]["uy"]);
    ++compared;
    if (std::all_of(coeffs.begin(), coeffs.end(), [](double v) { return v == 0.0; })) {
      // QUIRKS D8: a singular Jacobian returns the latest iterate, here the input.
      EXPECT_EQ(ux, refX);
      EXPECT_EQ(uy, refY);
      continue;
    }
    // swath's criterion (QUIRKS U8): the residual is within the tolerance.
    const double mine = residual(f, coeffs, dx, dy, ux, uy);
    EXPECT_LE(mine, tolerance);
    // The same undistorted point as the reference, to within what both residuals allow:
    // |u - u_ref| <= ||J^-1||_inf (r + r_ref), doubled for the curvature in between.
    double j[4];
    jac(refX, refY, j, coeffs);
    const double det = j[0] * j[3] - j[1] * j[2];
    const double inverseNorm =
        std::max(std::abs(j[3]) + std::abs(j[1]), std::abs(j[2]) + std::abs(j[0])) /
        std::abs(det);
    const double theirs = residual(f, coeffs, dx, dy, refX, refY);
    const double bound = 2.0 * inverseNorm * (mine + theirs) + 4e-16 * (1.0 + std::abs(refX));
    EXPECT_NEAR(ux, refX, bound);
    EXPECT_NEAR(uy, refY, bound);
  }
  EXPECT_EQ(compared, static_cast<int>(cases.size()));
}

TEST(NewtonRaphson, UndoesTheDistortionOverTheDetector) {
  for (const auto& [f, jac, c, scale, type] :
       {std::tuple{Distortion(transverse), Jacobian(transverseJacobian), kTransverse, 8.0,
                   TRANSVERSE},
        std::tuple{Distortion(radtan), Jacobian(radtanJacobian), kRadtan, 0.6, RADTAN}}) {
    for (int iy = -10; iy <= 10; ++iy) {
      for (int ix = -10; ix <= 10; ++ix) {
        const double x = scale * ix / 10.0;
        const double y = scale * iy / 10.0;
        double dx = 0.0, dy = 0.0;
        f(x, y, dx, dy, c);
        double ux = 0.0, uy = 0.0;
        newtonRaphson(dx, dy, ux, uy, c, type, 1e-12, f, jac);
        EXPECT_LE(residual(f, c, dx, dy, ux, uy), 1e-12);
        EXPECT_NEAR(ux, x, 1e-11) << x << ", " << y;
        EXPECT_NEAR(uy, y, 1e-11) << x << ", " << y;
      }
    }
  }
}

TEST(NewtonRaphson, StopsOnTheResidualNotOnTheDistortedValue) {
  // QUIRKS U8: f(x) = x - 0.5 is 0 at d = 0.5, which the reference's first test takes for
  // convergence; the point that distorts to d is u = 1.
  const std::vector<double> c = {-0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                                 0.0,  0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double ux = 0.0, uy = 0.0;
  newtonRaphson(0.5, 0.0, ux, uy, c, TRANSVERSE, 1e-3, transverse, transverseJacobian);
  EXPECT_NEAR(ux, 1.0, 1e-12);
  EXPECT_NEAR(uy, 0.0, 1e-12);
}

TEST(NewtonRaphson, SmallButRegularJacobianIsSolved) {
  // det J = 2e-8, below the reference's absolute 1e-6, but perfectly conditioned (QUIRKS D8).
  std::vector<double> c(20, 0.0);
  c[1] = 1e-4;
  c[12] = 2e-4;
  double ux = 0.0, uy = 0.0;
  newtonRaphson(3e-4, -4e-4, ux, uy, c, TRANSVERSE, 1e-15, transverse, transverseJacobian);
  EXPECT_NEAR(ux, 3.0, 1e-10);
  EXPECT_NEAR(uy, -2.0, 1e-10);
}

TEST(NewtonRaphson, SingularJacobianReturnsTheLatestIterate) {
  double ux = 0.0, uy = 0.0;
  const std::vector<double> zero(20, 0.0);
  newtonRaphson(1.0, 2.0, ux, uy, zero, TRANSVERSE, 1e-6, transverse, transverseJacobian);
  EXPECT_EQ(ux, 1.0);
  EXPECT_EQ(uy, 2.0);
  // Rank one: (x, y) -> (x, x).
  std::vector<double> rankOne(20, 0.0);
  rankOne[1] = 1.0;
  rankOne[11] = 1.0;
  newtonRaphson(1.0, 2.0, ux, uy, rankOne, TRANSVERSE, 1e-6, transverse, transverseJacobian);
  EXPECT_EQ(ux, 1.0);
  EXPECT_EQ(uy, 2.0);
}

TEST(NewtonRaphson, AtMostTwentySteps) {
  // f = 2u with a Jacobian that claims the identity: u -> d - u forever, never converging.
  int calls = 0;
  const auto f = [&calls](double x, double y, double& fx, double& fy,
                           const std::vector<double>&) {
    ++calls;
    fx = 2.0 * x;
    fy = 2.0 * y;
  };
  const auto jac = [](double, double, double* j, const std::vector<double>&) {
    j[0] = 1.0;
    j[1] = 0.0;
    j[2] = 0.0;
    j[3] = 1.0;
  };
  double ux = 0.0, uy = 0.0;
  newtonRaphson(1.0, -1.0, ux, uy, {}, TRANSVERSE, 1e-6, f, jac);
  EXPECT_EQ(calls, 21);  // 20 steps, and the residual of the last iterate
  EXPECT_EQ(ux, 1.0);    // the latest iterate: the even steps return to d
  EXPECT_EQ(uy, -1.0);
}

TEST(NewtonRaphson, NanInputGivesNan) {
  double ux = 0.0, uy = 0.0;
  newtonRaphson(std::numeric_limits<double>::quiet_NaN(), 1.0, ux, uy, kRadtan, RADTAN, 1e-6,
                radtan, radtanJacobian);
  EXPECT_TRUE(std::isnan(ux));
}

}  // namespace
}  // namespace swath
