// The ray / surface-at-height intersection: exact points built from geodetic coordinates, the
// long-range conditioning, the S1 miss and the S7 choice of root; the line form of the line
// scanner (either orientation of the look vector, the crossing nearest the sensor).
#include <swath/ellipsoid.h>
#include <swath/ray_intersection.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swath {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Vec {
  double v[3];
};

Vec toVec(const EcefVector& e) { return {{e.x, e.y, e.z}}; }

/// The outward unit normal at geodetic (lat, lon).
Vec normalAt(double lat, double lon) {
  return {{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}};
}

/// A camera `range` metres from p along unit u (tilted from the normal), looking back at p.
void cameraLookingAt(const Vec& p, const Vec& u, double range, double c[3], double d[3]) {
  for (int k = 0; k < 3; ++k) {
    c[k] = p.v[k] + range * u.v[k];
    d[k] = -u.v[k] * 3.0;  // any length
  }
}

Vec tilted(const Vec& n, double by) {
  // n turned by `by` towards +z and renormalised (n is not along z in these tests).
  Vec u{{n.v[0], n.v[1], n.v[2] + by}};
  const double len = std::hypot(u.v[0], u.v[1], u.v[2]);
  for (double& x : u.v) x /= len;
  return u;
}

TEST(RayIntersection, GalileoRangeOnASphereKeepsTheMillimetres) {
  // 1.07e9 m away (galileossi): b^2 - 4ac would lose about 0.3 mm here (notes §4.2).
  const double a = 1821.3e3;
  const double lat = 12.0 * kDeg, lon = -40.0 * kDeg;
  const Vec p = toVec(bodyFromGeodetic(lat, lon, 0.0, a, a));
  for (double range : {1e5, 1e7, 1.07e9}) {
    double c[3], d[3];
    cameraLookingAt(p, tilted(normalAt(lat, lon), 0.3), range, c, d);
    const RayHit hit = intersectAtHeight(makeRaySurface(a, a, c), c, d, 0.0);
    ASSERT_EQ(hit.status, PointStatus::ok) << range;
    const double error = std::hypot(hit.x - p.v[0], hit.y - p.v[1], hit.z - p.v[2]);
    // About an ulp of the range (2.4e-7 m at 1e9 m), far below the 1 mm budget.
    EXPECT_LE(error, 4e-16 * range + 1e-9) << range;
    EXPECT_LE(error, hit.achievedPrecisionM) << range;
  }
}

TEST(RayIntersection, FlattenedBodyAtNonZeroHeightIsAtTrueGeodeticHeight) {
  const double a = 256.6e3, b = 248.3e3;  // cassiniiss's body
  for (double h : {-1000.0, 2000.0, 15000.0}) {
    for (double lat : {-70.0 * kDeg, -5.0 * kDeg, 33.0 * kDeg, 80.0 * kDeg}) {
      const double lon = 100.0 * kDeg;
      const Vec p = toVec(bodyFromGeodetic(lat, lon, h, a, b));
      double c[3], d[3];
      cameraLookingAt(p, tilted(normalAt(lat, lon), 0.4), 3e5, c, d);
      const RayHit hit = intersectAtHeight(makeRaySurface(a, b, c), c, d, h);
      ASSERT_EQ(hit.status, PointStatus::ok) << h << " " << lat;
      EXPECT_NEAR(hit.x, p.v[0], 1e-6) << h << " " << lat;
      EXPECT_NEAR(hit.y, p.v[1], 1e-6);
      EXPECT_NEAR(hit.z, p.v[2], 1e-6);
      EXPECT_LE(hit.achievedPrecisionM, 1e-6);
      EXPECT_GE(hit.achievedPrecisionM, 0.0);
    }
  }
}

