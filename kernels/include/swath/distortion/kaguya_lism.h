#pragma once
/// KAGUYALISM: Kaguya (SELENE) LISM cameras, TC and MI (SEL_TC_V01.TI / SEL_MI_V01.TI; ISIS
/// KaguyaTcCameraDistortionMap; USGSCSM Distortion.cpp). A cubic in the distorted radius,
/// different for x and y, plus the boresight offset.
///
///     remove (closed form):  r = |d|,  ux = dx + (a0 + a1 r + a2 r^2 + a3 r^3) + bx,
///                                     uy = dy + (b0 + b1 r + b2 r^2 + b3 r^3) + by
///     apply:                 from the closed-form approximate inverse below (distortStart),
///                            Newton on the radius alone (distortLanes); beyond the start's
///                            range, Newton on the 2-D map (newton_solver.h).
///
/// Coefficients: 10, [bx, a0, a1, a2, a3, by, b0, b1, b2, b3] (boresight bx, by and a0, b0 in
/// mm; a1, b1 unitless; a2, b2 in mm^-1; a3, b3 in mm^-2). Coordinates in mm; the focal length
/// is not used. The a1 r term makes the map a cone at the origin: there the Jacobian takes the
/// radial derivative as 0 (its one-sided value along no direction in particular).
///
/// The apply start. With w = u - (a0 + bx, b0 + by) and B(r) = (a1 + a2 r + a3 r^2,
/// b1 + b2 r + b3 r^2), the map is u = d + (a0 + bx, b0 + by) + r B(r), r = |d|, so the
/// distorted point is d = w - r B(r) once r is known, and r solves the scalar equation
/// h(r) = |w - r B(r)|^2 - r^2 = 0. The start takes r0 = |w| - w . B(|w|) (first order in B),
/// one Newton step on h (no square root: h and h' are polynomials in r), and d = w - r1 B(r1).
/// d's error is the error of r1 times |B + r B'|, small itself: on Kaguya TC's detector below
/// 1e-10 mm. No data-dependent branch, one square root and one division, against a map
/// evaluation (a square root) per fixed-point step of newton_solver.h's generic start. Where
/// Kantorovich's bound on the start's own step proves r1 (provenAtStart) it is kept; else
/// Newton goes on in r alone (radiusApply): d follows from r in closed form. It is used where
/// kappa(|w|) = |B| + |w| |B'| (max over x and y) is at most kStartSlope, found once per model
/// (startRadiusMm); other points take the generic start.

