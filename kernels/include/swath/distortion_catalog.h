#pragma once
/// What every distortion model is called and how many coefficients it takes: the facts that the
/// ISD reader, the dispatcher, the tests and the benchmarks share. Built from the model list
/// (distortion_models.h), so it cannot disagree with the models.

#include <swath/distortion.h>

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace swath {

struct DistortionInfo {
  DistortionType type;
  std::string_view isdKey;       ///< key under `optical_distortion` in an ALE ISD
  std::string_view displayName;  ///< as in error messages ("LRO LROC NAC")
  std::size_t minCoefficients;
  std::size_t maxCoefficients;   ///< not every count in between need be valid: see below
};

/// Every model, in DistortionType order.
std::span<const DistortionInfo> distortionCatalog();

const DistortionInfo& distortionInfo(DistortionType type);

/// The model whose ISD key is `isdKey` (exact, lower case as ALE writes it), if any.
std::optional<DistortionType> distortionTypeFromIsdKey(std::string_view isdKey);

/// Whether `type` takes `count` coefficients (LUNARORBITER takes 4 or 6, not 5).
bool distortionCoefficientCountValid(DistortionType type, std::size_t count);

}  // namespace swath