TEST(RayIntersection, ARayGrazingTheInflatedEllipsoidThatNeverReachesTrueHeightMisses) {
  // QUIRKS S1. At h < 0 the inflated ellipsoid (a + h, b + h) lies outside the surface at
  // true height h away from the poles and the equator. A ray that cuts the inflated ellipsoid
  // 1 m deep at 45 degrees parametric latitude stays above h: the reference would return a
  // point there; swath reports the miss. 300 m deeper it reaches h.
  const double a = 1000e3, b = 500e3, h = -5000.0;
  const double A = a + h, B = b + h, t = 45.0 * kDeg;
  const double p[3] = {A * std::cos(t), 0.0, B * std::sin(t)};
  const double tangent[3] = {-A * std::sin(t), 0.0, B * std::cos(t)};
  double n[3] = {B * std::cos(t), 0.0, A * std::sin(t)};
  const double nLen = std::hypot(n[0], n[2]);
  for (double& x : n) x /= nLen;
  for (double depth : {1.0, 300.0}) {
    double c[3], d[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = p[k] - depth * n[k] - 2.0 * tangent[k];
      d[k] = tangent[k];
    }
    const RaySurface surface = makeRaySurface(a, b, c);
    double s1 = 0.0, s2 = 0.0;
    ASSERT_TRUE(detail::ellipsoidRoots(c, d, A, (A / B) * (A / B), s1, s2));
    ASSERT_GT(s1, 0.0);
    const RayHit hit = intersectAtHeight(surface, c, d, h);
    if (depth == 1.0) {
      EXPECT_EQ(hit.status, PointStatus::noIntersection);
      EXPECT_TRUE(std::isnan(hit.x));
      // The ray's lowest point is above h (the proof swath relies on, checked numerically).
      double lowest = 1e300;
      for (double s = s1; s <= s2; s += (s2 - s1) / 200.0) {
        lowest = std::min(lowest, geodeticHeight(c[0] + s * d[0], c[1] + s * d[1],
                                                 c[2] + s * d[2], a, b, 1e-9)
                                      .heightM);
      }
      EXPECT_GT(lowest, h);
    } else {
      ASSERT_EQ(hit.status, PointStatus::ok);
      EXPECT_NEAR(geodeticHeight(hit.x, hit.y, hit.z, a, b, 1e-10).heightM, h, 1e-6);
    }
  }
}

TEST(RayIntersection, InsideTheSurfaceTheIntersectionInFrontIsTaken) {
  // QUIRKS S7: a sensor below height h looks out; the root where the ray leaves, in front.
  const double a = 3396.19e3, b = 3376.2e3;  // Mars (msl)
  const Vec p = toVec(bodyFromGeodetic(-4.6 * kDeg, 137.4 * kDeg, -4700.0, a, b));
  const double c[3] = {p.v[0], p.v[1], p.v[2]};
  const double d[3] = {0.3, -0.2, 0.1};
  const RaySurface surface = makeRaySurface(a, b, c);
  for (double h : {0.0, -4000.0}) {
    const RayHit hit = intersectAtHeight(surface, c, d, h);
    ASSERT_EQ(hit.status, PointStatus::ok) << h;
    const double s = ((hit.x - c[0]) * d[0] + (hit.y - c[1]) * d[1] + (hit.z - c[2]) * d[2]);
    EXPECT_GT(s, 0.0) << "in front";
    EXPECT_NEAR(geodeticHeight(hit.x, hit.y, hit.z, a, b, 1e-10).heightM, h, 1e-6) << h;
  }
}

TEST(RayIntersection, ASurfaceBehindTheSensorOrBesideTheRayIsAMiss) {
  const double a = 1000e3, b = 900e3;
  const double c[3] = {2000e3, 0.0, 0.0};
  const RaySurface surface = makeRaySurface(a, b, c);
  const double away[3] = {1.0, 0.0, 0.0};
  const double beside[3] = {0.0, 1.0, 0.0};
  for (double h : {0.0, 500.0, -500.0}) {
    EXPECT_EQ(intersectAtHeight(surface, c, away, h).status, PointStatus::noIntersection) << h;
    EXPECT_EQ(intersectAtHeight(surface, c, beside, h).status, PointStatus::noIntersection) << h;
  }
  const double nan[3] = {std::nan(""), 0.0, 0.0};
  EXPECT_EQ(intersectAtHeight(surface, c, nan, 0.0).status, PointStatus::invalidInput);
}

