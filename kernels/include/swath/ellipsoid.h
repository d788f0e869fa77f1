#pragma once
/// Heights above a biaxial ellipsoid (x^2 + y^2) / a^2 + z^2 / b^2 = 1, a the equatorial
/// (semi-major) and b the polar (semi-minor) radius, and the inverse: the per-point formulas
/// behind the seed's computeEllipsoidElevation, shared with the batch face. Any a, b > 0 work,
/// from a sphere to a very oblate body, and a prolate one (b > a) as well.
///
/// The height of a point p is its signed distance to the NEAREST point of the ellipsoid:
/// positive outside, negative inside. Outside, and inside up to the evolute, that is the
/// geodetic height, along the one surface normal through p. Deeper inside several normals pass
/// through p and the nearest foot is the one taken, so the origin is at -min(a, b) (-b for an
/// oblate body, QUIRKS U10). Both poles and the equatorial plane are exact special cases.
///
/// Method (D. Eberly, "Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid",
/// Geometric Tools, 2013). In the meridian plane the point is (e0, e1) >= 0 with e0 along the
/// longer semi-axis L and e1 along the shorter S. Its nearest ellipse point is
/// (L^2 e0 / (t + L^2), S^2 e1 / (t + S^2)) for the unique root t > -S^2 of
///   (L e0 / (t + L^2))^2 + (S e1 / (t + S^2))^2 = 1.
/// With w = (t + S^2) / S^2 > 0 and c = (L^2 - S^2) / S^2 this is
///   g(w) = (A / (w + c))^2 + (B / w)^2 - 1 = 0,  A = L e0 / S^2, B = e1 / S,
/// g decreasing on w > 0, the root bracketed by [B, hypot(A, B)]. Newton's method on the
/// equivalent psi(w) = (g(w) + 1)^(-1/2) = 1 (psi is linear in w on a sphere and nearly so on
/// any ellipse), kept inside the bracket (geometric bisection where a step would leave it),
/// converges quadratically; it starts at w = hypot(e0 / L, e1 / S), which is the root on a
/// sphere and for a point on the surface.
/// The outward normal at the foot is along (e0 w, e1 (w + c)). The height is read off the
/// normal n with the support function of the ellipse, h = p . n - sqrt(L^2 n0^2 + S^2 n1^2)
/// (the signed distance from p to the tangent line with normal n): it is stationary in n at
/// the foot, so its error is second order in the normal's, and its last change bounds what is
/// left once the iteration is quadratic. Iteration stops when that change is at most the
/// desired precision (or at the rounding level of the coordinates, for a desired precision of
/// zero), which makes the result within the desired precision of the true height.
///
/// The inverse, bodyFromGeodetic: the surface point with normal n = (cos lat, sin lat) is
/// (a^2 cos lat, b^2 sin lat) / sqrt(a^2 cos^2 lat + b^2 sin^2 lat), then h along n; its sines
/// and cosines are swath's own (sin_cos.h), which the batch's SIMD lanes repeat bit for bit.

#include <swath/ecef_vector.h>
#include <swath/point_status.h>
#include <swath/sin_cos.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath {

/// Iterations allowed before a height is reported as notConverged (quadratic convergence needs
/// a handful; bisection steps on very oblate bodies near the equatorial plane need more).
inline constexpr int kEllipsoidMaxIterations = 100;

/// The height of one body-fixed point.
struct EllipsoidHeight {
  double heightM = std::numeric_limits<double>::quiet_NaN();  ///< signed distance, metres
  /// |change| of the height in the last iteration; 0 for the closed-form cases.
  double achievedPrecisionM = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  /// ok; notConverged (maxIterations reached: the latest height); invalidInput (a non-finite
  /// coordinate, or a semi-axis that is not positive and finite: NaN).
  PointStatus status = PointStatus::invalidInput;
};

/// Geodetic coordinates of one body-fixed point.
struct GeodeticPoint {
  double latitudeRad = std::numeric_limits<double>::quiet_NaN();   ///< of the foot's normal
  double longitudeRad = std::numeric_limits<double>::quiet_NaN();  ///< atan2(y, x)
  double heightM = std::numeric_limits<double>::quiet_NaN();
  double achievedPrecisionM = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  PointStatus status = PointStatus::invalidInput;
};

