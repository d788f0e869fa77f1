#include <gtest/gtest.h>
#include <swath/geo_transform_batch.h>
#include <swath/utilities.h>

#include "bitwise.h"

namespace swath {
namespace {

TEST(GeoTransformBatch, BothWaysEqualThePerPointFormulasAndTheSeedFunctions) {
  const GeoTransform gt{-180.0, 0.01, 0.002, 90.0, -0.001, -0.01};
  const GeoTransformInverse inv = invertGeoTransform(gt);
  const std::size_t n = 3000;
  const auto lines = test::uniform(n, 0.0, 18000.0, 10), samples = test::uniform(n, 0.0, 36000.0, 11);
  std::vector<double> x(n), y(n), l(n), s(n);
  std::vector<PointStatus> st(n);
  EXPECT_TRUE(mapFromPixelBatch(gt, {lines, samples}, {x, y}, st).allOk());
  EXPECT_TRUE(pixelFromMapBatch(inv, {x, y}, {l, s}, st).allOk());
  const std::vector<double> gdal = {gt.originX, gt.pixelWidth, gt.rowRotation,
                                    gt.originY, gt.columnRotation, gt.pixelHeight};
  for (std::size_t i = 0; i < n; ++i) {
    double ex, ey;
    mapFromPixel(gt, lines[i], samples[i], ex, ey);
    ASSERT_TRUE(test::sameBits(ex, x[i]));
    ASSERT_TRUE(test::sameBits(ey, y[i]));
    const std::vector<double> yx = pixelToMeter(lines[i], samples[i], gdal);
    ASSERT_TRUE(test::sameBits(yx[0], y[i]));
    ASSERT_TRUE(test::sameBits(yx[1], x[i]));
    const std::vector<double> ls = meterToPixel(x[i], y[i], gdal);
    ASSERT_TRUE(test::sameBits(ls[0], l[i]));
    ASSERT_TRUE(test::sameBits(ls[1], s[i]));
    EXPECT_NEAR(l[i], lines[i], 1e-8);
    EXPECT_NEAR(s[i], samples[i], 1e-8);
  }
}

}  // namespace
}  // namespace swath
