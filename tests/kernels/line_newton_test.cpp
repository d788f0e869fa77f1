// The cold groundToImage's Newton step (line_newton.h): the outcomes and lines of hand-made
// states (the step taken, cut by the trust region either way, clamped to the table, beyond it
// from its end, accepted only inside the piece, the sample left to the scalar step, not
// finite), and under every SIMD target the one-point function's bits and outcomes for random
// states of every kind.
#include <gtest/gtest.h>
#include <swath/line_newton.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "bitwise.h"
#include "simd_targets.h"

namespace swath::line_scan {
namespace {

using test::sameBitsOrNaN;

constexpr LineNewtonLimits kLimits{-500.0, 2500.0, 1e-4, 1e-4};

/// A state whose linearised system has the solution (dL, ds): F = -(dp dL - du ds).
struct Case {
  double p[2], dp[2], u[2], du[2], s, line, cap, pieceBegin, pieceEnd;
};

Case caseOf(double dL, double ds, double line, double cap, double pieceBegin, double pieceEnd) {
  Case c{};
  c.dp[0] = 3e-3;
  c.dp[1] = -7e-2;
  c.du[0] = 7e-3;
  c.du[1] = 2e-4;
  c.u[0] = 12.5;
  c.u[1] = -0.25;
  for (int j = 0; j < 2; ++j) c.p[j] = c.u[j] - (c.dp[j] * dL - c.du[j] * ds);
  c.s = 2500.0;
  c.line = line;
  c.cap = cap;
  c.pieceBegin = pieceBegin;
  c.pieceEnd = pieceEnd;
  return c;
}

LineNewtonStepOf<double> stepOf(const Case& c) {
  return lineNewtonStepOf<double>(c.p, c.dp, c.u, c.du, c.s, c.line, c.cap, c.pieceBegin,
                                  c.pieceEnd, kLimits);
}

bool runningOf(const LineNewtonStepOf<double>& r) {
  return !r.failed && !r.inner && !r.outside && !r.converged;
}

TEST(LineNewton, HandMadeStatesGiveTheSearchsOutcomes) {
  // A small step inside the piece: accepted, the sample moved by ds.
  LineNewtonStepOf<double> r = stepOf(caseOf(2e-5, 3e-5, 100.0, 16.0, 95.0, 105.0));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.line, 100.0 + 2e-5, 1e-9);
  EXPECT_NEAR(r.step, 2e-5, 1e-9);
  EXPECT_NEAR(r.sample, 2500.0 + 3e-5, 1e-9);
  EXPECT_EQ(r.cap, 16.0);
  // The same step out of the piece: one more evaluation.
  r = stepOf(caseOf(2e-5, 3e-5, 100.0, 16.0, 95.0, 100.0));
  EXPECT_TRUE(runningOf(r));
  // Cut by the trust region, which doubles, either way.
  r = stepOf(caseOf(50.0, 3e-5, 100.0, 16.0, 95.0, 105.0));
  EXPECT_TRUE(runningOf(r));
  EXPECT_EQ(r.line, 116.0);
  EXPECT_EQ(r.cap, 32.0);
  EXPECT_NEAR(r.step, 50.0, 1e-6);
  r = stepOf(caseOf(-50.0, 3e-5, 100.0, 16.0, 95.0, 105.0));
  EXPECT_EQ(r.line, 84.0);
  EXPECT_EQ(r.cap, 32.0);
  // Beyond the table from inside it: the next evaluation at its end; from its end: outside.
  r = stepOf(caseOf(-700.0, 3e-5, 100.0, 1e4, 95.0, 105.0));
  EXPECT_TRUE(runningOf(r));
  EXPECT_EQ(r.line, -500.0);
  r = stepOf(caseOf(3000.0, 3e-5, 100.0, 1e4, 95.0, 105.0));
  EXPECT_EQ(r.line, 2500.0);
  r = stepOf(caseOf(-7.0, 3e-5, -500.0, 16.0, -500.0, -490.0));
  EXPECT_TRUE(r.outside);
  EXPECT_NEAR(r.line, -507.0, 1e-6);
  // A step into the table from its end goes on.
  r = stepOf(caseOf(7.0, 3e-5, -500.0, 16.0, -500.0, -490.0));
  EXPECT_TRUE(runningOf(r));
  // The sample not settled: the scalar step's inner steps, except at the table's ends, where
  // one step is all.
  r = stepOf(caseOf(2e-5, 1e-2, 100.0, 16.0, 95.0, 105.0));
  EXPECT_TRUE(r.inner);
  EXPECT_FALSE(r.converged);
  r = stepOf(caseOf(2e-5, 1e-2, 2500.0, 16.0, 2490.0, 2500.0));
  EXPECT_FALSE(r.inner);
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.sample, 2500.01, 1e-9);
  // A singular system, a NaN projection.
  Case singular = caseOf(1.0, 1.0, 100.0, 16.0, 95.0, 105.0);
  singular.du[0] = singular.dp[0];
  singular.du[1] = singular.dp[1];
  EXPECT_TRUE(stepOf(singular).failed);
  Case nan = caseOf(1.0, 1.0, 100.0, 16.0, 95.0, 105.0);
  nan.p[1] = std::numeric_limits<double>::quiet_NaN();
  r = stepOf(nan);
  EXPECT_TRUE(r.failed);
  EXPECT_FALSE(r.inner);
}

