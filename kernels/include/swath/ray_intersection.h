#pragma once
/// Where a ray from a sensor first meets the surface at geodetic height h above a biaxial
/// ellipsoid: the one intersection both sensor models use (QUIRKS S1, S7). The frame camera
/// intersects a half-line (intersectAtHeight); the line scanner, whose look vector fixes a line
/// and not a direction, the crossing of that line nearest the sensor (intersectLineAtHeight,
/// which orients the line and then calls the same code).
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
///    enters the sphere of radius max(a, b) + |h|, which contains the surface. Newton stops
///    when |g| is at most the desired precision, or when its step is below the rounding noise
///    of the height (a few ulps of the point, seen along the ray), and takes that last step.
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
  /// Points Newton evaluated along the ray (0 for the closed form: h = 0 or a sphere).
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
  /// The rounding of a closed-form intersection, about an ulp of the sensor's range and of the
  /// point (placeSensor sets it).
  double roundingM = 0.0;
  /// Newton steps allowed along the ray before a point is notConverged.
  int maxIterations = kRayMaxIterations;
};

/// Puts the sensor of `surface` at c: the rounding of its intersections and, when
/// `needsHeight` (h != 0 on a flattened body: the only case that reads it), its height.
inline void placeSensor(RaySurface& surface, const double c[3], bool needsHeight) noexcept {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double range = std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
  surface.roundingM = 8.0 * kEps * (range + std::max(surface.semiMajorM, surface.semiMinorM));
  if (needsHeight) {
    surface.sensorHeightM =
        geodeticHeight(c[0], c[1], c[2], surface.semiMajorM, surface.semiMinorM, 1e-9).heightM;
  }
}

/// A RaySurface for a sensor at c above the ellipsoid (a, b), its height found once.
inline RaySurface makeRaySurface(double semiMajorM, double semiMinorM, const double c[3],
                                 double desiredPrecisionM = 1e-6,
                                 int maxIterations = kRayMaxIterations) noexcept {
  RaySurface s;
  s.semiMajorM = semiMajorM;
  s.semiMinorM = semiMinorM;
  s.desiredPrecisionM = desiredPrecisionM;
  s.maxIterations = maxIterations;
  placeSensor(s, c, true);
  return s;
}

namespace detail {

/// The roots s1 <= s2 of |c + s d|_K = r (K = diag(1, 1, k)), conditioned as the file comment
/// says; false when the ray misses.
inline bool ellipsoidRoots(const double c[3], const double d[3], double r, double k, double& s1,
                           double& s2) noexcept {
  const double a = d[0] * d[0] + d[1] * d[1] + k * d[2] * d[2];
  const double inverseA = 1.0 / a;  // one division for the three quotients
  const double s0 = -(d[0] * c[0] + d[1] * c[1] + k * d[2] * c[2]) * inverseA;
  const double p0[3] = {c[0] + s0 * d[0], c[1] + s0 * d[1], c[2] + s0 * d[2]};
  // Linear term about p0: zero but for rounding; kept, it costs three products.
  const double b = d[0] * p0[0] + d[1] * p0[1] + k * d[2] * p0[2];
  const double cc = (p0[0] * p0[0] + p0[1] * p0[1] + k * p0[2] * p0[2]) - r * r;
  const double disc = b * b - a * cc;
  if (!(disc >= 0.0)) return false;
  const double root = std::sqrt(disc);
  s1 = s0 + (-b - root) * inverseA;
  s2 = s0 + (-b + root) * inverseA;
  return true;
}

/// Step 2 of the file comment, for h != 0 on a flattened body: Newton along the ray from the
/// inflated ellipsoid's roots (s1, s2; inflatedHit false when it was missed).
RayHit intersectAlongRay(const RaySurface& surface, const double c[3], const double d[3],
                         double heightM, bool inflatedHit, double s1, double s2) noexcept;

}  // namespace detail

