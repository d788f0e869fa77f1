// RasterReader and RasterWriter: values, georeferencing, SRS, nodata and band descriptions
// survive a write and a read; the file exists under its final name only after commit(); bad
// inputs give errors that name the file.

#include <swath/error.h>
#include <swath/output_file.h>
#include <swath/raster.h>

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cstring>

#include "scratch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swath {
namespace {

namespace fs = std::filesystem;

/// A fresh folder for one test (ctest runs tests in parallel, one process each).
fs::path freshDir() { return test::freshTestDir("raster"); }

/// Files in `dir`, by name.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

const GeoTransform kMarsGrid{-50000.0, 100.0, 0.0, 30000.0, 0.0, -100.0};

RasterSpec twoBandSpec(BandType type) {
  RasterSpec spec;
  spec.width = 300;  // not a multiple of the 256 block: the last blocks are partial
  spec.height = 270;
  spec.geoTransform = kMarsGrid;
  spec.srs = Srs::fromUserInput("IAU_2015:49910");
  spec.bandDescriptions = {"line", "sample"};
  spec.type = type;
  spec.nodata = -1e30;
  return spec;
}

double valueAt(int band, int row, int column) {
  return band * 1000.0 + row + column / 512.0 + 1.0 / 3.0;
}

void writeByBlocks(RasterWriter& writer) {
  const BlockSize block = writer.blockSize();
  ASSERT_GT(block.width, 0);
  std::vector<double> buffer;
  for (int band = 1; band <= writer.bandCount(); ++band) {
    for (int y0 = 0; y0 < writer.height(); y0 += block.height) {
      for (int x0 = 0; x0 < writer.width(); x0 += block.width) {
        const RasterWindow w{x0, y0, std::min(block.width, writer.width() - x0),
                             std::min(block.height, writer.height() - y0)};
        buffer.resize(w.pixelCount());
        for (int r = 0; r < w.height; ++r) {
          for (int c = 0; c < w.width; ++c) {
            buffer[static_cast<std::size_t>(r * w.width + c)] = valueAt(band, y0 + r, x0 + c);
          }
        }
        writer.write(band, w, buffer);
      }
    }
  }
}

TEST(RasterWriter, Float64RoundTripKeepsValuesGeoreferencingAndDescriptions) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "lut.tif";
  {
    RasterWriter writer(out, twoBandSpec(BandType::float64));
    EXPECT_EQ(writer.blockSize().width, 256);  // TILED=YES by default
    EXPECT_EQ(writer.blockSize().height, 256);
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader reader(out, SrsRequirement::required);
  EXPECT_EQ(reader.width(), 300);
  EXPECT_EQ(reader.height(), 270);
  EXPECT_EQ(reader.bandCount(), 2);
  EXPECT_EQ(reader.blockSize().width, 256);
  EXPECT_EQ(reader.bandTypeName(1), "Float64");
  EXPECT_EQ(reader.bandDescription(1), "line");
  EXPECT_EQ(reader.bandDescription(2), "sample");
  ASSERT_TRUE(reader.nodata(2).has_value());
  EXPECT_EQ(*reader.nodata(2), -1e30);
  ASSERT_TRUE(reader.hasGeoTransform());
  EXPECT_EQ(reader.geoTransform().originX, kMarsGrid.originX);
  EXPECT_EQ(reader.geoTransform().pixelWidth, kMarsGrid.pixelWidth);
  EXPECT_EQ(reader.geoTransform().originY, kMarsGrid.originY);
  EXPECT_EQ(reader.geoTransform().pixelHeight, kMarsGrid.pixelHeight);
  EXPECT_EQ(reader.geoTransform().rowRotation, 0.0);
  EXPECT_EQ(reader.srs().kind, SrsKind::projected);
  EXPECT_EQ(reader.srs().semiMajorM, 3396190.0);
  EXPECT_EQ(reader.srs().semiMinorM, 3396190.0);
  EXPECT_NE(reader.srs().wkt.find("Equirectangular"), std::string::npos) << reader.srs().wkt;
  EXPECT_NE(reader.srs().projjson.find("\"type\""), std::string::npos);

  // A window across four blocks, every value exact in Float64.
  const RasterWindow w{200, 250, 90, 20};
  std::vector<double> values(w.pixelCount());
  reader.read(2, w, values);
  for (int r = 0; r < w.height; ++r) {
    for (int c = 0; c < w.width; ++c) {
      ASSERT_EQ(values[static_cast<std::size_t>(r * w.width + c)],
                valueAt(2, w.y0 + r, w.x0 + c))
          << "row " << r << " column " << c;
    }
  }
  // Compressed by default.
  const char* compression =
      reader.dataset().GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE");
  ASSERT_NE(compression, nullptr);
  EXPECT_STREQ(compression, "DEFLATE");
}

TEST(RasterWriter, Float32BandsReadAsFloatAndDouble) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "lut32.tif";
  {
    RasterWriter writer(out, twoBandSpec(BandType::float32));
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader reader(out);
  EXPECT_EQ(reader.bandTypeName(1), "Float32");
  const RasterWindow w{10, 20, 5, 3};
  std::vector<float> asFloat(w.pixelCount());
  std::vector<double> asDouble(w.pixelCount());
  reader.read(1, w, asFloat);
  reader.read(1, w, asDouble);
  for (std::size_t i = 0; i < asFloat.size(); ++i) {
    const int r = static_cast<int>(i) / w.width;
    const int c = static_cast<int>(i) % w.width;
    EXPECT_EQ(asFloat[i], static_cast<float>(valueAt(1, w.y0 + r, w.x0 + c)));
    EXPECT_EQ(asDouble[i], static_cast<double>(asFloat[i]));
  }
  // Float32 holds -1e30 only to its own precision; GDAL reports the stored value.
  ASSERT_TRUE(reader.nodata().has_value());
  EXPECT_EQ(*reader.nodata(), static_cast<double>(static_cast<float>(-1e30)));
}

TEST(RasterWriter, CompressionThreadsChangeNoPixel) {
  const fs::path dir = freshDir();
  for (const int threads : {1, 2}) {
    RasterSpec spec = twoBandSpec(BandType::float64);
    spec.compressionThreads = threads;
    RasterWriter writer(dir / ("lut" + std::to_string(threads) + ".tif"), spec);
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader one(dir / "lut1.tif"), two(dir / "lut2.tif");
  for (int band = 1; band <= 2; ++band) {
    std::vector<double> a(static_cast<std::size_t>(one.width()) * one.height()), b(a.size());
    one.read(band, RasterWindow{0, 0, one.width(), one.height()}, a);
    two.read(band, RasterWindow{0, 0, two.width(), two.height()}, b);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << band;
  }
}

TEST(RasterWriter, FlushedBlocksLeaveTheCacheWithTheirValues) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "flushed.tif";
  RasterSpec spec = twoBandSpec(BandType::float64);
  spec.creationOptions = {"BLOCKXSIZE=64", "BLOCKYSIZE=64"};
  const GIntBig before = GDALGetCacheUsed64();
  {
    RasterWriter writer(out, spec);
    std::vector<double> buffer;
    const auto writeWindow = [&](const RasterWindow& w) {
      for (int band = 1; band <= 2; ++band) {
        buffer.resize(w.pixelCount());
        for (int r = 0; r < w.height; ++r) {
          for (int c = 0; c < w.width; ++c) {
            buffer[static_cast<std::size_t>(r * w.width + c)] = valueAt(band, w.y0 + r, w.x0 + c);
          }
        }
        writer.write(band, w, buffer);
      }
    };
    // The left half of block (0, 0): not whole, so it stays in the cache.
    writeWindow(RasterWindow{0, 0, 32, 64});
    writer.flushBlocks(RasterWindow{0, 0, 32, 64});
    EXPECT_GT(GDALGetCacheUsed64(), before);
    // The other half, then the window of the whole block: it leaves the cache.
    writeWindow(RasterWindow{32, 0, 32, 64});
    writer.flushBlocks(RasterWindow{0, 0, 64, 64});
    EXPECT_EQ(GDALGetCacheUsed64(), before);
    // The rest block by block, the cut blocks at the raster's edges included.
    for (int y0 = 0; y0 < spec.height; y0 += 64) {
      for (int x0 = y0 == 0 ? 64 : 0; x0 < spec.width; x0 += 64) {
        const RasterWindow w{x0, y0, std::min(64, spec.width - x0), std::min(64, spec.height - y0)};
        writeWindow(w);
        writer.flushBlocks(w);
        EXPECT_EQ(GDALGetCacheUsed64(), before) << x0 << ", " << y0;
      }
    }
    writer.commit();
    EXPECT_THROW(writer.flushBlocks(RasterWindow{0, 0, 64, 64}), Error);
  }
  const RasterReader reader(out);
  std::vector<double> values(static_cast<std::size_t>(spec.width) * spec.height);
  for (int band = 1; band <= 2; ++band) {
    reader.read(band, RasterWindow{0, 0, spec.width, spec.height}, values);
    for (int r = 0; r < spec.height; ++r) {
      for (int c = 0; c < spec.width; ++c) {
        ASSERT_EQ(values[static_cast<std::size_t>(r * spec.width + c)], valueAt(band, r, c))
            << band << ": " << r << ", " << c;
      }
    }
  }
}

TEST(RasterWriter, ImageWithoutGeoTransformHasNoGeoreferencing) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "image.tif";
  RasterSpec spec = twoBandSpec(BandType::float32);
  spec.geoTransform = std::nullopt;
  spec.srs = std::nullopt;
  {
    RasterWriter writer(out, spec);
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader reader(out);
  EXPECT_FALSE(reader.hasGeoTransform());
  EXPECT_FALSE(reader.hasSrs());
}

TEST(RasterWriter, FileAppearsUnderItsNameOnlyAtCommit) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "ortho.tif";
  RasterWriter writer(out, twoBandSpec(BandType::float32));
  EXPECT_EQ(writer.temporaryPath().parent_path(), dir);
  EXPECT_TRUE(fs::exists(writer.temporaryPath()));
  writeByBlocks(writer);
  EXPECT_FALSE(fs::exists(out));
  writer.commit();
  EXPECT_TRUE(writer.committed());
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(writer.temporaryPath()));
  EXPECT_EQ(listing(dir), std::vector<std::string>{"ortho.tif"});
  EXPECT_THROW(writer.commit(), Error);
}

