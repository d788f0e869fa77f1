#pragma once
/// LUNARORBITER: the Lunar Orbiter High Resolution camera, as ISIS models it
/// (LoHighDistortionMap: a perspective correction of the scanned film, then a radial term about
/// the fiducial centre). The reference implementation has no case for it and returns its input
/// in both directions (QUIRKS D1); swath implements the model.
///
///     remove (closed form):  f = 1 + px dx + py dy,  pc = d f,  e = pc - (x0, y0),
///                            r2 = |e|^2,  u = pc - (k0 + k1 r2) e
///                            (no radial term where r2 <= 1e-6 mm^2, as in ISIS)
///     apply:                 Newton on the 2-D map (newton_solver.h), from the fitted
///                            approximate inverse (fitted_inverse_2d.h, distortStart) inside
///                            its domain, from u refined by fixed-point steps beyond it.
///
/// Coefficients: 4 or 6, [px, py, x0, y0, (k0, k1)]: the perspective factors px, py (mm^-1) and
/// the centre x0, y0 (mm) of `optical_distortion.lunarorbiter`, then the first two values of the
/// ISD's `INS<ikid>_OD_K` (k0 unitless, k1 mm^-2) when present; with 4, k0 = k1 = 0.
/// Coordinates in mm; the focal length is not used.

#include <swath/distortion.h>
#include <swath/distortion/fitted_inverse_2d.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct LunarOrbiter {
  static constexpr DistortionType kType = LUNARORBITER;
  static constexpr std::string_view kIsdKey = "lunarorbiter";
  static constexpr std::string_view kDisplayName = "Lunar Orbiter";
  static constexpr std::size_t kMinCoefficients = 4;
  static constexpr std::size_t kMaxCoefficients = 6;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for Lunar Orbiter must be of size 4 or 6, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;
  /// ISIS LoHighDistortionMap applies the radial term only beyond this squared radius (mm^2).
  static constexpr double kRadialCutoffMm2 = 1.0e-6;

  static constexpr bool acceptsCount(std::size_t n) { return n == 4 || n == 6; }

  struct Params {
    double px;
    double py;
    double x0;
    double y0;
    double k0;
    double k1;
    /// apply's start, fitted once per model. Degree 5: for the Lunar Orbiter HRC it reaches
    /// 84 mm from the centre (the bench square's 50 mm; degree 6 95 mm, 7 terms more, where
    /// the map itself is some 20 products and sums).
    FittedInverse2d<5> inverse;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    Params p{c[0], c[1], c[2], c[3], coefficientOr(c, 4), coefficientOr(c, 5), {}};
    p.inverse = fitInverse2d<5>([&p](double x, double y) { return undistort(p, x, y); },
                             [&p](double x, double y) { return undistortJacobian(p, x, y); });
    return p;
  }

  /// Apply's start (direction.h): the fitted inverse; returns the lanes it covers.
  template <class T>
  static MaskOf<T> distortStart(const Params& p, const T& ux, const T& uy, T& x, T& y) {
    return p.inverse.start(ux, uy, x, y);
  }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    const T f = 1.0 + p.px * dx + p.py * dy;
    const T pcx = dx * f;
    const T pcy = dy * f;
    const T ex = pcx - p.x0;
    const T ey = pcy - p.y0;
    const T r2 = ex * ex + ey * ey;
    const T radial = select(r2 > kRadialCutoffMm2, T(p.k0 + p.k1 * r2), splat<T>(0.0));
    return {pcx - radial * ex, pcy - radial * ey};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& dx, const T& dy) {
    const T f = 1.0 + p.px * dx + p.py * dy;
    // d pc / d d
    const T pxx = f + dx * p.px;
    const T pxy = dx * p.py;
    const T pyx = dy * p.px;
    const T pyy = f + dy * p.py;
    const T ex = dx * f - p.x0;
    const T ey = dy * f - p.y0;
    const T r2 = ex * ex + ey * ey;
    const T on = select(r2 > kRadialCutoffMm2, splat<T>(1.0), splat<T>(0.0));
    const T s = on * (p.k0 + p.k1 * r2);
    const T twoK1 = on * (2.0 * p.k1);
    // d u / d pc
    const T axx = 1.0 - s - twoK1 * ex * ex;
    const T axy = -twoK1 * ex * ey;
    const T ayy = 1.0 - s - twoK1 * ey * ey;
    return {axx * pxx + axy * pyx, axx * pxy + axy * pyy, axy * pxx + ayy * pyx,
            axy * pxy + ayy * pyy};
  }
};

}  // namespace swath::distortion
