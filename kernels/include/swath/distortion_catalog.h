#pragma once
/// What every distortion model is called and how many coefficients it takes: the facts that the
/// ISD reader, the dispatcher, the tests and the benchmarks share.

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
  std::size_t maxCoefficients;
};

/// Every model, in DistortionType order.
std::span<const DistortionInfo> distortionCatalog();

const DistortionInfo& distortionInfo(DistortionType type);

/// The model whose ISD key is `isdKey` (exact, lower case as ALE writes it), if any.
std::optional<DistortionType> distortionTypeFromIsdKey(std::string_view isdKey);

}  // namespace swath
