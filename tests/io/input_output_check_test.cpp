// No output may be one of the inputs: the same path, another spelling, a symbolic or hard link,
// a file a VRT input reads; nor may two outputs be one file. Anything else passes.

#include <swath/error.h>
#include <swath/input_output_check.h>
#include <swath/raster.h>

#include <gtest/gtest.h>

#include "scratch.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

/// A 2 x 2 GeoTIFF at `path`.
void writeTinyRaster(const fs::path& path) {
  RasterSpec spec;
  spec.width = 2;
  spec.height = 2;
  spec.bandDescriptions = {"height"};
  RasterWriter writer(path, spec);
  const std::vector<double> values{1.0, 2.0, 3.0, 4.0};
  writer.write(1, RasterWindow{0, 0, 2, 2}, values);
  writer.commit();
}

/// The message refuseOutputsThatAreInputs gives, or "" when it accepts.
std::string refusal(const std::vector<CommandFile>& inputs, const std::vector<CommandFile>& outputs) {
  try {
    refuseOutputsThatAreInputs(inputs, outputs);
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::INVALID_USE);
    return e.getMessage();
  }
  return {};
}

class InputOutputCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::freshTestDir("input_output_check");
    fs::create_directories(dir_ / "sub");
    writeTinyRaster(dir_ / "dem.tif");
    std::ofstream(dir_ / "isd.json") << "{}\n";
  }
  fs::path dir_;
};

TEST_F(InputOutputCheck, TheSamePathIsRefusedNamingBothFiles) {
  const std::string m = refusal({{"ISD", dir_ / "isd.json"}, {"DEM", dir_ / "dem.tif", true}},
                                {{"OUT", dir_ / "dem.tif"}});
  EXPECT_NE(m.find("the output OUT " + (dir_ / "dem.tif").string()), std::string::npos) << m;
  EXPECT_NE(m.find("is the input DEM " + (dir_ / "dem.tif").string()), std::string::npos) << m;
  EXPECT_NE(refusal({{"ISD", dir_ / "isd.json"}}, {{"--out", dir_ / "isd.json"}}), "");
}

TEST_F(InputOutputCheck, AnotherSpellingIsRefused) {
  EXPECT_NE(refusal({{"DEM", dir_ / "dem.tif", true}}, {{"OUT", dir_ / "sub" / ".." / "dem.tif"}}),
            "");
  EXPECT_NE(refusal({{"DEM", dir_ / "sub" / ".." / "." / "dem.tif", true}},
                    {{"OUT", dir_ / "dem.tif"}}),
            "");
  // Relative to the working folder, as a user types it.
  const fs::path before = fs::current_path();
  fs::current_path(dir_ / "sub");
  const std::string m = refusal({{"DEM", "../dem.tif", true}}, {{"OUT", dir_ / "dem.tif"}});
  fs::current_path(before);
  EXPECT_NE(m, "");
}

TEST_F(InputOutputCheck, SymbolicAndHardLinksAreRefused) {
  fs::create_symlink(dir_ / "dem.tif", dir_ / "sub" / "symlink.tif");
  fs::create_hard_link(dir_ / "dem.tif", dir_ / "sub" / "hardlink.tif");
  fs::create_directory_symlink(dir_, dir_ / "sub" / "folder_link");
  EXPECT_NE(refusal({{"DEM", dir_ / "dem.tif", true}}, {{"OUT", dir_ / "sub" / "symlink.tif"}}), "");
  EXPECT_NE(refusal({{"DEM", dir_ / "dem.tif", true}}, {{"OUT", dir_ / "sub" / "hardlink.tif"}}),
            "");
  EXPECT_NE(refusal({{"DEM", dir_ / "sub" / "symlink.tif", true}}, {{"OUT", dir_ / "dem.tif"}}), "");
  EXPECT_NE(
      refusal({{"DEM", dir_ / "dem.tif", true}}, {{"OUT", dir_ / "sub" / "folder_link" / "dem.tif"}}),
      "");
}

