#pragma once
/// KPLOSHADOWCAM: KPLO ShadowCam (kplo_shadowcam_v00.ti, INS-155151_OD_K; ISIS
/// ShadowCamDistortionMap). Distortion along the detector line (y) only, a cubic in the
/// distorted y.
///
///     remove (closed form):  ux = dx,  uy = dy (1 + k dy^2)
///     apply (own inverse):   |uy| = g(|dy|),  g(s) = s (1 + k s^2) on its principal branch
///                            (radial_inverse.h), sign of uy; dx = ux. For k < 0 there is no
///                            solution beyond g's maximum, 2 / (3 sqrt(-3 k)) (`outOfDomain`);
///                            the reference returns its input for |uy| > 40 mm (QUIRKS D6).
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

struct KploShadowCam {
  static constexpr DistortionType kType = KPLOSHADOWCAM;
  static constexpr std::string_view kIsdKey = "kplo_shadowcam";
  static constexpr std::string_view kDisplayName = "KPLO ShadowCam";
  static constexpr std::size_t kMinCoefficients = 1;
  static constexpr std::size_t kMaxCoefficients = 1;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for KPLO ShadowCam must be of size 1, current size: ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;

  static constexpr bool acceptsCount(std::size_t n) { return n == 1; }

  struct Params {
    double k;
    OddRadialPolynomial inverse;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    return {c[0], makeOddRadialPolynomial(1.0, c[0], 0.0)};
  }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    return {dx, dy * (1.0 + p.k * dy * dy)};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& /*dx*/, const T& dy) {
    return {splat<T>(1.0), splat<T>(0.0), splat<T>(0.0), 1.0 + 3.0 * p.k * dy * dy};
  }

  template <class T>
  static Solution<T> distortLanes(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& options) {
    Solution<T> out = invertOddRadialRatio(p.inverse, T(uy * uy), T(absOf(uy)), options);
    out.y = uy * out.x;
    out.x = ux;
    return out;
  }
};

}  // namespace swath::distortion
