// The fields only synthetic-aperture radar ISDs carry: pixel width, look direction, the range
// conversion table and the wavelength.

#include <swath/isd.h>

#include "isd_json.h"

namespace swath {

using isd_json::find;
using isd_json::warn;

double getScaledPixelWidth(const nlohmann::json& isd, WarningList* list) {
  if (const auto v = isd_json::finiteNumber(find(isd, {"scaled_pixel_width"}))) return *v;
  warn(list, "Could not parse the scaled pixel width.", "Utilities::getScaledPixelWidth()");
  return 0.0;
}

std::string getLookDirection(const nlohmann::json& isd, WarningList* list) {
  if (auto v = isd_json::string(find(isd, {"look_direction"}))) return *std::move(v);
  warn(list, "Could not parse the look direction.", "Utilities::getLookDirection()");
  return "";
}

std::vector<double> getScaleConversionCoefficients(const nlohmann::json& isd, WarningList* list) {
  if (auto v = isd_json::flatRows(find(isd, {"range_conversion_coefficients"}), 4)) {
    return *std::move(v);
  }
  warn(list, "Could not parse the range conversion coefficients.",
       "Utilities::getScaleConversionCoefficients()");
  return {};
}

std::vector<double> getScaleConversionTimes(const nlohmann::json& isd, WarningList* list) {
  if (auto v = isd_json::finiteNumbers(find(isd, {"range_conversion_times"}))) {
    return *std::move(v);
  }
  warn(list, "Could not parse the range conversion times.",
       "Utilities::getScaleConversionTimes()");
  return {};
}

double getWavelength(const nlohmann::json& isd, WarningList* list) {
  if (const auto v = isd_json::finiteNumber(find(isd, {"wavelength"}))) return *v;
  warn(list, "Could not parse the wavelength.", "Utilities::getWavelength()");
  return 0.0;
}

}  // namespace swath
