// libFuzzer target over swath's raster inputs: what RasterReader and DemSurface::fromFile (the
// readers behind every raster command) make of hostile rasters. An input whose first byte is
// odd is a file as it is (GeoTIFF seeds, mutated); otherwise the bytes choose a VRT: absurd
// sizes, zero to three bands of every GDAL band type, NaN, infinite, zero or rotated
// geotransform terms, nodata of every kind, SRSs of other bodies, geocentric or none, and
// source pixels (NaN, infinities, huge values) from the input. Anything but a swath::Error
// escaping, an error of more than one line, a crash or a sanitizer report is a failure.

#include <swath/error.h>
#include <swath/raster.h>
#include <swath/surface/dem_surface.h>

#include <fuzzer/FuzzedDataProvider.h>

#include "one_line_error.h"

#include <cpl_conv.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace {

// Real files (RasterReader checks that its path exists), in a folder of this process's own.
std::string kFile;
std::string kSource;

const std::array<int, 9> kSizes{0, 1, 2, 3, 255, 257, 65536, 1 << 24, std::numeric_limits<int>::max()};
const std::array<const char*, 15> kTypes{"Byte",   "Int8",    "UInt16",   "Int16",   "UInt32",
                                         "Int32",  "UInt64",  "Int64",    "Float32", "Float64",
                                         "CInt16", "CInt32",  "CFloat32", "CFloat64", "Bogus"};
const std::array<const char*, 10> kNodata{"nan", "inf", "-inf", "0", "-32768", "1e300", "-1e-320",
                                          "abc", "", "3.4028235e38"};
const std::array<double, 10> kTerms{0.0, 1.0, -1.0, 100.0, -100.0, 1e-300, 1e300,
                                    std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::infinity(), 3.5e6};
const std::array<const char*, 8> kSrs{"IAU_2015:49900", "IAU_2015:49910", "EPSG:4326",
                                      "EPSG:4978",      "IAU_2015:30100", "IAU_2015:49935",
                                      "",               "not an SRS"};

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// A 4 x 4 Float64 GeoTIFF of values from the input, the VRT's source.
void writeSource(FuzzedDataProvider& in) {
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* source = gtiff->Create(kSource.c_str(), 4, 4, 1, GDT_Float64, nullptr);
  if (source == nullptr) return;
  std::array<double, 16> values{};
  const std::array<double, 6> special{std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity(), 1e308, -1e308,
                                      -32768.0};
  for (double& v : values) {
    v = in.ConsumeBool() ? special[in.ConsumeIntegralInRange<std::size_t>(0, special.size() - 1)]
                         : in.ConsumeFloatingPointInRange<double>(-9000.0, 9000.0);
  }
  const CPLErr written = source->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 4, 4, values.data(), 4,
                                                            4, GDT_Float64, 0, 0, nullptr);
  (void)written;
  GDALClose(GDALDataset::ToHandle(source));
}

std::string structuredVrt(FuzzedDataProvider& in) {
  writeSource(in);
  const int width = kSizes[in.ConsumeIntegralInRange<std::size_t>(0, kSizes.size() - 1)];
  const int height = kSizes[in.ConsumeIntegralInRange<std::size_t>(0, kSizes.size() - 1)];
  std::string vrt = "<VRTDataset rasterXSize=\"" + std::to_string(width) + "\" rasterYSize=\"" +
                    std::to_string(height) + "\">\n";
  const char* srs = kSrs[in.ConsumeIntegralInRange<std::size_t>(0, kSrs.size() - 1)];
  if (*srs != '\0') vrt += std::string("  <SRS>") + srs + "</SRS>\n";
  if (in.ConsumeBool()) {
    vrt += "  <GeoTransform>";
    for (int i = 0; i < 6; ++i) {
      // Mostly a north-up grid with one term changed: deep enough to get past the first checks.
      const std::array<double, 6> plain{-1000.0, 10.0, 0.0, 1000.0, 0.0, -10.0};
      const double term = in.ConsumeIntegralInRange<int>(0, 3) == 0
                              ? kTerms[in.ConsumeIntegralInRange<std::size_t>(0, kTerms.size() - 1)]
                              : plain[static_cast<std::size_t>(i)];
      vrt += (i > 0 ? ", " : "") + number(term);
    }
    vrt += "</GeoTransform>\n";
  }
  const int bands = in.ConsumeIntegralInRange<int>(0, 3);
  for (int band = 1; band <= bands; ++band) {
    vrt += std::string("  <VRTRasterBand dataType=\"") +
           kTypes[in.ConsumeIntegralInRange<std::size_t>(0, kTypes.size() - 1)] + "\" band=\"" +
           std::to_string(band) + "\">\n";
    if (in.ConsumeBool()) {
      vrt += std::string("    <NoDataValue>") +
             kNodata[in.ConsumeIntegralInRange<std::size_t>(0, kNodata.size() - 1)] +
             "</NoDataValue>\n";
    }
    if (in.ConsumeBool()) {
      vrt += std::string("    <ComplexSource><SourceFilename>") + kSource +
             "</SourceFilename><SourceBand>1</SourceBand><SrcRect xOff=\"0\" yOff=\"0\" "
             "xSize=\"4\" ySize=\"4\"/><DstRect xOff=\"0\" yOff=\"0\" xSize=\"" +
             std::to_string(width) + "\" ySize=\"" + std::to_string(height) + "\"/>" +
             (in.ConsumeBool() ? "<ScaleRatio>" + number(kTerms[in.ConsumeIntegralInRange<std::size_t>(0, kTerms.size() - 1)]) + "</ScaleRatio>" : "") +
             "</ComplexSource>\n";
    }
    vrt += "  </VRTRasterBand>\n";
  }
  return vrt + "</VRTDataset>\n";
}

