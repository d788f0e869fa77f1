// The image's identity, size and times, and the line-scan rate table.

#include <swath/isd.h>

#include <cmath>

#include "isd_json.h"

namespace swath {
namespace {

using isd_json::find;
using isd_json::warn;

std::string stringOr(const nlohmann::json& isd, std::string_view key, WarningList* list,
                     const char* message, const char* function) {
  if (auto v = isd_json::string(find(isd, {key}))) return *std::move(v);
  warn(list, message, function);
  return "";
}

int intOr(const nlohmann::json& isd, std::string_view key, WarningList* list,
          const char* message, const char* function) {
  if (const auto v = isd_json::integer(find(isd, {key}))) return *v;
  warn(list, message, function);
  return 0;
}

double numberOr(const nlohmann::json& isd, std::string_view key, WarningList* list,
                const char* message, const char* function) {
  if (const auto v = isd_json::finiteNumber(find(isd, {key}))) return *v;
  warn(list, message, function);
  return 0.0;
}

std::vector<double> rateColumn(const std::vector<std::vector<double>>& lineScanRate,
                               std::size_t column, WarningList* list, const char* message,
                               const char* function) {
  std::vector<double> out;
  out.reserve(lineScanRate.size());
  for (const auto& row : lineScanRate) {
    if (row.size() != 3 || !std::isfinite(row[column])) {
      warn(list, message, function);
      return {};
    }
    out.push_back(row[column]);
  }
  return out;
}

}  // namespace

std::string getSensorModelName(const nlohmann::json& isd, WarningList* list) {
  return stringOr(isd, "name_model", list, "Could not parse the sensor model name.",
                  "Utilities::getSensorModelName()");
}

std::string getImageId(const nlohmann::json& isd, WarningList* list) {
  return stringOr(isd, "image_identifier", list, "Could not parse the image identifier.",
                  "Utilities::getImageId()");
}

std::string getSensorName(const nlohmann::json& isd, WarningList* list) {
  return stringOr(isd, "name_sensor", list, "Could not parse the sensor name.",
                  "Utilities::getSensorName()");
}

std::string getPlatformName(const nlohmann::json& isd, WarningList* list) {
  return stringOr(isd, "name_platform", list, "Could not parse the platform name.",
                  "Utilities::getPlatformName()");
}

std::string getLogFile(const nlohmann::json& isd, WarningList* list) {
  return stringOr(isd, "log_file", list, "Could not parse the log filename.",
                  "Utilities::getLogFile()");
}

int getTotalLines(const nlohmann::json& isd, WarningList* list) {
  return intOr(isd, "image_lines", list, "Could not parse the number of lines in the image.",
               "Utilities::getTotalLines()");
}

int getTotalSamples(const nlohmann::json& isd, WarningList* list) {
  return intOr(isd, "image_samples", list, "Could not parse the number of samples in the image.",
               "Utilities::getTotalSamples()");
}

double getStartingTime(const nlohmann::json& isd, WarningList* list) {
  return numberOr(isd, "starting_ephemeris_time", list, "Could not parse the image start time.",
                  "Utilities::getStartingTime()");
}

double getCenterTime(const nlohmann::json& isd, WarningList* list) {
  return numberOr(isd, "center_ephemeris_time", list, "Could not parse the center image time.",
                  "Utilities::getCenterTime()");
}

double getEndingTime(const nlohmann::json& isd, WarningList* list) {
  return numberOr(isd, "ending_ephemeris_time", list, "Could not parse the ending image time.",
                  "Utilities::getEndingTime()");
}

double getExposureDuration(const nlohmann::json& isd, WarningList* list) {
  return numberOr(isd, "line_exposure_duration", list,
                  "Could not parse the line exposure duration.",
                  "Utilities::getExposureDuration()");
}

std::vector<double> getIntegrationStartLines(const std::vector<std::vector<double>>& lineScanRate,
                                             WarningList* list) {
  return rateColumn(lineScanRate, 0, list,
                    "Could not parse the integration start lines in the integration time table.",
                    "Utilities::getIntegrationStartLines()");
}

std::vector<double> getIntegrationStartTimes(const std::vector<std::vector<double>>& lineScanRate,
                                             WarningList* list) {
  return rateColumn(lineScanRate, 1, list,
                    "Could not parse the integration start times in the integration time table.",
                    "Utilities::getIntegrationStartTimes()");
}

std::vector<double> getIntegrationTimes(const std::vector<std::vector<double>>& lineScanRate,
                                        WarningList* list) {
  return rateColumn(lineScanRate, 2, list,
                    "Could not parse the integration times in the integration time table.",
                    "Utilities::getIntegrationTimes()");
}

}  // namespace swath
