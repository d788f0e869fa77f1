// The detector and the body: summing, focal length, focal-plane-to-pixel transforms, detector
// origin, height range and radii.

#include <swath/isd.h>

#include "isd_json.h"

namespace swath {
namespace {

using isd_json::find;
using isd_json::warn;

double numberOr(const nlohmann::json* value, WarningList* list, const char* message,
                const char* function) {
  if (const auto v = isd_json::finiteNumber(value)) return *v;
  warn(list, message, function);
  return 0.0;
}

// `group.key` in metres, converted from `group.unit`, as the reference's metric_conversion does.
double lengthOr(const nlohmann::json& isd, std::string_view group, std::string_view key,
                WarningList* list, const char* message, const char* function) {
  const auto value = isd_json::finiteNumber(find(isd, {group, key}));
  const auto unit = isd_json::string(find(isd, {group, "unit"}));
  const auto metres = unit ? isd_json::metresPerUnit(*unit) : std::nullopt;
  if (value && metres) return *value * *metres;
  warn(list, message, function);
  return 0.0;
}

std::vector<double> numbersOr(const nlohmann::json* value, WarningList* list, const char* message,
                              const char* function) {
  if (auto v = isd_json::finiteNumbers(value)) return *std::move(v);
  warn(list, message, function);
  return {};
}

}  // namespace

int getSampleSumming(const nlohmann::json& isd, WarningList* list) {
  if (const auto v = isd_json::integer(find(isd, {"detector_sample_summing"}))) return *v;
  warn(list, "Could not parse the sample direction detector pixel summing.",
       "Utilities::getSampleSumming()");
  return 0;
}

int getLineSumming(const nlohmann::json& isd, WarningList* list) {
  if (const auto v = isd_json::integer(find(isd, {"detector_line_summing"}))) return *v;
  warn(list, "Could not parse the line direction detector pixel summing.",
       "Utilities::getLineSumming()");
  return 0;
}

double getFocalLength(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"focal_length_model", "focal_length"}), list,
                  "Could not parse the focal length.", "Utilities::getFocalLength()");
}

double getFocalLengthEpsilon(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"focal_length_model", "focal_epsilon"}), list,
                  "Could not parse the focal length uncertainty.",
                  "Utilities::getFocalLengthEpsilon()");
}

std::vector<double> getFocal2PixelLines(const nlohmann::json& isd, WarningList* list) {
  return numbersOr(find(isd, {"focal2pixel_lines"}), list,
                   "Could not parse the focal plane coordinate to detector lines transformation.",
                   "Utilities::getFocal2PixelLines()");
}

std::vector<double> getFocal2PixelSamples(const nlohmann::json& isd, WarningList* list) {
  return numbersOr(
      find(isd, {"focal2pixel_samples"}), list,
      "Could not parse the focal plane coordinate to detector samples transformation.",
      "Utilities::getFocal2PixelSamples()");
}

double getDetectorCenterLine(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"detector_center", "line"}), list,
                  "Could not parse the detector center line.",
                  "Utilities::getDetectorCenterLine()");
}

double getDetectorCenterSample(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"detector_center", "sample"}), list,
                  "Could not parse the detector center sample.",
                  "Utilities::getDetectorCenterSample()");
}

double getDetectorStartingLine(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"starting_detector_line"}), list,
                  "Could not parse the detector starting line.",
                  "Utilities::getDetectorStartingLine()");
}

double getDetectorStartingSample(const nlohmann::json& isd, WarningList* list) {
  return numberOr(find(isd, {"starting_detector_sample"}), list,
                  "Could not parse the detector starting sample.",
                  "Utilities::getDetectorStartingSample()");
}

double getMinHeight(const nlohmann::json& isd, WarningList* list) {
  return lengthOr(isd, "reference_height", "minheight", list,
                  "Could not parse the minimum height above the reference ellipsoid.",
                  "Utilities::getMinHeight()");
}

double getMaxHeight(const nlohmann::json& isd, WarningList* list) {
  return lengthOr(isd, "reference_height", "maxheight", list,
                  "Could not parse the maximum height above the reference ellipsoid.",
                  "Utilities::getMaxHeight()");
}

double getSemiMajorRadius(const nlohmann::json& isd, WarningList* list) {
  return lengthOr(isd, "radii", "semimajor", list,
                  "Could not parse the reference ellipsoid semimajor radius.",
                  "Utilities::getSemiMajorRadius()");
}

double getSemiMinorRadius(const nlohmann::json& isd, WarningList* list) {
  return lengthOr(isd, "radii", "semiminor", list,
                  "Could not parse the reference ellipsoid semiminor radius.",
                  "Utilities::getSemiMinorRadius()");
}

}  // namespace swath
