#pragma once
/// DAWNFC: Dawn Framing Camera (ISIS DawnFcDistortionMap; USGSCSM Distortion.cpp). "Reversed"
/// from the other radial models: the distorted point is a function of the undistorted one.
///
///     apply (closed form):  r2 = ux^2 + uy^2,  d = u (1 + k r2)
///     remove:               |d| = g(|u|),  g(s) = s (1 + k s^2), inverted on its principal
///                           branch by Newton on the radius (radial_inverse.h); u = d |u| / |d|.
///                           The reference's fixed point prints "Didn't converge" and returns
///                           its input (QUIRKS D5); here a point beyond the branch (k < 0 only)
///                           is `outOfDomain`.
///
/// Coefficients: 1, [k] in mm^-2. Coordinates in mm; the focal length is not used.

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion/radial_inverse.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct DawnFc {
  static constexpr DistortionType kType = DAWNFC;
  static constexpr std::string_view kIsdKey = "dawnfc";
  static constexpr std::string_view kDisplayName = "Dawn FC";
  static constexpr std::size_t kMinCoefficients = 1;
  static constexpr std::size_t kMaxCoefficients = 1;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for Dawn FC must be of size 1, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::apply;

  static constexpr bool acceptsCount(std::size_t n) { return n == 1; }

  struct Params {
    double k;
    OddRadialPolynomial inverse;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    return {c[0], makeOddRadialPolynomial(1.0, c[0], 0.0)};
  }

  template <class T>
  static Point2<T> distort(const Params& p, const T& ux, const T& uy) {
    const T r2 = ux * ux + uy * uy;
    return {ux * (1.0 + p.k * r2), uy * (1.0 + p.k * r2)};
  }

  template <class T>
  static Jacobian2<T> distortJacobian(const Params& p, const T& ux, const T& uy) {
    const T f = 1.0 + p.k * (ux * ux + uy * uy);
    const T cross = 2.0 * p.k * ux * uy;
    return {f + 2.0 * p.k * ux * ux, cross, cross, f + 2.0 * p.k * uy * uy};
  }

  /// The limits of the shortcut below for `options`, found once per batch.
  static FirstStepLimits shortcutLimits(const Params& p, const SolveOptions& options) {
    return firstStepLimits(p.inverse, options);
  }

  /// undistortLanes' answer where its first step settles every lane (provedFirstStep).
  template <class T>
  static bool undistortAtStart(const Params& p, const FirstStepLimits& limits, const T& dx,
                               const T& dy, Solution<T>& out) {
    if (!provedFirstStep(p.inverse, limits, T(dx * dx + dy * dy), out)) return false;
    const T scale = out.x;
    out.x = dx * scale;
    out.y = dy * scale;
    return true;
  }

  template <class T>
  static Solution<T> undistortLanes(const Params& p, const T& dx, const T& dy,
                                    const SolveOptions& options) {
    Solution<T> out = invertOddRadialRatio(p.inverse, T(dx * dx + dy * dy), options);
    const T scale = out.x;
    out.x = dx * scale;
    out.y = dy * scale;
    return out;
  }
};

}  // namespace swath::distortion
