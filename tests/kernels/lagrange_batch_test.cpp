#include <gtest/gtest.h>
#include <swath/lagrange_batch.h>
#include <swath/utilities.h>

#include <cmath>

#include "bitwise.h"

namespace swath {
namespace {

// An orbit-like ephemeris: 40 samples, 2.5 s apart.
std::vector<double> orbitSamples(int count, double t0, double dt) {
  std::vector<double> v;
  for (int k = 0; k < count; ++k) {
    const double t = t0 + k * dt;
    v.insert(v.end(), {3.4e6 * std::cos(1e-3 * t), 3.4e6 * std::sin(1e-3 * t), 1e3 * t});
  }
  return v;
}

TEST(LagrangeBatch, EqualsTheSeedFunctionBitForBitInsideAtAndBeyondBothEnds) {
  const int count = 40;
  const double t0 = 100.0, dt = 2.5;
  const auto values = orbitSamples(count, t0, dt);
  const auto times = test::uniform(3000, t0 - 20.0, t0 + count * dt + 20.0, 12);
  std::vector<double> x(times.size()), y(times.size()), z(times.size());
  std::vector<PointStatus> st(times.size());
  const EquallySpacedSamples samples{values, count, 3, t0, dt};
  for (int order : {2, 5, 8}) {
    EXPECT_TRUE(lagrangeInterpBatch(samples, times, order, {x, y, z}, st).allOk());
    for (std::size_t i = 0; i < times.size(); ++i) {
      double e[3];
      lagrangeInterp(count, values.data(), t0, dt, times[i], 3, order, e);
      ASSERT_TRUE(test::sameBits(e[0], x[i])) << order << " " << times[i];
      ASSERT_TRUE(test::sameBits(e[1], y[i]));
      ASSERT_TRUE(test::sameBits(e[2], z[i]));
    }
  }
}

TEST(LagrangeBatch, QuaternionsComeOutUnitAndAgreeWithTheSeedDirection) {
  // A steady rotation about z, sampled every second.
  const int count = 30;
  std::vector<double> q;
  for (int k = 0; k < count; ++k) {
    const double half = 0.01 * k;
    q.insert(q.end(), {0.0, 0.0, std::sin(half), std::cos(half)});
  }
  const auto times = test::uniform(500, 0.0, count - 1.0, 13);
  std::vector<double> x(500), y(500), z(500), w(500);
  std::vector<PointStatus> st(500);
  EXPECT_TRUE(
      interpolateQuaternionsBatch({q, count, 4, 0.0, 1.0}, times, 8, {x, y, z, w}, st).allOk());
  for (std::size_t i = 0; i < times.size(); ++i) {
    double e[4];
    lagrangeInterp(count, q.data(), 0.0, 1.0, times[i], 4, 8, e);
    const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
    EXPECT_NEAR(z[i], e[2] / n, 1e-16);
    EXPECT_NEAR(w[i], e[3] / n, 1e-16);
    EXPECT_NEAR(x[i] * x[i] + y[i] * y[i] + z[i] * z[i] + w[i] * w[i], 1.0, 1e-15);
    // Order 8 inside, down to 2 in the first and last interval.
    EXPECT_NEAR(std::atan2(z[i], w[i]), 0.01 * times[i], 2e-8);
  }
}

TEST(LagrangeBatch, BadSamplesAreErrorsAndNaNTimesInvalid) {
  const auto values = orbitSamples(10, 0.0, 1.0);
  std::vector<double> times = {1.0, NAN}, x(2), y(2), z(2);
  std::vector<PointStatus> st(2);
  EXPECT_THROW(lagrangeInterpBatch({values, 1, 3, 0.0, 1.0}, times, 8, {x, y, z}, st), Error);
  EXPECT_THROW(lagrangeInterpBatch({values, 10, 3, 0.0, 0.0}, times, 8, {x, y, z}, st), Error);
  EXPECT_THROW(lagrangeInterpBatch({values, 10, 3, 0.0, 1.0}, times, 1, {x, y, z}, st), Error);
  EXPECT_THROW(lagrangeInterpBatch({values, 9, 3, 0.0, 1.0}, times, 8, {x, y, z}, st), Error);
  const BatchSummary s = lagrangeInterpBatch({values, 10, 3, 0.0, 1.0}, times, 8, {x, y, z}, st);
  EXPECT_EQ(st[1], PointStatus::invalidInput);
  EXPECT_EQ(s.firstFailureIndex, 1u);
}

}  // namespace
}  // namespace swath