TEST(RasterWriter, AbandonedWriterLeavesNothing) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "dem2image.tif";
  fs::path temporary;
  {
    RasterWriter writer(out, twoBandSpec(BandType::float64));
    temporary = writer.temporaryPath();
    writeByBlocks(writer);
    EXPECT_TRUE(fs::exists(temporary));
    const std::vector<fs::path> writing = outputsInProgress();
    EXPECT_EQ(std::count(writing.begin(), writing.end(), out), 1);
  }  // an exception unwinding past the writer does the same
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(listing(dir).empty());
  // Forgotten too: no longer listed as being written (an interruption's line), nothing kept.
  const std::vector<fs::path> pending = outputsInProgress();
  EXPECT_EQ(std::count(pending.begin(), pending.end(), out), 0);
}

TEST(RasterWriter, AbandonedRewriteKeepsThePreviousFile) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "lut.tif";
  {
    std::ofstream(out) << "an earlier result";
  }
  {
    RasterWriter writer(out, twoBandSpec(BandType::float64));
    writeByBlocks(writer);
  }
  std::ifstream in(out);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "an earlier result");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"lut.tif"});
}

TEST(RasterWriter, CommitReplacesAFileAndItsStaleSidecar) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "lut.tif";
  std::ofstream(out) << "old";
  std::ofstream(dir / "lut.tif.aux.xml") << "<PAMDataset>stale statistics</PAMDataset>";
  RasterWriter writer(out, twoBandSpec(BandType::float64));
  writeByBlocks(writer);
  writer.commit();
  EXPECT_EQ(RasterReader(out).bandCount(), 2);
  EXPECT_EQ(listing(dir), std::vector<std::string>{"lut.tif"});
}

