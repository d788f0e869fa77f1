#include <gtest/gtest.h>
#include <swath/ellipsoid.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::num;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDeg = std::numbers::pi / 180.0;

struct Body {
  const char* name;
  double a;  // equatorial
  double b;  // polar
};

const std::vector<Body>& bodies() {
  static const std::vector<Body> list = {
      {"Moon sphere", 1737400.0, 1737400.0},
      {"WGS84", 6378137.0, 6356752.314245179},
      {"Mars IAU", 3396190.0, 3376200.0},
      {"very oblate 1000/500 km", 1.0e6, 5.0e5},
      {"prolate 500/1000 km", 5.0e5, 1.0e6},
  };
  return list;
}

// An independent oracle: the signed distance from (x, y, z) to the ellipsoid by brute force in
// long double, sampling the meridian ellipse (a cos t, b sin t) densely over the quadrant of
// the point, refining the best sample by golden-section search and polishing the minimum with
// Newton's method on the derivative of the squared distance.
long double nearestDistance(double x, double y, double z, double a, double b) {
  const long double u = std::hypot(static_cast<long double>(x), static_cast<long double>(y));
  const long double v = std::fabs(static_cast<long double>(z));
  const long double la = a, lb = b;
  const auto d2 = [&](long double t) {
    const long double du = la * std::cos(t) - u;
    const long double dv = lb * std::sin(t) - v;
    return du * du + dv * dv;
  };
  const long double quarter = std::numbers::pi_v<long double> / 2;
  const int n = 2000;
  int best = 0;
  for (int i = 1; i <= n; ++i) {
    if (d2(quarter * i / n) < d2(quarter * best / n)) best = i;
  }
  long double lo = quarter * std::max(best - 1, 0) / n;
  long double hi = quarter * std::min(best + 1, n) / n;
  const long double g = (std::sqrt(5.0L) - 1) / 2;
  for (int k = 0; k < 120; ++k) {
    const long double m1 = hi - g * (hi - lo);
    const long double m2 = lo + g * (hi - lo);
    if (d2(m1) < d2(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  long double t = (lo + hi) / 2;
  for (int k = 0; k < 6; ++k) {
    const long double c = std::cos(t), s = std::sin(t);
    const long double slope = (la * c - u) * (-la * s) + (lb * s - v) * (lb * c);
    const long double curvature =
        la * la * s * s - (la * c - u) * la * c + lb * lb * c * c - (lb * s - v) * lb * s;
    const long double next = t - slope / curvature;
    if (next >= 0 && next <= quarter) t = next;
  }
  const long double d = std::sqrt(d2(t));
  const bool inside = (u / la) * (u / la) + (v / lb) * (v / lb) < 1;
  return inside ? -d : d;
}

TEST(ComputeEllipsoidElevation, ReferenceCasesAgainstTheTrueHeight) {
  // QUIRKS U10: compared with `true_height`, not with the reference's own values, which are NaN
  // at the south pole and the origin and up to 580 km off on the 1000/500 km body.
  SWATH_REQUIRE_SHARED();
  const auto& cases =
      test::reference("utilities.json")["functions"]["computeEllipsoidElevation"]["cases"];
  int compared = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE("case " + std::to_string(c["id"].get<int>()));
    const auto& in = c["inputs"];
    if (in["desired_precision"].is_string()) {
      // The defaults: desired_precision 0.001 and no achieved_precision pointer.
      ASSERT_EQ(in["desired_precision"].get<std::string>(), "default 0.001");
      const double h = computeEllipsoidElevation(num(in["x"]), num(in["y"]), num(in["z"]),
                                                 num(in["semiMajor"]), num(in["semiMinor"]));
      EXPECT_NEAR(h, num(c["outputs"]["height"]), 0.001);
      ++compared;
      continue;
    }
    const double desired = num(in["desired_precision"]);
    double achieved = std::numeric_limits<double>::quiet_NaN();
    const double h = computeEllipsoidElevation(num(in["x"]), num(in["y"]), num(in["z"]),
                                               num(in["semiMajor"]), num(in["semiMinor"]),
                                               desired, &achieved);
    const double trueHeight = num(c["outputs"]["true_height"]);
    EXPECT_LE(std::abs(h - trueHeight), desired) << "h " << h << " true " << trueHeight;
    EXPECT_GE(achieved, 0.0);
    EXPECT_LE(achieved, std::max(desired, 16 * kEps * std::abs(h)));
    const EllipsoidHeight r = geodeticHeight(num(in["x"]), num(in["y"]), num(in["z"]),
                                             num(in["semiMajor"]), num(in["semiMinor"]), desired);
    EXPECT_EQ(r.status, PointStatus::ok);
    EXPECT_EQ(r.heightM, h);
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<int>(cases.size()));
}

TEST(ComputeEllipsoidElevation, KnownHeightsAtEquatorMidLatitudesAndPoles) {
  for (const Body& body : bodies()) {
    SCOPED_TRACE(body.name);
    // bodyFromGeodetic rounds each coordinate to half a unit in the last place of the radius.
    const double rounding = 4.0 * kEps * std::max(body.a, body.b);
    for (const double latDeg : {-90.0, -89.9, -60.0, -45.0, -30.0, -1e-7, 0.0, 1e-7, 30.0,
                                45.0, 60.0, 89.9, 90.0}) {
      for (const double lonDeg : {-170.0, -48.3, 0.0, 33.0, 121.7}) {
        for (const double h : {-1000.0, 0.0, 2000.0, 1.0e5}) {
          const EcefVector p = bodyFromGeodetic(latDeg * kDeg, lonDeg * kDeg, h, body.a, body.b);
          double achieved = -1.0;
          const double got = computeEllipsoidElevation(p.x, p.y, p.z, body.a, body.b, 1e-9,
                                                       &achieved);
          EXPECT_NEAR(got, h, 1e-9 + rounding) << latDeg << " " << lonDeg;
          EXPECT_GE(achieved, 0.0);
          const GeodeticPoint g =
              geodeticFromBody(p.x, p.y, p.z, body.a, body.b, 1e-9);
          EXPECT_EQ(g.status, PointStatus::ok);
          EXPECT_NEAR(g.latitudeRad, latDeg * kDeg, 1e-12) << latDeg << " " << lonDeg;
          if (std::abs(latDeg) < 90.0) {
            EXPECT_NEAR(g.longitudeRad, lonDeg * kDeg, 1e-12) << latDeg << " " << lonDeg;
          }
        }
      }
    }
  }
}

TEST(ComputeEllipsoidElevation, PolesEquatorAndCentreAreExact) {
  for (const Body& body : bodies()) {
    SCOPED_TRACE(body.name);
    for (const double h : {-1000.0, 0.0, 2000.0, 47.0e6}) {
      // Only the rounding of the test's own sums b + h and a + h is allowed.
      const double rounding = kEps * (std::max(body.a, body.b) + std::abs(h));
      double achieved = -1.0;
      EXPECT_NEAR(
          computeEllipsoidElevation(0.0, 0.0, body.b + h, body.a, body.b, 0.0, &achieved), h,
          rounding);
      EXPECT_EQ(achieved, 0.0);
      EXPECT_NEAR(computeEllipsoidElevation(0.0, 0.0, -(body.b + h), body.a, body.b), h,
                  rounding);
      EXPECT_NEAR(computeEllipsoidElevation(body.a + h, 0.0, 0.0, body.a, body.b, 0.0, &achieved),
                  h, rounding);
      EXPECT_EQ(achieved, 0.0);
      EXPECT_NEAR(computeEllipsoidElevation(0.0, -(body.a + h), 0.0, body.a, body.b), h,
                  rounding);
    }
    // The origin: the nearest points are the poles of an oblate body (-b), the equator of a
    // prolate one (-a).
    double achieved = -1.0;
    EXPECT_EQ(computeEllipsoidElevation(0.0, 0.0, 0.0, body.a, body.b, 1e-3, &achieved),
              -std::min(body.a, body.b));
    EXPECT_EQ(achieved, 0.0);
  }
}

TEST(ComputeEllipsoidElevation, AgreesWithABruteForceNearestPoint) {
  std::mt19937_64 rng(20260615);
  std::uniform_real_distribution<double> unit(-1.3, 1.3);
  std::vector<Body> all = bodies();
  all.push_back({"flattened 1000:1", 1.0e6, 1.0e3});
  for (const Body& body : all) {
    SCOPED_TRACE(body.name);
    for (int k = 0; k < 300; ++k) {
      double x = unit(rng) * body.a;
      double y = unit(rng) * body.a;
      double z = unit(rng) * body.b;
      if (k % 3 == 0) z *= 1e-6;  // close to the equatorial plane
      if (k % 5 == 0) {           // close to the polar axis
        x *= 1e-3;
        y *= 1e-3;
      }
      if (k % 7 == 0) {  // deep inside, near the centre
        x *= 1e-2;
        y *= 1e-2;
        z *= 1e-2;
      }
      const EllipsoidHeight r = geodeticHeight(x, y, z, body.a, body.b, 1e-6);
      ASSERT_EQ(r.status, PointStatus::ok) << x << " " << y << " " << z;
      const double expected = static_cast<double>(nearestDistance(x, y, z, body.a, body.b));
      EXPECT_NEAR(r.heightM, expected, 1e-6) << x << " " << y << " " << z;
      EXPECT_LE(r.achievedPrecisionM, 1e-6);
      EXPECT_LT(r.iterations, 40);
    }
  }
}

TEST(ComputeEllipsoidElevation, GoodBeyondTheLastPlaceOfTheRadius) {
  // On Earth the radius's last place is 9.3e-10 m; the height is carried in double-double
  // where it cancels, so it is good to the height's own last place (plain doubles: 1.7e-9 m
  // here), as the reference's 1e-9 m requests need.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> lat(-1.57, 1.57), lon(-3.1, 3.1), height(-100, 100);
  const double a = 6378137.0, b = 6356752.314245179;
  for (int k = 0; k < 200; ++k) {
    const EcefVector p = bodyFromGeodetic(lat(rng), lon(rng), height(rng), a, b);
    const double h = computeEllipsoidElevation(p.x, p.y, p.z, a, b, 1e-12);
    EXPECT_NEAR(h, static_cast<double>(nearestDistance(p.x, p.y, p.z, a, b)), 1e-11);
  }
}

TEST(ComputeEllipsoidElevation, NearTheCentre) {
  // Deep inside, where several normals meet: the nearest foot wins (here near the north pole).
  const double a = 6378137.0, b = 6356752.314245179;
  const double h = computeEllipsoidElevation(1.0, 1.0, 1.0, a, b, 1e-9);
  EXPECT_NEAR(h, static_cast<double>(nearestDistance(1.0, 1.0, 1.0, a, b)), 1e-8);
  EXPECT_GT(h, -(b - 1.0) + 1e-6);  // nearer than the pole straight above
}

TEST(ComputeEllipsoidElevation, DesiredPrecisionIsHonoured) {
  const double a = 1.0e6, b = 5.0e5;  // the reference's failures were on this body
  for (const double latDeg : {15.0, 45.0, 75.0}) {
    const EcefVector p = bodyFromGeodetic(latDeg * kDeg, 0.3, 2000.0, a, b);
    const double precise = computeEllipsoidElevation(p.x, p.y, p.z, a, b, 0.0);
    for (const double desired : {10.0, 1e-3, 1e-9}) {
      double achieved = -1.0;
      const double h = computeEllipsoidElevation(p.x, p.y, p.z, a, b, desired, &achieved);
      EXPECT_LE(std::abs(h - precise), desired);
      EXPECT_LE(achieved, desired);
      EXPECT_GE(achieved, 0.0);
    }
  }
}

TEST(ComputeEllipsoidElevation, InvalidInputGivesNan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  double achieved = 0.0;
  EXPECT_TRUE(std::isnan(computeEllipsoidElevation(nan, 0.0, 1.0, 1.0, 1.0, 1e-3, &achieved)));
  EXPECT_TRUE(std::isnan(achieved));
  EXPECT_TRUE(std::isnan(computeEllipsoidElevation(1.0, inf, 1.0, 1.0, 1.0)));
  EXPECT_TRUE(std::isnan(computeEllipsoidElevation(1.0, 1.0, 1.0, 0.0, 1.0)));
  EXPECT_TRUE(std::isnan(computeEllipsoidElevation(1.0, 1.0, 1.0, 1.0, -1.0)));
  EXPECT_TRUE(std::isnan(computeEllipsoidElevation(1.0, 1.0, 1.0, inf, 1.0)));
  EXPECT_EQ(geodeticHeight(nan, 0.0, 0.0, 1.0, 1.0, 1e-3).status, PointStatus::invalidInput);
}

TEST(BodyFromGeodetic, KnownPoints) {
  const double a = 6378137.0, b = 6356752.314245179;
  const EcefVector e = bodyFromGeodetic(0.0, 0.0, 100.0, a, b);
  EXPECT_NEAR(e.x, a + 100.0, 1e-9);
  EXPECT_EQ(e.y, 0.0);
  EXPECT_EQ(e.z, 0.0);
  const EcefVector n = bodyFromGeodetic(std::numbers::pi / 2, 1.0, -50.0, a, b);
  EXPECT_NEAR(n.x, 0.0, 1e-9);
  EXPECT_NEAR(n.y, 0.0, 1e-9);
  EXPECT_NEAR(n.z, b - 50.0, 1e-9);
  // On a sphere: the geocentric point at radius R + h.
  const EcefVector s = bodyFromGeodetic(0.4, -2.0, 10.0, 1000.0, 1000.0);
  EXPECT_NEAR(s.x, 1010.0 * std::cos(0.4) * std::cos(-2.0), 1e-12);
  EXPECT_NEAR(s.y, 1010.0 * std::cos(0.4) * std::sin(-2.0), 1e-12);
  EXPECT_NEAR(s.z, 1010.0 * std::sin(0.4), 1e-12);
  // The surface point lies on the ellipsoid and the offset is along its normal.
  const double lat = 0.7;
  const EcefVector f = bodyFromGeodetic(lat, 0.0, 0.0, a, b);
  EXPECT_NEAR((f.x / a) * (f.x / a) + (f.z / b) * (f.z / b), 1.0, 4 * kEps);
  const EcefVector g = bodyFromGeodetic(lat, 0.0, 1000.0, a, b);
  EXPECT_NEAR(std::atan2(g.z - f.z, g.x - f.x), lat, 1e-12);
}

}  // namespace
}  // namespace swath