/// intersectLineAtHeight as the line scanner calls it: the sensor placed per ray.
RayHit lineHit(double a, double b, const double c[3], const double d[3], double h,
               double precisionM = 1e-9) {
  RaySurface surface;
  surface.semiMajorM = a;
  surface.semiMinorM = b;
  surface.desiredPrecisionM = precisionM;
  const InflatedSurface inflated = inflatedSurface(surface, h);
  placeSensor(surface, c, !inflated.exact);
  return intersectLineAtHeight(surface, inflated, c, d);
}

TEST(RayIntersection, ALineMeetsTheSurfaceNearestTheSensorWhicheverWayItPoints) {
  // The look vector of a line scanner fixes a line: pointing at the body or away from it, the
  // same point, the crossing nearest the sensor, at true geodetic height.
  const double a = 3396.19e3, b = 3376.2e3;
  for (double h : {0.0, -3000.0, 2500.0}) {
    for (double lat : {-60.0 * kDeg, 4.0 * kDeg, 75.0 * kDeg}) {
      const double lon = 137.0 * kDeg;
      const Vec p = toVec(bodyFromGeodetic(lat, lon, h, a, b));
      double c[3], d[3];
      cameraLookingAt(p, tilted(normalAt(lat, lon), 0.25), 3e5, c, d);
      const double away[3] = {-d[0], -d[1], -d[2]};
      for (const double* dir : {static_cast<const double*>(d), static_cast<const double*>(away)}) {
        const RayHit hit = lineHit(a, b, c, dir, h);
        ASSERT_EQ(hit.status, PointStatus::ok) << h << " " << lat;
        EXPECT_NEAR(hit.x, p.v[0], 1e-6) << h << " " << lat;
        EXPECT_NEAR(hit.y, p.v[1], 1e-6);
        EXPECT_NEAR(hit.z, p.v[2], 1e-6);
        EXPECT_NEAR(geodeticHeight(hit.x, hit.y, hit.z, a, b, 0.0).heightM, h, 1e-8);
        EXPECT_GE(hit.achievedPrecisionM, 0.0);
        EXPECT_LE(hit.achievedPrecisionM, 1e-6);
      }
    }
  }
}

TEST(RayIntersection, ALineFromBelowTheSurfaceOrBesideTheBodyHasNoCrossing) {
  const double a = 1000e3, b = 900e3;
  // Below h (at 990 m over a body asked for 2000 m, the constVelocity ISDs' case): either
  // crossing is as near, none is on the side the sensor sees.
  const Vec inside = toVec(bodyFromGeodetic(10.0 * kDeg, 20.0 * kDeg, 990.0, a, b));
  const double c[3] = {inside.v[0], inside.v[1], inside.v[2]};
  const double d[3] = {0.3, -0.2, 0.1};
  EXPECT_EQ(lineHit(a, b, c, d, 2000.0).status, PointStatus::noIntersection);
  // Above a sphere's surface at h (the closed-form branch): a crossing.
  EXPECT_EQ(lineHit(a, a, c, d, -0.01 * a).status, PointStatus::ok);
  // A line that passes beside the body, at every height.
  const double far[3] = {2000e3, 0.0, 0.0};
  const double beside[3] = {0.0, 1.0, 0.0};
  for (double h : {0.0, 500.0, -500.0}) {
    EXPECT_EQ(lineHit(a, b, far, beside, h).status, PointStatus::noIntersection) << h;
  }
  const double nan[3] = {std::nan(""), 0.0, 0.0};
  EXPECT_EQ(lineHit(a, b, far, nan, 0.0).status, PointStatus::invalidInput);
}

}  // namespace
}  // namespace swath
