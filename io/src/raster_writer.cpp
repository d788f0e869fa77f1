#include <swath/raster.h>

#include <swath/error.h>
#include <swath/output_file.h>

#include <cpl_string.h>
#include <gdal_priv.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <random>
#include <system_error>

#include "gdal_support.h"

namespace swath {

namespace {

constexpr const char* kDriverName = "GTiff";

[[noreturn]] void fail(Error::ErrorType type, const std::string& message, const char* function) {
  throw Error(type, message, function);
}

std::filesystem::path auxPath(const std::filesystem::path& path) {
  return std::filesystem::path(path.string() + ".aux.xml");
}

/// The defaults with `user` applied over them, key by key.
CPLStringList creationOptions(const std::vector<std::string>& user, int compressionThreads,
                              const std::filesystem::path& finalPath) {
  CPLStringList options;
  for (const std::string& option : kDefaultCreationOptions) options.AddString(option.c_str());
  if (compressionThreads > 1) {
    options.SetNameValue("NUM_THREADS", std::to_string(compressionThreads).c_str());
  }
  for (const std::string& option : user) {
    const auto equals = option.find('=');
    if (equals == std::string::npos || equals == 0) {
      fail(Error::INVALID_USE,
           "cannot write " + finalPath.string() + ": creation option '" + option +
               "' is not KEY=VALUE",
           "RasterWriter::RasterWriter");
    }
    options.SetNameValue(option.substr(0, equals).c_str(), option.substr(equals + 1).c_str());
  }
  return options;
}

}  // namespace

RasterWriter::RasterWriter(std::filesystem::path finalPath, RasterSpec spec)
    : finalPath_(std::move(finalPath)), spec_(std::move(spec)) {
  constexpr const char* kFunction = "RasterWriter::RasterWriter";
  detail::ensureGdalRegistered();
  const std::string target = finalPath_.string();
  if (spec_.width < 1 || spec_.height < 1 || spec_.bandDescriptions.empty()) {
    fail(Error::INVALID_USE,
         "cannot write " + target + ": a raster needs a positive size and at least one band",
         kFunction);
  }
  std::error_code ec;
  const std::filesystem::path folder =
      finalPath_.parent_path().empty() ? std::filesystem::path(".") : finalPath_.parent_path();
  if (!std::filesystem::is_directory(folder, ec)) {
    fail(Error::FILE_WRITE, "cannot write " + target + ": no folder " + folder.string(),
         kFunction);
  }
  if (std::filesystem::is_directory(finalPath_, ec)) {
    fail(Error::FILE_WRITE, "cannot write " + target + ": it is a folder", kFunction);
  }
  temporaryPath_ = temporaryPathFor(finalPath_);

  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(kDriverName);
  if (driver == nullptr) {
    fail(Error::FILE_WRITE, "cannot write " + target + ": GDAL has no GTiff driver", kFunction);
  }
  const CPLStringList options = creationOptions(spec_.creationOptions, spec_.compressionThreads, finalPath_);
  detail::GdalErrorCapture errors;
  if (GDALValidateCreationOptions(GDALDriver::ToHandle(driver), options.List()) == FALSE) {
    fail(Error::FILE_WRITE,
         "cannot write " + target + ": " + errors.message("invalid creation option"),
         kFunction);
  }
  dataset_ = driver->Create(temporaryPath_.c_str(), spec_.width, spec_.height, bandCount(),
                            spec_.type == BandType::float64 ? GDT_Float64 : GDT_Float32,
                            options.List());
  if (dataset_ == nullptr) {
    fail(Error::FILE_WRITE,
         "cannot write " + target + ": " +
             describeWriteFailure(finalPath_, errors.message("GDAL could not create the file")),
         kFunction);
  }
  try {
    bool ok = true;
    if (spec_.geoTransform) {
      const GeoTransform& g = *spec_.geoTransform;
      std::array<double, 6> gt{g.originX, g.pixelWidth,     g.rowRotation,
                               g.originY, g.columnRotation, g.pixelHeight};
      ok = dataset_->SetGeoTransform(gt.data()) == CE_None;
    }
    if (spec_.srs) ok = ok && dataset_->SetSpatialRef(detail::makeOgrSrs(*spec_.srs).get()) == CE_None;
    for (int band = 1; ok && band <= bandCount(); ++band) {
      GDALRasterBand* b = dataset_->GetRasterBand(band);
      b->SetDescription(spec_.bandDescriptions[static_cast<std::size_t>(band - 1)].c_str());
      if (spec_.nodata) ok = b->SetNoDataValue(*spec_.nodata) == CE_None;
    }
    if (!ok || errors.failed()) {
      fail(Error::FILE_WRITE,
           "cannot write " + target + ": " + errors.message("GDAL refused the georeferencing"),
           kFunction);
    }
    dataset_->GetRasterBand(1)->GetBlockSize(&blockSize_.width, &blockSize_.height);
  } catch (...) {
    abandon();
    throw;
  }
}

RasterWriter::~RasterWriter() {
  if (!committed_) abandon();
}

void RasterWriter::abandon() noexcept {
  if (dataset_ != nullptr) {
    detail::GdalErrorCapture quiet;
    // A file about to be deleted need not have its cached blocks compressed and written: an
    // interrupted run stops at once rather than after flushing (MarkSuppressOnClose).
    dataset_->MarkSuppressOnClose();
    GDALClose(GDALDataset::ToHandle(dataset_));
    dataset_ = nullptr;
  }
  if (!temporaryPath_.empty()) discardTemporary(temporaryPath_);
}

GDALDataset& RasterWriter::dataset() const {
  if (dataset_ == nullptr) {
    fail(Error::INVALID_USE, finalPath_.string() + " is already committed",
         "RasterWriter::dataset");
  }
  return *dataset_;
}

void RasterWriter::write(int band, const RasterWindow& window, std::span<const double> values) {
  writeAs(band, window, values.data(), values.size(), true);
}

void RasterWriter::write(int band, const RasterWindow& window, std::span<const float> values) {
  writeAs(band, window, values.data(), values.size(), false);
}

void RasterWriter::writeAs(int band, const RasterWindow& window, const void* values,
                           std::size_t size, bool asDouble) {
  constexpr const char* kFunction = "RasterWriter::write";
  const std::string target = finalPath_.string();
  if (dataset_ == nullptr) {
    fail(Error::INVALID_USE, "cannot write " + target + ": it is already committed", kFunction);
  }
  if (band < 1 || band > bandCount()) {
    fail(Error::INDEX_OUT_OF_RANGE,
         "cannot write " + target + ": no band " + std::to_string(band), kFunction);
  }
  if (window.width < 1 || window.height < 1 || window.x0 < 0 || window.y0 < 0 ||
      window.x0 > spec_.width - window.width || window.y0 > spec_.height - window.height) {
    fail(Error::INVALID_USE,
         "cannot write " + target + ": window " + std::to_string(window.width) + "x" +
             std::to_string(window.height) + " at (" + std::to_string(window.x0) + ", " +
             std::to_string(window.y0) + ") is not inside the raster",
         kFunction);
  }
  if (size != window.pixelCount()) {
    fail(Error::INVALID_USE,
         "cannot write " + target + ": " + std::to_string(size) + " values for a window of " +
             std::to_string(window.pixelCount()) + " pixels",
         kFunction);
  }
  detail::GdalErrorCapture errors;
  // RasterIO takes a non-const buffer for both directions; GF_Write only reads it.
  const CPLErr err = dataset_->GetRasterBand(band)->RasterIO(
      GF_Write, window.x0, window.y0, window.width, window.height, const_cast<void*>(values),
      window.width, window.height, asDouble ? GDT_Float64 : GDT_Float32, 0, 0, nullptr);
  if (err != CE_None) {
    fail(Error::FILE_WRITE,
         "cannot write " + target + ": " +
             describeWriteFailure(finalPath_, errors.message("write failed")),
         kFunction);
  }
}

void RasterWriter::flushBlocks(const RasterWindow& window) {
  const std::string target = finalPath_.string();
  if (dataset_ == nullptr) {
    fail(Error::INVALID_USE, "cannot write " + target + ": it is already committed",
         "RasterWriter::flushBlocks");
  }
  const int bw = blockSize_.width, bh = blockSize_.height;
  const auto whole = [](int begin, int end, int size, int extent, int& first, int& last) {
    first = (begin + size - 1) / size;
    last = (end == extent ? (end + size - 1) : end) / size;  // one past the last
  };
  int bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
  whole(window.x0, window.x0 + window.width, bw, spec_.width, bx0, bx1);
  whole(window.y0, window.y0 + window.height, bh, spec_.height, by0, by1);
  detail::GdalErrorCapture errors;
  for (int band = 1; band <= bandCount(); ++band) {
    GDALRasterBand* b = dataset_->GetRasterBand(band);
    for (int by = by0; by < by1; ++by) {
      for (int bx = bx0; bx < bx1; ++bx) {
        if (b->FlushBlock(bx, by) != CE_None) {
          fail(Error::FILE_WRITE,
               "cannot write " + target + ": " +
                   describeWriteFailure(finalPath_, errors.message("write failed")),
               "RasterWriter::flushBlocks");
        }
      }
    }
  }
}

void RasterWriter::setMetadataItem(const std::string& key, const std::string& value,
                                   const std::string& domain) {
  detail::GdalErrorCapture errors;
  if (dataset().SetMetadataItem(key.c_str(), value.c_str(), domain.c_str()) != CE_None) {
    fail(Error::FILE_WRITE,
         "cannot write " + finalPath_.string() + ": " + errors.message("metadata refused"),
         "RasterWriter::setMetadataItem");
  }
}

void RasterWriter::commit() {
  constexpr const char* kFunction = "RasterWriter::commit";
  const std::string target = finalPath_.string();
  if (committed_ || dataset_ == nullptr) {
    fail(Error::INVALID_USE, target + " is already committed", kFunction);
  }
  bool closedOk = false;
  std::string reason;
  {
    detail::GdalErrorCapture errors;
    // Blocks still in GDAL's cache are written here: a full disk shows up now, if not before.
    dataset_->FlushCache(true);
    GDALClose(GDALDataset::ToHandle(dataset_));
    dataset_ = nullptr;
    closedOk = !errors.failed();
    reason = errors.message("closing failed");
  }
  std::error_code ec;
  if (closedOk && !std::filesystem::is_regular_file(temporaryPath_, ec)) {
    closedOk = false;
    reason = "the temporary file " + temporaryPath_.string() + " disappeared";
  }
  if (!closedOk) {
    // Described while the partial file still takes its room on the disk.
    const std::string why = describeWriteFailure(finalPath_, reason);
    abandon();
    fail(Error::FILE_WRITE, "cannot write " + target + ": " + why, kFunction);
  }
  // A side-car left by an earlier file of that name would describe the old file, not this one.
  std::filesystem::remove(auxPath(finalPath_), ec);
  // Through moveIntoPlace: an interrupted run publishes nothing more (swath/interruption.h).
  try {
    moveIntoPlace(temporaryPath_, finalPath_);
  } catch (const Error&) {
    abandon();
    throw;
  }
  committed_ = true;
}

BlockSize blockSizeFor(const RasterSpec& spec) {
  constexpr const char* kFunction = "blockSizeFor";
  detail::ensureGdalRegistered();
  if (spec.width < 1 || spec.height < 1 || spec.bandDescriptions.empty()) {
    fail(Error::INVALID_USE, "a raster needs a positive size and at least one band", kFunction);
  }
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(kDriverName);
  if (driver == nullptr) fail(Error::FILE_WRITE, "GDAL has no GTiff driver", kFunction);
  CPLStringList options = creationOptions(spec.creationOptions, 1, "(block size probe)");
  // Sparse: closing writes no block, so the probe costs nothing whatever the raster's size.
  options.SetNameValue("SPARSE_OK", "TRUE");
  options.SetNameValue("NUM_THREADS", nullptr);
  static std::atomic<unsigned> serial{0};
  const std::string name = "/vsimem/swath_block_probe_" + std::to_string(serial++) + ".tif";
  detail::GdalErrorCapture errors;
  GDALDataset* probe = driver->Create(name.c_str(), spec.width, spec.height,
                                      static_cast<int>(spec.bandDescriptions.size()),
                                      spec.type == BandType::float64 ? GDT_Float64 : GDT_Float32,
                                      options.List());
  if (probe == nullptr) {
    fail(Error::FILE_WRITE, errors.message("GDAL refused the creation options"), kFunction);
  }
  BlockSize block;
  probe->GetRasterBand(1)->GetBlockSize(&block.width, &block.height);
  probe->MarkSuppressOnClose();
  GDALClose(GDALDataset::ToHandle(probe));
  VSIUnlink(name.c_str());
  return block;
}

}  // namespace swath