TEST(RasterWriter, UserCreationOptionsOverrideTheDefaults) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "striped.tif";
  RasterSpec spec = twoBandSpec(BandType::float32);
  spec.creationOptions = {"TILED=NO", "COMPRESS=LZW"};
  RasterWriter writer(out, spec);
  EXPECT_EQ(writer.blockSize().width, spec.width);  // strips span the whole width
  writeByBlocks(writer);
  writer.commit();
  const RasterReader reader(out);
  EXPECT_STREQ(reader.dataset().GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE"), "LZW");
}

TEST(RasterWriter, BadCreationOptionsNameTheFile) {
  const fs::path dir = freshDir();
  RasterSpec spec = twoBandSpec(BandType::float32);
  spec.creationOptions = {"COMPRESS"};
  try {
    RasterWriter writer(dir / "x.tif", spec);
    FAIL() << "accepted an option without '='";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.tif"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("KEY=VALUE"), std::string::npos) << e.what();
  }
  spec.creationOptions = {"COMPRESS=NO_SUCH_CODEC"};
  try {
    RasterWriter writer(dir / "y.tif", spec);
    FAIL() << "accepted an unknown codec";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_WRITE);
    EXPECT_NE(std::string(e.what()).find("y.tif"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NO_SUCH_CODEC"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(listing(dir).empty());
}

TEST(RasterWriter, MissingFolderIsAFileWriteErrorNamingTheFile) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "no" / "such" / "folder" / "lut.tif";
  try {
    RasterWriter writer(out, twoBandSpec(BandType::float64));
    FAIL() << "created a file in a missing folder";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_WRITE);
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
}

TEST(RasterWriter, WindowsAndBuffersAreChecked) {
  const fs::path dir = freshDir();
  RasterWriter writer(dir / "w.tif", twoBandSpec(BandType::float64));
  std::vector<double> values(10 * 10, 1.0);
  EXPECT_THROW(writer.write(1, RasterWindow{295, 0, 10, 10}, values), Error);  // past the edge
  EXPECT_THROW(writer.write(3, RasterWindow{0, 0, 10, 10}, values), Error);    // no band 3
  EXPECT_THROW(writer.write(1, RasterWindow{0, 0, 10, 9}, values), Error);     // wrong size
  writer.write(1, RasterWindow{0, 0, 10, 10}, values);
}

TEST(RasterWriter, NoSrsWritesARasterWithout) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "plain.tif";
  RasterSpec spec = twoBandSpec(BandType::float32);
  spec.srs.reset();
  spec.nodata.reset();
  {
    RasterWriter writer(out, spec);
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader reader(out);
  EXPECT_FALSE(reader.hasSrs());
  EXPECT_FALSE(reader.nodata().has_value());
  try {
    RasterReader required(out, SrsRequirement::required);
    FAIL() << "opened a raster without SRS under SrsRequirement::required";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no spatial reference system"), std::string::npos);
  }
  EXPECT_THROW(reader.srs(), Error);
}

TEST(RasterReader, MissingFileIsNamed) {
  const fs::path missing = freshDir() / "absent.tif";
  try {
    RasterReader reader(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    EXPECT_EQ(std::string(e.what()), "cannot open " + missing.string() + ": no such file");
  }
}

TEST(RasterReader, NotARasterIsNamed) {
  const fs::path text = freshDir() / "notes.tif";
  std::ofstream(text) << "this is a note, not a GeoTIFF\n";
  try {
    RasterReader reader(text);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(text.string() + " is not a raster GDAL can read", 0), 0u) << what;
  }
}

TEST(RasterReader, UnreadableFileIsNamed) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "locked.tif";
  {
    RasterWriter writer(out, twoBandSpec(BandType::float32));
    writer.commit();
  }
  fs::permissions(out, fs::perms::none);
  if (std::ifstream(out).good()) {
    fs::permissions(out, fs::perms::owner_all);
    GTEST_SKIP() << "running with privileges that read any file";
  }
  try {
    RasterReader reader(out);
    ADD_FAILURE() << "opened an unreadable file";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
  fs::permissions(out, fs::perms::owner_all);
}

TEST(RasterReader, TruncatedFileIsAReadErrorNamingTheFile) {
  // A GeoTIFF cut short (an interrupted copy): its header opens, its tiles are gone.
  const fs::path dir = freshDir();
  const fs::path out = dir / "cut.tif";
  {
    RasterSpec spec = twoBandSpec(BandType::float64);
    spec.creationOptions = {"COMPRESS=NONE"};
    RasterWriter writer(out, spec);
    writeByBlocks(writer);
    writer.commit();
  }
  // Half the file keeps the header and directory GDAL writes first, and loses tiles of the
  // second band: opening works, reading the band fails, and says which file.
  const auto size = fs::file_size(out);
  ASSERT_GT(size, 1000u);
  fs::resize_file(out, size / 2);
  try {
    const RasterReader reader(out);
    std::vector<double> values(static_cast<std::size_t>(reader.width()) * reader.height());
    reader.read(2, RasterWindow{0, 0, reader.width(), reader.height()}, values);
    FAIL() << "read a truncated file";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    EXPECT_EQ(std::string(e.what()).rfind("cannot read " + out.string() + " band 2: ", 0), 0u)
        << e.what();
  }
}

TEST(RasterReader, ReadOutsideTheRasterIsRefused) {
  const fs::path dir = freshDir();
  const fs::path out = dir / "r.tif";
  {
    RasterWriter writer(out, twoBandSpec(BandType::float32));
    writeByBlocks(writer);
    writer.commit();
  }
  const RasterReader reader(out);
  std::vector<double> values(100);
  EXPECT_THROW(reader.read(1, RasterWindow{-1, 0, 10, 10}, values), Error);
  EXPECT_THROW(reader.read(1, RasterWindow{0, 265, 10, 10}, values), Error);
  EXPECT_THROW(reader.read(0, RasterWindow{0, 0, 10, 10}, values), Error);
  EXPECT_THROW(reader.read(1, RasterWindow{0, 0, 10, 11}, values), Error);
  reader.read(1, RasterWindow{290, 260, 10, 10}, values);
  EXPECT_EQ(values[99], static_cast<double>(static_cast<float>(valueAt(1, 269, 299))));
}

TEST(RasterReader, GdalSeesWhatTheWriterWrote) {
  // The writer's GeoTIFF through another reader than swath's: GDAL's own dataset API on the
  // raw file, checking the tiling and the per-band nodata a GIS would read.
  const fs::path dir = freshDir();
  const fs::path out = dir / "seen.tif";
  {
    RasterWriter writer(out, twoBandSpec(BandType::float64));
    writeByBlocks(writer);
    writer.commit();
  }
  GDALDataset* ds = GDALDataset::Open(out.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY);
  ASSERT_NE(ds, nullptr);
  int bx = 0, by = 0;
  ds->GetRasterBand(2)->GetBlockSize(&bx, &by);
  EXPECT_EQ(bx, 256);
  int has = 0;
  EXPECT_EQ(ds->GetRasterBand(2)->GetNoDataValue(&has), -1e30);
  EXPECT_EQ(has, 1);
  double v = 0.0;
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, 7, 9, 1, 1, &v, 1, 1, GDT_Float64, 0, 0,
                                           nullptr),
            CE_None);
  EXPECT_EQ(v, valueAt(1, 9, 7));
  GDALClose(GDALDataset::ToHandle(ds));
}

