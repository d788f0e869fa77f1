#pragma once
/// CAHVOR: the radial part of the CAHVOR camera model (Gennery, "Least-squares camera
/// calibration including lens distortion and automatic editing of calibration points", 2001;
/// USGSCSM Distortion.cpp, as used for MSL), a RADIAL polynomial about an offset centre.
///
///     remove (closed form):  s = d - (x0, y0),  rr = |s|^2,  dr = k0 + k1 rr + k2 rr^2,
///                            u = s (1 - dr) + (x0, y0)
///     apply (own inverse):   the exact inverse of remove: with e = u - (x0, y0),
///                            |e| = g(r),  g(r) = r (1 - k0 - k1 r^2 - k2 r^4) on its principal
///                            branch (radial_inverse.h), d = (x0, y0) + e r / |e|.
///                            The reference's apply takes the radius of the unshifted point and
///                            is not the inverse of its remove when (x0, y0) != 0 (QUIRKS D4).
///
/// Coefficients: 5 or 6, [k0, k1, k2, x0, y0, (unused)]: k0 unitless, k1 mm^-2, k2 mm^-4, x0, y0
/// in mm. Coordinates in mm; the focal length is not used.

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>
#include <swath/distortion/radial_inverse.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct Cahvor {
  static constexpr DistortionType kType = CAHVOR;
  static constexpr std::string_view kIsdKey = "cahvor";
  static constexpr std::string_view kDisplayName = "CAHVOR";
  static constexpr std::size_t kMinCoefficients = 5;
  static constexpr std::size_t kMaxCoefficients = 6;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for CAHVOR must be of size 5 or 6, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;

  static constexpr bool acceptsCount(std::size_t n) { return n == 5 || n == 6; }

  struct Params {
    double k0;
    double k1;
    double k2;
    double x0;
    double y0;
    OddRadialPolynomial inverse;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    return {c[0], c[1], c[2], c[3], c[4], makeOddRadialPolynomial(1.0 - c[0], -c[1], -c[2])};
  }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    const T sx = dx - p.x0;
    const T sy = dy - p.y0;
    const T rr = sx * sx + sy * sy;
    const T dr = p.k0 + (rr * (p.k1 + rr * p.k2));
    return {sx * (1.0 - dr) + p.x0, sy * (1.0 - dr) + p.y0};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& dx, const T& dy) {
    const T sx = dx - p.x0;
    const T sy = dy - p.y0;
    const T rr = sx * sx + sy * sy;
    const T f = 1.0 - (p.k0 + rr * (p.k1 + rr * p.k2));
    const T twoSlope = 2.0 * (p.k1 + 2.0 * p.k2 * rr);
    return {f - twoSlope * sx * sx, -twoSlope * sx * sy, -twoSlope * sx * sy,
            f - twoSlope * sy * sy};
  }

  /// The limits of the shortcut below for `options`, found once per batch.
  static FirstStepLimits shortcutLimits(const Params& p, const SolveOptions& options) {
    return firstStepLimits(p.inverse, options);
  }

  /// distortLanes' answer where its first step settles every lane (provedFirstStep).
  template <class T>
  static bool distortAtStart(const Params& p, const FirstStepLimits& limits, const T& ux,
                             const T& uy, Solution<T>& out) {
    const T ex = ux - p.x0;
    const T ey = uy - p.y0;
    if (!provedFirstStep(p.inverse, limits, T(ex * ex + ey * ey), out)) return false;
    const T scale = out.x;
    out.x = ex * scale + p.x0;
    out.y = ey * scale + p.y0;
    return true;
  }

  template <class T>
  static Solution<T> distortLanes(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& options) {
    const T ex = ux - p.x0;
    const T ey = uy - p.y0;
    Solution<T> out = invertOddRadialRatio(p.inverse, T(ex * ex + ey * ey), options);
    const T scale = out.x;
    out.x = ex * scale + p.x0;
    out.y = ey * scale + p.y0;
    return out;
  }
};

}  // namespace swath::distortion
