#pragma once
/// TRANSVERSE: a full cubic in x and y for each distorted coordinate (the ISIS/USGSCSM
/// "transverse" model of MESSENGER MDIS and the framing cameras; USGSCSM Distortion.cpp
/// computeTransverseDistortion).
///
///     apply (closed form):  dx = sum_i cx[i] m_i(ux, uy),  dy = sum_i cy[i] m_i(ux, uy),
///                           m = (1, x, y, x^2, x y, y^2, x^3, x^2 y, x y^2, y^3)
///     remove:               Newton on the 2-D map (newton_solver.h), from the fitted
///                           approximate inverse (fitted_inverse_2d.h) inside its domain,
///                           from d refined by fixed-point steps beyond it,
///                           with the map and its Jacobian in nested (Horner) form in x and
///                           y (hornerMap): every term, no branch on a zero coefficient, 18
///                           products and 18 sums a map instead of the monomials' 7 and up
///                           to 20 more; the same cubic to rounding (the residual is taken
///                           of it, not of the apply's term-by-term sum); a short step that
///                           Kantorovich's bound proves (newtonBound) stops there.
///
/// Coefficients: 20, [cx[0..9], cy[0..9]], each in mm^(1 - degree). Coordinates in mm; the
/// focal length is not used. With simpleFramerISD's coefficients (cx = cy = m_1) the map is
/// singular everywhere: remove returns its guess with status `singular` (QUIRKS D8).

