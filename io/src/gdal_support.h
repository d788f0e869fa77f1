#pragma once
// What every GDAL-facing file of io/ shares: registering the drivers once, catching GDAL's
// error messages instead of letting them print, and OGR objects built from a swath::Srs with
// the axis order swath promises (longitude or easting first).

#include <swath/error_text.h>
#include <swath/srs.h>

#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <memory>
#include <string>
#include <string_view>

namespace swath::detail {

/// GDALAllRegister(), once per process.
void ensureGdalRegistered();

/// While alive, GDAL's errors and warnings on this thread go to this object, not to stderr (GDAL's
/// error handler stack is per thread). message() is the last failure's text, or the last
/// warning's when nothing failed.
class GdalErrorCapture {
 public:
  GdalErrorCapture();
  ~GdalErrorCapture();
  GdalErrorCapture(const GdalErrorCapture&) = delete;
  GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

  bool failed() const { return failed_; }
  /// The message, or `fallback` when GDAL gave none.
  std::string message(const std::string& fallback) const;

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum number, const char* text);
  bool failed_ = false;
  std::string failure_;
  std::string warning_;
};

/// The OGR object of `srs`, its data axes set to (longitude, latitude[, height]) for a
/// geographic CRS and to GDAL's traditional GIS order (easting, northing) otherwise, whatever
/// order the CRS's definition gives.
std::unique_ptr<OGRSpatialReference> makeOgrSrs(const Srs& srs);

/// Sets the data-axis order described at makeOgrSrs on `ogr`.
void setLongitudeFirst(OGRSpatialReference& ogr);

/// The swath description of `ogr`. Throws swath::Error (INVALID_USE) naming `what` when it
/// has no ellipsoid.
Srs srsFromOgr(const OGRSpatialReference& ogr, const std::string& what);

}  // namespace swath::detail
