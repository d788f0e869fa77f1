#pragma once
// Tolerant access to ISD JSON shared by the seed-compatible getters: every function here returns
// an empty optional (never throws) when a key is missing, null or of the wrong type, so that each
// getter can append its one warning and return its documented default.

#include <swath/warning.h>

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swath::isd_json {

/// The value under `root[keys[0]][keys[1]]...`, or nullptr when a level is not an object or
/// lacks the key.
const nlohmann::json* find(const nlohmann::json& root, std::initializer_list<std::string_view> keys);

/// A finite number (integer or floating point; not a boolean, not a string).
std::optional<double> finiteNumber(const nlohmann::json* value);

/// An integer that fits `int`; a floating-point value is accepted when it is integral (ALE writes
/// summing as 1.0).
std::optional<int> integer(const nlohmann::json* value);

std::optional<std::string> string(const nlohmann::json* value);

/// An array whose every element is a finite number.
std::optional<std::vector<double>> finiteNumbers(const nlohmann::json* value);

/// An array of arrays of exactly `width` finite numbers each, flattened row after row and each
/// value multiplied by `scale`.
std::optional<std::vector<double>> flatRows(const nlohmann::json* value, std::size_t width,
                                            double scale = 1.0);

/// The `naif_keywords` entry `INS<ikid>_OD_K` that holds a Lunar Orbiter camera's radial terms:
/// ikid is the first of `instrument_pointing.constant_frames` (the camera's frame, as ALE writes
/// it); without that key, the only `INS*_OD_K` entry. nullptr when there is none. The key found
/// is stored in `key` when given.
const nlohmann::json* findLunarOrbiterOdK(const nlohmann::json& isd, std::string* key = nullptr);

/// Metres per unit for a unit name (m, km, cm, mm; case-insensitive), or empty when unknown.
std::optional<double> metresPerUnit(std::string_view unit);

/// Appends the getters' warning (DATA_NOT_AVAILABLE) when a list is given.
void warn(WarningList* list, const char* message, const char* function);

}  // namespace swath::isd_json
