// The line-scan table's root as lanes (line_table_batch.h) under every SIMD target: the
// one-point tableRoot's bits, and NaN where it has no root, on a synthetic push-broom table
// (a camera moving along y above the plane z = 0, a slowly turning attitude, a bent detector
// line) for points inside the table, beyond its ends, behind the camera, and non-finite.
#include <gtest/gtest.h>
#include <swath/line_table_batch.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath::line_scan {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A camera 1 m a line along y at 1000 m over z = 0, looking down (sensor z towards the
/// ground: viewSide -1), its attitude turning by a few milliradians over the table; the
/// detector along sensor x, the line offset along sensor y.
LineTable pushBroomTable() {
  LineTable t;
  t.lambda0 = -50.0;
  t.lineStep = 1.5;
  t.invLineStep = 1.0 / t.lineStep;
  for (int j = 0; j < 200; ++j) {
    const double line = t.lambda0 + j * t.lineStep;
    LineTableNode node{};
    node.c[0] = 1e-4 * line * line;
    node.c[1] = line;
    node.c[2] = 1000.0 + 0.5 * std::sin(0.05 * line);
    // Sensor from body: about x by a, then about z by b (small angles), and z flipped so that
    // the sensor's +z looks up: ground points have v_z < 0.
    const double a = 2e-3 * std::sin(0.02 * line), b = 1e-3 * std::cos(0.03 * line);
    const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
    const double rt[9] = {cb, -sb * ca, sb * sa, sb, cb * ca, -cb * sa, 0.0, sa, ca};
    for (int k = 0; k < 9; ++k) node.rt[k] = rt[k];
    t.nodes.push_back(node);
  }
  t.focalScale = 10.0;
  t.viewSide = 1.0;
  t.lineA = 0.0;
  t.lineB = 0.0;
  t.lineC = -100.0;
  t.sampleA = 500.0;
  t.sampleB = -100.0;
  t.sampleC = 0.0;
  t.sigma0 = -300.0;
  t.sampleStep = 1600.0 / 256.0;
  t.invSampleStep = 1.0 / t.sampleStep;
  for (int k = 0; k <= 256; ++k) {
    const double s = t.sigma0 + k * t.sampleStep - 500.0;
    t.bend.push_back(2e-7 * s * s);
  }
  t.fitCentre = {0.0, 0.0, 0.0};
  t.fitGradient = {0.0, 1.0, 0.0};
  t.fitLine0 = 3.0;  // a few lines off: the table's Newton takes steps
  t.fitScale = 1e-2;
  t.fitQuadratic = {1e-3, 0.0, 0.0, 2e-4, 0.0, 0.0};
  return t;
}

TEST(LineTableBatch, TableRootsGiveTheOnePointBitsUnderEveryTarget) {
  const LineTable t = pushBroomTable();
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> across(-400.0, 400.0), along(-120.0, 330.0),
      height(-60.0, 60.0);
  std::vector<double> x, y, z;
  auto add = [&](double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
  };
  for (int k = 0; k < 997; ++k) add(across(random), along(random), height(random));
  add(0.0, 10.0, 2000.0);  // above the camera: on the side it does not image
  add(0.0, 10.0, 1000.0);  // level with it: no usable residual
  add(kNaN, 0.0, 0.0);
  add(0.0, std::numeric_limits<double>::infinity(), 0.0);
  add(0.0, 0.0, -std::numeric_limits<double>::infinity());
  // Interleave the special points with the rest.
  for (std::size_t i = 997, j = 5; i < x.size(); ++i, j += 131) {
    std::swap(x[i], x[j]);
    std::swap(y[i], y[j]);
    std::swap(z[i], z[j]);
  }
  for (const double stopStep : {0.0, kTableAcceptStep}) {
    SCOPED_TRACE(stopStep);
    std::size_t found = 0, inside = 0, none = 0;
    test::forEachSimdTarget([&](const std::string&) {
      for (const std::size_t n : {x.size(), std::size_t{0}, std::size_t{1}, std::size_t{7}}) {
        std::vector<double> lines(n, 7.0);
        tableRootsBatch(t, XyzIn{{x.data(), n}, {y.data(), n}, {z.data(), n}}, stopStep,
                        lines);
        for (std::size_t k = 0; k < n; ++k) {
          const double p[3] = {x[k], y[k], z[k]};
          double line = 0.0, slope = 0.0;
          if (tableRoot(t, p, line, slope, stopStep)) {
            ASSERT_TRUE(sameBits(line, lines[k])) << k;
            ++found;
            // A root inside the table: the table model's residual vanishes there.
            if (line > tableFirstLine(t) && line < tableLastLine(t)) {
              ++inside;
              const TableResidualOf<double> r = tableResidualOf<double>(t, p, line);
              ASSERT_TRUE(r.valid) << k;
              ASSERT_LT(std::abs(r.value), stopStep == 0.0 ? 1e-6 : 1e-2) << k;
            }
          } else {
            ASSERT_TRUE(std::isnan(lines[k])) << k;
            if (n == x.size()) ++none;
          }
        }
      }
    });
    // Most points have a root, most of them inside the table; the five special ones have
    // none.
    EXPECT_GT(inside, found / 2);
    EXPECT_GE(none, 5 * availableSimdTargets().size());
  }
}

}  // namespace
}  // namespace swath::line_scan
