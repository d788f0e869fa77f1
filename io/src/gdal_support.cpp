#include "gdal_support.h"

#include <swath/error.h>

#include <cpl_conv.h>
#include <gdal.h>

#include <mutex>
#include <vector>

namespace swath::detail {

void ensureGdalRegistered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

GdalErrorCapture::GdalErrorCapture() {
  CPLPushErrorHandlerEx(&GdalErrorCapture::handle, this);
}

GdalErrorCapture::~GdalErrorCapture() { CPLPopErrorHandler(); }

void CPL_STDCALL GdalErrorCapture::handle(CPLErr level, CPLErrorNum, const char* text) {
  auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
  if (self == nullptr) return;
  const std::string message = oneLine(text != nullptr ? text : "");
  if (level == CE_Failure || level == CE_Fatal) {
    self->failed_ = true;
    self->failure_ = message;
  } else if (level == CE_Warning) {
    self->warning_ = message;
  }
}

std::string GdalErrorCapture::message(const std::string& fallback) const {
  if (!failure_.empty()) return failure_;
  if (!warning_.empty()) return warning_;
  return fallback;
}

void setLongitudeFirst(OGRSpatialReference& ogr) {
  ogr.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (!ogr.IsGeographic()) return;
  // GDAL's traditional order swaps only CRSs whose axes are (north, east); an IAU "Ographic"
  // CRS is (north, west) and would stay latitude first. Put the longitude axis first
  // explicitly, whatever its direction.
  const int axes = ogr.GetAxesCount();
  std::vector<int> mapping;
  int latitudeAxis = 0;
  for (int i = 0; i < axes && i < 2; ++i) {
    OGRAxisOrientation orientation = OAO_Other;
    ogr.GetAxis(nullptr, i, &orientation);
    if (orientation == OAO_East || orientation == OAO_West) {
      mapping.push_back(i + 1);
    } else {
      latitudeAxis = i + 1;
    }
  }
  if (mapping.size() != 1 || latitudeAxis == 0) return;
  mapping.push_back(latitudeAxis);
  for (int i = 2; i < axes; ++i) mapping.push_back(i + 1);
  ogr.SetDataAxisToSRSAxisMapping(mapping);
}

std::unique_ptr<OGRSpatialReference> makeOgrSrs(const Srs& srs) {
  auto ogr = std::make_unique<OGRSpatialReference>();
  GdalErrorCapture errors;
  const std::string& text = !srs.wkt.empty() ? srs.wkt : srs.projjson;
  if (text.empty() || ogr->SetFromUserInput(text.c_str()) != OGRERR_NONE) {
    throw Error(Error::INVALID_USE,
                "GDAL cannot rebuild the spatial reference system '" + srs.name +
                    "': " + errors.message("no definition"),
                "makeOgrSrs");
  }
  setLongitudeFirst(*ogr);
  return ogr;
}

namespace {

std::string exported(const OGRSpatialReference& ogr, bool json) {
  char* text = nullptr;
  const char* const wktOptions[] = {"FORMAT=WKT2_2019", "MULTILINE=YES", nullptr};
  const OGRErr err =
      json ? ogr.exportToPROJJSON(&text, nullptr) : ogr.exportToWkt(&text, wktOptions);
  std::string out = err == OGRERR_NONE && text != nullptr ? text : "";
  CPLFree(text);
  return out;
}

}  // namespace

Srs srsFromOgr(const OGRSpatialReference& ogr, const std::string& what) {
  // PROJ reports a CRS without an ellipsoid on GDAL's error channel; the throw below says it.
  const GdalErrorCapture quiet;
  Srs srs;
  srs.wkt = exported(ogr, false);
  srs.projjson = exported(ogr, true);
  const char* name = ogr.GetName();
  srs.name = oneLine(name != nullptr ? name : "");
  if (ogr.IsGeographic()) {
    srs.kind = SrsKind::geographic;
  } else if (ogr.IsProjected()) {
    srs.kind = SrsKind::projected;
  } else if (ogr.IsGeocentric()) {
    srs.kind = SrsKind::geocentric;
  } else {
    srs.kind = SrsKind::other;
  }
  OGRErr majorErr = OGRERR_NONE;
  OGRErr minorErr = OGRERR_NONE;
  srs.semiMajorM = ogr.GetSemiMajor(&majorErr);
  srs.semiMinorM = ogr.GetSemiMinor(&minorErr);
  if (majorErr != OGRERR_NONE || minorErr != OGRERR_NONE || !(srs.semiMajorM > 0.0) ||
      !(srs.semiMinorM > 0.0)) {
    throw Error(Error::INVALID_USE,
                what + ": the spatial reference system '" + srs.name + "' has no ellipsoid",
                "srsFromOgr");
  }
  if (srs.kind == SrsKind::geographic) {
    for (int i = 0; i < ogr.GetAxesCount() && i < 2; ++i) {
      OGRAxisOrientation orientation = OAO_Other;
      ogr.GetAxis(nullptr, i, &orientation);
      if (orientation == OAO_West) srs.longitudePositiveWest = true;
    }
  }
  return srs;
}

}  // namespace swath::detail