/// What the intersection at one height needs that does not depend on the ray: the inflated
/// ellipsoid (a + h, b + h) as r = a + h and k = (r / (b + h))^2. A batch at one height
/// resolves it once.
struct InflatedSurface {
  double heightM = 0.0;
  double radius = 0.0;
  double k = 1.0;
  bool valid = false;  ///< both inflated semi-axes positive and h finite
  bool exact = false;  ///< h = 0 or a sphere: the inflated ellipsoid is the surface at h
};

inline InflatedSurface inflatedSurface(const RaySurface& surface, double heightM) noexcept {
  InflatedSurface s;
  s.heightM = heightM;
  const double ai = surface.semiMajorM + heightM;
  const double bi = surface.semiMinorM + heightM;
  s.valid = std::isfinite(heightM) && ai > 0.0 && bi > 0.0;
  s.radius = ai;
  s.k = (ai / bi) * (ai / bi);
  s.exact = heightM == 0.0 || surface.semiMajorM == surface.semiMinorM;
  return s;
}

/// The first point in front of the sensor at c (body-fixed, m, finite: the model checks it
/// once) along direction d (any length) at the height `inflated` was made for.
inline RayHit intersectAtHeight(const RaySurface& surface, const InflatedSurface& inflated,
                                const double c[3], const double d[3]) noexcept {
  RayHit hit;
  if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2]) ||
      !std::isfinite(inflated.heightM)) {
    return hit;
  }
  // 1. The inflated ellipsoid.
  double s1 = 0.0;
  double s2 = 0.0;
  const bool inflatedHit =
      inflated.valid && detail::ellipsoidRoots(c, d, inflated.radius, inflated.k, s1, s2);
  if (!inflated.exact) {
    return detail::intersectAlongRay(surface, c, d, inflated.heightM, inflatedHit, s1, s2);
  }
  // The inflated ellipsoid is the surface at height h: exact up to rounding. The first root
  // in front of the sensor.
  const double s = !inflatedHit ? -1.0 : (s1 > 0.0 ? s1 : s2);
  if (!(s > 0.0)) {
    hit.status = PointStatus::noIntersection;
    return hit;
  }
  hit.x = c[0] + s * d[0];
  hit.y = c[1] + s * d[1];
  hit.z = c[2] + s * d[2];
  hit.achievedPrecisionM = surface.roundingM;
  hit.status = PointStatus::ok;
  return hit;
}

/// The same at height h.
inline RayHit intersectAtHeight(const RaySurface& surface, const double c[3], const double d[3],
                                double heightM) noexcept {
  return intersectAtHeight(surface, inflatedSurface(surface, heightM), c, d);
}

/// The crossing nearest the sensor of the line c + s d (s of either sign) with the surface at
/// the height `inflated` was made for: the line scanner's convention, where the look vector
/// fixes a line and not a direction (its (-x, -y, -f) points away from the body for real ISDs
/// such as CTX, LRO and Kaguya, towards it for USGSCSM's synthetic orbits, and the reference
/// takes the root of smaller magnitude, of either sign). The line is turned towards the body
/// and intersected as a ray. A sensor on or below that surface has no nearest crossing on
/// the side it sees: noIntersection. `surface` must hold the sensor's height where the
/// intersection needs it (placeSensor with needsHeight = !inflated.exact).
inline RayHit intersectLineAtHeight(const RaySurface& surface, const InflatedSurface& inflated,
                                    const double c[3], const double d[3]) noexcept {
  if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2]) ||
      !std::isfinite(inflated.heightM)) {
    return RayHit{};
  }
  RayHit miss;
  miss.status = PointStatus::noIntersection;
  if (!inflated.valid) return miss;
  const double k = inflated.k;
  const bool sensorAbove =
      inflated.exact
          ? c[0] * c[0] + c[1] * c[1] + k * c[2] * c[2] > inflated.radius * inflated.radius
          : surface.sensorHeightM > inflated.heightM;
  if (!sensorAbove) return miss;
  const double outward = c[0] * d[0] + c[1] * d[1] + k * c[2] * d[2];
  const double towards = outward > 0.0 ? -1.0 : 1.0;
  const double ray[3] = {towards * d[0], towards * d[1], towards * d[2]};
  return intersectAtHeight(surface, inflated, c, ray);
}

}  // namespace swath
