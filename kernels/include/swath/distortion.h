#pragma once
/// Optical distortion: the seed-compatible face of the nine models.

namespace swath {

/// The reference implementation's distortion models, in its order (RADIAL = 0). ALE's ISDs
/// number them differently; getDistortionModel(int) maps between the two.
enum DistortionType {
  RADIAL,
  TRANSVERSE,
  KAGUYALISM,
  DAWNFC,
  LROLROCNAC,
  CAHVOR,
  LUNARORBITER,
  RADTAN,
  KPLOSHADOWCAM
};

}  // namespace swath