TEST_F(InputOutputCheck, AFileAVrtInputReadsIsRefused) {
  std::ofstream(dir_ / "mosaic.vrt")
      << "<VRTDataset rasterXSize=\"2\" rasterYSize=\"2\">\n"
         "  <VRTRasterBand dataType=\"Float32\" band=\"1\">\n"
         "    <SimpleSource>\n"
         "      <SourceFilename relativeToVRT=\"1\">dem.tif</SourceFilename>\n"
         "      <SourceBand>1</SourceBand>\n"
         "    </SimpleSource>\n"
         "  </VRTRasterBand>\n"
         "</VRTDataset>\n";
  const std::string m =
      refusal({{"DEM", dir_ / "mosaic.vrt", true}}, {{"OUT", dir_ / "sub" / ".." / "dem.tif"}});
  EXPECT_NE(m.find("a file that the input DEM " + (dir_ / "mosaic.vrt").string() + " reads"),
            std::string::npos)
      << m;
  // Not a raster input (an ISD): only the file itself counts.
  EXPECT_EQ(refusal({{"ISD", dir_ / "mosaic.vrt"}}, {{"OUT", dir_ / "dem.tif"}}), "");
}

// GDAL lists one level of a VRT's sources; a VRT of VRTs (a mosaic of mosaics) is followed to
// the end, and one that names itself through another does not loop.
TEST_F(InputOutputCheck, AFileAVrtOfVrtsReadsIsRefused) {
  const auto vrtOf = [](const std::string& source) {
    return "<VRTDataset rasterXSize=\"2\" rasterYSize=\"2\">\n"
           "  <VRTRasterBand dataType=\"Float32\" band=\"1\">\n"
           "    <SimpleSource>\n"
           "      <SourceFilename relativeToVRT=\"1\">" + source + "</SourceFilename>\n"
           "      <SourceBand>1</SourceBand>\n"
           "    </SimpleSource>\n"
           "  </VRTRasterBand>\n"
           "</VRTDataset>\n";
  };
  std::ofstream(dir_ / "outer.vrt") << vrtOf("middle.vrt");
  std::ofstream(dir_ / "middle.vrt") << vrtOf("inner.vrt");
  std::ofstream(dir_ / "inner.vrt") << vrtOf("dem.tif");
  const std::string m = refusal({{"DEM", dir_ / "outer.vrt", true}}, {{"OUT", dir_ / "dem.tif"}});
  EXPECT_NE(m.find("is " + (dir_ / "dem.tif").string() + ", a file that the input DEM " +
                   (dir_ / "outer.vrt").string() + " reads"),
            std::string::npos)
      << m;
  EXPECT_NE(refusal({{"DEM", dir_ / "outer.vrt", true}}, {{"OUT", dir_ / "inner.vrt"}}), "");
  std::ofstream(dir_ / "loop_a.vrt") << vrtOf("loop_b.vrt");
  std::ofstream(dir_ / "loop_b.vrt") << vrtOf("loop_a.vrt");
  EXPECT_EQ(refusal({{"DEM", dir_ / "loop_a.vrt", true}}, {{"OUT", dir_ / "dem.tif"}}), "");
  EXPECT_NE(refusal({{"DEM", dir_ / "loop_a.vrt", true}}, {{"OUT", dir_ / "loop_b.vrt"}}), "");
}

TEST_F(InputOutputCheck, TwoOutputsThatAreOneFileAreRefused) {
  const std::string m =
      refusal({}, {{"OUT", dir_ / "lut.tif"}, {"--preview", dir_ / "sub" / ".." / "lut.tif"}});
  EXPECT_NE(m.find("are one file"), std::string::npos) << m;
}

TEST_F(InputOutputCheck, DistinctFilesPassAndMissingInputsAreLeftToTheCommand) {
  EXPECT_EQ(refusal({{"ISD", dir_ / "isd.json"}, {"DEM", dir_ / "dem.tif", true}},
                    {{"OUT", dir_ / "lut.tif"}, {"--preview", dir_ / "lut.png"}, {"--preview", ""}}),
            "");
  EXPECT_EQ(refusal({{"DEM", dir_ / "missing.tif", true}, {"ISD", ""}}, {{"OUT", dir_ / "lut.tif"}}),
            "");
  // A new file beside an input of the same name in another folder is another file.
  EXPECT_EQ(refusal({{"DEM", dir_ / "dem.tif", true}}, {{"OUT", dir_ / "sub" / "dem.tif"}}), "");
}

}  // namespace
}  // namespace swath
