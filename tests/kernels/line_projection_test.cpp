// The line scanner's moving-pose projection (line_projection.h) under every SIMD target: the
// one-point function's bits and seen flags for points in front of, behind and beside the
// camera, NaN and infinite, and a derivative that matches central differences of the
// projection along a pose moving linearly with the line.
#include <gtest/gtest.h>
#include <swath/line_projection.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath::line_scan {
namespace {

using test::sameBitsOrNaN;

/// A pose (not normalised quaternion, its matrix) at parameter s, moving linearly in s.
struct MovingPose {
  double c[3], q[4], dc[3], dq[4];
  void at(double s, double cs[3], double qs[4], double r[9]) const {
    for (int j = 0; j < 3; ++j) cs[j] = c[j] + s * dc[j];
    for (int j = 0; j < 4; ++j) qs[j] = q[j] + s * dq[j];
    const double n = qs[0] * qs[0] + qs[1] * qs[1] + qs[2] * qs[2] + qs[3] * qs[3];
    const double x = qs[0], y = qs[1], z = qs[2], w = qs[3];
    // Body from sensor of q / |q| (x, y, z, w), row-major.
    const double m[9] = {x * x - y * y - z * z + w * w, 2 * (x * y - z * w), 2 * (x * z + y * w),
                         2 * (x * y + z * w), -x * x + y * y - z * z + w * w, 2 * (y * z - x * w),
                         2 * (x * z - y * w), 2 * (y * z + x * w), -x * x - y * y + z * z + w * w};
    for (int j = 0; j < 9; ++j) r[j] = m[j] / n;
  }
};

TEST(LineProjection, BatchGivesTheOnePointBitsUnderEveryTarget) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 333;
  std::vector<std::vector<double>> c(3, std::vector<double>(n)), r(9, std::vector<double>(n)),
      q(4, std::vector<double>(n)), dc(3, std::vector<double>(n)), dq(4, std::vector<double>(n)),
      x(3, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    MovingPose m{};
    for (int j = 0; j < 3; ++j) m.c[j] = 3.4e6 * unit(random);
    for (int j = 0; j < 4; ++j) m.q[j] = unit(random);
    for (int j = 0; j < 3; ++j) m.dc[j] = 5.0 * unit(random);
    for (int j = 0; j < 4; ++j) m.dq[j] = 1e-5 * unit(random);
    double cs[3], qs[4], rs[9];
    m.at(0.0, cs, qs, rs);
    for (int j = 0; j < 3; ++j) c[j][k] = cs[j], dc[j][k] = m.dc[j];
    for (int j = 0; j < 4; ++j) q[j][k] = qs[j], dq[j][k] = m.dq[j];
    for (int j = 0; j < 9; ++j) r[j][k] = rs[j];
    // 300 km from the camera in a random direction: about half in front of it.
    for (int j = 0; j < 3; ++j) x[j][k] = cs[j] + 1.7e5 * unit(random);
  }
  x[0][7] = std::numeric_limits<double>::quiet_NaN();
  x[2][8] = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 3; ++j) x[j][9] = c[j][9];  // at the camera
  const double viewSide = -1.0, focalScale = 352.9;
  std::size_t seenCount = 0;
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{3}}) {
      std::vector<std::vector<double>> p(2, std::vector<double>(count, 7.0)),
          dp(2, std::vector<double>(count, 7.0));
      const std::unique_ptr<bool[]> seenFlags(new bool[count + 1]);
      bool* seen = seenFlags.get();
      const LinePosesIn poses{{c[0].data(), c[1].data(), c[2].data()},
                              {r[0].data(), r[1].data(), r[2].data(), r[3].data(), r[4].data(),
                               r[5].data(), r[6].data(), r[7].data(), r[8].data()},
                              {q[0].data(), q[1].data(), q[2].data(), q[3].data()},
                              {dc[0].data(), dc[1].data(), dc[2].data()},
                              {dq[0].data(), dq[1].data(), dq[2].data(), dq[3].data()}};
      projectAlongLinesBatch(poses, x[0].data(), x[1].data(), x[2].data(), viewSide, focalScale,
                             {{p[0].data(), p[1].data()}, {dp[0].data(), dp[1].data()}, seen},
                             count);
      for (std::size_t k = 0; k < count; ++k) {
        double ck[3], rk[9], qk[4], dck[3], dqk[4], xk[3];
        for (int j = 0; j < 3; ++j) ck[j] = c[j][k], dck[j] = dc[j][k], xk[j] = x[j][k];
        for (int j = 0; j < 4; ++j) qk[j] = q[j][k], dqk[j] = dq[j][k];
        for (int j = 0; j < 9; ++j) rk[j] = r[j][k];
        const LineProjectionOf<double> one =
            projectAlongLine<double>(ck, rk, qk, dck, dqk, xk, viewSide, focalScale);
        ASSERT_EQ(one.seen, seen[k]) << k;
        if (count == n && one.seen) ++seenCount;
        for (int j = 0; j < 2; ++j) {
          ASSERT_TRUE(sameBitsOrNaN(one.p[j], p[j][k])) << k;
          ASSERT_TRUE(sameBitsOrNaN(one.dp[j], dp[j][k])) << k;
        }
      }
    }
  });
  const std::size_t targets = availableSimdTargets().size();
  EXPECT_GT(seenCount, n / 4 * targets);
  EXPECT_LT(seenCount, 3 * n / 4 * targets);
}

TEST(LineProjection, DerivativeMatchesCentralDifferences) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    MovingPose m{};
    for (int j = 0; j < 3; ++j) m.c[j] = 3.4e6 * unit(random);
    for (int j = 0; j < 4; ++j) m.q[j] = unit(random);
    for (int j = 0; j < 3; ++j) m.dc[j] = 5.0 * unit(random);
    for (int j = 0; j < 4; ++j) m.dq[j] = 1e-4 * unit(random);
    double x[3];
    for (int j = 0; j < 3; ++j) x[j] = m.c[j] + 3e5 * unit(random);
    auto projectAt = [&](double s) {
      double cs[3], qs[4], rs[9];
      m.at(s, cs, qs, rs);
      return projectAlongLine<double>(cs, rs, qs, m.dc, m.dq, x, -1.0, 352.9);
    };
    const LineProjectionOf<double> at = projectAt(0.0);
    if (!at.seen) continue;
    const double h = 1e-2;
    const LineProjectionOf<double> plus = projectAt(h), minus = projectAt(-h);
    for (int j = 0; j < 2; ++j) {
      const double numeric = (plus.p[j] - minus.p[j]) / (2 * h);
      EXPECT_NEAR(at.dp[j], numeric, 1e-6 * (1.0 + std::abs(numeric))) << trial;
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace swath::line_scan
