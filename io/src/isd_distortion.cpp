// Which distortion model an ISD describes and its coefficients, in the order the models read
// them. The ISD keys and coefficient counts come from the distortion catalogue.

#include <swath/distortion_catalog.h>
#include <swath/isd.h>

#include <array>

#include "isd_json.h"

namespace swath {
namespace {

using isd_json::find;
using isd_json::warn;

constexpr const char* kCoeffsFunction = "Utilities::getDistortion()";

// The reference's warning texts, where it had one; its CAHVOR text named the radial model.
const char* coefficientsMessage(DistortionType type) {
  switch (type) {
    case TRANSVERSE: return "Could not parse a set of transverse distortion model coefficients.";
    case RADIAL: return "Could not parse the radial distortion model coefficients.";
    case KAGUYALISM: return "Could not parse a set of Kaguya LISM distortion model coefficients.";
    case DAWNFC: return "Could not parse the dawn radial distortion model coefficients.";
    case LROLROCNAC: return "Could not parse the lrolrocnac distortion model coefficients.";
    case CAHVOR: return "Could not parse the cahvor distortion model coefficients.";
    case LUNARORBITER: return "Could not parse the Lunar Orbiter distortion model coefficients.";
    case RADTAN: return "Could not parse the radtan distortion model coefficients.";
    case KPLOSHADOWCAM: return "Could not parse the kplo_shadowcam distortion model coefficients.";
  }
  return "Could not parse the distortion model coefficients.";
}

const nlohmann::json* modelBlock(const nlohmann::json& isd, DistortionType type) {
  return find(isd, {"optical_distortion", distortionInfo(type).isdKey});
}

std::optional<std::vector<double>> transverse(const nlohmann::json& isd) {
  const nlohmann::json* block = modelBlock(isd, TRANSVERSE);
  if (block == nullptr) return std::nullopt;
  auto x = isd_json::finiteNumbers(find(*block, {"x"}));
  auto y = isd_json::finiteNumbers(find(*block, {"y"}));
  if (!x || !y) return std::nullopt;
  // Ten terms per axis, padded or cut, as the reference reads them.
  const std::size_t perAxis = distortionInfo(TRANSVERSE).maxCoefficients / 2;
  x->resize(perAxis, 0.0);
  y->resize(perAxis, 0.0);
  x->insert(x->end(), y->begin(), y->end());
  return x;
}

std::optional<std::vector<double>> kaguyaLism(const nlohmann::json& isd) {
  const nlohmann::json* block = modelBlock(isd, KAGUYALISM);
  if (block == nullptr) return std::nullopt;
  auto x = isd_json::finiteNumbers(find(*block, {"x"}));
  auto y = isd_json::finiteNumbers(find(*block, {"y"}));
  const auto boresightX = isd_json::finiteNumber(find(*block, {"boresight_x"}));
  const auto boresightY = isd_json::finiteNumber(find(*block, {"boresight_y"}));
  if (!x || !y || !boresightX || !boresightY) return std::nullopt;
  // Per axis: the boresight offset, then four polynomial terms.
  const std::size_t terms = distortionInfo(KAGUYALISM).maxCoefficients / 2 - 1;
  x->resize(terms, 0.0);
  y->resize(terms, 0.0);
  std::vector<double> out;
  out.reserve(2 * (terms + 1));
  out.push_back(*boresightX);
  out.insert(out.end(), x->begin(), x->end());
  out.push_back(*boresightY);
  out.insert(out.end(), y->begin(), y->end());
  return out;
}

std::optional<std::vector<double>> lunarOrbiter(const nlohmann::json& isd) {
  const nlohmann::json* block = modelBlock(isd, LUNARORBITER);
  if (block == nullptr) return std::nullopt;
  std::vector<double> out;
  for (const char* key : {"perspective_x", "perspective_y", "center_point_x", "center_point_y"}) {
    const auto v = isd_json::finiteNumber(find(*block, {key}));
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  // ISIS's LoHighDistortionMap uses the first two radial terms of the instrument kernel.
  if (const nlohmann::json* odK = isd_json::findLunarOrbiterOdK(isd)) {
    const auto k = isd_json::finiteNumbers(odK);
    if (!k || k->size() < 2) return std::nullopt;
    out.push_back((*k)[0]);
    out.push_back((*k)[1]);
  }
  return out;
}

std::optional<std::vector<double>> coefficientArray(const nlohmann::json& isd,
                                                    DistortionType type) {
  const nlohmann::json* block = modelBlock(isd, type);
  if (block == nullptr) return std::nullopt;
  return isd_json::finiteNumbers(find(*block, {"coefficients"}));
}

std::vector<double> defaultCoefficients(DistortionType type) {
  const DistortionInfo& info = distortionInfo(type);
  if (type == TRANSVERSE) {
    // The identity: x' = x (x term 1), y' = y (y term 2 of the second half).
    std::vector<double> identity(info.maxCoefficients, 0.0);
    identity[1] = 1.0;
    identity[info.maxCoefficients / 2 + 2] = 1.0;
    return identity;
  }
  // Lunar Orbiter: 4 values is the model without its radial term.
  if (type == LUNARORBITER) return std::vector<double>(info.minCoefficients, 0.0);
  return std::vector<double>(info.maxCoefficients, 0.0);
}

}  // namespace

DistortionType getDistortionModel(const nlohmann::json& isd, WarningList* list) {
  const nlohmann::json* block = find(isd, {"optical_distortion"});
  if (block == nullptr || !block->is_object() || block->empty()) {
    warn(list, "Could not parse the distortion model.", "Utilities::getDistortionModel()");
    return TRANSVERSE;
  }
  // nlohmann keeps object keys sorted: begin() is the first name in sorted order (QUIRKS G6).
  if (const auto type = distortionTypeFromIsdKey(block->begin().key())) return *type;
  warn(list, "Unknown distortion model name; using the transverse model.",
       "Utilities::getDistortionModel()");
  return TRANSVERSE;
}

DistortionType getDistortionModel(int aleDistortionModel, WarningList* list) {
  // ALE's enum order, which puts TRANSVERSE before RADIAL (QUIRKS G7).
  static constexpr std::array<DistortionType, 9> kAleOrder{
      TRANSVERSE, RADIAL, KAGUYALISM, DAWNFC, LROLROCNAC, CAHVOR, LUNARORBITER, RADTAN,
      KPLOSHADOWCAM};
  if (aleDistortionModel >= 0 && aleDistortionModel < static_cast<int>(kAleOrder.size())) {
    return kAleOrder[static_cast<std::size_t>(aleDistortionModel)];
  }
  warn(list, "Could not parse the distortion model.", "Utilities::getDistortionModel()");
  return TRANSVERSE;
}

std::vector<double> getDistortionCoeffs(const nlohmann::json& isd, WarningList* list) {
  const DistortionType type = getDistortionModel(isd);
  std::optional<std::vector<double>> coefficients;
  switch (type) {
    case TRANSVERSE: coefficients = transverse(isd); break;
    case KAGUYALISM: coefficients = kaguyaLism(isd); break;
    case LUNARORBITER: coefficients = lunarOrbiter(isd); break;
    case RADIAL:
    case DAWNFC:
    case LROLROCNAC:
    case CAHVOR:
    case RADTAN:
    case KPLOSHADOWCAM: coefficients = coefficientArray(isd, type); break;
  }
  if (coefficients) return *std::move(coefficients);
  warn(list, coefficientsMessage(type), kCoeffsFunction);
  return defaultCoefficients(type);
}

std::vector<double> getRadialDistortion(const nlohmann::json& isd, WarningList* list) {
  if (auto v = coefficientArray(isd, RADIAL)) return *std::move(v);
  warn(list, "Could not parse the radial distortion model coefficients.",
       "Utilities::getRadialDistortion()");
  return {};
}

}  // namespace swath
