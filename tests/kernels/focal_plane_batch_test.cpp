#include <gtest/gtest.h>
#include <swath/focal_plane_batch.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>

#include "bitwise.h"

namespace swath {
namespace {

using test::sameBits;

DetectorParams ctxLikeDetector() {
  DetectorParams d;
  d.sampleOrigin = 2542.96099;
  d.lineOrigin = 0.430442527;
  d.sampleSumming = 2.0;
  d.lineSumming = 1.0;
  d.startingSample = 38.0;
  d.startingLine = 3.5;
  d.iTransS = {0.25, 0.01, 142.85714285714};
  d.iTransL = {-0.5, 142.85714285714, 0.02};
  return d;
}

TEST(FocalPlaneBatch, EqualsTheSeedFunctionsBitForBit) {
  const DetectorParams d = ctxLikeDetector();
  const FocalPlaneAffine a = makeFocalPlaneAffine(d);
  const std::size_t n = 4099;
  const auto lines = test::uniform(n, -10.0, 5000.0, 1);
  const auto samples = test::uniform(n, -10.0, 5000.0, 2);
  std::vector<double> x(n), y(n), l(n), s(n);
  std::vector<PointStatus> st(n);
  const BatchSummary fs = focalFromPixelBatch(a, {lines, samples}, {x, y}, st);
  EXPECT_TRUE(fs.allOk());
  EXPECT_EQ(fs.total(), n);
  const BatchSummary ps = pixelFromFocalBatch(a, {x, y}, {l, s}, st);
  EXPECT_TRUE(ps.allOk());
  for (std::size_t i = 0; i < n; ++i) {
    double ex, ey, el, es;
    computeDistortedFocalPlaneCoordinates(lines[i], samples[i], d.sampleOrigin, d.lineOrigin,
                                          d.sampleSumming, d.lineSumming, d.startingSample,
                                          d.startingLine, d.iTransS.data(), d.iTransL.data(), ex,
                                          ey);
    ASSERT_TRUE(sameBits(ex, x[i])) << i;
    ASSERT_TRUE(sameBits(ey, y[i])) << i;
    computePixel(x[i], y[i], d.sampleOrigin, d.lineOrigin, d.sampleSumming, d.lineSumming,
                 d.startingSample, d.startingLine, d.iTransS.data(), d.iTransL.data(), el, es);
    ASSERT_TRUE(sameBits(el, l[i])) << i;
    ASSERT_TRUE(sameBits(es, s[i])) << i;
    EXPECT_NEAR(l[i], lines[i], 1e-9);
    EXPECT_NEAR(s[i], samples[i], 1e-9);
  }
}

TEST(FocalPlaneBatch, WorksInPlace) {
  const FocalPlaneAffine a = makeFocalPlaneAffine(ctxLikeDetector());
  std::vector<double> u = {10.0, 20.0}, v = {30.0, 40.0};
  std::vector<double> x(2), y(2);
  std::vector<PointStatus> st(2);
  focalFromPixelBatch(a, {u, v}, {x, y}, st);
  focalFromPixelBatch(a, {u, v}, {u, v}, st);
  EXPECT_TRUE(sameBits(x[1], u[1]));
  EXPECT_TRUE(sameBits(y[0], v[0]));
}

TEST(FocalPlaneBatch, NonFiniteInputAndDegenerateDetectorGetTheirStatus) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> lines = {1.0, nan, 3.0}, samples = {1.0, 2.0, INFINITY};
  std::vector<double> x(3), y(3);
  std::vector<PointStatus> st(3);
  const BatchSummary s =
      focalFromPixelBatch(makeFocalPlaneAffine(ctxLikeDetector()), {lines, samples}, {x, y}, st);
  EXPECT_EQ(st[0], PointStatus::ok);
  EXPECT_EQ(st[1], PointStatus::invalidInput);
  EXPECT_EQ(st[2], PointStatus::invalidInput);
  EXPECT_EQ(s.firstFailureIndex, 1u);
  EXPECT_EQ(s.count(PointStatus::invalidInput), 2u);

  DetectorParams singular = ctxLikeDetector();
  singular.iTransL = {0.0, 1.0, 2.0};
  singular.iTransS = {0.0, 2.0, 4.0};
  focalFromPixelBatch(makeFocalPlaneAffine(singular), {lines, samples}, {x, y}, st);
  EXPECT_EQ(st[0], PointStatus::outOfDomain);
  EXPECT_TRUE(std::isnan(x[0]));
}

TEST(FocalPlaneBatch, MismatchedLengthsAreAnErrorBeforeAnyWork) {
  std::vector<double> lines(3, 1.0), samples(2, 1.0), x(3), y(3);
  std::vector<PointStatus> st(3);
  EXPECT_THROW(focalFromPixelBatch(makeFocalPlaneAffine(ctxLikeDetector()), {lines, samples},
                                   {x, y}, st),
               Error);
}

}  // namespace
}  // namespace swath
