// Preview PNGs: decimated to the size asked, nodata transparent, grey rising with the value,
// false colour's red and green following the two bands; bad paths named in the error.

#include <swath/error.h>
#include <swath/preview.h>
#include <swath/raster.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <filesystem>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir() {
  static const fs::path dir = test::freshTestDir("preview");
  return dir;
}

/// A 200 x 100 raster: band 1 = sample, band 2 = line, nodata (-1) in the left 20 columns.
fs::path rampRaster() {
  const fs::path path = scratchDir() / "ramp.tif";
  RasterSpec spec{200, 100, GeoTransform{}, std::nullopt, {"line", "sample"}, BandType::float32, -1.0, {}};
  RasterWriter w(path, spec);
  std::vector<double> a, b;
  for (int j = 0; j < 100; ++j) {
    for (int i = 0; i < 200; ++i) {
      a.push_back(i < 20 ? -1.0 : i);
      b.push_back(i < 20 ? -1.0 : j);
    }
  }
  w.write(1, RasterWindow{0, 0, 200, 100}, std::span<const double>(a));
  w.write(2, RasterWindow{0, 0, 200, 100}, std::span<const double>(b));
  w.commit();
  return path;
}

std::vector<double> band(const RasterReader& r, int b) {
  std::vector<double> v(static_cast<std::size_t>(r.width()) * r.height());
  r.read(b, RasterWindow{0, 0, r.width(), r.height()}, std::span<double>(v));
  return v;
}

TEST(Preview, GreyIsDecimatedStretchedAndTransparentAtNodata) {
  const fs::path png = scratchDir() / "grey.png";
  fs::remove(png);
  writePreview(rampRaster(), png, PreviewStyle::grey, 50);
  const RasterReader r(png);
  EXPECT_EQ(r.width(), 50);
  EXPECT_EQ(r.height(), 25);
  ASSERT_EQ(r.bandCount(), 4);
  const std::vector<double> grey = band(r, 1), alpha = band(r, 4);
  EXPECT_EQ(alpha[0], 0.0);       // nodata column
  EXPECT_EQ(alpha[49], 255.0);
  EXPECT_EQ(grey[0], 0.0);
  EXPECT_GE(grey[6], 1.0);        // darkest valid pixels are 1, not black
  EXPECT_LT(grey[10], grey[30]);  // rises with band 1
  EXPECT_EQ(grey[49], 255.0);     // above the 98th percentile
}

TEST(Preview, FalseColourFollowsBothBands) {
  const fs::path png = scratchDir() / "lut.png";
  writePreview(rampRaster(), png, PreviewStyle::falseColour, 1000);
  const RasterReader r(png);
  ASSERT_EQ(r.width(), 200);  // never enlarged
  const std::vector<double> red = band(r, 1), green = band(r, 2), alpha = band(r, 4);
  const auto at = [](int line, int sample) { return static_cast<std::size_t>(line) * 200 + sample; };
  EXPECT_LT(red[at(50, 30)], red[at(50, 190)]);
  EXPECT_EQ(green[at(50, 30)], green[at(50, 190)]);
  EXPECT_LT(green[at(10, 100)], green[at(90, 100)]);
  EXPECT_EQ(alpha[at(50, 5)], 0.0);
}

TEST(Preview, NamesTheFileItCannotReadOrWrite) {
  try {
    writePreview(scratchDir() / "missing.tif", scratchDir() / "x.png", PreviewStyle::grey);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("missing.tif"), std::string::npos) << e.getMessage();
  }
  try {
    writePreview(rampRaster(), scratchDir() / "no" / "such" / "x.png", PreviewStyle::grey);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("x.png"), std::string::npos) << e.getMessage();
  }
  EXPECT_FALSE(fs::exists(scratchDir() / "no"));
}

}  // namespace
}  // namespace swath
