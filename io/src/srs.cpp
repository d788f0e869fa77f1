#include <swath/srs.h>

#include <swath/error.h>

#include "gdal_support.h"

namespace swath {

Srs Srs::fromUserInput(std::string_view definition) {
  detail::ensureGdalRegistered();
  const std::string text(definition);
  const std::string shown = "'" + oneLine(text).append("'");
  OGRSpatialReference ogr;
  detail::GdalErrorCapture errors;
  if (text.empty() || ogr.SetFromUserInput(text.c_str()) != OGRERR_NONE) {
    throw Error(Error::INVALID_USE,
                "not a spatial reference system GDAL knows: " + shown + ": " +
                    errors.message("empty definition"),
                "Srs::fromUserInput");
  }
  return detail::srsFromOgr(ogr, shown);
}

}  // namespace swath
