#pragma once
/// A closed-form approximate inverse of a 2-D distortion map F, fitted once per model: the
/// start of the 2-D Newton directions (TRANSVERSE and RADTAN remove, LUNARORBITER apply), so
/// that a point inside its domain needs no fixed-point step (newton_solver.h's
/// startNearIdentity) and stops after the one Newton step that proves convergence.
///
///     p0(t) = t + Q(u, v),  (u, v) = (t - c) / h,  Q of total degree D in u and v,
///
/// over the square |u|, |v| <= 1 of centre c = F(0) and half-width h. Q is fitted by least
/// squares (Eigen) to the exact inverse minus t, computed by the existing solver (Newton from
/// the identity, to rounding) at (D + 4) x (D + 4) Chebyshev nodes of the square, and kept only
/// where its error is at most kFitError on a denser check grid (kCheck x kCheck, edges and
/// corners included) and at every node: a hundredth of the default precision (1e-6 mm), as
/// radial_inverse.h's 1-D starts, so that the first Newton step is shorter than `precision`
/// and leaves the iterate exact to rounding.
///
/// The domain comes from the coefficients alone (the directions are built from them, with no
/// detector size): h starts at the largest half-width R of a square about p = 0 on which the
/// map's Jacobian stays within kDomainSlope of its value at 0 (entry by entry, on a
/// kSlopeGrid x kSlopeGrid grid of the square, R stepped by 1 % from 1e-3 mm to 1e5 mm), i.e.
/// where F is the identity-like map its fixed-point start assumes; then, while the fit misses
/// kFitError, h shrinks by the factor its error predicts (the error of a degree-d fit grows
/// about as h^(d + 1)), at most 0.9 and at least 0.25 a time, at most kAttempts times. Where
/// the Jacobian is already off at 0 (a singular map such as simpleFramerISD's, QUIRKS D8), a
/// node's solve fails, or no attempt meets kFitError, nothing is fitted and every point takes
/// the generic start.
///
/// The degree D is each model's (transverse.h, radtan.h, lunar_orbiter.h say why), fixed at
/// compile time so that the evaluation unrolls: a degree more reaches farther (about by the
/// factor (1e-8 / error)^(1 / (D + 1))) and costs D + 2 more products and sums a coordinate.
/// Fit cost, once per model built: 1.7 to 2.6 ms (a few thousand exact solves; docs/simd.md).
///
/// Each lane's start depends on its own t alone, so the batch equals the one-point face bit
/// for bit.

#include <swath/distortion/lanes.h>

#include <array>
#include <cstddef>
#include <functional>

namespace swath::distortion {

/// Q's coefficients per coordinate at total degree d.
constexpr std::size_t fittedTerms(int d) { return static_cast<std::size_t>((d + 1) * (d + 2) / 2); }

/// The fit's constants, the same for every degree.
struct FitLimits {
  /// The start's largest error (max norm, mm) on the check grid and at the nodes.
  static constexpr double kFitError = 1e-8;
  static constexpr double kDomainSlope = 0.05;
  static constexpr int kCheck = 25;
  static constexpr int kSlopeGrid = 9;
  static constexpr int kAttempts = 12;
  static constexpr int kMaxDegree = 8;
};

/// The fit of a degree (its coefficients in the order of FittedInverse2d::qx), as
/// fitPolynomial2d computes it.
struct FittedPolynomial2d {
  bool fitted = false;
  double centerX = 0.0;
  double centerY = 0.0;
  double halfWidth = 0.0;
  double worstError = 0.0;
  std::array<double, fittedTerms(FitLimits::kMaxDegree)> qx{};
  std::array<double, fittedTerms(FitLimits::kMaxDegree)> qy{};
};

/// Fits Q of total degree `degree` (at most FitLimits::kMaxDegree) for F (the map the
/// direction inverts) and its Jacobian, as the file comment says; `fitted` is false where no
/// fit holds. Setup only (a few thousand exact solves).
FittedPolynomial2d fitPolynomial2d(const std::function<Point2<double>(double, double)>& map,
                                   const std::function<Jacobian2<double>(double, double)>& jacobian,
                                   int degree);

/// The start of one model: Q's degree is the model's choice (its file says why), fixed at
/// compile time so that the evaluation is unrolled.
template <int Degree>
struct FittedInverse2d : FitLimits {
  static constexpr int kDegree = Degree;
  static constexpr std::size_t kTerms = fittedTerms(Degree);

