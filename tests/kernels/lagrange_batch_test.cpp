#include <gtest/gtest.h>
#include <swath/lagrange.h>
#include <swath/lagrange_batch.h>
#include <swath/utilities.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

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

// Inside the data the batch evaluates each interval's polynomial in powers of tau
// (kernels/src/lagrange_power_form.h) rather than the seed's Lagrange form: the same
// polynomial in another basis, so not the same bits but within 1e-12 relative (the issue's
// rule for SIMD faces; measured: under 1e-15). Beyond both ends (extrapolation) it takes the
// seed's form: the same bits.
TEST(LagrangeBatch, AgreesWithTheSeedFunctionInsideAndBitForBitBeyondBothEnds) {
  const int count = 40;
  const double t0 = 100.0, dt = 2.5, end = t0 + (count - 1) * dt;
  const auto values = orbitSamples(count, t0, dt);
  auto times = test::uniform(3000, t0 - 20.0, end + 20.0, 12);
  times.insert(times.end(), {t0, end, t0 + 3 * dt, end - 3 * dt, std::nextafter(end, 0.0)});
  std::vector<double> x(times.size()), y(times.size()), z(times.size());
  std::vector<PointStatus> st(times.size());
  const EquallySpacedSamples samples{values, count, 3, t0, dt};
  double largest = 0.0;
  for (int order : {2, 5, 8}) {
    EXPECT_TRUE(lagrangeInterpBatch(samples, times, order, {x, y, z}, st).allOk());
    for (std::size_t i = 0; i < times.size(); ++i) {
      double e[3];
      lagrangeInterp(count, values.data(), t0, dt, times[i], 3, order, e);
      const double got[3] = {x[i], y[i], z[i]};
      for (int c = 0; c < 3; ++c) {
        if (times[i] >= t0 && times[i] <= end) {
          const double relative = std::abs(got[c] - e[c]) / std::abs(e[c]);
          ASSERT_LE(relative, 1e-12) << order << " " << times[i] << " component " << c;
          largest = std::max(largest, relative);
        } else {
          ASSERT_TRUE(test::sameBits(e[c], got[c])) << order << " " << times[i];
        }
      }
    }
  }
  EXPECT_LT(largest, 1e-15);
}

// The power forms are tabulated per batch (all intervals, those the times fall in, or each
// point's own for a batch smaller than its intervals): the same function each time, so a
// point's bits do not depend on how a batch is sliced (and so on the thread count).
TEST(LagrangeBatch, SlicingDoesNotChangeTheBits) {
  const int count = 300;
  const double t0 = 0.0, dt = 1.0;
  const auto values = orbitSamples(count, t0, dt);
  const EquallySpacedSamples samples{values, count, 3, t0, dt};
  auto times = test::uniform(1000, t0, t0 + (count - 1) * dt, 5);
  std::sort(times.begin(), times.begin() + 500);  // narrow slices: a table of a few intervals
  const std::size_t n = times.size();
  std::vector<double> x(n), y(n), z(n);
  std::vector<PointStatus> st(n);
  lagrangeInterpBatch(samples, times, 8, {x, y, z}, st);
  for (std::size_t slice : {1, 7, 64, 299, 500}) {
    std::vector<double> sx(n), sy(n), sz(n);
    std::vector<PointStatus> sst(n);
    for (std::size_t b = 0; b < n; b += slice) {
      const std::size_t e = std::min(n, b + slice);
      const auto cut = [&](std::vector<double>& v) { return std::span(v).subspan(b, e - b); };
      lagrangeInterpBatch(samples, std::span<const double>(times).subspan(b, e - b), 8,
                          {cut(sx), cut(sy), cut(sz)}, std::span(sst).subspan(b, e - b));
    }
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(test::sameBits(x[i], sx[i])) << "slice " << slice << ", point " << i;
      ASSERT_TRUE(test::sameBits(y[i], sy[i])) << "slice " << slice << ", point " << i;
      ASSERT_TRUE(test::sameBits(z[i], sz[i])) << "slice " << slice << ", point " << i;
      ASSERT_EQ(st[i], sst[i]);
    }
  }
}

