#pragma once
/// KAGUYALISM: Kaguya (SELENE) LISM cameras, TC and MI (SEL_TC_V01.TI / SEL_MI_V01.TI; ISIS
/// KaguyaTcCameraDistortionMap; USGSCSM Distortion.cpp). A cubic in the distorted radius,
/// different for x and y, plus the boresight offset.
///
///     remove (closed form):  r = |d|,  ux = dx + (a0 + a1 r + a2 r^2 + a3 r^3) + bx,
///                                     uy = dy + (b0 + b1 r + b2 r^2 + b3 r^3) + by
///     apply:                 Newton on the 2-D map (newton_solver.h).
///
/// Coefficients: 10, [bx, a0, a1, a2, a3, by, b0, b1, b2, b3] (boresight bx, by and a0, b0 in
/// mm; a1, b1 unitless; a2, b2 in mm^-1; a3, b3 in mm^-2). Coordinates in mm; the focal length
/// is not used. The a1 r term makes the map a cone at the origin: there the Jacobian takes the
/// radial derivative as 0 (its one-sided value along no direction in particular).

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct KaguyaLism {
  static constexpr DistortionType kType = KAGUYALISM;
  static constexpr std::string_view kIsdKey = "kaguyalism";
  static constexpr std::string_view kDisplayName = "Kaguya LISM";
  static constexpr std::size_t kMinCoefficients = 10;
  static constexpr std::size_t kMaxCoefficients = 10;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for Kaguya LISM must be of size 10, got: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;

  static constexpr bool acceptsCount(std::size_t n) { return n == 10; }

  struct Params {
    double bx, a0, a1, a2, a3;
    double by, b0, b1, b2, b3;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    return {c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]};
  }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    const T r2 = dx * dx + dy * dy;
    const T r = sqrtOf(r2);
    const T r3 = r2 * r;
    const T drx = p.a0 + p.a1 * r + p.a2 * r2 + p.a3 * r3;
    const T dry = p.b0 + p.b1 * r + p.b2 * r2 + p.b3 * r3;
    return {dx + drx + p.bx, dy + dry + p.by};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& dx, const T& dy) {
    const T r2 = dx * dx + dy * dy;
    const T r = sqrtOf(r2);
    // d r / dx = x / r, taken as 0 at the origin.
    const T invR = select(r > 0.0, T(1.0 / r), splat<T>(0.0));
    const T sx = (p.a1 + 2.0 * p.a2 * r + 3.0 * p.a3 * r2) * invR;
    const T sy = (p.b1 + 2.0 * p.b2 * r + 3.0 * p.b3 * r2) * invR;
    return {1.0 + sx * dx, sx * dy, sy * dx, 1.0 + sy * dy};
  }
};

}  // namespace swath::distortion
