#include <swath/ray_intersection.h>

namespace swath::detail {

RayHit intersectAlongRay(const RaySurface& surface, const double c[3], const double d[3],
                         double heightM, bool inflatedHit, double s1, double s2) noexcept {
  RayHit hit;
  const double a = surface.semiMajorM;
  const double b = surface.semiMinorM;
  const bool above = surface.sensorHeightM > heightM;
  const auto pointAt = [&](double s, RayHit& out) {
    out.x = c[0] + s * d[0];
    out.y = c[1] + s * d[1];
    out.z = c[2] + s * d[2];
  };
  const auto miss = [&] {
    hit = RayHit{};
    hit.status = PointStatus::noIntersection;
    return hit;
  };

  // 2. Newton along the ray on the convex g(s) = height(c + s d) - h. Above the surface the
  // root is where g falls through zero (entering), below it where g rises through zero
  // (leaving); `side` * g' > 0 is "moving towards that root".
  const double side = above ? -1.0 : 1.0;
  const auto sphereStart = [&](double& start) {
    // Where the ray enters (above) or leaves (below) a sphere that contains the surface.
    const double radius = std::max(a, b) + std::abs(heightM);
    double e1 = 0.0;
    double e2 = 0.0;
    if (!ellipsoidRoots(c, d, radius, 1.0, e1, e2)) return false;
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

}  // namespace swath::detail
