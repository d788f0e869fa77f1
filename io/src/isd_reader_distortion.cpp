// The strict reader's distortion block: one known model, its coefficients in the models' order,
// counts checked against the distortion catalogue.

#include <swath/distortion_catalog.h>

#include <string>

#include "isd_json.h"
#include "isd_reader_parts.h"

namespace swath::isd_reader {
namespace {

std::string knownModels() {
  std::string names;
  for (const DistortionInfo& info : distortionCatalog()) {
    if (!names.empty()) names += ", ";
    names += info.isdKey;
  }
  return names;
}

// Both axes of a polynomial model: up to `perAxis` terms each, padded with zeros.
std::vector<double> axisTerms(const Node& block, const char* key, std::size_t perAxis) {
  std::vector<double> terms = block.at(key).numbers(1, perAxis, "polynomial terms");
  terms.resize(perAxis, 0.0);
  return terms;
}

std::vector<double> transverse(const Node& block) {
  const std::size_t perAxis = distortionInfo(TRANSVERSE).maxCoefficients / 2;
  std::vector<double> out = axisTerms(block, "x", perAxis);
  const std::vector<double> y = axisTerms(block, "y", perAxis);
  out.insert(out.end(), y.begin(), y.end());
  return out;
}

std::vector<double> kaguyaLism(const Node& block) {
  // Per axis: the boresight offset, then the polynomial terms.
  const std::size_t perAxis = distortionInfo(KAGUYALISM).maxCoefficients / 2 - 1;
  std::vector<double> out{block.at("boresight_x").number()};
  const std::vector<double> x = axisTerms(block, "x", perAxis);
  out.insert(out.end(), x.begin(), x.end());
  out.push_back(block.at("boresight_y").number());
  const std::vector<double> y = axisTerms(block, "y", perAxis);
  out.insert(out.end(), y.begin(), y.end());
  return out;
}

std::vector<double> lunarOrbiter(const Node& root, const Node& block) {
  std::vector<double> out;
  for (const char* key : {"perspective_x", "perspective_y", "center_point_x", "center_point_y"}) {
    out.push_back(block.at(key).number());
  }
  // The radial terms ISIS's LoHighDistortionMap takes from the instrument kernel (QUIRKS D1).
  std::string odKey;
  if (isd_json::findLunarOrbiterOdK(root.json(), &odKey) != nullptr) {
    const std::vector<double> k = root.at("naif_keywords")
                                      .at(odKey)
                                      .numbers(2, std::numeric_limits<std::size_t>::max(),
                                               "radial distortion terms");
    out.push_back(k[0]);
    out.push_back(k[1]);
  }
  return out;
}

}  // namespace

void readDistortion(const Node& root, Isd& isd) {
  const Node distortion = root.at("optical_distortion");
  const std::string oneModel = "an object naming one distortion model (" + knownModels() + ")";
  distortion.requireObject(oneModel);
  const nlohmann::json& models = distortion.json();
  if (models.size() != 1) distortion.fail(oneModel);
  const std::string name = models.begin().key();
  const Node block = distortion.at(name);
  const auto type = distortionTypeFromIsdKey(name);
  if (!type) {
    distortion.fail("a distortion model swath knows (" + knownModels() + "), not \"" + name +
                    "\"");
  }
  const DistortionInfo& info = distortionInfo(*type);
  block.requireObject("the " + std::string(info.displayName) + " distortion parameters");

  switch (*type) {
    case TRANSVERSE: isd.distortionCoefficients = transverse(block); break;
    case KAGUYALISM: isd.distortionCoefficients = kaguyaLism(block); break;
    case LUNARORBITER: isd.distortionCoefficients = lunarOrbiter(root, block); break;
    case RADIAL:
    case DAWNFC:
    case LROLROCNAC:
    case CAHVOR:
    case RADTAN:
    case KPLOSHADOWCAM:
      isd.distortionCoefficients =
          block.at("coefficients")
              .numbers(info.minCoefficients, info.maxCoefficients,
                       std::string(info.displayName) + " distortion coefficients");
      break;
  }
  const std::size_t count = isd.distortionCoefficients.size();
  if (count < info.minCoefficients || count > info.maxCoefficients) {
    block.fail(std::to_string(info.minCoefficients) + " to " +
               std::to_string(info.maxCoefficients) + " " + std::string(info.displayName) +
               " coefficients");
  }
  isd.distortion = *type;
}

}  // namespace swath::isd_reader