namespace detail {

/// The nearest point of the ellipse (s / longAxis)^2 + (t / shortAxis)^2 = 1 to (e0, e1),
/// e0, e1 >= 0, longAxis >= shortAxis > 0: the outward unit normal there and the distance.
struct EllipseFoot {
  double n0 = 0.0;
  double n1 = 0.0;
  double height = std::numeric_limits<double>::quiet_NaN();
  double achieved = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  PointStatus status = PointStatus::invalidInput;
};

/// a * b = hi + lo exactly (an error-free product, by fused multiply-add).
inline void twoProduct(double a, double b, double& hi, double& lo) noexcept {
  hi = a * b;
  lo = std::fma(a, b, -hi);
}

/// hypot(a, b) as sqrt(a^2 + b^2) where neither square can overflow and the larger cannot
/// underflow (within an ulp or so of std::hypot, which costs several times more and was a
/// third of a height's time; the SIMD lanes repeat it exactly); std::hypot beyond. Used where
/// the result is refined (the distance from the axis), only normalises (the foot's normal, to
/// which the height is stationary) or starts the iteration; the bracket of the root is widened
/// by its rounding.
inline double hypotInRange(double a, double b) noexcept {
  const double larger = std::max(std::abs(a), std::abs(b));
  if (larger < 1e150 && larger > 1e-150) return std::sqrt(a * a + b * b);
  return std::hypot(a, b);
}

/// a + b = hi + lo exactly (Knuth's two-sum).
inline void twoSum(double a, double b, double& hi, double& lo) noexcept {
  hi = a + b;
  const double bVirtual = hi - a;
  lo = (a - (hi - bVirtual)) + (b - bVirtual);
}

/// p . n - sqrt(L^2 n0^2 + S^2 n1^2), the signed distance from p = (e0 + e0lo, e1 + e1lo) to
/// the ellipse's tangent line with unit outward normal n. Both terms are about the radius and
/// nearly cancel near the surface, so each is carried as an unevaluated sum of two doubles
/// (error-free products and sums): the result is then good to a few units in the last place
/// of the HEIGHT, not of the radius, which the 1e-9 m precisions asked for on Earth-sized
/// bodies (ulp of the radius: 9.3e-10 m) need.
inline double supportDistance(double e0, double e0lo, double e1, double e1lo, double longAxis,
                              double shortAxis, double n0, double n1) noexcept {
  double p0 = 0.0, p0lo = 0.0, p1 = 0.0, p1lo = 0.0, p = 0.0, plo = 0.0;
  twoProduct(e0, n0, p0, p0lo);
  twoProduct(e1, n1, p1, p1lo);
  twoSum(p0, p1, p, plo);
  plo += p0lo + p1lo + e0lo * n0 + e1lo * n1;

  double ln0 = 0.0, ln0lo = 0.0, sn1 = 0.0, sn1lo = 0.0;
  twoProduct(longAxis, n0, ln0, ln0lo);
  twoProduct(shortAxis, n1, sn1, sn1lo);
  double l2 = 0.0, l2lo = 0.0, s2 = 0.0, s2lo = 0.0, q2 = 0.0, q2lo = 0.0;
  twoProduct(ln0, ln0, l2, l2lo);
  twoProduct(sn1, sn1, s2, s2lo);
  twoSum(l2, s2, q2, q2lo);
  q2lo += l2lo + s2lo + 2.0 * (ln0 * ln0lo + sn1 * sn1lo);
  const double q = std::sqrt(q2);
  // One Newton correction of the square root carries it to double-double accuracy.
  const double qlo = q > 0.0 ? (std::fma(-q, q, q2) + q2lo) / (2.0 * q) : 0.0;
  return (p - q) + (plo - qlo);
}

/// The foot for (e0 + e0lo, e1 + e1lo): the lo parts carry the rounding of a coordinate that
/// is itself a computed value (the distance from the axis, hypot(x, y)).
inline EllipseFoot ellipseFoot(double e0, double e0lo, double e1, double e1lo, double longAxis,
                               double shortAxis, double desiredPrecision,
                               int maxIterations) noexcept {
  EllipseFoot foot;
  foot.iterations = 0;
  foot.achieved = 0.0;
  foot.status = PointStatus::ok;
  if (e0 == 0.0 && e1 != 0.0) {
    // On the short axis (the polar axis of an oblate body): the pole is nearest.
    foot.n0 = 0.0;
    foot.n1 = 1.0;
    foot.height = (e1 - shortAxis) + e1lo;
    return foot;
  }
  if (e1 == 0.0) {
    // On the long axis (the equatorial plane of an oblate body). From the centre of curvature
    // of the vertex, x_c = (L^2 - S^2) / L, outwards the vertex is nearest; between the centre
    // of the ellipse and x_c the nearest point is off the axis (the origin: the pole, at S).
    const double curvatureCentre = (longAxis - shortAxis) * (longAxis + shortAxis) / longAxis;
    if (e0 >= curvatureCentre) {
      foot.n0 = 1.0;
      foot.n1 = 0.0;
      foot.height = (e0 - longAxis) + e0lo;
      return foot;
    }
    const double s0 = longAxis * (e0 / curvatureCentre);  // = L^2 e0 / (L^2 - S^2)
    const double ratio = s0 / longAxis;
    const double t0 = shortAxis * std::sqrt((1.0 - ratio) * (1.0 + ratio));
    const double m0 = s0 / longAxis / longAxis;
    const double m1 = t0 / shortAxis / shortAxis;
    const double norm = std::hypot(m0, m1);
    foot.n0 = m0 / norm;
    foot.n1 = m1 / norm;
    foot.height = -std::hypot(e0 - s0, t0);
    return foot;
  }

  const double s2 = shortAxis * shortAxis;
  const double c = (longAxis - shortAxis) * (longAxis + shortAxis) / s2;
  const double A = longAxis * e0 / s2;
  const double B = e1 / shortAxis;
  double lo = B;
  // hypot(A, B) bounds the root from above (the root itself on a sphere); widened by four
  // ulps, the rounding of sqrt(A^2 + B^2) cannot put the root outside the bracket.
  double hi = hypotInRange(A, B) * (1.0 + 4.0 * std::numeric_limits<double>::epsilon());
  double w = std::clamp(hypotInRange(e0 / longAxis, e1 / shortAxis), lo, hi);

  auto heightAt = [&](double wk, double& n0, double& n1) {
    const double m0 = e0 * wk;
    const double m1 = e1 * (wk + c);
    const double norm = hypotInRange(m0, m1);
    n0 = m0 / norm;
    n1 = m1 / norm;
    return supportDistance(e0, e0lo, e1, e1lo, longAxis, shortAxis, n0, n1);
  };
  double height = heightAt(w, foot.n0, foot.n1);
  const double target = desiredPrecision > 0.0 ? desiredPrecision : 0.0;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  double change = std::numeric_limits<double>::infinity();
  bool converged = false;
  for (int iteration = 1; iteration <= maxIterations; ++iteration) {
    const double q0 = A / (w + c);
    const double q1 = B / w;
    const double sum = q0 * q0 + q1 * q1;  // g(w) + 1
    if (sum == 1.0) {
      change = 0.0;
      converged = true;
      break;
    }
    if (sum > 1.0) {
      lo = w;
    } else {
      hi = w;
    }
    // Newton on psi(w) = (g(w) + 1)^(-1/2) = 1 rather than on g itself: psi is w / hypot(A, B)
    // on a sphere and close to linear on any ellipse, near the axis (psi ~ w / B) as near the
    // equator (psi ~ (w + c) / A), where g's 1 / w^2 pole would slow Newton to a crawl.
    const double psi = 1.0 / std::sqrt(sum);
    const double slope = sum * std::sqrt(sum) / (q0 * q0 / (w + c) + q1 * q1 / w);  // 1/psi'
    double next = w + (1.0 - psi) * slope;
    const bool newtonStep = next > lo && next < hi;
    // Otherwise bisect, geometrically: the bracket can span orders of magnitude (lo > 0).
    if (!newtonStep) next = std::sqrt(lo) * std::sqrt(hi);
    if (next == w) {
      change = 0.0;
      converged = true;
      break;
    }
    w = next;
    double n0 = 0.0;
    double n1 = 0.0;
    const double nextHeight = heightAt(w, n0, n1);
    change = std::abs(nextHeight - height);
    height = nextHeight;
    foot.n0 = n0;
    foot.n1 = n1;
    foot.iterations = iteration;
    // Below `noise` a change is the rounding of the height itself, not distance left to go
    // (it matters only for a desired precision of zero or below the height's last place).
    const double noise =
        8.0 * kEps * std::abs(height) + 64.0 * kEps * kEps * (e0 + e1 + longAxis);
    if (newtonStep && (change <= target || change <= noise)) {
      converged = true;
      break;
    }
  }
  foot.height = height;
  foot.achieved = change;
  foot.status = converged ? PointStatus::ok : PointStatus::notConverged;
  return foot;
}

/// The foot of a body-fixed point, solved in its meridian plane; the normal is returned as
/// (along the distance from the axis, along z).
inline EllipseFoot meridianFoot(double x, double y, double z, double semiMajor,
                                double semiMinor, double desiredPrecision, int maxIterations,
                                double& normalU, double& normalZ) noexcept {
  normalU = std::numeric_limits<double>::quiet_NaN();
  normalZ = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) ||
      !std::isfinite(semiMajor) || !std::isfinite(semiMinor) || !(semiMajor > 0.0) ||
      !(semiMinor > 0.0)) {
    return EllipseFoot{};
  }
  // u = hypot(x, y) as hi + lo: its rounding would otherwise be a height error of up to half
  // a unit in the last place of the radius.
  const double u = hypotInRange(x, y);
  double uLo = 0.0;
  if (u > 0.0) {
    double xx = 0.0, xxLo = 0.0, yy = 0.0, yyLo = 0.0, uu = 0.0, uuLo = 0.0;
    twoProduct(x, x, xx, xxLo);
    twoProduct(y, y, yy, yyLo);
    twoSum(xx, yy, uu, uuLo);
    uuLo += xxLo + yyLo;
    if (std::isfinite(uu)) uLo = (std::fma(-u, u, uu) + uuLo) / (2.0 * u);
  }
  const double v = std::abs(z);
  const bool oblate = semiMajor >= semiMinor;
  const EllipseFoot foot =
      oblate
          ? ellipseFoot(u, uLo, v, 0.0, semiMajor, semiMinor, desiredPrecision, maxIterations)
          : ellipseFoot(v, 0.0, u, uLo, semiMinor, semiMajor, desiredPrecision, maxIterations);
  normalU = oblate ? foot.n0 : foot.n1;
  const double alongZ = oblate ? foot.n1 : foot.n0;
  normalZ = std::signbit(z) ? -alongZ : alongZ;
  return foot;
}

}  // namespace detail

