#include <swath/preview.h>

#include <swath/error.h>
#include <swath/output_file.h>
#include <swath/raster.h>

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "gdal_support.h"

namespace swath {

namespace {

constexpr const char* kFunction = "writePreview";

struct Stretch {
  double low = 0.0;
  double high = 1.0;

  std::uint8_t byteOf(double v) const {
    const double t = high > low ? (v - low) / (high - low) : 0.5;
    return static_cast<std::uint8_t>(std::lround(std::clamp(t, 0.0, 1.0) * 254.0) + 1);
  }
};

/// Band `band` of `reader` decimated to width x height by GDAL (nearest), nodata as NaN.
std::vector<float> decimatedBand(const RasterReader& reader, int band, int width, int height) {
  std::vector<float> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  GDALRasterBand* b = reader.dataset().GetRasterBand(band);
  detail::GdalErrorCapture errors;
  if (b->RasterIO(GF_Read, 0, 0, reader.width(), reader.height(), values.data(), width, height,
                  GDT_Float32, 0, 0, nullptr) != CE_None) {
    throw Error(Error::FILE_READ,
                "cannot read " + reader.path().string() + " for its preview: " +
                    errors.message("read failed"),
                kFunction);
  }
  if (const std::optional<double> nodata = reader.nodata(band)) {
    const auto n = static_cast<float>(*nodata);
    for (float& v : values) {
      if (v == n) v = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return values;
}

/// The values at fractions `lowFraction` and `highFraction` of the sorted finite values.
Stretch percentiles(const std::vector<float>& values, double lowFraction, double highFraction) {
  std::vector<float> finite;
  finite.reserve(values.size());
  for (float v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  if (finite.empty()) return {};
  const auto at = [&](double fraction) {
    const auto k = static_cast<std::size_t>(fraction * static_cast<double>(finite.size() - 1));
    std::nth_element(finite.begin(), finite.begin() + static_cast<std::ptrdiff_t>(k), finite.end());
    return static_cast<double>(finite[k]);
  };
  return {at(lowFraction), at(highFraction)};
}

}  // namespace

void writePreview(const std::filesystem::path& raster, const std::filesystem::path& png,
                  PreviewStyle style, int maxSide) {
  if (maxSide < 1) throw Error(Error::INVALID_USE, "a preview needs a positive size", kFunction);
  const RasterReader reader(raster);
  if (style == PreviewStyle::falseColour && reader.bandCount() < 2) {
    throw Error(Error::INVALID_USE,
                "a false-colour preview needs two bands; " + raster.string() + " has one",
                kFunction);
  }
  const double scale = std::min(1.0, static_cast<double>(maxSide) /
                                         std::max(reader.width(), reader.height()));
  const int width = std::max(1, static_cast<int>(std::lround(reader.width() * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(reader.height() * scale)));
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);

  // Red, green, blue, alpha. Byte 0 is left for nothing: valid pixels are 1-255, so a viewer
  // that ignores alpha still tells nodata (black) from the darkest value.
  std::vector<std::uint8_t> rgba(4 * n, 0);
  if (style == PreviewStyle::grey) {
    const std::vector<float> v = decimatedBand(reader, 1, width, height);
    const Stretch s = percentiles(v, 0.02, 0.98);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(v[i])) continue;
      const std::uint8_t g = s.byteOf(v[i]);
      rgba[i] = rgba[n + i] = rgba[2 * n + i] = g;
      rgba[3 * n + i] = 255;
    }
  } else {
    const std::vector<float> a = decimatedBand(reader, 1, width, height);
    const std::vector<float> b = decimatedBand(reader, 2, width, height);
    const Stretch sa = percentiles(a, 0.0, 1.0);
    const Stretch sb = percentiles(b, 0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
      rgba[i] = sa.byteOf(a[i]);
      rgba[n + i] = sb.byteOf(b[i]);
      rgba[2 * n + i] = 64;
      rgba[3 * n + i] = 255;
    }
  }

  detail::ensureGdalRegistered();
  detail::GdalErrorCapture errors;
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* pngDriver = GetGDALDriverManager()->GetDriverByName("PNG");
  if (mem == nullptr || pngDriver == nullptr) {
    throw Error(Error::FILE_WRITE, "GDAL has no PNG driver: cannot write " + png.string(),
                kFunction);
  }
  std::unique_ptr<GDALDataset> picture(mem->Create("", width, height, 4, GDT_Byte, nullptr));
  for (int band = 1; band <= 4; ++band) {
    GDALRasterBand* out = picture->GetRasterBand(band);
    out->SetColorInterpretation(band == 4 ? GCI_AlphaBand : static_cast<GDALColorInterp>(GCI_RedBand + band - 1));
    if (out->RasterIO(GF_Write, 0, 0, width, height, rgba.data() + (band - 1) * n, width, height,
                      GDT_Byte, 0, 0, nullptr) != CE_None) {
      throw Error(Error::FILE_WRITE, "cannot build the preview " + png.string(), kFunction);
    }
  }
  const std::filesystem::path temporary = temporaryPathFor(png);
  GDALDataset* written = pngDriver->CreateCopy(temporary.c_str(), picture.get(), FALSE, nullptr,
                                               nullptr, nullptr);
  bool ok = written != nullptr;
  if (ok) {
    GDALClose(GDALDataset::ToHandle(written));
    ok = !errors.failed();
  }
  std::error_code ignored;
  std::filesystem::remove(std::filesystem::path(temporary.string() + ".aux.xml"), ignored);
  if (!ok) {
    const std::string why = describeWriteFailure(png, errors.message("PNG creation failed"));
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE,
                "cannot write " + png.string() + ": " + why, kFunction);
  }
  moveIntoPlace(temporary, png);
}

}  // namespace swath
