#include <swath/geolocation_vrt.h>

#include <swath/error.h>
#include <swath/output_file.h>
#include <swath/raster.h>

#include <cpl_string.h>
#include <gdal_priv.h>

#include <string>
#include <system_error>

#include "gdal_support.h"

namespace swath {

void writeGeolocationVrt(const std::filesystem::path& image, const GeolocationLayout& layout,
                         const std::filesystem::path& vrt) {
  constexpr const char* kFunction = "writeGeolocationVrt";
  const std::filesystem::path imagePath = std::filesystem::absolute(image);
  const std::filesystem::path arraysPath = std::filesystem::absolute(layout.arrays);
  const RasterReader source(imagePath);
  detail::GdalErrorCapture errors;
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("VRT");
  const std::filesystem::path temporary = temporaryPathFor(vrt);
  GDALDataset* out = driver == nullptr ? nullptr
                                       : driver->CreateCopy(temporary.c_str(), &source.dataset(),
                                                            FALSE, nullptr, nullptr, nullptr);
  if (out == nullptr) {
    const std::string why = describeWriteFailure(vrt, errors.message("VRT creation failed"));
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE, "cannot write " + vrt.string() + ": " + why, kFunction);
  }
  CPLStringList geolocation;
  geolocation.SetNameValue("SRS", layout.srs.wkt.c_str());
  geolocation.SetNameValue("X_DATASET", arraysPath.c_str());
  geolocation.SetNameValue("X_BAND", std::to_string(layout.longitudeBand).c_str());
  geolocation.SetNameValue("Y_DATASET", arraysPath.c_str());
  geolocation.SetNameValue("Y_BAND", std::to_string(layout.latitudeBand).c_str());
  geolocation.SetNameValue("PIXEL_OFFSET", "0");
  geolocation.SetNameValue("LINE_OFFSET", "0");
  geolocation.SetNameValue("PIXEL_STEP", std::to_string(layout.step).c_str());
  geolocation.SetNameValue("LINE_STEP", std::to_string(layout.step).c_str());
  geolocation.SetNameValue("GEOREFERENCING_CONVENTION", "PIXEL_CENTER");
  const bool set = out->SetMetadata(geolocation.List(), "GEOLOCATION") == CE_None;
  GDALClose(GDALDataset::ToHandle(out));
  if (!set || errors.failed()) {
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE,
                "cannot write " + vrt.string() + ": " + errors.message("metadata refused"),
                kFunction);
  }
  moveIntoPlace(temporary, vrt);
}

}  // namespace swath
