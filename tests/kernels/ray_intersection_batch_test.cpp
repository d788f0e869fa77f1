// The batch of rays from one sensor (ray_intersection_batch.h) under every SIMD target: the
// one-ray face's bits, precisions and statuses, for the closed-form heights that run as lanes
// (h = 0, or any height on a sphere) and for those that take Newton along the ray, with rays
// that hit, miss, start inside the body (S7) or are not finite.
#include <gtest/gtest.h>
#include <swath/ray_intersection_batch.h>

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Rays {
  std::vector<double> x, y, z;
};

/// Rays from c towards random points of a box around the body (most hit, some miss), with
/// a non-finite, a zero, a huge and a reversed ray every few points.
Rays raysFrom(const double c[3], double radius, std::size_t n, std::uint64_t seed) {
  const auto tx = test::uniform(n, -1.3 * radius, 1.3 * radius, seed);
  const auto ty = test::uniform(n, -1.3 * radius, 1.3 * radius, seed + 1);
  const auto tz = test::uniform(n, -1.3 * radius, 1.3 * radius, seed + 2);
  Rays r{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    r.x[i] = tx[i] - c[0];
    r.y[i] = ty[i] - c[1];
    r.z[i] = tz[i] - c[2];
    switch (i % 11) {
      case 3: r.y[i] = kNaN; break;
      case 5: r.z[i] = -kInf; break;
      case 7: r.x[i] = r.y[i] = r.z[i] = 0.0; break;
      case 9: r.x[i] *= 1e300; break;
      case 10: r.x[i] = -r.x[i], r.y[i] = -r.y[i], r.z[i] = -r.z[i]; break;
      default: break;
    }
  }
  return r;
}

void expectOneRayBits(const RaySurface& surface, const double c[3], const Rays& rays,
                      const std::vector<double>& heights) {
  const std::size_t n = rays.x.size();
  std::vector<double> x(n, 7.0), y(n, 7.0), z(n, 7.0), precision(n, 7.0);
  std::vector<PointStatus> status(n, PointStatus::singular);
  const BatchSummary summary = intersectAtHeightBatch(
      surface, c, {rays.x, rays.y, rays.z}, heights, {x, y, z}, precision, status);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d[3] = {rays.x[i], rays.y[i], rays.z[i]};
    const RayHit e = intersectAtHeight(surface, c, d, heights.size() == 1 ? heights[0] : heights[i]);
    ASSERT_EQ(e.status, status[i]) << "ray " << i;
    ASSERT_TRUE(sameBits(e.x, x[i])) << "ray " << i;
    ASSERT_TRUE(sameBits(e.y, y[i])) << "ray " << i;
    ASSERT_TRUE(sameBits(e.z, z[i])) << "ray " << i;
    ASSERT_TRUE(sameBits(e.achievedPrecisionM, precision[i])) << "ray " << i;
    hits += e.status == PointStatus::ok;
  }
  EXPECT_EQ(summary.count(PointStatus::ok), hits);
  if (n > 100 && std::isfinite(heights[0])) {
    // The rays are of every kind: hits, misses and non-finite ones.
    EXPECT_GT(hits, n / 10);
    EXPECT_GT(summary.count(PointStatus::noIntersection), n / 20);
    EXPECT_GT(summary.count(PointStatus::invalidInput), n / 20);
  }
  // Without precisions: the same points.
  std::vector<double> x2(n), y2(n), z2(n);
  intersectAtHeightBatch(surface, c, {rays.x, rays.y, rays.z}, heights, {x2, y2, z2}, {}, status);
  for (std::size_t i = 0; i < n; ++i) ASSERT_TRUE(sameBits(x[i], x2[i])) << "ray " << i;
}

TEST(RayIntersectionBatch, GivesTheOneRayBitsUnderEveryTarget) {
  const double a = 2439.4e3;
  struct Case {
    const char* name;
    double b;
    double c[3];
  };
  const Case cases[] = {
      {"flattened body, orbit", 0.98 * a, {3.1e6, -1.2e6, 0.9e6}},
      {"sphere, far", a, {-2.0e8, 3.0e7, 1.0e7}},
      {"flattened body, sensor inside (S7)", 0.98 * a, {1.0e5, -2.0e5, 3.0e5}},
  };
  test::forEachSimdTarget([&](const std::string&) {
    for (const Case& k : cases) {
      SCOPED_TRACE(k.name);
      const RaySurface surface = makeRaySurface(a, k.b, k.c);
      for (std::size_t n : {0, 1, 2, 3, 5, 8, 9, 17, 129, 1500}) {
        SCOPED_TRACE(n);
        const Rays rays = raysFrom(k.c, a, n, n + 11);
        // Lanes (h = 0, and any height on the sphere) and Newton (h != 0 when flattened).
        for (double h : {0.0, 2000.0, -3000.0}) {
          SCOPED_TRACE(h);
          expectOneRayBits(surface, k.c, rays, {h});
        }
        expectOneRayBits(surface, k.c, rays, {kNaN});
        auto heights = test::uniform(n, -2000.0, 4000.0, n + 5);
        for (std::size_t i = 0; i < n; i += 3) heights[i] = 0.0;
        expectOneRayBits(surface, k.c, rays, heights);
      }
    }
  });
}