#include <swath/distortion.h>
#include <swath/distortion/lanes.h>
#include <swath/distortion/model_support.h>
#include <swath/distortion/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

  /// The largest kappa (file comment) at which distortStart is used. For Kaguya TC the start's
  /// error is 2e-11 mm on the detector, 4.5e-9 mm at 31 mm (the corners of the bench's 22 mm
  /// square, kappa 0.018), 1.3e-8 mm at kappa 0.021, 3.2e-7 mm at kappa 0.037: below the
  /// default precision (1e-6 mm), so that Newton stops after one step, up to this bound.
  static constexpr double kStartSlope = 0.02;

  struct Params {
    double bx, a0, a1, a2, a3;
    double by, b0, b1, b2, b3;
    /// distortStart covers |u - (a0 + bx, b0 + by)| < startRadiusMm.
    double startRadiusMm;
    /// 4 L, L a bound of |h''| over the radii the start's Newton step can reach
    /// (startProofBound); infinity: nothing is proved.
    double fourCurvature;
    /// roundingFloor of the largest such radius: what r1's rounding may add to its error.
    double proofRounding;
  };

  static Params params(std::span<const double> c, double /*focalLengthMm*/) {
    Params p{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], 0.0, 0.0, 0.0};
    p.startRadiusMm = startRadius(p);
    startProofBound(p);
    return p;
  }

  /// Fills fourCurvature and proofRounding. With v = w - r B(r), Bt = B + r B' and
  /// C = 2 B' + r B'', h'' = 2 |Bt|^2 - 2 v . C - 2, so |h''| <= 2 + 2 |Bt|^2 + 2 |v| |C|; each
  /// term is bounded by its coefficients' magnitudes at the radius R, |v| by R (1 + |B|). R
  /// must hold the step's interval [r0 - 2 eta, r0 + 2 eta]: with rho < startRadiusMm,
  /// r0 <= rho (1 + |B|), and provenAtStart's condition keeps eta <= |h'(r0)| / (4 L),
  /// |h'(r0)| <= 2 r0 + 2 |v| |Bt|. R = 2.5 startRadiusMm, checked against that reach.
  static void startProofBound(Params& p) {
    p.fourCurvature = std::numeric_limits<double>::infinity();
    if (!(p.startRadiusMm > 0.0)) return;
    const double reach = 2.5 * p.startRadiusMm;
    auto majorant = [reach](double c0, double c1, double c2) {
      return std::abs(c0) + reach * (std::abs(c1) + reach * std::abs(c2));
    };
    const double b = std::hypot(majorant(p.a1, p.a2, p.a3), majorant(p.b1, p.b2, p.b3));
    const double bt =
        std::hypot(majorant(p.a1, 2.0 * p.a2, 3.0 * p.a3), majorant(p.b1, 2.0 * p.b2, 3.0 * p.b3));
    const double c = std::hypot(majorant(2.0 * p.a2, 6.0 * p.a3, 0.0),
                                majorant(2.0 * p.b2, 6.0 * p.b3, 0.0));
    const double v = reach * (1.0 + b);
    // 1 % above the bound, for its own rounding.
    const double curvature = 1.01 * (2.0 + 2.0 * bt * bt + 2.0 * v * c);
    const double r0 = p.startRadiusMm * (1.0 + b);
    const double slope = 2.0 * r0 + 2.0 * (p.startRadiusMm + r0 * b) * bt;
    if (!(r0 + slope / (2.0 * curvature) <= reach)) return;
    p.fourCurvature = 4.0 * curvature;
    p.proofRounding = roundingFloor(reach);
  }

  /// kappa of the file comment at radius r.
  static double startSlope(const Params& p, double r) {
    const double bx = std::abs(p.a1 + r * (p.a2 + r * p.a3));
    const double by = std::abs(p.b1 + r * (p.b2 + r * p.b3));
    const double slopeX = std::abs(p.a2 + 2.0 * p.a3 * r);
    const double slopeY = std::abs(p.b2 + 2.0 * p.b3 * r);
    return std::max(bx, by) + r * std::max(slopeX, slopeY);
  }

  /// The first radius at which kappa exceeds kStartSlope (0 when it does at the centre), found
  /// on radii 1 % apart from 1e-3 mm to 1e5 mm (a focal plane far larger than any detector),
  /// then by bisection to 1e-6 of the radius.
  static double startRadius(const Params& p) {
    if (!(startSlope(p, 0.0) <= kStartSlope)) return 0.0;
    double inside = 0.0;
    for (double r = 1e-3; r <= 1e5; r *= 1.01) {
      if (!(startSlope(p, r) <= kStartSlope)) {
        double outside = r;
        while (outside - inside > 1e-6 * outside) {
          const double mid = 0.5 * (inside + outside);
          (startSlope(p, mid) <= kStartSlope ? inside : outside) = mid;
        }
        return inside;
      }
      inside = r;
    }
    return inside;
  }

  /// The Newton step h(r) / h'(r) of the file comment at radius r (0 where h' >= 0: only at
  /// the centre, where r = 0 is already the root), and h'(r) (radiusNewton).
  template <class T>
  struct RadiusStep {
    T step;   ///< h(r) / h'(r), 0 where h' >= 0
    T slope;  ///< h'(r)
  };

  template <class T>
  static RadiusStep<T> radiusNewton(const Params& p, const T& wx, const T& wy, const T& r) {
    const T bx = p.a1 + r * (p.a2 + r * p.a3);
    const T by = p.b1 + r * (p.b2 + r * p.b3);
    const T vx = wx - r * bx;
    const T vy = wy - r * by;
    const T h = vx * vx + vy * vy - r * r;
    const T slope = -2.0 * (vx * (bx + r * (p.a2 + 2.0 * p.a3 * r)) +
                            vy * (by + r * (p.b2 + 2.0 * p.b3 * r))) -
                    2.0 * r;
    // h' = -2 r (1 + O(kappa)) < 0 but at the centre.
    return {select(slope < 0.0, T(h / slope), splat<T>(0.0)), slope};
  }

  template <class T>
  static T radiusStep(const Params& p, const T& wx, const T& wy, const T& r) {
    return radiusNewton(p, wx, wy, r).step;
  }

  /// r0 = |w| - w . B(|w|) of the file comment.
  template <class T>
  static T firstOrderRadius(const Params& p, const T& wx, const T& wy, const T& rho) {
    return rho - (wx * (p.a1 + rho * (p.a2 + rho * p.a3)) +
                  wy * (p.b1 + rho * (p.b2 + rho * p.b3)));
  }

  /// r1 of the file comment: r0, then one Newton step on h.
  template <class T>
  static T startRadiusOf(const Params& p, const T& wx, const T& wy, const T& rho) {
    const T r0 = firstOrderRadius(p, wx, wy, rho);
    return r0 - radiusStep(p, wx, wy, r0);
  }

  /// Lanes whose r1 = r0 - step is proved within `precision` of the root by Kantorovich's
  /// theorem for that step: with eta = |step|, beta = 1 / |h'(r0)|, L >= |h''| on
  /// [r0 - 2 eta, r0 + 2 eta] and k = beta L eta <= 1/2, the root lies within
  /// t = eta (1 - sqrt(1 - 2 k)) / k <= 2 eta of r0 and r1 within t - eta of it
  /// (newton_solver.h's NewtonBound, in one dimension). (t - eta) / eta is convex in k, 0 at
  /// 0 and 0.1716 at 1/4, so k <= 1/4 gives t - eta <= 0.6863 k eta < 0.7 beta L eta^2.
  /// r1's own rounding (proofRounding) is added. No division: both sides times |h'(r0)|.
  template <class T>
  static MaskOf<T> provenAtStart(const Params& p, const RadiusStep<T>& s, double precision) {
    // 0.7 L eta^2 <= allowed |h'| as (4 L eta) eta <= (allowed / 0.175) |h'|.
    const double allowed = (precision - p.proofRounding) / 0.175;
    const T eta = absOf(s.step);
    const T fourLEta = p.fourCurvature * eta;
    const T magnitude = -s.slope;
    return s.slope < 0.0 && fourLEta <= magnitude && T(fourLEta * eta) <= allowed * magnitude;
  }

  /// The apply start of the file comment in (x, y); returns the lanes it covers.
  template <class T>
  static MaskOf<T> distortStart(const Params& p, const T& ux, const T& uy, T& x, T& y) {
    const T wx = ux - (p.a0 + p.bx);
    const T wy = uy - (p.b0 + p.by);
    const T rho = sqrtOf(T(wx * wx + wy * wy));
    const T r1 = startRadiusOf(p, wx, wy, rho);
    x = wx - r1 * (p.a1 + r1 * (p.a2 + r1 * p.a3));
    y = wy - r1 * (p.b1 + r1 * (p.b2 + r1 * p.b3));
    return rho < p.startRadiusMm;
  }

  /// Apply. Where distortStart holds, Newton on the radius alone (radiusApply); elsewhere the
  /// generic 2-D Newton (newton_solver.h), run only for vectors that have such a lane.
  template <class T>
  static Solution<T> distortLanes(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& options) {
    const T wx = ux - (p.a0 + p.bx);
    const T wy = uy - (p.b0 + p.by);
    const T rho = sqrtOf(T(wx * wx + wy * wy));
    const auto covered = rho < p.startRadiusMm;
    if (!anyOf(covered)) return genericApply(p, ux, uy, options);
    Solution<T> out = radiusApply(p, ux, uy, wx, wy, rho, covered, options);
    // The generic lanes after the others: nothing of theirs is live across radiusApply.
    if (!allOf(covered)) {
      const Solution<T> generic = genericApply(p, ux, uy, options);
      out.x = select(covered, out.x, generic.x);
      out.y = select(covered, out.y, generic.y);
      out.residual = select(covered, out.residual, generic.residual);
      out.iterations = select(covered, out.iterations, generic.iterations);
      out.status = select(covered, out.status, generic.status);
    }
    return out;
  }

  template <class T>
  static Solution<T> genericApply(const Params& p, const T& ux, const T& uy,
                                  const SolveOptions& options) {
    return solveFromIdentity([&p](const T& x, const T& y) { return undistort(p, x, y); },
                             [&p](const T& x, const T& y) { return undistortJacobian(p, x, y); },
                             ux, uy, options);
  }

  /// Newton on the radius from r0. The start's step (r0 to r1) proves r1 where Kantorovich's
  /// bound allows (provenAtStart: the bench square and the detector at the default precision),
  /// which then takes no further step; other lanes step on from r1, r <- r - h(r) / h'(r),
  /// until a step is no longer than `precision` (mm; d moves by at most kappa times as much).
  /// Then d = w - r B(r), accepted when its residual |F(d) - u| (max norm) is within
  /// `tolerance`; the iteration count is the steps after r1. One division a step and one
  /// square root for the residual, where the 2-D Newton spent a map and a Jacobian (two square
  /// roots and a division) and a 2-D solve.
  template <class T>
  static Solution<T> radiusApply(const Params& p, const T& ux, const T& uy, const T& wx,
                                 const T& wy, const T& rho, const MaskOf<T>& covered,
                                 const SolveOptions& options) {
    const T r0 = firstOrderRadius(p, wx, wy, rho);
    const RadiusStep<T> start = radiusNewton(p, wx, wy, r0);
    T r = r0 - start.step;
    const auto proven = covered && provenAtStart(p, start, options.precision);
    T status =
        select(proven, statusLane<T>(PointStatus::ok), statusLane<T>(PointStatus::notConverged));
    T iterations = splat<T>(0.0);
    auto active = covered && !proven;
    for (int iteration = 0; iteration < options.maxIterations && anyOf(active); ++iteration) {
      const T step = radiusStep(p, wx, wy, r);
      iterations = select(active, T(iterations + 1.0), iterations);
      r = select(active, T(r - step), r);
      const T length = absOf(step);
      const auto converged =
          active && (length <= options.precision || length <= roundingFloor(r));
      status = select(converged, statusLane<T>(PointStatus::ok), status);
      active = active && !converged;
    }
    const T x = wx - r * (p.a1 + r * (p.a2 + r * p.a3));
    const T y = wy - r * (p.b1 + r * (p.b2 + r * p.b3));
    const Point2<T> f = undistort(p, x, y);
    const T residual = maxAbs(T(f.x - ux), T(f.y - uy));
    const auto rejected = status == statusLane<T>(PointStatus::ok) &&
                          !(residual <= options.tolerance ||
                            residual <= roundingFloor(T(absOf(ux) + absOf(uy))));
    status = select(rejected, statusLane<T>(PointStatus::notConverged), status);
    return {x, y, residual, iterations, status};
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
