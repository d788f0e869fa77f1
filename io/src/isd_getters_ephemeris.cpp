// Sun and sensor positions, velocities and orientations (QUIRKS G4: ALE's keys first, then the
// keys the reference read).

#include <swath/isd.h>

#include <algorithm>

#include "isd_json.h"

namespace swath {
namespace {

using isd_json::find;
using isd_json::warn;

// ALE writes kilometres (and km/s) and, in its own ISDs, no `unit` key.
constexpr double kAleMetresPerUnit = 1000.0;

// Rows of three under `group.key`, in metres (or m/s). `group.unit` rules when present and must
// then be a known unit; without it the values are in `defaultMetresPerUnit`, or unreadable when
// there is no default (the reference's keys always carry their unit).
std::optional<std::vector<double>> metricRows(const nlohmann::json& isd, std::string_view group,
                                              std::string_view key,
                                              std::optional<double> defaultMetresPerUnit) {
  std::optional<double> scale = defaultMetresPerUnit;
  if (const nlohmann::json* unit = find(isd, {group, "unit"})) {
    const auto name = isd_json::string(unit);
    scale = name ? isd_json::metresPerUnit(*name) : std::nullopt;
  }
  if (!scale) return std::nullopt;
  return isd_json::flatRows(find(isd, {group, key}), 3, *scale);
}

std::vector<double> valueOr(std::optional<std::vector<double>> value, WarningList* list,
                            const char* message, const char* function) {
  if (value) return *std::move(value);
  warn(list, message, function);
  return {};
}

}  // namespace

std::vector<double> getSunPositions(const nlohmann::json& isd, WarningList* list) {
  return valueOr(metricRows(isd, "sun_position", "positions", kAleMetresPerUnit), list,
                 "Could not parse the sun positions.", "Utilities::getSunPositions()");
}

std::vector<double> getSunVelocities(const nlohmann::json& isd, WarningList* list) {
  return valueOr(metricRows(isd, "sun_position", "velocities", kAleMetresPerUnit), list,
                 "Could not parse the sun velocities.", "Utilities::getSunVelocities()");
}

std::vector<double> getSensorPositions(const nlohmann::json& isd, WarningList* list) {
  auto value = metricRows(isd, "instrument_position", "positions", kAleMetresPerUnit);
  if (!value) value = metricRows(isd, "sensor_position", "positions", std::nullopt);
  return valueOr(std::move(value), list, "Could not parse the sensor positions.",
                 "Utilities::getSensorPositions()");
}

std::vector<double> getSensorVelocities(const nlohmann::json& isd, WarningList* list) {
  auto value = metricRows(isd, "instrument_position", "velocities", kAleMetresPerUnit);
  if (!value) value = metricRows(isd, "sensor_position", "velocities", std::nullopt);
  return valueOr(std::move(value), list, "Could not parse the sensor velocities.",
                 "Utilities::getSensorVelocities()");
}

std::vector<double> getSensorOrientations(const nlohmann::json& isd, WarningList* list) {
  // The seed returns (x, y, z, w); ALE writes (w, x, y, z), the older USGSCSM key (x, y, z, w).
  auto value = isd_json::flatRows(find(isd, {"instrument_pointing", "quaternions"}), 4);
  if (value) {
    for (std::size_t i = 0; i + 3 < value->size(); i += 4) {
      std::rotate(value->begin() + static_cast<std::ptrdiff_t>(i),
                  value->begin() + static_cast<std::ptrdiff_t>(i + 1),
                  value->begin() + static_cast<std::ptrdiff_t>(i + 4));
    }
  }
  if (!value) value = isd_json::flatRows(find(isd, {"sensor_orientation", "quaternions"}), 4);
  return valueOr(std::move(value), list, "Could not parse the sensor orientations.",
                 "Utilities::getSensorOrientations()");
}

}  // namespace swath