/// Lines from their own origins (intersectLinesAtHeightBatch) against placeSensor and
/// intersectLineAtHeight line by line: bits, precisions and statuses.
void expectOneLineBits(const RaySurface& surface, const Rays& origins, const Rays& lines,
                       const std::vector<double>& heights) {
  const std::size_t n = lines.x.size();
  // One allocation for the four outputs (g++ 12 warns falsely, free-nonheap-object, on four).
  std::vector<double> outputs(4 * n, 7.0);
  const std::span<double> x(outputs.data(), n), y(outputs.data() + n, n),
      z(outputs.data() + 2 * n, n), precision(outputs.data() + 3 * n, n);
  std::vector<PointStatus> status(n, PointStatus::singular);
  const BatchSummary summary =
      intersectLinesAtHeightBatch(surface, {origins.x, origins.y, origins.z},
                                  {lines.x, lines.y, lines.z}, heights, {x, y, z}, precision,
                                  status);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c[3] = {origins.x[i], origins.y[i], origins.z[i]};
    const double d[3] = {lines.x[i], lines.y[i], lines.z[i]};
    const InflatedSurface inflated =
        inflatedSurface(surface, heights.size() == 1 ? heights[0] : heights[i]);
    RaySurface placed = surface;
    placeSensor(placed, c, !inflated.exact);
    const RayHit e = intersectLineAtHeight(placed, inflated, c, d);
    ASSERT_EQ(e.status, status[i]) << "line " << i;
    ASSERT_TRUE(sameBits(e.x, x[i])) << "line " << i;
    ASSERT_TRUE(sameBits(e.y, y[i])) << "line " << i;
    ASSERT_TRUE(sameBits(e.z, z[i])) << "line " << i;
    ASSERT_TRUE(sameBits(e.achievedPrecisionM, precision[i])) << "line " << i;
    hits += e.status == PointStatus::ok;
  }
  EXPECT_EQ(summary.count(PointStatus::ok), hits);
  if (n > 100 && std::isfinite(heights[0])) {
    EXPECT_GT(hits, n / 10);
    EXPECT_GT(summary.count(PointStatus::noIntersection), n / 20);
    EXPECT_GT(summary.count(PointStatus::invalidInput), n / 20);
  }
}

TEST(RayIntersectionBatch, LinesFromTheirOwnOriginsGiveTheOneLineBitsUnderEveryTarget) {
  const double a = 2439.4e3;
  test::forEachSimdTarget([&](const std::string&) {
    for (double b : {0.98 * a, a}) {
      SCOPED_TRACE(b);
      const double centre[3] = {3.1e6, -1.2e6, 0.9e6};
      for (std::size_t n : {0, 1, 3, 5, 9, 17, 1500}) {
        SCOPED_TRACE(n);
        // Origins along an orbit-like box, every seventh inside the body (no crossing on the
        // side it sees); lines of both orientations towards the body and away from it.
        Rays origins{test::uniform(n, 2.6e6, 3.6e6, n + 1), test::uniform(n, -1.5e6, 1.5e6, n + 2),
                     test::uniform(n, -1.0e6, 1.0e6, n + 3)};
        for (std::size_t i = 0; i < n; i += 7) {
          origins.x[i] *= 0.1;
          origins.y[i] *= 0.1;
          origins.z[i] *= 0.1;
        }
        const Rays lines = raysFrom(centre, a, n, n + 17);
        const RaySurface surface = makeRaySurface(a, b, centre);
        for (double h : {0.0, 2000.0}) {
          SCOPED_TRACE(h);
          expectOneLineBits(surface, origins, lines, {h});
        }
        expectOneLineBits(surface, origins, lines, {kNaN});
        auto heights = test::uniform(n, -2000.0, 4000.0, n + 5);
        for (std::size_t i = 0; i < n; i += 3) heights[i] = 0.0;
        expectOneLineBits(surface, origins, lines, heights);
      }
    }
  });
}

TEST(RayIntersectionBatch, WrongSizesAreRefusedByName) {
  const double c[3] = {3e6, 0.0, 0.0};
  const RaySurface surface = makeRaySurface(2e6, 2e6, c);
  std::vector<double> v(4, 1.0), out(4);
  std::vector<PointStatus> status(4);
  const std::vector<double> twoHeights(2, 0.0);
  try {
    intersectAtHeightBatch(surface, c, {v, v, v}, twoHeights, {out, out, out}, {}, status);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.getMessage()).find("intersectAtHeightBatch: heights must hold 1 or 4"),
              std::string::npos)
        << e.getMessage();
  }
}

TEST(RayIntersectionBatch, NewtonLanesKeepTheCapsPrecisionsAndRestartsOfTheOneRayFace) {
  // A very oblate body, heights far from the surface (restarts, misses past the limb), caps
  // that stop rays unconverged, a zero precision (stop on the rounding noise), and a sensor on
  // the polar axis whose rays along it meet feet the lanes leave to the one-ray face.
  const double a = 1.0e6, b = 5.0e5;
  const double orbit[3] = {1.9e6, 0.7e6, -1.1e6};
  const double overPole[3] = {0.0, 0.0, 2.0e6};
  test::forEachSimdTarget([&](const std::string&) {
    for (const double* c : {orbit, overPole}) {
      for (const int cap : {1, 2, kRayMaxIterations}) {
        for (const double precision : {1e-6, 0.0, 10.0}) {
          SCOPED_TRACE(::testing::Message() << "sensor z " << c[2] << " cap " << cap
                                            << " precision " << precision);
          const RaySurface surface = makeRaySurface(a, b, c, precision, cap);
          Rays rays = raysFrom(c, a, 100, 77);  // 100: no quota of hits (a cap of 1 has none)
          for (std::size_t i = 0; i < 100; i += 13) {
            rays.x[i] = -c[0];  // straight at the centre: on the axis for the polar sensor
            rays.y[i] = -c[1];
            rays.z[i] = -c[2];
          }
          for (double h : {5.0e4, -5.0e4, -2.0e5}) {
            SCOPED_TRACE(h);
            expectOneRayBits(surface, c, rays, {h});
          }
        }
      }
    }
  });
}

}  // namespace
}  // namespace swath
