#include <swath/distortion_catalog.h>
#include <swath/distortion_models.h>

#include <array>

namespace swath {
namespace {

template <class... Models>
constexpr std::array<DistortionInfo, sizeof...(Models)> catalogOf(ModelList<Models...>) {
  return {{{Models::kType, Models::kIsdKey, Models::kDisplayName, Models::kMinCoefficients,
            Models::kMaxCoefficients}...}};
}

constexpr auto kCatalog = catalogOf(DistortionModels{});

template <class... Models>
bool countValid(ModelList<Models...>, DistortionType type, std::size_t count) {
  return ((type == Models::kType && Models::acceptsCount(count)) || ...);
}

}  // namespace

std::span<const DistortionInfo> distortionCatalog() { return kCatalog; }

const DistortionInfo& distortionInfo(DistortionType type) {
  return kCatalog[static_cast<std::size_t>(type)];
}

std::optional<DistortionType> distortionTypeFromIsdKey(std::string_view isdKey) {
  for (const auto& info : kCatalog) {
    if (info.isdKey == isdKey) return info.type;
  }
  return std::nullopt;
}

bool distortionCoefficientCountValid(DistortionType type, std::size_t count) {
  return countValid(DistortionModels{}, type, count);
}

}  // namespace swath
