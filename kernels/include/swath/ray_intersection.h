#pragma once
/// Where a ray from a sensor first meets the surface at geodetic height h above a biaxial
/// ellipsoid: the per-point intersection both sensor models share (QUIRKS S1, S7).
///
/// The reference intersects the "inflated" ellipsoid with semi-axes (a + h, b + h). That is the
/// surface at height h only for h = 0 or a sphere; elsewhere it is off by up to
/// h (a - b) / a-ish (13 m at 2000 m on a flattened body). swath intersects the true surface:
///
/// 1. The inflated ellipsoid, solved well-conditioned: with K = diag(1, 1, (a'/b')^2) the ray
///    c + s d meets it where |c + s d|_K = a'. The closest approach s0 = -(d.Kc)/(d.Kd) is
///    formed first and the quadratic is solved again about p0 = c + s0 d, whose linear term
///    vanishes and whose constant term |p0|_K^2 - a'^2 no longer cancels the sensor's range:
///    the roots lose only the rounding of p0 (about an ulp of |c|), not the digits that
///    b^2 - 4ac loses at long range (0.3 mm at Galileo's 1e6 km, notes §4.2).
/// 2. For h = 0 or a sphere that root is the answer. Otherwise it starts Newton's method on
///    g(s) = height(c + s d) - h along the ray, g'(s) = n . d with n the unit normal at the
///    foot (ellipsoid.h). The height is the signed distance to a convex body, so g is convex
///    in s: Newton from a point on the near side of the root (g > 0, g' < 0 for a sensor
///    above h) climbs monotonically to the first root and cannot overshoot it, and a point
///    with g > 0 and g' >= 0 proves that the ray never comes down to h (a miss, S1). A start
///    on the wrong side (g < 0) is moved to the near side by one Newton step (the tangent of
///    a convex function lies below it); a start past the minimum falls back to where the ray
///    enters the sphere of radius max(a, b) + |h|, which contains the surface.
/// The intersection taken is the first one in FRONT of the sensor (s > 0), also for a sensor
/// below h (a rover inside the ellipsoid, S7: the root where the ray leaves).

#include <swath/ellipsoid.h>
#include <swath/point_status.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath {

/// Newton steps allowed along the ray before a point is notConverged.
inline constexpr int kRayMaxIterations = 30;

/// One ray's intersection.
struct RayHit {
  double x = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();
  double z = std::numeric_limits<double>::quiet_NaN();
  /// A bound on |height(point) - h|, metres; infinity when there is no point.
  double achievedPrecisionM = std::numeric_limits<double>::infinity();
  int iterations = 0;
  /// ok; noIntersection (the ray never reaches height h in front of the sensor);
  /// notConverged (the latest point); invalidInput (a non-finite ray or height).
  PointStatus status = PointStatus::invalidInput;
};

/// The ellipsoid and what does not depend on the ray.
struct RaySurface {
  double semiMajorM = 0.0;
  double semiMinorM = 0.0;
  /// Height of the sensor above the ellipsoid (geodeticHeight of c), which says on which side
  /// of the surface at h it is.
  double sensorHeightM = 0.0;
  /// Newton along the ray stops once |height - h| is at most this.
  double desiredPrecisionM = 1e-6;
};

namespace detail {

/// The roots s1 <= s2 of |c + s d|_K = r (K = diag(1, 1, k)), conditioned as the file comment
/// says; false when the ray misses.
inline bool ellipsoidRoots(const double c[3], const double d[3], double r, double k, double& s1,
                           double& s2) noexcept {
  const double a = d[0] * d[0] + d[1] * d[1] + k * d[2] * d[2];
  const double s0 = -(d[0] * c[0] + d[1] * c[1] + k * d[2] * c[2]) / a;
  const double p0[3] = {c[0] + s0 * d[0], c[1] + s0 * d[1], c[2] + s0 * d[2]};
  // Linear term about p0: zero but for rounding; kept, it costs three products.
  const double b = d[0] * p0[0] + d[1] * p0[1] + k * d[2] * p0[2];
  const double cc = (p0[0] * p0[0] + p0[1] * p0[1] + k * p0[2] * p0[2]) - r * r;
  const double disc = b * b - a * cc;
  if (!(disc >= 0.0)) return false;
  const double root = std::sqrt(disc);
  s1 = s0 + (-b - root) / a;
  s2 = s0 + (-b + root) / a;
  return true;
}

}  // namespace detail

