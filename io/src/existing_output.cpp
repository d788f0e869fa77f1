#include <swath/existing_output.h>

#include <gdal_priv.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <system_error>

#include "gdal_support.h"

namespace swath {
namespace {

struct CloseDataset {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};

std::string sizeText(int width, int height, int bands, const char* type) {
  return std::to_string(width) + " x " + std::to_string(height) + ", " + std::to_string(bands) +
         " band" + (bands == 1 ? "" : "s") + " of " + type;
}

/// Equal to within rounding of the decimal forms GDAL may store them in.
bool near(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

ExistingOutput inspectExistingOutput(const std::filesystem::path& path, const RasterSpec& expected) {
  ExistingOutput result;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return result;
  detail::ensureGdalRegistered();
  detail::GdalErrorCapture errors;
  const std::unique_ptr<GDALDataset, CloseDataset> ds(GDALDataset::FromHandle(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds || ds->GetRasterCount() < 1) {
    result.state = ExistingOutputState::unreadable;
    result.description = errors.message("GDAL does not read it as a raster");
    return result;
  }
  const int bands = ds->GetRasterCount();
  const GDALDataType type = ds->GetRasterBand(1)->GetRasterDataType();
  result.description = sizeText(ds->GetRasterXSize(), ds->GetRasterYSize(), bands,
                                GDALGetDataTypeName(type));
  const int expectedBands = static_cast<int>(expected.bandDescriptions.size());
  const GDALDataType expectedType =
      expected.type == BandType::float64 ? GDT_Float64 : GDT_Float32;
  const std::string wanted = sizeText(expected.width, expected.height, expectedBands,
                                      GDALGetDataTypeName(expectedType));
  result.state = ExistingOutputState::different;
  if (std::string(ds->GetDriver()->GetDescription()) != "GTiff") {
    result.description = "it is a " + std::string(ds->GetDriver()->GetDescription()) +
                         " file, not a GeoTIFF";
    return result;
  }
  if (ds->GetRasterXSize() != expected.width || ds->GetRasterYSize() != expected.height ||
      bands != expectedBands || type != expectedType) {
    result.description = "it is " + result.description + ", this output is " + wanted;
    return result;
  }
  if (expected.geoTransform) {
    std::array<double, 6> gt{};
    const GeoTransform& g = *expected.geoTransform;
    const std::array<double, 6> want{g.originX, g.pixelWidth,     g.rowRotation,
                                     g.originY, g.columnRotation, g.pixelHeight};
    bool same = ds->GetGeoTransform(gt.data()) == CE_None;
    for (std::size_t k = 0; same && k < 6; ++k) same = near(gt[k], want[k]);
    if (!same) {
      result.description = "its geotransform is not this output's (another part or job?)";
      return result;
    }
  }
  result.state = ExistingOutputState::complete;
  return result;
}

}  // namespace swath