// A thread keeps the table of every interval for its next batch over equal samples
// (kernels/src/thread_memo.h): samples changed in place, at the same address, must be seen.
TEST(LagrangeBatch, SamplesChangedInPlaceBetweenBatchesAreSeen) {
  const int count = 50;
  const double t0 = 10.0, dt = 2.0;
  auto values = orbitSamples(count, t0, dt);
  const EquallySpacedSamples samples{values, count, 3, t0, dt};
  const auto times = test::uniform(400, t0, t0 + (count - 1) * dt, 9);
  const std::size_t n = times.size();
  std::vector<double> x(n), y(n), z(n);
  std::vector<PointStatus> st(n);
  const auto expectSeed = [&](const char* when) {
    ASSERT_TRUE(lagrangeInterpBatch(samples, times, 8, {x, y, z}, st).allOk()) << when;
    for (std::size_t i = 0; i < n; ++i) {
      double e[3];
      lagrangeInterp(count, values.data(), t0, dt, times[i], 3, 8, e);
      const double got[3] = {x[i], y[i], z[i]};
      for (int c = 0; c < 3; ++c) {
        ASSERT_LE(std::abs(got[c] - e[c]), 1e-12 * std::abs(e[c])) << when << " " << i;
      }
    }
  };
  expectSeed("first batch");
  expectSeed("the same samples again");
  for (double& v : values) v *= 1.5;
  expectSeed("after the samples were scaled in place");
  values[3 * 20 + 2] += 1e4;
  expectSeed("after one sample moved");
}

// Where a stencil holds a non-finite or huge sample the power form is refused and the seed's
// Lagrange form decides: its NaNs, infinities and statuses, bit for bit; elsewhere 1e-12.
TEST(LagrangeBatch, NonFiniteAndHugeSamplesKeepTheSeedResults) {
  const int count = 30;
  const double t0 = 100.0, dt = 1.0;
  auto values = orbitSamples(count, t0, dt);
  values[3 * 6 + 0] = std::numeric_limits<double>::quiet_NaN();
  values[3 * 15 + 1] = std::numeric_limits<double>::infinity();
  values[3 * 22 + 2] = 1.5e300;
  values[3 * 23 + 2] = -1.7e300;
  const EquallySpacedSamples samples{values, count, 3, t0, dt};
  const auto times = test::uniform(2000, t0, t0 + (count - 1) * dt, 9);
  const std::size_t n = times.size();
  std::vector<double> x(n), y(n), z(n);
  std::vector<PointStatus> st(n);
  lagrangeInterpBatch(samples, times, 8, {x, y, z}, st);
  std::size_t nonFinite = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double e[3];
    lagrangeInterp(count, values.data(), t0, dt, times[i], 3, 8, e);
    const LagrangeStencil s = lagrangeStencil(count, t0, dt, times[i], 8);
    bool refused = false;
    for (int k = 3 * s.first; k < 3 * (s.first + s.order); ++k) {
      refused = refused || !(std::abs(values[k]) <= 1e290);
    }
    const double got[3] = {x[i], y[i], z[i]};
    for (int c = 0; c < 3; ++c) {
      if (refused) {
        ASSERT_TRUE(test::sameBits(e[c], got[c])) << times[i] << " component " << c;
      } else {
        ASSERT_LE(std::abs(got[c] - e[c]), 1e-12 * std::abs(e[c])) << times[i];
      }
    }
    ASSERT_EQ(st[i], std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2])
                         ? PointStatus::ok
                         : PointStatus::outOfDomain)
        << times[i];
    nonFinite += st[i] != PointStatus::ok;
  }
  EXPECT_GT(nonFinite, 100u);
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
