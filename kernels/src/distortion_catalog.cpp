#include <swath/distortion_catalog.h>

#include <array>

namespace swath {
namespace {

constexpr std::array<DistortionInfo, 9> kCatalog{{
    {RADIAL, "radial", "radial", 1, 3},
    {TRANSVERSE, "transverse", "transverse", 20, 20},
    {KAGUYALISM, "kaguyalism", "Kaguya LISM", 10, 10},
    {DAWNFC, "dawnfc", "Dawn FC", 1, 1},
    {LROLROCNAC, "lrolrocnac", "LRO LROC NAC", 1, 1},
    {CAHVOR, "cahvor", "CAHVOR", 5, 6},
    {LUNARORBITER, "lunarorbiter", "Lunar Orbiter", 4, 6},
    {RADTAN, "radtan", "radtan", 5, 5},
    {KPLOSHADOWCAM, "kplo_shadowcam", "KPLO ShadowCam", 1, 1},
}};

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

}  // namespace swath