// Reading a DEM whole is refused above this size by DemSurface itself only when the machine has
// not the memory; the fuzzer, which runs under a 2 GB limit, reads smaller ones.
constexpr double kMaxPixelsReadWhole = 16e6;

void exercise() {
  try {
    const swath::RasterReader reader(kFile);
    reader.blockSize(1);
    reader.nodata(1);
    reader.bandTypeName(1);
    reader.bandDescription(1);
    const swath::RasterWindow window{0, 0, std::min(reader.width(), 64),
                                     std::min(reader.height(), 64)};
    std::vector<double> values(window.pixelCount());
    reader.read(1, window, values);
    std::vector<float> floats(window.pixelCount());
    reader.read(reader.bandCount(), window, floats);
  } catch (const swath::Error& e) {
    swath::fuzz::checkOneLine(e);
  }
  try {
    const swath::RasterReader reader(kFile, swath::SrsRequirement::required);
    if (static_cast<double>(reader.width()) * reader.height() > kMaxPixelsReadWhole) return;
    const swath::DemSurface dem = swath::DemSurface::fromFile(kFile);
    const swath::GeoTransform& g = dem.grid().geoTransform;
    volatile double h = dem.heightAt(g.originX, g.originY) + dem.heightAtPixel(0.5, 0.5) +
                        dem.heightAtPixel(-1.0, 1e300) + dem.minHeightM() + dem.maxHeightM();
    (void)h;
  } catch (const swath::Error& e) {
    swath::fuzz::checkOneLine(e);
  }
}

std::filesystem::path scratch;

void removeScratch() {
  std::error_code ignored;
  std::filesystem::remove_all(scratch, ignored);
}

/// Seeds: small GeoTIFFs of several band types, with and without georeferencing, each behind
/// the odd byte that makes it a file as it is; and a few structured inputs.
void writeSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
  const std::array<GDALDataType, 4> types{GDT_Byte, GDT_Int16, GDT_Float32, GDT_Float64};
  int n = 0;
  for (GDALDataType type : types) {
    for (bool georeferenced : {false, true}) {
      const std::string tif = (scratch / "seed.tif").string();
      GDALDataset* ds = gtiff->Create(tif.c_str(), 8, 6, 1, type, nullptr);
      if (georeferenced) {
        std::array<double, 6> gt{137.0, 0.01, 0.0, -4.0, 0.0, -0.01};
        ds->SetGeoTransform(gt.data());
        OGRSpatialReference srs;
        srs.SetFromUserInput("IAU_2015:49900");
        ds->SetSpatialRef(&srs);
        ds->GetRasterBand(1)->SetNoDataValue(-32768.0);
      }
      std::vector<double> values(48);
      for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i * 7 % 50);
      const CPLErr written = ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 8, 6, values.data(),
                                                            8, 6, GDT_Float64, 0, 0, nullptr);
      (void)written;
      GDALClose(GDALDataset::ToHandle(ds));
      std::ifstream in(tif, std::ios::binary);
      std::ofstream out(dir / ("tiff_" + std::to_string(n++)), std::ios::binary);
      out.put('\x01');
      out << in.rdbuf();
    }
  }
  for (int i = 0; i < 8; ++i) {
    std::ofstream out(dir / ("structured_" + std::to_string(i)), std::ios::binary);
    out.put('\x00');
    for (int j = 0; j < 64; ++j) out.put(static_cast<char>((i * 37 + j * 11) % 251));
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  scratch =
      std::filesystem::temp_directory_path() / ("swath_raster_fuzz." + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  std::atexit(removeScratch);
  kFile = (scratch / "raster").string();
  kSource = (scratch / "source.tif").string();
  GDALAllRegister();
  CPLSetConfigOption("GDAL_NUM_THREADS", "1");
  CPLSetConfigOption("GDAL_CACHEMAX", "64");
  constexpr std::string_view kFlag = "-swath_write_seeds=";
  for (int i = 1; i < *argc; ++i) {
    const std::string_view arg = (*argv)[i];
    if (arg.substr(0, kFlag.size()) == kFlag) {
      writeSeeds(std::string(arg.substr(kFlag.size())));
      std::exit(0);
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::ofstream out(kFile, std::ios::binary | std::ios::trunc);
  if (data[0] % 2 == 1) {
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  } else {
    FuzzedDataProvider in(data + 1, size - 1);
    const std::string vrt = structuredVrt(in);
    out.write(vrt.data(), static_cast<std::streamsize>(vrt.size()));
  }
  out.close();
  exercise();
  std::remove(kFile.c_str());
  std::remove(kSource.c_str());
  return 0;
}
