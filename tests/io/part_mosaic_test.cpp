#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/part_mosaic.h>
#include <swath/raster.h>

#include "scratch.h"

#include <filesystem>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

/// A north-up raster of `rows` rows from row `firstRow` of a 40-column grid, value = row * 100
/// + column, with swath's part metadata when `part` is given ("I/N").
fs::path writeRows(const fs::path& path, int firstRow, int rows, const std::string& part = "",
                   int wholeRows = 0, int width = 40) {
  RasterSpec spec;
  spec.width = width;
  spec.height = rows;
  spec.geoTransform = GeoTransform{1000.0, 10.0, 0.0, 5000.0 - 10.0 * firstRow, 0.0, -10.0};
  spec.srs = Srs::fromUserInput("IAU_2015:49900");
  spec.bandDescriptions = {"a"};
  spec.nodata = -1.0;
  RasterWriter writer(path, spec);
  std::vector<double> values(static_cast<std::size_t>(width) * rows);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < width; ++c) values[static_cast<std::size_t>(r) * width + c] = (firstRow + r) * 100.0 + c;
  }
  writer.write(1, {0, 0, width, rows}, values);
  if (!part.empty()) {
    writer.setMetadataItem("SWATH_PART", part);
    writer.setMetadataItem("SWATH_PART_FIRST_ROW", std::to_string(firstRow));
    writer.setMetadataItem("SWATH_WHOLE_HEIGHT", std::to_string(wholeRows));
  }
  writer.commit();
  return path;
}

std::string refusal(const fs::path& vrt, const std::vector<fs::path>& parts) {
  try {
    writePartMosaic(vrt, parts);
  } catch (const Error& e) {
    EXPECT_FALSE(fs::exists(vrt));
    return e.getMessage();
  }
  return "";
}

TEST(PartMosaic, JoinsPartsInAnyOrderIntoTheWholeGrid) {
  const fs::path dir = test::freshTestDir("part_mosaic");
  const fs::path a = writeRows(dir / "a.tif", 0, 16, "0/3", 50);
  const fs::path b = writeRows(dir / "b.tif", 16, 16, "1/3", 50);
  const fs::path c = writeRows(dir / "c.tif", 32, 18, "2/3", 50);
  const PartMosaicSummary s = writePartMosaic(dir / "m.vrt", {c, a, b});
  EXPECT_EQ(s.width, 40);
  EXPECT_EQ(s.height, 50);
  EXPECT_EQ(s.parts, 3);
  const RasterReader mosaic(dir / "m.vrt");
  ASSERT_EQ(mosaic.height(), 50);
  std::vector<double> values(40 * 50);
  mosaic.read(1, {0, 0, 40, 50}, values);
  for (int r = 0; r < 50; ++r) {
    for (int col = 0; col < 40; ++col) ASSERT_EQ(values[r * 40 + col], r * 100.0 + col) << r << "," << col;
  }
  EXPECT_DOUBLE_EQ(mosaic.geoTransform().originY, 5000.0);
}

TEST(PartMosaic, RefusesPartsThatDoNotFitNamingTheFile) {
  const fs::path dir = test::freshTestDir("part_mosaic");
  const fs::path a = writeRows(dir / "a.tif", 0, 16, "0/3", 50);
  const fs::path b = writeRows(dir / "b.tif", 16, 16, "1/3", 50);
  const fs::path c = writeRows(dir / "c.tif", 32, 18, "2/3", 50);
  const fs::path narrow = writeRows(dir / "narrow.tif", 16, 16, "1/3", 50, 30);
  const fs::path other = writeRows(dir / "other.tif", 16, 16, "1/4", 50);
  const fs::path plainTop = writeRows(dir / "top.tif", 0, 20);
  const fs::path plainBottom = writeRows(dir / "bottom.tif", 16, 34);
  const fs::path plainLow = writeRows(dir / "low.tif", 22, 10);
  const fs::path vrt = dir / "m.vrt";
  EXPECT_THAT(refusal(vrt, {a, c}), HasSubstr("cannot mosaic " + c.string() + ": rows 16 to 31 of the 50-row grid, before it, are in no part given"));
  EXPECT_THAT(refusal(vrt, {a, b}), HasSubstr(b.string() + ": rows 32 to 49 of the grid, after it, are in no part given"));
  EXPECT_THAT(refusal(vrt, {a, narrow, c}), HasSubstr(narrow.string() + ": it is 30 columns wide"));
  EXPECT_THAT(refusal(vrt, {a, other, c}), HasSubstr(other.string() + ": it is part 1/4"));
  EXPECT_THAT(refusal(vrt, {a, b, b, c}), HasSubstr(b.string() + ": it is given twice"));
  EXPECT_THAT(refusal(vrt, {a, plainBottom}), HasSubstr("is not a part written by swath --tile"));
  EXPECT_THAT(refusal(vrt, {plainTop, plainBottom}), HasSubstr(plainBottom.string() + ": its rows overlap those of " + plainTop.string()));
  EXPECT_THAT(refusal(vrt, {plainTop, plainLow}), HasSubstr(plainLow.string() + ": 2 rows between it and"));
  EXPECT_THAT(refusal(vrt, {a, dir / "none.tif", c}), HasSubstr("cannot mosaic " + (dir / "none.tif").string()));
  EXPECT_TRUE(refusal(vrt, {plainTop, writeRows(dir / "rest.tif", 20, 30)}).empty());
}

}  // namespace
}  // namespace swath
