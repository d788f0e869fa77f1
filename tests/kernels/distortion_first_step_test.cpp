// The radial inverse's proved first step (provedFirstStep, radial_inverse.h): where it settles
// a vector it gives invertOddRadialRatio's bits, statuses and counts, for every option set;
// it settles the bench squares of DAWNFC remove and CAHVOR apply, and gives way outside its
// range, at the centre, on non-finite input and where the precision is below its starts.
#include "distortion_batch_bits.h"

#include <swath/distortion/radial_inverse.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace swath::distortion {
namespace {

struct RadialG {
  const char* name;
  double c0, c1, c2;
  double benchReach;  // the bench square's corner (mm), 0: not a bench set
};

// DAWNFC remove (k), CAHVOR apply's synthetic set (1 - k0, -k1, -k2), KPLO ShadowCam apply,
// CTX's and a pincushion RADIAL apply.
constexpr RadialG kRadials[] = {
    {"DAWNFC", 1.0, 9.2e-6, 0.0, 7.0 * std::numbers::sqrt2},
    {"CAHVOR", 1.0 - 1e-4, 2.5e-4, -3e-7, 12.0 * std::numbers::sqrt2 + 0.41},
    {"KPLO ShadowCam", 1.0, -1.741e-5, 0.0, 0.0},
    {"CTX", 1.0073433925920054, -2.8375878636241697e-05, -1.2841989124027099e-08, 0.0},
    {"pincushion", 1.0, 2e-4, 3e-7, 0.0},
};

std::vector<SolveOptions> optionSets() {
  std::vector<SolveOptions> sets(7);
  sets[1].precision = 1e-10;  // the frame camera's: Newton's bound proves the step
  sets[2].precision = 1e-12;
  sets[2].tolerance = 1e-12;
  sets[3].tolerance = 1e-17;  // below rounding: the loop rejects, so must the shortcut
  sets[4].maxIterations = 1;
  sets[5].maxIterations = 0;
  sets[6].precision = 1e-3;
  return sets;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool settles(const OddRadialPolynomial& g, const SolveOptions& options, double q,
             Solution<double>& out) {
  return provedFirstStep(g, firstStepLimits(g, options), q, out);
}

TEST(RadialFirstStep, WhereItSettlesItGivesTheLoopsBits) {
  for (const RadialG& r : kRadials) {
    const OddRadialPolynomial g = makeOddRadialPolynomial(r.c0, r.c1, r.c2);
    ASSERT_GT(g.firstStepEndSquared, 0.0) << r.name;
    const double end = std::sqrt(g.firstStepEndSquared);
    for (const SolveOptions& options : optionSets()) {
      int settled = 0;
      for (int i = 0; i <= 3000; ++i) {
        const double t = 1.2 * end * i / 3000;
        const double q = t * t;
        Solution<double> fast;
        if (!settles(g, options, q, fast)) continue;
        ++settled;
        const Solution<double> loop = invertOddRadialRatio(g, q, options);
        ASSERT_TRUE(sameBits(fast.x, loop.x)) << r.name << " t " << t;
        ASSERT_TRUE(sameBits(fast.residual, loop.residual)) << r.name << " t " << t;
        ASSERT_EQ(fast.iterations, loop.iterations) << r.name << " t " << t;
        ASSERT_EQ(fast.status, loop.status) << r.name << " t " << t;
      }
      if (options.maxIterations >= 1 && options.precision >= 1e-6 && options.tolerance >= 1e-6) {
        EXPECT_GT(settled, 2000) << r.name;  // most of its range, not beyond it
        EXPECT_LE(settled, 2500) << r.name;
      }
    }
  }
}

TEST(RadialFirstStep, SettlesTheBenchSquares) {
  SolveOptions frame;
  frame.precision = 1e-10;
  for (const RadialG& r : kRadials) {
    if (r.benchReach == 0.0) continue;
    const OddRadialPolynomial g = makeOddRadialPolynomial(r.c0, r.c1, r.c2);
    ASSERT_GT(std::sqrt(g.firstStepEndSquared), r.benchReach) << r.name;
    for (double t = 1e-3; t < r.benchReach; t += 0.0173) {
      Solution<double> s;
      EXPECT_TRUE(settles(g, SolveOptions{}, t * t, s)) << r.name << " t " << t;
      // DAWNFC's reach holds its range: at a tenth of a nanometre Newton's bound proves it.
      if (r.c2 == 0.0) {
        EXPECT_TRUE(settles(g, frame, t * t, s)) << r.name << " t " << t;
      }
    }
  }
}

TEST(RadialFirstStep, GivesWayOutsideItsRangeAndOnBadInput) {
  const OddRadialPolynomial g = makeOddRadialPolynomial(1.0, 9.2e-6, 0.0);
  Solution<double> s;
  const SolveOptions defaults;
  EXPECT_FALSE(settles(g, defaults, 0.0, s));  // the centre: the loop's 1 / c0
  EXPECT_FALSE(settles(g, defaults, g.firstStepEndSquared, s));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(settles(g, defaults, nan, s));
  EXPECT_FALSE(settles(g, defaults, std::numeric_limits<double>::infinity(), s));
  SolveOptions tiny;
  tiny.precision = 1e-30;  // below what the start and one step prove, even by Newton's bound
  EXPECT_FALSE(settles(g, tiny, 25.0, s));
  // CAHVOR's Newton bound does not reach across its range: no proof at 1e-10 mm.
  const OddRadialPolynomial cahvor = makeOddRadialPolynomial(1.0 - 1e-4, 2.5e-4, -3e-7);
  EXPECT_EQ(cahvor.firstStepProofScale, 0.0);
  SolveOptions frame;
  frame.precision = 1e-10;
  EXPECT_FALSE(settles(cahvor, frame, 25.0, s));
  // A linear g has no fitted start, so no first step either.
  EXPECT_EQ(makeOddRadialPolynomial(1.0, 0.0, 0.0).firstStepEndSquared, 0.0);
}

// Batches whose vectors are settled whole, split across the range's edge, or hold a
// non-finite point, against the one-point face under every target and option set.
TEST(RadialFirstStep, BatchGivesTheScalarBitsAcrossTheRangesEdge) {
  const DistortionModel dawn(DAWNFC, std::vector<double>{9.2e-6}, 150.08);
  const DistortionModel cahvor(CAHVOR, std::vector<double>{1e-4, -2.5e-4, 3e-7, 0.35, -0.2, 0.0},
                               34.0);
  for (const bool remove : {true, false}) {
    const DistortionModel& model = remove ? dawn : cahvor;
    const OddRadialPolynomial& g =
        remove ? std::get<BoundDistortion<DawnFc>>(model.bound()).params.inverse
               : std::get<BoundDistortion<Cahvor>>(model.bound()).params.inverse;
    const double end = std::sqrt(g.firstStepEndSquared);
    std::vector<double> x, y;
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> inside(0.0, 0.9 * end);
    std::uniform_real_distribution<double> across(0.8 * end, 1.1 * end);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    const double cx = remove ? 0.0 : 0.35;
    const double cy = remove ? 0.0 : -0.2;
    for (int i = 0; i < 1200; ++i) {
      const double r = i < 600 ? inside(rng) : across(rng);
      const double a = angle(rng);
      x.push_back(cx + r * std::cos(a));
      y.push_back(cy + r * std::sin(a));
    }
    x[77] = std::numeric_limits<double>::quiet_NaN();
    x[301] = cx;
    y[301] = cy;
    test::expectBatchGivesTheOnePointBits(model, remove, x, y);
  }
}

}  // namespace
}  // namespace swath::distortion