#include <swath/distortion.h>
#include <swath/distortion/fitted_inverse_2d.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct Transverse {
  static constexpr DistortionType kType = TRANSVERSE;
  static constexpr std::string_view kIsdKey = "transverse";
  static constexpr std::string_view kDisplayName = "transverse";
  static constexpr std::size_t kMinCoefficients = 20;
  static constexpr std::size_t kMaxCoefficients = 20;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for transverse must be of size 20, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::apply;

  static constexpr bool acceptsCount(std::size_t n) { return n == 20; }

  struct Params {
    std::array<double, 10> cx;
    std::array<double, 10> cy;
    NewtonBound newton;  ///< remove's proof of a short step (newtonBound)
    /// remove's start, fitted once per model. Degree 6: for MDIS it reaches 7.8 mm, over the
    /// detector (7.2 mm); degree 5 reaches 4.7 mm, degree 7 11.7 mm at 8 more terms.
    FittedInverse2d<6> inverse;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    Params p;
    for (std::size_t i = 0; i < 10; ++i) {
      p.cx[i] = c[i];
      p.cy[i] = c[10 + i];
    }
    p.newton = newtonBound(p);
    p.inverse = fitInverse2d<6>([&p](double x, double y) { return hornerMap(p, x, y); },
                             [&p](double x, double y) { return hornerJacobian(p, x, y); });
    return p;
  }

  /// The square newtonBound covers, mm: wider than any focal plane.
  static constexpr double kBoundReachMm = 500.0;

  /// The Jacobian's Lipschitz constant (max norm) over |p| <= kBoundReachMm, for remove's
  /// Newton steps (newton_solver.h's NewtonBound). A row of J(p) - J(q) is at most
  /// |Fxx| + 2 |Fxy| + |Fyy| times |p - q| at the segment's worst point; the cubic's second
  /// derivatives are linear in x and y, so that sum of their magnitudes is convex and its
  /// largest value on the square is at a corner.
  static NewtonBound newtonBound(const Params& p) {
    const double r = kBoundReachMm;
    double largest = 0.0;
    for (const double x : {-r, r}) {
      for (const double y : {-r, r}) {
        for (const std::array<double, 10>* c : {&p.cx, &p.cy}) {
          const double fxx = 2.0 * (*c)[3] + 6.0 * (*c)[6] * x + 2.0 * (*c)[7] * y;
          const double fxy = (*c)[4] + 2.0 * (*c)[7] * x + 2.0 * (*c)[8] * y;
          const double fyy = 2.0 * (*c)[5] + 2.0 * (*c)[8] * x + 6.0 * (*c)[9] * y;
          largest = std::max(largest, std::abs(fxx) + 2.0 * std::abs(fxy) + std::abs(fyy));
        }
      }
    }
    return {largest, r};
  }

  /// sum + m c, skipping a zero coefficient: m 0 would add a zero, which changes nothing but
  /// the sign of a zero sum, and most real cameras (MDIS) have half their 20 terms zero.
  template <class T>
  static void addTerm(T& sum, const T& m, double c) {
    if (c != 0.0) sum = sum + m * c;
  }

  template <class T>
  static Point2<T> distort(const Params& p, const T& x, const T& y) {
    const T xx = x * x;
    const T xy = x * y;
    const T yy = y * y;
    // The monomials in the coefficient order, summed in that order (as the reference does).
    const std::array<T, 10> m{splat<T>(1.0), x, y, xx, xy, yy, xx * x, xx * y, x * yy, yy * y};
    T dx = splat<T>(0.0);
    T dy = splat<T>(0.0);
    for (std::size_t i = 0; i < 10; ++i) {
      addTerm(dx, m[i], p.cx[i]);
      addTerm(dy, m[i], p.cy[i]);
    }
    return {dx, dy};
  }

  template <class T>
  static Jacobian2<T> distortJacobian(const Params& p, const T& x, const T& y) {
    // d m / dx and d m / dy, term by term, in the coefficient order; the structural zeros of
    // the derivatives are left out (they add nothing).
    const T xx3 = 3.0 * x * x;
    const T xy2 = 2.0 * x * y;
    const T yy = y * y;
    const T xx = x * x;
    const T yy3 = 3.0 * y * y;
    const T one = splat<T>(1.0);
    const T x2 = 2.0 * x;
    const T y2 = 2.0 * y;
    Jacobian2<T> j{splat<T>(0.0), splat<T>(0.0), splat<T>(0.0), splat<T>(0.0)};
    auto row = [&](const std::array<double, 10>& c, T& dx, T& dy) {
      addTerm(dx, one, c[1]);
      addTerm(dy, one, c[2]);
      addTerm(dx, x2, c[3]);
      addTerm(dx, y, c[4]);
      addTerm(dy, x, c[4]);
      addTerm(dy, y2, c[5]);
      addTerm(dx, xx3, c[6]);
      addTerm(dx, xy2, c[7]);
      addTerm(dy, xx, c[7]);
      addTerm(dx, yy, c[8]);
      addTerm(dy, xy2, c[8]);
      addTerm(dy, yy3, c[9]);
    };
    row(p.cx, j.xx, j.xy);
    row(p.cy, j.yx, j.yy);
    return j;
  }

  /// One coordinate's cubic, c in the coefficient order, nested:
  /// c0 + y (c2 + y (c5 + y c9)) + x ((c1 + y (c4 + y c8)) + x ((c3 + y c7) + x c6)).
  template <class T>
  static T hornerCubic(const std::array<double, 10>& c, const T& x, const T& y) {
    const T alongY = c[0] + y * (c[2] + y * (c[5] + y * c[9]));
    const T linearX = c[1] + y * (c[4] + y * c[8]);
    const T quadraticX = (c[3] + y * c[7]) + x * c[6];
    return alongY + x * (linearX + x * quadraticX);
  }

  /// The cubic's derivatives in x and y, nested likewise.
  template <class T>
  static Point2<T> hornerSlopes(const std::array<double, 10>& c, const T& x, const T& y) {
    const T dx = (c[1] + y * (c[4] + y * c[8])) +
                 x * ((2.0 * c[3] + y * (2.0 * c[7])) + x * (3.0 * c[6]));
    const T dy = (c[2] + x * (c[4] + x * c[7])) +
                 y * ((2.0 * c[5] + x * (2.0 * c[8])) + y * (3.0 * c[9]));
    return {dx, dy};
  }

  template <class T>
  static Point2<T> hornerMap(const Params& p, const T& x, const T& y) {
    return {hornerCubic(p.cx, x, y), hornerCubic(p.cy, x, y)};
  }

  template <class T>
  static Jacobian2<T> hornerJacobian(const Params& p, const T& x, const T& y) {
    const Point2<T> rowX = hornerSlopes(p.cx, x, y);
    const Point2<T> rowY = hornerSlopes(p.cy, x, y);
    return {rowX.x, rowX.y, rowY.x, rowY.y};
  }

  template <class T>
  static Solution<T> undistortLanes(const Params& p, const T& dx, const T& dy,
                                    const SolveOptions& options) {
    return solveFromStart(
        [&p](const T& x, const T& y) { return hornerMap(p, x, y); },
        [&p](const T& x, const T& y) { return hornerJacobian(p, x, y); },
        [&p](const T& tx, const T& ty, T& x, T& y) { return p.inverse.start(tx, ty, x, y); }, dx,
        dy, options, p.newton);
  }
};

}  // namespace swath::distortion
