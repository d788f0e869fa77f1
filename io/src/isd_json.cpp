#include "isd_json.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>

namespace swath::isd_json {

const nlohmann::json* find(const nlohmann::json& root,
                           std::initializer_list<std::string_view> keys) {
  const nlohmann::json* node = &root;
  for (const std::string_view key : keys) {
    if (!node->is_object()) return nullptr;
    const auto it = node->find(key);
    if (it == node->end()) return nullptr;
    node = &*it;
  }
  return node;
}

std::optional<double> finiteNumber(const nlohmann::json* value) {
  // is_number() excludes booleans, which nlohmann would otherwise convert to 0 or 1.
  if (value == nullptr || !value->is_number()) return std::nullopt;
  const double v = value->get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> integer(const nlohmann::json* value) {
  if (value == nullptr) return std::nullopt;
  constexpr auto kMin = std::numeric_limits<int>::min();
  constexpr auto kMax = std::numeric_limits<int>::max();
  if (value->is_number_unsigned()) {
    const auto v = value->get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(kMax)) return std::nullopt;
    return static_cast<int>(v);
  }
  if (value->is_number_integer()) {
    const auto v = value->get<std::int64_t>();
    if (v < kMin || v > kMax) return std::nullopt;
    return static_cast<int>(v);
  }
  if (value->is_number_float()) {
    const double v = value->get<double>();
    if (!std::isfinite(v) || std::trunc(v) != v || v < kMin || v > kMax) return std::nullopt;
    return static_cast<int>(v);
  }
  return std::nullopt;
}

std::optional<std::string> string(const nlohmann::json* value) {
  if (value == nullptr || !value->is_string()) return std::nullopt;
  return value->get<std::string>();
}

std::optional<std::vector<double>> finiteNumbers(const nlohmann::json* value) {
  if (value == nullptr || !value->is_array()) return std::nullopt;
  std::vector<double> out;
  out.reserve(value->size());
  for (const auto& element : *value) {
    const auto v = finiteNumber(&element);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

std::optional<std::vector<double>> flatRows(const nlohmann::json* value, std::size_t width,
                                            double scale) {
  if (value == nullptr || !value->is_array()) return std::nullopt;
  std::vector<double> out;
  out.reserve(value->size() * width);
  for (const auto& row : *value) {
    if (!row.is_array() || row.size() != width) return std::nullopt;
    for (const auto& element : row) {
      const auto v = finiteNumber(&element);
      if (!v) return std::nullopt;
      out.push_back(*v * scale);
    }
  }
  return out;
}

const nlohmann::json* findLunarOrbiterOdK(const nlohmann::json& isd, std::string* key) {
  const nlohmann::json* keywords = find(isd, {"naif_keywords"});
  if (keywords == nullptr || !keywords->is_object()) return nullptr;
  const nlohmann::json* frames = find(isd, {"instrument_pointing", "constant_frames"});
  if (frames != nullptr && frames->is_array() && !frames->empty()) {
    if (const auto ikid = integer(&frames->front())) {
      const std::string name = "INS" + std::to_string(*ikid) + "_OD_K";
      const auto it = keywords->find(name);
      if (it != keywords->end()) {
        if (key != nullptr) *key = name;
        return &*it;
      }
    }
  }
  const nlohmann::json* only = nullptr;
  for (auto it = keywords->begin(); it != keywords->end(); ++it) {
    const std::string& name = it.key();
    const bool isOdK = name.size() > 8 && name.compare(0, 3, "INS") == 0 &&
                       name.compare(name.size() - 5, 5, "_OD_K") == 0;
    if (!isOdK) continue;
    if (only != nullptr) return nullptr;
    only = &*it;
    if (key != nullptr) *key = name;
  }
  return only;
}

std::optional<double> metresPerUnit(std::string_view unit) {
  std::string lower(unit);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // Multiplying by 1000.0 is what the reference's metric_conversion does (val * 10^3), so the
  // converted values agree with it bit for bit.
  if (lower == "m") return 1.0;
  if (lower == "km") return 1000.0;
  if (lower == "cm") return 0.01;
  if (lower == "mm") return 0.001;
  return std::nullopt;
}

void warn(WarningList* list, const char* message, const char* function) {
  if (list != nullptr) list->emplace_back(Warning::DATA_NOT_AVAILABLE, message, function);
}

}  // namespace swath::isd_json
