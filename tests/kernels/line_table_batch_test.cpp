// The line-scan table's root as lanes (line_table_batch.h) under every SIMD target: the
// one-point tableRoot's bits, and NaN where it has no root, on a synthetic push-broom table
// (a camera moving along y above the plane z = 0, a slowly turning attitude, a bent detector
// line) for points inside the table, beyond its ends, behind the camera, and non-finite; the
// exact search's starts (the root moved by its interval's correction times tau (1 - tau), the
// cold sample from the detector's table, a finite sample kept): the one-point bits under
// every target.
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
using test::sameBitsOrNaN;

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

/// The table with corrections of the exact search's start, and a detector table (a slight
/// stretch of the undistorted sample).
LineTable correctedTable() {
  LineTable t = pushBroomTable();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t j = 0; j + 1 < t.nodes.size(); ++j) {
    t.rootCorrection.push_back(1e-2 * unit(random));
  }
  for (std::size_t k = 0; k < t.bend.size(); ++k) {
    const double sigma = t.sigma0 + static_cast<double>(k) * t.sampleStep;
    t.detectorSample.push_back(sigma + 1e-5 * (sigma - 500.0) * (sigma - 500.0));
  }
  return t;
}

TEST(LineTableBatch, ExactSearchStartsGiveTheOnePointBitsUnderEveryTarget) {
  const LineTable t = correctedTable();
  // At a node the start is the root; mid-interval it moves by a quarter of the correction;
  // without corrections it is the root.
  const double node = t.lambda0 + 3.0 * t.lineStep;
  EXPECT_EQ(exactSearchStart(t, node), node);
  const double middle = t.lambda0 + 4.5 * t.lineStep;
  EXPECT_NEAR(exactSearchStart(t, middle), middle + 0.25 * t.rootCorrection[4], 1e-12);
  EXPECT_NE(exactSearchStart(t, middle), middle);
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double last = tableLastLine(t);
  std::vector<double> lines;
  for (int k = 0; k < 203; ++k) {
    lines.push_back(t.lambda0 + (last - t.lambda0) * (0.5 + 0.5 * unit(random)));
  }
  lines.insert(lines.begin() + 5, t.lambda0);
  lines.insert(lines.begin() + 17, last);
  lines.insert(lines.begin() + 30, kNaN);
  const std::size_t n = lines.size();
  for (const bool corrected : {true, false}) {
    LineTable table = t;
    if (!corrected) table.rootCorrection.clear();
    test::forEachSimdTarget([&](const std::string&) {
      for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{9}}) {
        std::vector<double> starts(count, 7.0);
        exactSearchStartsBatch(table, lines.data(), starts.data(), count);
        for (std::size_t k = 0; k < count; ++k) {
          const double one = exactSearchStart(table, lines[k]);
          ASSERT_TRUE(sameBitsOrNaN(one, starts[k])) << k;
          if (!corrected) {
            ASSERT_TRUE(sameBitsOrNaN(lines[k], starts[k])) << k;
          }
        }
      }
    });
  }
}

TEST(LineTableBatch, SampleStartsGiveTheOnePointBitsUnderEveryTarget) {
  const LineTable t = correctedTable();
  // On the detector table's node k the cold sample is its value; halfway, the mean.
  const double px = (t.sampleA - (t.sigma0 + 10.0 * t.sampleStep)) / -t.sampleB;
  EXPECT_NEAR(coldSampleOf(t, px, 0.0), t.detectorSample[10], 1e-9);
  const double halfway = px + 0.5 * t.sampleStep / t.sampleB;
  EXPECT_NEAR(coldSampleOf(t, halfway, 0.0),
              0.5 * (t.detectorSample[10] + t.detectorSample[11]), 1e-9);
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> focal(-5.0, 5.0), sample(0.0, 1000.0),
      coin(0.0, 1.0);
  std::vector<double> x, y, samples;
  for (int k = 0; k < 301; ++k) {
    x.push_back(focal(random));
    y.push_back(focal(random));
    // Half of them with a sample already (a later pass), half cold (NaN), some infinite.
    const double c = coin(random);
    samples.push_back(c < 0.5 ? sample(random)
                              : (c < 0.95 ? kNaN : std::numeric_limits<double>::infinity()));
  }
  x[3] = kNaN;
  y[4] = std::numeric_limits<double>::infinity();
  const std::size_t n = x.size();
  for (const bool tabled : {true, false}) {
    LineTable table = t;
    if (!tabled) table.detectorSample.clear();
    test::forEachSimdTarget([&](const std::string&) {
      for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{9}}) {
        std::vector<double> starts(count, 7.0);
        sampleStartsBatch(table, x.data(), y.data(), samples.data(), starts.data(), count);
        for (std::size_t k = 0; k < count; ++k) {
          const double one =
              std::isfinite(samples[k]) ? samples[k] : coldSampleOf(table, x[k], y[k]);
          ASSERT_TRUE(sameBitsOrNaN(one, starts[k])) << k;
        }
      }
    });
  }
}

}  // namespace
}  // namespace swath::line_scan
