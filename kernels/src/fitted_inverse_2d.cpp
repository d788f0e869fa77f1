// The fit of fitted_inverse_2d.h: the domain from the map's Jacobian, the exact inverse by
// the generic solver, least squares by Eigen, the check on a denser grid.
#include <swath/distortion/fitted_inverse_2d.h>
#include <swath/distortion/newton_solver.h>
#include <swath/point_status.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <vector>

namespace swath::distortion {
namespace {

using Map = std::function<Point2<double>(double, double)>;
using Jacobian = std::function<Jacobian2<double>(double, double)>;
using Fit = FitLimits;

/// fitOn's error where a solve fails or the fit is not finite.
constexpr double kNoFit = std::numeric_limits<double>::infinity();

/// The largest entry of |J(p) - J(0)| over a grid of the square [-r, r]^2 about p = 0.
double slopeChange(const Jacobian& jacobian, const Jacobian2<double>& j0, double r) {
  double worst = 0.0;
  for (int i = 0; i < Fit::kSlopeGrid; ++i) {
    for (int k = 0; k < Fit::kSlopeGrid; ++k) {
      const double x = -r + 2.0 * r * i / (Fit::kSlopeGrid - 1);
      const double y = -r + 2.0 * r * k / (Fit::kSlopeGrid - 1);
      const Jacobian2<double> j = jacobian(x, y);
      const double e = std::max({std::abs(j.xx - j0.xx), std::abs(j.xy - j0.xy),
                                 std::abs(j.yx - j0.yx), std::abs(j.yy - j0.yy)});
      if (!(e <= worst)) worst = e;  // a NaN counts as the worst
    }
  }
  return worst;
}

/// R of the file comment: the last radius, 1 % apart from 1e-3 mm, at which the Jacobian
/// has moved by at most kDomainSlope (0 when not even 1e-3 mm holds).
double slopeRadius(const Jacobian& jacobian) {
  const Jacobian2<double> j0 = jacobian(0.0, 0.0);
  const double det = j0.xx * j0.yy - j0.xy * j0.yx;
  // A map singular at its centre has no inverse to fit (simpleFramerISD's, QUIRKS D8).
  if (!(std::abs(det) > 1e-6 * (std::abs(j0.xx * j0.yy) + std::abs(j0.xy * j0.yx)))) return 0.0;
  double inside = 0.0;
  for (double r = 1e-3; r <= 1e5; r *= 1.01) {
    if (!(slopeChange(jacobian, j0, r) <= Fit::kDomainSlope)) return inside;
    inside = r;
  }
  return inside;
}

/// The exact inverse (to rounding) at t, or false where the solver does not converge.
bool invertExactly(const Map& map, const Jacobian& jacobian, double tx, double ty, double& x,
                   double& y) {
  SolveOptions exact;
  exact.precision = 1e-13;
  exact.tolerance = 1e-10;
  const Solution<double> s = solveFromIdentity(map, jacobian, tx, ty, exact);
  x = s.x;
  y = s.y;
  return s.status == static_cast<double>(PointStatus::ok);
}

/// The monomials u^i v^j of Q, total degree d, in the coefficient order of FittedInverse2d.
Eigen::RowVectorXd monomials(double u, double v, int d) {
  Eigen::RowVectorXd row(static_cast<Eigen::Index>(fittedTerms(d)));
  Eigen::Index k = 0;
  double ui = 1.0;
  for (int i = 0; i <= d; ++i, ui *= u) {
    double vj = 1.0;
    for (int j = 0; j <= d - i; ++j, vj *= v) row(k++) = ui * vj;
  }
  return row;
}

/// Fits Q of degree d on the square of half-width h about `fit`'s centre; returns its largest
/// error at the nodes and on the check grid, or infinity where a solve fails.
double fitOn(const Map& map, const Jacobian& jacobian, int d, double h, FittedPolynomial2d& fit) {
  const int n = d + 4;  // Chebyshev nodes per side: (d + 4)^2 against (d + 1)(d + 2) / 2 terms
  const auto terms = static_cast<Eigen::Index>(fittedTerms(d));
  Eigen::MatrixXd a(n * n, terms);
  Eigen::MatrixXd b(n * n, 2);
  std::vector<double> nodes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) nodes[i] = -std::cos(std::numbers::pi * (i + 0.5) / n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const Eigen::Index row = i * n + k;
      const double tx = fit.centerX + h * nodes[i];
      const double ty = fit.centerY + h * nodes[k];
      double x = 0.0;
      double y = 0.0;
      if (!invertExactly(map, jacobian, tx, ty, x, y)) return kNoFit;
      a.row(row) = monomials(nodes[i], nodes[k], d);
      b(row, 0) = x - tx;
      b(row, 1) = y - ty;
    }
  }
  const Eigen::MatrixXd q = a.colPivHouseholderQr().solve(b);
  if (!q.allFinite()) return kNoFit;
  double worst = 0.0;
  auto check = [&](double u, double v) {
    const double tx = fit.centerX + h * u;
    const double ty = fit.centerY + h * v;
    double x = 0.0;
    double y = 0.0;
    if (!invertExactly(map, jacobian, tx, ty, x, y)) return false;
    const Eigen::RowVectorXd m = monomials(u, v, d);
    const double e =
        std::max(std::abs(tx + m.dot(q.col(0)) - x), std::abs(ty + m.dot(q.col(1)) - y));
    if (!(e <= worst)) worst = e;
    return true;
  };
  for (int i = 0; i < Fit::kCheck; ++i) {
    for (int k = 0; k < Fit::kCheck; ++k) {
      if (!check(-1.0 + 2.0 * i / (Fit::kCheck - 1), -1.0 + 2.0 * k / (Fit::kCheck - 1))) {
        return kNoFit;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      if (!check(nodes[i], nodes[k])) return kNoFit;
    }
  }
  for (Eigen::Index k = 0; k < terms; ++k) {
    fit.qx[static_cast<std::size_t>(k)] = q(k, 0);
    fit.qy[static_cast<std::size_t>(k)] = q(k, 1);
  }
  fit.halfWidth = h;
  return worst;
}

}  // namespace

FittedPolynomial2d fitPolynomial2d(const Map& map, const Jacobian& jacobian, int degree) {
  FittedPolynomial2d fit;
  if (degree < 1 || degree > Fit::kMaxDegree) return fit;
  double h = slopeRadius(jacobian);
  if (!(h > 0.0)) return fit;
  const Point2<double> c = map(0.0, 0.0);
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return fit;
  fit.centerX = c.x;
  fit.centerY = c.y;
  for (int attempt = 0; attempt < Fit::kAttempts; ++attempt) {
    const double error = fitOn(map, jacobian, degree, h, fit);
    if (error <= Fit::kFitError) {
      fit.worstError = error;
      fit.fitted = true;
      return fit;
    }
    // The error grows about as h^(d + 1): aim at 0.9 of the predicted width.
    double shrink = 0.5;
    if (std::isfinite(error)) {
      shrink = 0.9 * std::pow(Fit::kFitError / error, 1.0 / (degree + 1));
      shrink = std::clamp(shrink, 0.25, 0.9);
    }
    h *= shrink;
  }
  return FittedPolynomial2d{};
}

}  // namespace swath::distortion
