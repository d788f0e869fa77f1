#pragma once
/// RADIAL: a polynomial in the radius of the distorted point (USGSCSM Distortion.cpp; ISIS
/// CameraDistortionMap with ODK coefficients).
///
///     remove (closed form):  r2 = dx^2 + dy^2,  dr = k0 + k1 r2 + k2 r2^2,  u = d (1 - dr)
///     apply:                 |u| = g(|d|),  g(s) = s (1 - k0 - k1 s^2 - k2 s^4), inverted on
///                            its principal branch by Newton on the radius (radial_inverse.h);
///                            d = u |d| / |u|.
///
/// Coefficients [k0, k1, k2]: k0 unitless, k1 in mm^-2, k2 in mm^-4. One to three are given
/// (galileossi has one); missing ones are zero, more than three is an error (QUIRKS D3).
/// Coordinates in focal-plane mm; the focal length is not used.

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion/radial_inverse.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct Radial {
  static constexpr DistortionType kType = RADIAL;
  static constexpr std::string_view kIsdKey = "radial";
  static constexpr std::string_view kDisplayName = "radial";
  static constexpr std::size_t kMinCoefficients = 1;
  static constexpr std::size_t kMaxCoefficients = 3;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for radial must be of size 1 to 3, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;

  static constexpr bool acceptsCount(std::size_t n) { return n >= 1 && n <= 3; }

  struct Params {
    double k0;
    double k1;
    double k2;
    OddRadialPolynomial inverse;  ///< g of the file comment
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    Params p{coefficientOr(c, 0), coefficientOr(c, 1), coefficientOr(c, 2), {}};
    p.inverse = makeOddRadialPolynomial(1.0 - p.k0, -p.k1, -p.k2);
    return p;
  }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    const T rr = dx * dx + dy * dy;
    const T dr = p.k0 + (rr * (p.k1 + rr * p.k2));
    return {dx * (1.0 - dr), dy * (1.0 - dr)};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& dx, const T& dy) {
    const T rr = dx * dx + dy * dy;
    const T f = 1.0 - (p.k0 + rr * (p.k1 + rr * p.k2));
    const T twoSlope = 2.0 * (p.k1 + 2.0 * p.k2 * rr);  // d(dr)/d(rr) times d(rr)/dx / x
    return {f - twoSlope * dx * dx, -twoSlope * dx * dy, -twoSlope * dx * dy,
            f - twoSlope * dy * dy};
  }

  template <class T>
  static Solution<T> distortLanes(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& options) {
    Solution<T> out = invertOddRadialRatio(p.inverse, T(ux * ux + uy * uy), options);
    const T scale = out.x;
    out.x = ux * scale;
    out.y = uy * scale;
    return out;
  }
};

}  // namespace swath::distortion