/// The height of body-fixed point (x, y, z) above the ellipsoid with semi-axes semiMajorM
/// (equatorial) and semiMinorM (polar), iterated until the height changes by at most
/// desiredPrecisionM (metres, or whatever unit the inputs share).
inline EllipsoidHeight geodeticHeight(double x, double y, double z, double semiMajorM,
                                      double semiMinorM, double desiredPrecisionM,
                                      int maxIterations = kEllipsoidMaxIterations) noexcept {
  double normalU = 0.0;
  double normalZ = 0.0;
  const detail::EllipseFoot foot = detail::meridianFoot(
      x, y, z, semiMajorM, semiMinorM, desiredPrecisionM, maxIterations, normalU, normalZ);
  EllipsoidHeight out;
  out.heightM = foot.height;
  out.achievedPrecisionM = foot.achieved;
  out.iterations = foot.iterations;
  out.status = foot.status;
  return out;
}

/// Geodetic latitude (of the nearest foot's normal; +90 deg at the centre of an oblate body),
/// longitude and height of body-fixed point (x, y, z).
inline GeodeticPoint geodeticFromBody(double x, double y, double z, double semiMajorM,
                                      double semiMinorM, double desiredPrecisionM,
                                      int maxIterations = kEllipsoidMaxIterations) noexcept {
  double normalU = 0.0;
  double normalZ = 0.0;
  const detail::EllipseFoot foot = detail::meridianFoot(
      x, y, z, semiMajorM, semiMinorM, desiredPrecisionM, maxIterations, normalU, normalZ);
  GeodeticPoint out;
  out.status = foot.status;
  if (foot.status == PointStatus::invalidInput) return out;
  out.latitudeRad = std::atan2(normalZ, normalU);
  out.longitudeRad = std::atan2(y, x);
  out.heightM = foot.height;
  out.achievedPrecisionM = foot.achieved;
  out.iterations = foot.iterations;
  return out;
}

/// The body-fixed point at geodetic latitude and longitude (radians) and height heightM above
/// the ellipsoid with semi-axes semiMajorM (equatorial) and semiMinorM (polar).
inline EcefVector bodyFromGeodetic(double latitudeRad, double longitudeRad, double heightM,
                                   double semiMajorM, double semiMinorM) noexcept {
  double sinLat = 0.0, cosLat = 0.0, sinLon = 0.0, cosLon = 0.0;
  sinCos(latitudeRad, sinLat, cosLat);
  sinCos(longitudeRad, sinLon, cosLon);
  const double an = semiMajorM * cosLat;
  const double bn = semiMinorM * sinLat;
  // sqrt(a^2 cos^2 + b^2 sin^2): the support function of the meridian ellipse at the normal.
  const double support = std::sqrt(an * an + bn * bn);
  const double u = cosLat * (semiMajorM * semiMajorM / support + heightM);
  const double z = sinLat * (semiMinorM * semiMinorM / support + heightM);
  return EcefVector{u * cosLon, u * sinLon, z};
}

}  // namespace swath