  bool fitted = false;
  double centerX = 0.0;
  double centerY = 0.0;
  double halfWidth = 0.0;     ///< h, mm
  double invHalfWidth = 0.0;  ///< 1 / h
  double worstError = 0.0;    ///< the fit's largest error on its check grid and nodes, mm
  /// Q's coefficients per coordinate: for i = 0..kDegree the coefficients of u^i v^j,
  /// j = 0..kDegree - i, one after the other.
  std::array<double, kTerms> qx{};
  std::array<double, kTerms> qy{};

  /// p0 of the file comment in (x, y) (t itself where nothing is fitted); returns the lanes
  /// the fit covers.
  template <class T>
  MaskOf<T> start(const T& tx, const T& ty, T& x, T& y) const {
    if (!fitted) {
      x = tx;
      y = ty;
      return !everyLane<T>();
    }
    const T u = (tx - centerX) * invHalfWidth;
    const T v = (ty - centerY) * invHalfWidth;
    const Point2<T> q = correction(u, v);
    x = tx + q.x;
    y = ty + q.y;
    return absOf(u) <= 1.0 && absOf(v) <= 1.0;
  }

  /// Q(u, v) for both coordinates: Horner in u over the powers' polynomials in v, each by
  /// Horner in v as it is needed (few live values: the lane values are four vectors wide).
  template <class T>
  Point2<T> correction(const T& u, const T& v) const {
    T x = alongV(qx, kDegree, v);
    T y = alongV(qy, kDegree, v);
    for (int i = kDegree; i-- > 0;) {
      x = alongV(qx, i, v) + u * x;
      y = alongV(qy, i, v) + u * y;
    }
    return {x, y};
  }

  /// Where u^i's coefficients begin: the powers below it take kDegree + 1, kDegree, ... each.
  static constexpr std::size_t offsetOf(int i) {
    return static_cast<std::size_t>(i * (2 * kDegree + 3 - i) / 2);
  }

  /// The polynomial in v of u^i (degree kDegree - i), by Horner.
  template <class T>
  static T alongV(const std::array<double, kTerms>& q, int i, const T& v) {
    const std::size_t k = offsetOf(i);
    std::size_t j = static_cast<std::size_t>(kDegree - i);
    T s = splat<T>(q[k + j]);
    while (j-- > 0) s = q[k + j] + v * s;
    return s;
  }
};

/// The start of degree D fitted to F and its Jacobian (FittedPolynomial2d's coefficients).
template <int D>
FittedInverse2d<D> fitInverse2d(const std::function<Point2<double>(double, double)>& map,
                                const std::function<Jacobian2<double>(double, double)>& jacobian) {
  static_assert(D >= 1 && D <= FitLimits::kMaxDegree);
  const FittedPolynomial2d p = fitPolynomial2d(map, jacobian, D);
  FittedInverse2d<D> fit;
  fit.fitted = p.fitted;
  fit.centerX = p.centerX;
  fit.centerY = p.centerY;
  fit.halfWidth = p.halfWidth;
  fit.invHalfWidth = p.fitted ? 1.0 / p.halfWidth : 0.0;
  fit.worstError = p.worstError;
  for (std::size_t k = 0; k < fit.kTerms; ++k) {
    fit.qx[k] = p.qx[k];
    fit.qy[k] = p.qy[k];
  }
  return fit;
}

}  // namespace swath::distortion