TEST(RasterReader, CorruptSrsNameGivesOneLineErrorAndNoGdalNoise) {
  // A CRS name from a file is foreign text: a corrupt GeoTIFF citation key or a hand-made VRT
  // can break it over lines, and PROJ complains on stderr about a CRS without an ellipsoid.
  const fs::path dir = freshDir();
  const fs::path vrt = dir / "broken_name.vrt";
  std::ofstream(vrt) << "<VRTDataset rasterXSize=\"4\" rasterYSize=\"4\">\n"
                        "  <SRS>LOCAL_CS[\"line one\n\r\tline two\"]</SRS>\n"
                        "  <GeoTransform>0, 1, 0, 0, 0, -1</GeoTransform>\n"
                        "  <VRTRasterBand dataType=\"Float32\" band=\"1\"/>\n"
                        "</VRTDataset>\n";
  testing::internal::CaptureStderr();
  try {
    const RasterReader reader(vrt, SrsRequirement::required);
    testing::internal::GetCapturedStderr();
    FAIL() << "a CRS without an ellipsoid was accepted";
  } catch (const Error& e) {
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, "");
    EXPECT_EQ(e.getMessage().find_first_of("\n\r\t"), std::string::npos) << e.getMessage();
    EXPECT_NE(e.getMessage().find(vrt.string()), std::string::npos) << e.getMessage();
    EXPECT_NE(e.getMessage().find("'line one line two' has no ellipsoid"), std::string::npos)
        << e.getMessage();
  }
}

TEST(Srs, MultiLineDefinitionGivesOneLineError) {
  try {
    Srs::fromUserInput("GEOGCS[\"x\",\n  NONSENSE[1]]\n");
    FAIL() << "nonsense was accepted as an SRS";
  } catch (const Error& e) {
    EXPECT_EQ(e.getMessage().find('\n'), std::string::npos) << e.getMessage();
    EXPECT_NE(e.getMessage().find("'GEOGCS[\"x\", NONSENSE[1]]'"), std::string::npos)
        << e.getMessage();
  }
}

}  // namespace
}  // namespace swath
