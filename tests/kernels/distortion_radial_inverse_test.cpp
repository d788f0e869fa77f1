// The radial inverse (radial_inverse.h) stops a Newton step once Newton's own error bound
// proves the iterate within the precision: at the frame camera's 1e-10 mm, the fitted starts
// need one step, and every answer is still within the precision of the exact root.
#include <swath/distortion/radial_inverse.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace swath::distortion {
namespace {

struct Radial {
  const char* name;
  double c0, c1, c2;
};

// g(s) = s (c0 + c1 s^2 + c2 s^4) of real cameras' RADIAL apply (1 - k0, -k1, -k2): Cassini
// ISS (weak, no branch end) and CTX (strong, a branch end at 57.9 mm); a pincushion one.
constexpr Radial kRadials[] = {
    {"Cassini ISS", 1.0, 8e-6, 0.0},
    {"CTX", 1.0073433925920054, -2.8375878636241697e-05, -1.2841989124027099e-08},
    {"pincushion", 1.0, 2e-4, 3e-7},
};

TEST(RadialInverse, NewtonsBoundIsFittedWhereItHolds) {
  for (const Radial& r : kRadials) {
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
  for (const Radial& r : kRadials) {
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

}  // namespace
}  // namespace swath::distortion
