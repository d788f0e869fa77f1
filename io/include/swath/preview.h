#pragma once
/// Quick-look PNG pictures of swath's outputs, for people who would rather look than read: the
/// raster read back at reduced resolution (longest side at most maxSide pixels), stretched to
/// 8 bits, nodata transparent. Written under a temporary name and renamed, like every output.

#include <filesystem>

namespace swath {

enum class PreviewStyle {
  /// Band 1 in grey, stretched between its 2nd and 98th percentiles (an orthoimage, a DEM).
  grey,
  /// A lookup table's two bands (line, sample) in false colour: red rises with band 1, green
  /// with band 2, each stretched over its own range; blue marks valid pixels dimly.
  falseColour,
};

/// Writes the preview of `raster` to `png`. Throws swath::Error naming the file that cannot be
/// read (FILE_READ) or written (FILE_WRITE).
void writePreview(const std::filesystem::path& raster, const std::filesystem::path& png,
                  PreviewStyle style, int maxSide = 1024);

}  // namespace swath
