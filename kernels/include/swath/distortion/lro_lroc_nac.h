#pragma once
/// LROLROCNAC: LRO Narrow Angle Cameras (ISIS LroNarrowAngleDistortionMap; USGSCSM
/// Distortion.cpp). Distortion along the detector line (y) only.
///
///     remove (closed form):  ux = dx,  uy = dy / (1 + k dy^2)
///     apply (closed form, this file's own inverse):  the quadratic k uy dy^2 - dy + uy = 0 on
///                            the branch through the origin,
///                            dy = 2 uy / (1 + sqrt(1 - 4 k uy^2)),  dx = ux;
///                            no real solution when 4 k uy^2 > 1 (`outOfDomain`). The reference
///                            iterates instead and returns its input for |uy| > 40 mm
///                            (QUIRKS D6).
///
/// Coefficients: 1, [k] in mm^-2. Coordinates in mm; the focal length is not used. For k < 0
/// remove is undefined where 1 + k dy^2 = 0 (`outOfDomain`; the seed face throws there, as the
/// reference does).

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace swath::distortion {

struct LroLrocNac {
  static constexpr DistortionType kType = LROLROCNAC;
  static constexpr std::string_view kIsdKey = "lrolrocnac";
  static constexpr std::string_view kDisplayName = "LRO LROC NAC";
  static constexpr std::size_t kMinCoefficients = 1;
  static constexpr std::size_t kMaxCoefficients = 1;
  static constexpr std::string_view kCountMessage =
      "Distortion coefficients for LRO LROC NAC must be of size 1, current size: ";
  /// The reference's error for remove where 1 + k dy^2 = 0 (followed by dy).
  static constexpr std::string_view kRemoveDomainMessage =
      "Unable to remove distortion for LRO LROC NAC. Focal plane position ";
  static constexpr ClosedForm kClosedForm = ClosedForm::remove;

  static constexpr bool acceptsCount(std::size_t n) { return n == 1; }

  struct Params {
    double k;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) { return {c[0]}; }

  template <class T>
  static Point2<T> undistort(const Params& p, const T& dx, const T& dy) {
    const T den = 1.0 + p.k * dy * dy;
    return {dx, dy / den};
  }

  template <class T>
  static Jacobian2<T> undistortJacobian(const Params& p, const T& /*dx*/, const T& dy) {
    const T ky2 = p.k * dy * dy;
    const T den = 1.0 + ky2;
    return {splat<T>(1.0), splat<T>(0.0), splat<T>(0.0), (1.0 - ky2) / (den * den)};
  }

  template <class T>
  static Solution<T> distortLanes(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& /*options*/) {
    const T disc = 1.0 - 4.0 * p.k * uy * uy;
    Solution<T> out;
    out.x = ux;
    out.y = 2.0 * uy / (1.0 + sqrtOf(disc));
    const Point2<T> back = undistort(p, out.x, out.y);
    out.residual = maxAbs(T(back.x - ux), T(back.y - uy));
    out.iterations = splat<T>(0.0);
    out.status = select(disc >= 0.0, statusLane<T>(PointStatus::ok),
                        statusLane<T>(PointStatus::outOfDomain));
    return out;
  }
};

}  // namespace swath::distortion
