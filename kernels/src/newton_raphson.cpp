#include <swath/utilities.h>

#include <cmath>

namespace swath {

namespace {

// The reference tries at most 20 times; swath takes at most 20 Newton steps (QUIRKS U8).
constexpr int kMaxNewtonSteps = 20;

// A Jacobian is treated as singular when |det J| <= kSingular * ||J||_F^2. For a 2x2 matrix
// |det J| = s1 * s2 and ||J||_F^2 = s1^2 + s2^2 (singular values s1 >= s2), so the ratio is
// about 1 / cond(J): this is a condition-number test, the same for a Jacobian in mm or in
// focal-length units, where the reference's |det J| < 1e-6 depends on the scale (QUIRKS D8).
constexpr double kSingular = 1e-13;

}  // namespace

void newtonRaphson(
    double dx, double dy, double& ux, double& uy, std::vector<double> const& opticalDistCoeffs,
    DistortionType /*distortionType*/, const double tolerance,
    std::function<void(double, double, double&, double&, std::vector<double> const&)>
        distortionFunction,
    std::function<void(double, double, double*, std::vector<double> const&)> distortionJacobian) {
  double x = dx;
  double y = dy;
  for (int step = 0;; ++step) {
    double fx = 0.0;
    double fy = 0.0;
    distortionFunction(x, y, fx, fy, opticalDistCoeffs);
    const double rx = dx - fx;
    const double ry = dy - fy;
    // The seed's test: the residual, |dx - f_x| + |dy - f_y| <= tolerance. A NaN residual ends
    // the search too (the latest iterate is returned).
    if (!(std::abs(rx) + std::abs(ry) > tolerance) || step == kMaxNewtonSteps) break;

    double j[4] = {0.0, 0.0, 0.0, 0.0};  // d f_x/dx, d f_x/dy, d f_y/dx, d f_y/dy
    distortionJacobian(x, y, j, opticalDistCoeffs);
    const double det = j[0] * j[3] - j[1] * j[2];
    const double frobenius2 = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
    // Singular (or NaN): return the latest iterate, as the seed documents (QUIRKS D8).
    if (!(std::abs(det) > kSingular * frobenius2)) break;
    // Solve J * delta = r by Cramer's rule.
    x += (j[3] * rx - j[1] * ry) / det;
    y += (j[0] * ry - j[2] * rx) / det;
  }
  ux = x;
  uy = y;
}

}  // namespace swath
