#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/geo_transform.h>
#include <swath/utilities.h>

#include <cmath>
#include <limits>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;
using test::nums;

const nlohmann::json& referenceCases(const char* function) {
  return test::reference("utilities.json")["functions"][function]["cases"];
}

bool rotated(const std::vector<double>& gt) { return gt[2] != 0.0 || gt[4] != 0.0; }

TEST(GeoTransform, ReferencePixelToMeter) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, rotatedCases = 0;
  for (const auto& c : referenceCases("pixelToMeter")) {
    const auto& in = c["inputs"];
    const std::vector<double> gt = nums(in["geoTransform"]);
    const double line = num(in["line"]), sample = num(in["sample"]);
    const std::vector<double> out = pixelToMeter(line, sample, gt);
    const auto expected = nums(c["outputs"]["value"]);
    ASSERT_EQ(out.size(), 2u);
    if (rotated(gt)) {
      // QUIRKS U14: the reference ignored gt[2] and gt[4]; swath uses them.
      EXPECT_TRUE(closeRel(gt[3] + line * gt[5], expected[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(gt[0] + sample * gt[1], expected[1], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(gt[3] + sample * gt[4] + line * gt[5], out[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(gt[0] + sample * gt[1] + line * gt[2], out[1], 1e-12)) << c["id"];
      ++rotatedCases;
    } else {
      // Includes the all-zero geotransform: every pixel maps to (gt[0], gt[3]) in both.
      EXPECT_TRUE(closeRel(expected[0], out[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(expected[1], out[1], 1e-12)) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 28);
  EXPECT_GT(rotatedCases, 0);
}

TEST(GeoTransform, ReferenceMeterToPixel) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, singular = 0, rotatedCases = 0;
  for (const auto& c : referenceCases("meterToPixel")) {
    const auto& in = c["inputs"];
    const std::vector<double> gt = nums(in["geoTransform"]);
    const double x = num(in["meter_x"]), y = num(in["meter_y"]);
    if (gt[1] * gt[5] - gt[2] * gt[4] == 0.0) {
      // swath's decision: a singular geotransform has no inverse, an Error (the reference
      // divided by zero and returned infinities and NaN).
      EXPECT_THROW(meterToPixel(x, y, gt), Error) << c["id"];
      ++singular;
    } else if (rotated(gt)) {
      // QUIRKS U14: the reference ignored gt[2] and gt[4]; swath's pixel maps back to (x, y).
      const auto expected = nums(c["outputs"]["value"]);
      EXPECT_TRUE(closeRel((y - gt[3]) / gt[5], expected[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel((x - gt[0]) / gt[1], expected[1], 1e-12)) << c["id"];
      const std::vector<double> out = meterToPixel(x, y, gt);
      const std::vector<double> yx = pixelToMeter(out[0], out[1], gt);
      EXPECT_TRUE(closeRel(y, yx[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(x, yx[1], 1e-12)) << c["id"];
      ++rotatedCases;
    } else {
      const std::vector<double> out = meterToPixel(x, y, gt);
      const auto expected = nums(c["outputs"]["value"]);
      ASSERT_EQ(out.size(), 2u);
      EXPECT_TRUE(closeRel(expected[0], out[0], 1e-12)) << c["id"];
      EXPECT_TRUE(closeRel(expected[1], out[1], 1e-12)) << c["id"];
    }
    ++checked;
  }
  EXPECT_EQ(checked, 28);
  EXPECT_EQ(singular, 6);
  EXPECT_GT(rotatedCases, 0);
}

TEST(GeoTransform, RotationTermsByHand) {
  // x = 100 + 4 * 2 + 10 * 0.5 = 113, y = 200 + 4 * 0.25 + 10 * (-3) = 171.
  const std::vector<double> gt = {100.0, 2.0, 0.5, 200.0, 0.25, -3.0};
  const std::vector<double> yx = pixelToMeter(10.0, 4.0, gt);
  EXPECT_DOUBLE_EQ(yx[0], 171.0);  // QUIRKS U14: y first
  EXPECT_DOUBLE_EQ(yx[1], 113.0);
  const std::vector<double> ls = meterToPixel(113.0, 171.0, gt);
  EXPECT_NEAR(ls[0], 10.0, 1e-13);  // line first
  EXPECT_NEAR(ls[1], 4.0, 1e-13);
}

TEST(GeoTransform, InverseUndoesForwardWithRotationTerms) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    GeoTransform gt;
    gt.originX = 1e6 * unit(rng);
    gt.originY = 1e6 * unit(rng);
    const double angle = 3.0 * unit(rng), res = 0.25 + 100.0 * std::abs(unit(rng));
    gt.pixelWidth = res * std::cos(angle);
    gt.rowRotation = -res * std::sin(angle) * (1.0 + 0.1 * unit(rng));
    gt.columnRotation = res * std::sin(angle);
    gt.pixelHeight = -res * std::cos(angle);
    if (trial % 5 == 0) gt.rowRotation = gt.columnRotation = 0.0;  // north-up
    const GeoTransformInverse inv = invertGeoTransform(gt);
    const double line = 1e4 * unit(rng), sample = 1e4 * unit(rng);
    double x = 0.0, y = 0.0, line2 = 0.0, sample2 = 0.0;
    mapFromPixel(gt, line, sample, x, y);
    pixelFromMap(inv, x, y, line2, sample2);
    // Map coordinates carry about 1e6 * 1e-16 m of rounding; a pixel is at least 0.25 m.
    EXPECT_NEAR(line2, line, 1e-8) << trial;
    EXPECT_NEAR(sample2, sample, 1e-8) << trial;
    // The seed faces on top agree with the inline ones.
    const std::vector<double> terms = {gt.originX, gt.pixelWidth, gt.rowRotation,
                                       gt.originY, gt.columnRotation, gt.pixelHeight};
    const std::vector<double> yx = pixelToMeter(line, sample, terms);
    EXPECT_EQ(yx[0], y);
    EXPECT_EQ(yx[1], x);
    const std::vector<double> ls = meterToPixel(x, y, terms);
    EXPECT_EQ(ls[0], line2);
    EXPECT_EQ(ls[1], sample2);
  }
}

TEST(GeoTransform, SingularNonFiniteAndWrongSizeAreErrors) {
  // gt[1] * gt[5] == gt[2] * gt[4]: rows proportional, including through the rotation terms.
  EXPECT_THROW(invertGeoTransform(GeoTransform{0.0, 1.0, 2.0, 0.0, 3.0, 6.0}), Error);
  EXPECT_THROW(invertGeoTransform(GeoTransform{0.0, 0.0, 0.0, 0.0, 0.0, -1.0}), Error);
  EXPECT_THROW(
      invertGeoTransform(GeoTransform{std::numeric_limits<double>::quiet_NaN(), 1, 0, 0, 0, -1}),
      Error);
  try {
    meterToPixel(1.0, 1.0, {0.0, 0.1, 0.0, 0.0, 0.0, 0.0});
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::ILLEGAL_MATH_OPERATION);
  }
  try {
    pixelToMeter(1.0, 1.0, {0.0, 1.0, 0.0, 0.0, 0.0});
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::INVALID_USE);
    EXPECT_EQ(e.getFunction(), "pixelToMeter");
  }
  EXPECT_THROW(meterToPixel(1.0, 1.0, {}), Error);
}

}  // namespace
}  // namespace swath
