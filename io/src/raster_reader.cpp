#include <swath/raster.h>

#include <swath/error.h>

#include <gdal_priv.h>

#include <array>
#include <fstream>
#include <system_error>

#include "gdal_support.h"

namespace swath {

namespace {

[[noreturn]] void fail(Error::ErrorType type, const std::string& message, const char* function) {
  throw Error(type, message, function);
}

std::string quoted(const std::filesystem::path& path) { return path.string(); }

}  // namespace

void RasterReader::Close::operator()(GDALDataset* ds) const {
  if (ds != nullptr) {
    detail::GdalErrorCapture quiet;
    GDALClose(GDALDataset::ToHandle(ds));
  }
}

RasterReader::RasterReader(const std::filesystem::path& path, SrsRequirement srsRequirement)
    : path_(path) {
  constexpr const char* kFunction = "RasterReader::RasterReader";
  detail::ensureGdalRegistered();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    fail(Error::FILE_READ, "cannot open " + quoted(path) + ": no such file", kFunction);
  }
  if (std::filesystem::is_regular_file(path, ec) && !std::ifstream(path).good()) {
    fail(Error::FILE_READ, "cannot open " + quoted(path) + ": the file cannot be read",
         kFunction);
  }
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec) openedBytes_ = bytes;
  }
  {
    detail::GdalErrorCapture errors;
    GDALDataset* ds = GDALDataset::FromHandle(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                   nullptr, nullptr, nullptr));
    dataset_.reset(ds);
    if (ds == nullptr) {
      fail(Error::FILE_READ,
           quoted(path) + " is not a raster GDAL can read: " +
               errors.message("format not recognised"),
           kFunction);
    }
  }
  width_ = dataset_->GetRasterXSize();
  height_ = dataset_->GetRasterYSize();
  bandCount_ = dataset_->GetRasterCount();
  if (bandCount_ < 1 || width_ < 1 || height_ < 1) {
    fail(Error::FILE_READ, quoted(path) + " is not a raster: it has no band", kFunction);
  }
  std::array<double, 6> gt{};
  hasGeoTransform_ = dataset_->GetGeoTransform(gt.data()) == CE_None;
  geoTransform_ = hasGeoTransform_ ? GeoTransform::fromGdal(gt) : GeoTransform{0, 1, 0, 0, 0, 1};

  if (const OGRSpatialReference* ogr = dataset_->GetSpatialRef(); ogr != nullptr) {
    try {
      srs_ = detail::srsFromOgr(*ogr, quoted(path));
    } catch (const Error&) {
      if (srsRequirement == SrsRequirement::required) throw;
    }
  }
  if (srsRequirement == SrsRequirement::required && !srs_) {
    fail(Error::FILE_READ, quoted(path) + " has no spatial reference system (SRS)", kFunction);
  }
}

RasterReader::~RasterReader() = default;
RasterReader::RasterReader(RasterReader&&) noexcept = default;
RasterReader& RasterReader::operator=(RasterReader&&) noexcept = default;

const Srs& RasterReader::srs() const {
  if (!srs_) {
    fail(Error::FILE_READ, quoted(path_) + " has no spatial reference system (SRS)",
         "RasterReader::srs");
  }
  return *srs_;
}

void RasterReader::checkBand(int band, const char* function) const {
  if (band < 1 || band > bandCount_) {
    fail(Error::INDEX_OUT_OF_RANGE,
         quoted(path_) + ": no band " + std::to_string(band) + " (it has " +
             std::to_string(bandCount_) + ")",
         function);
  }
}

BlockSize RasterReader::blockSize(int band) const {
  checkBand(band, "RasterReader::blockSize");
  BlockSize size;
  dataset_->GetRasterBand(band)->GetBlockSize(&size.width, &size.height);
  return size;
}

std::optional<double> RasterReader::nodata(int band) const {
  checkBand(band, "RasterReader::nodata");
  int has = 0;
  const double value = dataset_->GetRasterBand(band)->GetNoDataValue(&has);
  if (has == 0) return std::nullopt;
  return value;
}

std::string RasterReader::bandDescription(int band) const {
  checkBand(band, "RasterReader::bandDescription");
  const char* text = dataset_->GetRasterBand(band)->GetDescription();
  return text != nullptr ? text : "";
}

std::string RasterReader::bandTypeName(int band) const {
  checkBand(band, "RasterReader::bandTypeName");
  return GDALGetDataTypeName(dataset_->GetRasterBand(band)->GetRasterDataType());
}

void RasterReader::read(int band, const RasterWindow& window, std::span<double> out) const {
  readAs(band, window, out.data(), out.size(), true);
}

void RasterReader::read(int band, const RasterWindow& window, std::span<float> out) const {
  readAs(band, window, out.data(), out.size(), false);
}

void RasterReader::readAs(int band, const RasterWindow& window, void* out, std::size_t size,
                          bool asDouble) const {
  constexpr const char* kFunction = "RasterReader::read";
  checkBand(band, kFunction);
  if (window.width < 1 || window.height < 1 || window.x0 < 0 || window.y0 < 0 ||
      window.x0 > width_ - window.width || window.y0 > height_ - window.height) {
    fail(Error::INVALID_USE,
         quoted(path_) + ": window " + std::to_string(window.width) + "x" +
             std::to_string(window.height) + " at (" + std::to_string(window.x0) + ", " +
             std::to_string(window.y0) + ") is not inside the " + std::to_string(width_) +
             "x" + std::to_string(height_) + " raster",
         kFunction);
  }
  if (size != window.pixelCount()) {
    fail(Error::INVALID_USE,
         quoted(path_) + ": a buffer of " + std::to_string(size) + " values for a window of " +
             std::to_string(window.pixelCount()) + " pixels",
         kFunction);
  }
  detail::GdalErrorCapture errors;
  const CPLErr err = dataset_->GetRasterBand(band)->RasterIO(
      GF_Read, window.x0, window.y0, window.width, window.height, out, window.width,
      window.height, asDouble ? GDT_Float64 : GDT_Float32, 0, 0, nullptr);
  if (err != CE_None) {
    fail(Error::FILE_READ,
         "cannot read " + quoted(path_) + " band " + std::to_string(band) + ": " +
             whyReadFailed(errors.message("read failed")),
         kFunction);
  }
}

std::string RasterReader::whyReadFailed(const std::string& gdalReason) const {
  // A file that another job rewrote, or that a network file system lost, makes libtiff
  // report a tile it cannot decode; the file itself says what happened.
  if (!openedBytes_) return gdalReason;
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) return "the file was removed while it was read";
  const std::uintmax_t bytes = std::filesystem::file_size(path_, ec);
  if (!ec && bytes != *openedBytes_) {
    return "the file changed while it was read (" + std::to_string(*openedBytes_) +
           " bytes when opened, " + std::to_string(bytes) + " now)";
  }
  return gdalReason;
}

}  // namespace swath
