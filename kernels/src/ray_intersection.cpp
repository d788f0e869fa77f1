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
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const double dLength = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int iteration = 0; iteration < surface.maxIterations; ++iteration) {
    pointAt(s, hit);
    double normalU = 0.0;
    double normalZ = 0.0;
    const EllipseFoot foot =
        meridianFoot(hit.x, hit.y, hit.z, a, b, 0.1 * surface.desiredPrecisionM,
                     kEllipsoidMaxIterations, normalU, normalZ);
    if (foot.status == PointStatus::invalidInput) return RayHit{};
    const double residual = foot.height - heightM;
    // The outward unit normal at the foot, from the meridian's (normalU, normalZ).
    const double u = hypotInRange(hit.x, hit.y);  // as the SIMD lanes (ray_lanes.cpp)
    const double slope =
        (u > 0.0 ? normalU * (hit.x * d[0] + hit.y * d[1]) / u : 0.0) + normalZ * d[2];
    const bool towardsRoot = side * slope > 0.0;
    // The height is known to a few ulps of the point; along the ray that is this much of s.
    const double pointSize = std::max({std::abs(hit.x), std::abs(hit.y), std::abs(hit.z)});
    const double noise = 4.0 * kEps * pointSize / std::max(std::abs(slope), 1e-3 * dLength);
    const double step = towardsRoot ? -residual / slope : 0.0;
    if (std::abs(residual) <= surface.desiredPrecisionM ||
        (towardsRoot && std::abs(step) <= noise)) {
      // Converged: the last Newton step costs nothing and leaves the residual quadratically
      // smaller; the bound stays that of the point evaluated.
      s += step;
      pointAt(s, hit);
      hit.iterations = iteration + 1;
      hit.achievedPrecisionM = std::abs(residual) + foot.achieved;
      hit.status = PointStatus::ok;
      return hit;
    }
    if (!towardsRoot) {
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
    s += step;
    if (above) s = std::max(s, 0.0);
    nearSide = true;
  }
  hit.iterations = surface.maxIterations;
  hit.status = PointStatus::notConverged;
  hit.achievedPrecisionM = std::numeric_limits<double>::infinity();
  return hit;
}

}  // namespace swath::detail
