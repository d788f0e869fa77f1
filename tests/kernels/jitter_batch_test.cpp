#include <gtest/gtest.h>
#include <swath/jitter_batch.h>
#include <swath/utilities.h>

#include "bitwise.h"

namespace swath {
namespace {

using test::sameBits;

TEST(JitterBatch, RemoveAndAddEqualTheSeedFunctionsBitForBit) {
  const std::vector<double> lineCoeffs = {1e-9, -2e-6, 4e-3}, sampleCoeffs = {-3e-9, 1e-6, 2e-3};
  std::vector<double> lineTimes(1024);
  for (std::size_t i = 0; i < lineTimes.size(); ++i) lineTimes[i] = 0.01 * static_cast<double>(i);
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  const std::size_t n = 2000;
  const auto lines = test::uniform(n, -5.0, 1030.0, 3);
  const auto samples = test::uniform(n, 0.0, 2048.0, 4);
  std::vector<double> dl(n), ds(n), jl(n), js(n);
  std::vector<PointStatus> st(n);
  EXPECT_TRUE(removeJitterBatch(p, {lines, samples}, {dl, ds}, st).allOk());
  const BatchSummary added = addJitterBatch(p, {lines, samples}, 1e-9, 30, {jl, js}, st);
  EXPECT_EQ(added.total(), n);
  for (std::size_t i = 0; i < n; ++i) {
    double el, es;
    removeJitter(lines[i], samples[i], lineCoeffs, sampleCoeffs, lineTimes, el, es);
    ASSERT_TRUE(sameBits(el, dl[i]));
    ASSERT_TRUE(sameBits(es, ds[i]));
    addJitter(lines[i], samples[i], 1e-9, 30, lineCoeffs, sampleCoeffs, lineTimes, el, es);
    ASSERT_TRUE(sameBits(el, jl[i]));
    ASSERT_TRUE(sameBits(es, js[i]));
    if (st[i] == PointStatus::ok) {
      removeJitter(jl[i], js[i], lineCoeffs, sampleCoeffs, lineTimes, el, es);
      EXPECT_NEAR(el, lines[i], 1e-9);
      EXPECT_NEAR(es, samples[i], 1e-9);
    }
  }
}

// A thread keeps the table of every line's jitter for its next batch over equal polynomials and
// lines (kernels/src/thread_memo.h): coefficients or times changed in place must be seen.
TEST(JitterBatch, ParametersChangedInPlaceBetweenBatchesAreSeen) {
  std::vector<double> lineCoeffs = {1e-9, -2e-6, 4e-3}, sampleCoeffs = {-3e-9, 1e-6, 2e-3};
  std::vector<double> lineTimes(300);
  for (std::size_t i = 0; i < lineTimes.size(); ++i) lineTimes[i] = 0.02 * static_cast<double>(i);
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  const std::size_t n = 1000;
  const auto lines = test::uniform(n, 0.0, 301.0, 5);
  const auto samples = test::uniform(n, 0.0, 1024.0, 6);
  std::vector<double> dl(n), ds(n), jl(n), js(n);
  std::vector<PointStatus> st(n);
  const auto expectSeed = [&](const char* when) {
    removeJitterBatch(p, {lines, samples}, {dl, ds}, st);
    addJitterBatch(p, {lines, samples}, 1e-9, 30, {jl, js}, st);
    for (std::size_t i = 0; i < n; ++i) {
      double el, es;
      removeJitter(lines[i], samples[i], lineCoeffs, sampleCoeffs, lineTimes, el, es);
      ASSERT_TRUE(sameBits(el, dl[i]) && sameBits(es, ds[i])) << when << " " << i;
      addJitter(lines[i], samples[i], 1e-9, 30, lineCoeffs, sampleCoeffs, lineTimes, el, es);
      ASSERT_TRUE(sameBits(el, jl[i]) && sameBits(es, js[i])) << when << " " << i;
    }
  };
  expectSeed("first batch");
  expectSeed("the same parameters again");
  lineCoeffs[1] = 3e-6;
  expectSeed("after a line coefficient changed");
  sampleCoeffs[2] = -1e-3;
  expectSeed("after a sample coefficient changed");
  for (double& t : lineTimes) t += 0.5;
  expectSeed("after the line times moved");
}

TEST(JitterBatch, AddJitterThatCannotConvergeIsReported) {
  // Line jitter of one line per unit time with one time per line: the fixed point cycles.
  const std::vector<double> lineCoeffs = {1.0}, sampleCoeffs = {0.0};
  const std::vector<double> lineTimes = {0.0, 1.0, 0.0, 1.0, 0.0, 1.0};
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  std::vector<double> lines = {2.2}, samples = {1.0}, jl(1), js(1);
  std::vector<PointStatus> st(1);
  const BatchSummary s = addJitterBatch(p, {lines, samples}, 1e-6, 20, {jl, js}, st);
  EXPECT_EQ(st[0], PointStatus::notConverged);
  EXPECT_EQ(s.firstFailureStatus, PointStatus::notConverged);
}

}  // namespace
}  // namespace swath
