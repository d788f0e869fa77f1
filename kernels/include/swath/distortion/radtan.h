#pragma once
/// RADTAN: the radial-tangential (Brown-Conrady) model in OpenCV's convention
/// (cv::projectPoints with an identity camera; USGSCSM Distortion.cpp computeRadTanDistortion),
/// on focal-plane coordinates normalised by the focal length f.
///
///     apply (closed form):  (x, y) = u / f,  r2 = x^2 + y^2,
///                           rad = 1 + k1 r2 + k2 r2^2 + k3 r2^3,
///                           d = f (x rad + 2 p1 x y + p2 (r2 + 2 x^2),
///                                  y rad + p1 (r2 + 2 y^2) + 2 p2 x y)
///     remove:               Newton on the 2-D map (newton_solver.h), in mm: the tolerance is
///                           in mm, not in normalised units as in the reference (QUIRKS D7).
///                           Without tangential terms and k3 (p1 = p2 = k3 = 0, as Dawn FC's
///                           RADTAN ISD) the map is radial, d = u (1 + k1 r2 + k2 r2^2), and
///                           remove inverts |d| = g(|u|), g(s) = s (1 + k1 s^2 / f^2 +
///                           k2 s^4 / f^4), on its principal branch (radial_inverse.h: one
///                           division a step instead of a 2-D Newton's map, Jacobian and
///                           solve); beyond the branch end (k1 < 0) a point is `outOfDomain`.
///                           Otherwise the 2-D Newton starts from the fitted approximate
///                           inverse (fitted_inverse_2d.h) inside its domain.
///
/// Coefficients: 5, [k1, k2, p1, p2, k3], all unitless. Coordinates in mm; f in mm. The
/// Jacobian d d / d u equals the Jacobian of the normalised map (f cancels).

#include <swath/distortion.h>
#include <swath/distortion/fitted_inverse_2d.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion/radial_inverse.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct RadTan {
  static constexpr DistortionType kType = RADTAN;
  static constexpr std::string_view kIsdKey = "radtan";
  static constexpr std::string_view kDisplayName = "radtan";
  static constexpr std::size_t kMinCoefficients = 5;
  static constexpr std::size_t kMaxCoefficients = 5;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for the radtan distortion model must be of size 5, in the order "
      "k1, k2, p1, p2, k3. Got: ";
  /// The reference raises the count error from here, whichever direction was asked for.
  static constexpr std::string_view kCountErrorFunction = "computeRadTanDistortion";
  static constexpr ClosedForm kClosedForm = ClosedForm::apply;

  static constexpr bool acceptsCount(std::size_t n) { return n == 5; }

  struct Params {
    double k1;
    double k2;
    double p1;
    double p2;
    double k3;
    double focalLengthMm;
    /// 1 / focalLengthMm: a product per coordinate instead of a division (within an ulp).
    double invFocalLengthMm;
    bool radialOnly;  ///< p1 = p2 = k3 = 0: remove by the radial inverse
    OddRadialPolynomial radial;  ///< g of the file comment (when radialOnly)
    /// The 2-D remove's start (when not radialOnly), of TRANSVERSE's degree (its cubic and
    /// quintic terms in r are alike): 8.1 mm on the strong synthetic camera of the tests.
    FittedInverse2d<6> inverse;
  };

  static Params params(std::span<const double> c, double focalLengthMm) {
    Params p{c[0], c[1], c[2], c[3], c[4], focalLengthMm, 1.0 / focalLengthMm, false, {}, {}};
    p.radialOnly = p.p1 == 0.0 && p.p2 == 0.0 && p.k3 == 0.0;
    if (p.radialOnly) {
      const double f2 = focalLengthMm * focalLengthMm;
      p.radial = makeOddRadialPolynomial(1.0, p.k1 / f2, p.k2 / (f2 * f2));
    } else {
      p.inverse = fitInverse2d<6>([&p](double x, double y) { return distort(p, x, y); },
                               [&p](double x, double y) { return distortJacobian(p, x, y); });
    }
    return p;
  }

  /// The normalised map (unitless in, unitless out): the seed's computeRadTanDistortion.
  template <class T>
  static Point2<T> normalizedDistort(const Params& p, const T& x, const T& y) {
    const T r2 = (x * x) + (y * y);
    const T rad = 1.0 + p.k1 * r2 + p.k2 * r2 * r2 + p.k3 * r2 * r2 * r2;
    return {x * rad + (2.0 * p.p1 * x * y + p.p2 * (r2 + 2.0 * x * x)),
            y * rad + (p.p1 * (r2 + 2.0 * y * y) + 2.0 * p.p2 * x * y)};
  }

  /// The normalised map's Jacobian: the seed's radTanDistortionJacobian.
  template <class T>
  static Jacobian2<T> normalizedJacobian(const Params& p, const T& x, const T& y) {
    const T r2 = x * x + y * y;
    const T rad = 1.0 + p.k1 * r2 + p.k2 * r2 * r2 + p.k3 * r2 * r2 * r2;
    // d rad / d r2
    const T slope = p.k1 + 2.0 * p.k2 * r2 + 3.0 * p.k3 * r2 * r2;
    return {rad + 2.0 * x * x * slope + 2.0 * p.p1 * y + 6.0 * p.p2 * x,
            2.0 * x * y * slope + 2.0 * p.p1 * x + 2.0 * p.p2 * y,
            2.0 * x * y * slope + 2.0 * p.p1 * x + 2.0 * p.p2 * y,
            rad + 2.0 * y * y * slope + 6.0 * p.p1 * y + 2.0 * p.p2 * x};
  }

  template <class T>
  static Point2<T> distort(const Params& p, const T& ux, const T& uy) {
    const T x = ux * p.invFocalLengthMm;
    const T y = uy * p.invFocalLengthMm;
    const Point2<T> d = normalizedDistort(p, x, y);
    return {d.x * p.focalLengthMm, d.y * p.focalLengthMm};
  }

  template <class T>
  static Jacobian2<T> distortJacobian(const Params& p, const T& ux, const T& uy) {
    return normalizedJacobian(p, T(ux * p.invFocalLengthMm), T(uy * p.invFocalLengthMm));
  }

  /// Remove: the radial inverse when the map is radial, else the generic 2-D Newton (the
  /// choice is per model, the same for every point of a batch).
  template <class T>
  static Solution<T> undistortLanes(const Params& p, const T& dx, const T& dy,
                                    const SolveOptions& options) {
    if (p.radialOnly) {
      Solution<T> out = invertOddRadialRatio(p.radial, T(dx * dx + dy * dy), options);
      const T scale = out.x;
      out.x = dx * scale;
      out.y = dy * scale;
      return out;
    }
    return solveFromStart(
        [&p](const T& x, const T& y) { return distort(p, x, y); },
        [&p](const T& x, const T& y) { return distortJacobian(p, x, y); },
        [&p](const T& tx, const T& ty, T& x, T& y) { return p.inverse.start(tx, ty, x, y); }, dx,
        dy, options);
  }
};

}  // namespace swath::distortion
