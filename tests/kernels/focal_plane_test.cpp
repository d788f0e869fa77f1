#include <gtest/gtest.h>
#include <swath/focal_plane.h>
#include <swath/utilities.h>

#include <cmath>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

std::array<double, 3> triple(const nlohmann::json& j) {
  return {num(j[0]), num(j[1]), num(j[2])};
}

TEST(FocalPlane, HandComputedPixelToFocalAndBack) {
  // 100 detector pixels per mm, x along lines and y along samples; 2x2 summing.
  const double iTransS[3] = {0.0, 0.0, 100.0};
  const double iTransL[3] = {0.0, 100.0, 0.0};
  double x = 0.0, y = 0.0;
  computeDistortedFocalPlaneCoordinates(10.0, 100.0, 2500.0, 0.5, 2.0, 2.0, 0.0, 0.0, iTransS,
                                        iTransL, x, y);
  // detLine = 20, detSample = 200: x = (20 - 0.5) / 100, y = (200 - 2500) / 100.
  EXPECT_DOUBLE_EQ(x, 0.195);
  EXPECT_DOUBLE_EQ(y, -23.0);
  double line = 0.0, sample = 0.0;
  computePixel(x, y, 2500.0, 0.5, 2.0, 2.0, 0.0, 0.0, iTransS, iTransL, line, sample);
  EXPECT_DOUBLE_EQ(line, 10.0);
  EXPECT_DOUBLE_EQ(sample, 100.0);
}

TEST(FocalPlane, ReferenceComputeDistortedFocalPlaneCoordinates) {
  SWATH_REQUIRE_SHARED();
  int checked = 0;
  for (const auto& c : referenceCases("computeDistortedFocalPlaneCoordinates")) {
    const auto& in = c["inputs"];
    const auto s = triple(in["iTransS"]);
    const auto l = triple(in["iTransL"]);
    double x = 0.0, y = 0.0;
    computeDistortedFocalPlaneCoordinates(
        num(in["line"]), num(in["sample"]), num(in["sampleOrigin"]), num(in["lineOrigin"]),
        num(in["sampleSumming"]), num(in["lineSumming"]), num(in["startingSample"]),
        num(in["startingLine"]), s.data(), l.data(), x, y);
    // Includes the singular iTransS case: NaN in the reference and in swath.
    EXPECT_TRUE(closeRel(num(c["outputs"]["distortedX"]), x, 1e-12)) << "case " << c["id"];
    EXPECT_TRUE(closeRel(num(c["outputs"]["distortedY"]), y, 1e-12)) << "case " << c["id"];
    ++checked;
  }
  EXPECT_EQ(checked, 93);
}

TEST(FocalPlane, ReferenceComputePixel) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, zeroSumming = 0;
  for (const auto& c : referenceCases("computePixel")) {
    const auto& in = c["inputs"];
    const auto s = triple(in["iTransS"]);
    const auto l = triple(in["iTransL"]);
    double line = 0.0, sample = 0.0;
    computePixel(num(in["distortedX"]), num(in["distortedY"]), num(in["sampleOrigin"]),
                 num(in["lineOrigin"]), num(in["sampleSumming"]), num(in["lineSumming"]),
                 num(in["startingSample"]), num(in["startingLine"]), s.data(), l.data(), line,
                 sample);
    if (num(in["sampleSumming"]) == 0.0 || num(in["lineSumming"]) == 0.0) {
      // swath's decision (QUIRKS rule 2): no pixel exists, NaN. The reference divided by zero.
      EXPECT_TRUE(std::isinf(num(c["outputs"]["line"])));
      EXPECT_TRUE(std::isnan(line));
      EXPECT_TRUE(std::isnan(sample));
      ++zeroSumming;
    } else {
      EXPECT_TRUE(closeRel(num(c["outputs"]["line"]), line, 1e-12)) << "case " << c["id"];
      EXPECT_TRUE(closeRel(num(c["outputs"]["sample"]), sample, 1e-12)) << "case " << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 93);
  EXPECT_EQ(zeroSumming, 1);
}

TEST(FocalPlane, ComputePixelUndoesFocalPlaneForAnyDetector) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double summings[] = {1.0, 2.0, 4.0, 0.5, 3.0, -1.0};
  for (int trial = 0; trial < 200; ++trial) {
    // A rotated, anisotropic, offset focal2pixel transform: never singular.
    const double angle = 3.14159 * unit(rng);
    const double scaleS = 50.0 + 100.0 * std::abs(unit(rng));
    const double scaleL = 50.0 + 100.0 * std::abs(unit(rng));
    const double iTransS[3] = {5.0 * unit(rng), -scaleS * std::sin(angle),
                               scaleS * std::cos(angle)};
    const double iTransL[3] = {5.0 * unit(rng), scaleL * std::cos(angle),
                               scaleL * std::sin(angle)};
    const double sampleOrigin = 2500.0 * (1.0 + unit(rng));
    const double lineOrigin = 500.0 * unit(rng);
    const double sampleSumming = summings[trial % 6];
    const double lineSumming = summings[(trial / 6) % 6];
    const double startingSample = 100.0 * unit(rng);
    const double startingLine = 1000.0 * unit(rng);
    const double line = 5000.0 * unit(rng);
    const double sample = 5000.0 * unit(rng);
    double x = 0.0, y = 0.0;
    computeDistortedFocalPlaneCoordinates(line, sample, sampleOrigin, lineOrigin, sampleSumming,
                                          lineSumming, startingSample, startingLine, iTransS,
                                          iTransL, x, y);
    double line2 = 0.0, sample2 = 0.0;
    computePixel(x, y, sampleOrigin, lineOrigin, sampleSumming, lineSumming, startingSample,
                 startingLine, iTransS, iTransL, line2, sample2);
    EXPECT_NEAR(line2, line, 1e-9) << "trial " << trial;
    EXPECT_NEAR(sample2, sample, 1e-9) << "trial " << trial;
  }
}

TEST(FocalPlane, DegenerateGeometryIsFlaggedOnceAndGivesNaN) {
  DetectorParams d;
  d.iTransS = {0.0, 1.0, 2.0};
  d.iTransL = {0.0, 2.0, 4.0};  // rows proportional: singular
  FocalPlaneAffine a = makeFocalPlaneAffine(d);
  EXPECT_FALSE(a.focalFromPixelDefined);
  EXPECT_TRUE(a.pixelFromFocalDefined);
  double x = 0.0, y = 0.0;
  focalFromPixel(a, 1.0, 2.0, x, y);
  EXPECT_TRUE(std::isnan(x));
  EXPECT_TRUE(std::isnan(y));

  d.iTransL = {0.0, 2.0, -4.0};
  d.lineSumming = 0.0;
  a = makeFocalPlaneAffine(d);
  EXPECT_TRUE(a.focalFromPixelDefined);
  EXPECT_FALSE(a.pixelFromFocalDefined);
  double line = 0.0, sample = 0.0;
  pixelFromFocal(a, 1.0, 2.0, line, sample);
  EXPECT_TRUE(std::isnan(line));
  // Only the direction with the zero factor is lost: sample = (1 * 1 + 2 * 2) / 1.
  EXPECT_DOUBLE_EQ(sample, 5.0);
}

}  // namespace
}  // namespace swath
