// The radial inverse (radial_inverse.h) stops a Newton step once Newton's own error bound
// proves the iterate within the precision: at the frame camera's 1e-10 mm, the fitted starts
// need one step, and every answer is still within the precision of the exact root.
#include "distortion_batch_bits.h"

#include <swath/distortion/radial_inverse.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <variant>
#include <vector>

namespace swath::distortion {
namespace {

struct RadialG {
  const char* name;
  double c0, c1, c2;
};

// g(s) = s (c0 + c1 s^2 + c2 s^4) of real cameras' RADIAL apply (1 - k0, -k1, -k2): Cassini
// ISS (weak, no branch end) and CTX (strong, a branch end at 57.9 mm); a pincushion one.
constexpr RadialG kRadials[] = {
    {"Cassini ISS", 1.0, 8e-6, 0.0},
    {"CTX", 1.0073433925920054, -2.8375878636241697e-05, -1.2841989124027099e-08},
    {"pincushion", 1.0, 2e-4, 3e-7},
};

TEST(RadialInverse, NewtonsBoundIsFittedWhereItHolds) {
  for (const RadialG& r : kRadials) {
    const OddRadialPolynomial g = makeOddRadialPolynomial(r.c0, r.c1, r.c2);
    ASSERT_GT(g.quadraticReach, 0.0) << r.name;
    EXPECT_LE(g.quadraticReach, g.sMax) << r.name;
    // The reach's own condition: 4 K S <= 1, K = bound / 2.
    EXPECT_LE(2.0 * g.quadraticBound * g.quadraticReach, 1.0) << r.name;
  }
  // A linear g: Newton's step is exact, no reach limit.
  EXPECT_TRUE(std::isinf(makeOddRadialPolynomial(1.0, 0.0, 0.0).quadraticReach));
}

TEST(RadialInverse, OneStepAtATenthOfANanometreAndWithinItOfTheRoot) {
  SolveOptions tight;
  tight.precision = 1e-10;
  for (const RadialG& r : kRadials) {
    const OddRadialPolynomial g = makeOddRadialPolynomial(r.c0, r.c1, r.c2);
    int oneStep = 0, points = 0;
    // Radii across a detector of up to 20 mm, within the bound's reach.
    const double end = std::min(20.0, 0.9 * g.quadraticReach);
    ASSERT_GT(end, 5.0) << r.name;
    for (double t = 0.01; t < end; t += 0.0371) {
      const Solution<double> s = invertOddRadialRatio(g, t * t, t, tight);
      ASSERT_EQ(s.status, static_cast<double>(PointStatus::ok)) << r.name << " t " << t;
      const double exact = detail::invertExactly(g, t);
      EXPECT_NEAR(s.x * t, exact, 1e-10) << r.name << " t " << t;
      ++points;
      oneStep += s.iterations == 1.0;
    }
    // Before the bound, every one of these took two steps (the start's 1e-8 mm first).
    EXPECT_EQ(oneStep, points) << r.name;
  }
}

TEST(RadialInverse, BoundIsNotTakenForALongStep) {
  // A long step proves nothing, nor a short one reaching past the bound's reach.
  const OddRadialPolynomial g = makeOddRadialPolynomial(1.0, 2e-4, 3e-7);
  SolveOptions tight;
  tight.precision = 1e-10;
  const double t = 0.8 * g.quadraticReach;
  EXPECT_FALSE(g.provenWithin(1e-3, t, tight.precision));
  EXPECT_FALSE(g.provenWithin(1e-7, g.quadraticReach, tight.precision));
  EXPECT_TRUE(g.provenWithin(1e-8, t, tight.precision));
}

// The inner polynomial (kInnerDegree) is fitted inside the outer one, over at least
// kInnerReachMm, and is as close as it (within kPolynomialError, on a sample twenty times the
// fit's own) over its range, which holds the bench squares of DAWNFC remove (9.9 mm at the
// corners) and KPLO ShadowCam apply (18.9 mm). Where it would cover less (strong distortion:
// CTX, the pincushion, CAHVOR's synthetic set) there is none.
TEST(RadialInverse, InnerPolynomialIsWithinAHundredthOfThePrecisionOverItsRange) {
  struct Case {
    RadialG g;
    double covers;  // 0: no inner polynomial
  };
  const Case cases[] = {{kRadials[0], 20.0},
                        {kRadials[1], 0.0},
                        {kRadials[2], 0.0},
                        {{"CAHVOR", 1.0 - 1e-4, 2.5e-4, -3e-7}, 0.0},
                        {{"DAWNFC", 1.0, 9.2e-6, 0.0}, 20.0},
                        {{"KPLO ShadowCam", 1.0, -1.741e-5, 0.0}, 20.0}};
  for (const Case& c : cases) {
    const OddRadialPolynomial g = makeOddRadialPolynomial(c.g.c0, c.g.c1, c.g.c2);
    if (c.covers == 0.0) {
      EXPECT_EQ(g.innerEndSquared, 0.0) << c.g.name;
      continue;
    }
    const double end = std::sqrt(g.innerEndSquared);
    EXPECT_GE(end, c.covers) << c.g.name;
    EXPECT_LE(end, g.polynomialEnd) << c.g.name;
    double worst = 0.0;
    for (int i = 1; i < 5120; ++i) {
      const double t = end * i / 5120;
      worst = std::max(worst,
                       std::abs(t * polynomialAt(g.inner, t * t) - detail::invertExactly(g, t)));
    }
    EXPECT_LE(worst, OddRadialPolynomial::kPolynomialError) << c.g.name;
  }
  // A linear g has no fitted start at all.
  EXPECT_EQ(makeOddRadialPolynomial(1.0, 0.0, 0.0).innerEndSquared, 0.0);
}

// The batch against the one-point face, bit for bit, statuses too, for points inside and
// beyond the inner polynomial's range in one batch (its edge runs through the vectors), at the
// default tolerances, the tight ones and capped at one and two Newton steps, under every SIMD
// target: DAWNFC remove (radial) and KPLO ShadowCam apply (along y).
TEST(RadialInverse, BatchAcrossTheInnerEdgeGivesTheScalarBits) {
  const DistortionModel dawn(DAWNFC, std::vector<double>{9.2e-6}, 150.08);
  const DistortionModel kplo(KPLOSHADOWCAM, std::vector<double>{-1.741e-5}, 699.275);
  for (const bool remove : {true, false}) {
    const DistortionModel& model = remove ? dawn : kplo;
    const OddRadialPolynomial& g =
        remove ? std::get<BoundDistortion<DawnFc>>(model.bound()).params.inverse
               : std::get<BoundDistortion<KploShadowCam>>(model.bound()).params.inverse;
    ASSERT_GT(g.innerEndSquared, 0.0);
    const double end = std::sqrt(g.innerEndSquared);
    std::vector<double> x, y;
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> radius(0.7 * end, 1.3 * end);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    for (int i = 0; i < 1001; ++i) {
      const double r = radius(rng);
      const double a = angle(rng);
      // DAWNFC's radius, KPLO ShadowCam's |y|, across the edge.
      x.push_back(remove ? r * std::cos(a) : 3.0 * std::cos(a));
      y.push_back(remove ? r * std::sin(a) : std::copysign(r, std::sin(a)));
    }
    test::expectBatchGivesTheOnePointBits(model, remove, x, y);
  }
}

}  // namespace
}  // namespace swath::distortion