LineNewtonOutcome outcomeOf(const LineNewtonStepOf<double>& r) {
  if (r.failed) return LineNewtonOutcome::failed;
  if (r.inner) return LineNewtonOutcome::inner;
  if (r.outside) return LineNewtonOutcome::outside;
  if (r.converged) return LineNewtonOutcome::converged;
  return LineNewtonOutcome::running;
}

TEST(LineNewton, BatchGivesTheOnePointBitsUnderEveryTarget) {
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 517;
  std::vector<Case> cases(n);
  for (std::size_t k = 0; k < n; ++k) {
    // Steps from 1e-7 to 1e3 lines, sample steps from 1e-7 to 1e-1 px, lines inside the
    // table and at its ends.
    const double dL = unit(random) * std::pow(10.0, -7.0 + 10.0 * std::abs(unit(random)));
    const double ds = unit(random) * std::pow(10.0, -7.0 + 6.0 * std::abs(unit(random)));
    double line = 1000.0 + 1500.0 * unit(random);
    if (k % 11 == 3) line = kLimits.firstLine;
    if (k % 11 == 4) line = kLimits.lastLine;
    const double begin = line - 8.0 * std::abs(unit(random));
    const double end = line + 8.0 * std::abs(unit(random));
    cases[k] = caseOf(dL, ds, line, 16.0 * std::pow(2.0, k % 5), begin, end);
    cases[k].p[0] += 1e-3 * unit(random) * std::abs(dL);  // the solution's rounding varies
  }
  cases[5].p[0] = std::numeric_limits<double>::quiet_NaN();
  cases[6].du[1] = std::numeric_limits<double>::infinity();
  cases[7].du[0] = cases[7].dp[0];
  cases[7].du[1] = cases[7].dp[1];
  std::vector<std::vector<double>> in(13, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const Case& c = cases[k];
    const double values[13] = {c.p[0], c.p[1], c.dp[0],  c.dp[1], c.u[0],
                               c.u[1], c.du[0], c.du[1], c.s,     c.line,
                               c.cap,  c.pieceBegin, c.pieceEnd};
    for (int j = 0; j < 13; ++j) in[j][k] = values[j];
  }
  int seen[5] = {};
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{1}, std::size_t{7}}) {
      std::vector<double> line(count, 7.0), sample(count, 7.0), step(count, 7.0),
          cap(count, 7.0);
      std::vector<LineNewtonOutcome> outcome(count, LineNewtonOutcome::running);
      lineNewtonStepsBatch({{in[0].data(), in[1].data()},
                            {in[2].data(), in[3].data()},
                            {in[4].data(), in[5].data()},
                            {in[6].data(), in[7].data()},
                            in[8].data(),
                            in[9].data(),
                            in[10].data(),
                            in[11].data(),
                            in[12].data()},
                           kLimits, {line.data(), sample.data(), step.data(), cap.data(),
                                     outcome.data()},
                           count);
      for (std::size_t k = 0; k < count; ++k) {
        const LineNewtonStepOf<double> one = stepOf(cases[k]);
        const LineNewtonOutcome expected = outcomeOf(one);
        ASSERT_EQ(expected, outcome[k]) << k;
        if (count == n) ++seen[static_cast<int>(expected)];
        if (expected == LineNewtonOutcome::inner || expected == LineNewtonOutcome::failed) {
          continue;  // outputs that mean nothing
        }
        ASSERT_TRUE(sameBitsOrNaN(one.line, line[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.sample, sample[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.step, step[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.cap, cap[k])) << k;
      }
    }
  });
  // Every outcome among the random states.
  for (int o = 0; o < 5; ++o) EXPECT_GT(seen[o], 0) << o;
}

}  // namespace
}  // namespace swath::line_scan