/// The first point in front of the sensor at c (body-fixed, m) along direction d (any length)
/// at geodetic height h.
inline RayHit intersectAtHeight(const RaySurface& surface, const double c[3], const double d[3],
                                double heightM) noexcept {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  RayHit hit;
  if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2]) ||
      !std::isfinite(heightM) || !std::isfinite(c[0]) || !std::isfinite(c[1]) ||
      !std::isfinite(c[2])) {
    return hit;
  }
  const double a = surface.semiMajorM;
  const double b = surface.semiMinorM;
  const bool above = surface.sensorHeightM > heightM;
  const auto pointAt = [&](double s, RayHit& out) {
    out.x = c[0] + s * d[0];
    out.y = c[1] + s * d[1];
    out.z = c[2] + s * d[2];
  };
  const auto miss = [&] {
    hit.status = PointStatus::noIntersection;
    return hit;
  };

  // 1. The inflated ellipsoid.
  const double ai = a + heightM;
  const double bi = b + heightM;
  double s1 = 0.0;
  double s2 = 0.0;
  const bool inflatedHit =
      ai > 0.0 && bi > 0.0 && detail::ellipsoidRoots(c, d, ai, (ai / bi) * (ai / bi), s1, s2);
  if (heightM == 0.0 || a == b) {
    // The inflated ellipsoid is the surface at height h: exact up to rounding, which is about
    // an ulp of the sensor's range and of the point. First root in front of the sensor.
    const double s = !inflatedHit ? -1.0 : (s1 > 0.0 ? s1 : s2);
    if (!(s > 0.0)) return miss();
    pointAt(s, hit);
    const double range = std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
    hit.achievedPrecisionM = 8.0 * kEps * (range + std::max(a, b));
    hit.status = PointStatus::ok;
    return hit;
  }

  // 2. Newton along the ray on the convex g(s) = height(c + s d) - h. Above the surface the
  // root is where g falls through zero (entering), below it where g rises through zero
  // (leaving); `side` * g' > 0 is "moving towards that root".
  const double side = above ? -1.0 : 1.0;
  const auto sphereStart = [&](double& start) {
    // Where the ray enters (above) or leaves (below) a sphere that contains the surface.
    const double radius = std::max(a, b) + std::abs(heightM);
    double e1 = 0.0;
    double e2 = 0.0;
    if (!detail::ellipsoidRoots(c, d, radius, 1.0, e1, e2)) return false;
    start = above ? std::max(e1, 0.0) : e2;
    return start >= 0.0;
  };
  double s = -1.0;
  if (inflatedHit) s = above ? s1 : s2;
  // A point known to lie on the near side of the root, from which Newton is monotone.
  bool nearSide = false;
  bool restarted = false;
  if (!(s > 0.0)) {
    if (!sphereStart(s)) return miss();
    nearSide = true;
    restarted = true;
  }
  for (int iteration = 0; iteration < kRayMaxIterations; ++iteration) {
    pointAt(s, hit);
    const GeodeticPoint g =
        geodeticFromBody(hit.x, hit.y, hit.z, a, b, 0.1 * surface.desiredPrecisionM);
    if (g.status == PointStatus::invalidInput) return RayHit{};
    const double residual = g.heightM - heightM;
    const double cosLat = std::cos(g.latitudeRad);
    const double slope = cosLat * std::cos(g.longitudeRad) * d[0] +
                         cosLat * std::sin(g.longitudeRad) * d[1] +
                         std::sin(g.latitudeRad) * d[2];
    hit.iterations = iteration;
    if (std::abs(residual) <= surface.desiredPrecisionM) {
      hit.achievedPrecisionM = std::abs(residual) + g.achievedPrecisionM;
      hit.status = PointStatus::ok;
      return hit;
    }
    if (!(side * slope > 0.0)) {
      // Moving away from the root. On the near side that proves a miss (convexity: the ray
      // has passed its lowest height above h); a guess past the minimum restarts once.
      if (nearSide || restarted) return miss();
      if (!sphereStart(s)) return miss();
      nearSide = true;
      restarted = true;
      continue;
    }
    // The tangent of a convex function lies below it: after this step the point is on the
    // near side, whichever side it was on.
    s -= residual / slope;
    if (above) s = std::max(s, 0.0);
    nearSide = true;
  }
  hit.status = PointStatus::notConverged;
  hit.achievedPrecisionM = std::numeric_limits<double>::infinity();
  return hit;
}

}  // namespace swath
