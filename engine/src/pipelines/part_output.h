#pragma once
// What the raster pipelines share to write one part of their output grid (--tile I/N,
// swath/execution/output_part.h) and to skip an output that is already complete
// (--skip-existing).

#include <swath/execution/output_part.h>
#include <swath/existing_output.h>
#include <swath/raster.h>

#include <filesystem>
#include <string>
#include <vector>

namespace swath::pipelines {

/// The metadata keys a part carries, read back by `swath mosaic`.
inline constexpr const char* kPartKey = "SWATH_PART";                  // "I/N"
inline constexpr const char* kPartFirstRowKey = "SWATH_PART_FIRST_ROW";  // of the whole grid
inline constexpr const char* kWholeHeightKey = "SWATH_WHOLE_HEIGHT";    // the whole's rows

/// `whole` cut to `rows`: the part's height, and the geotransform moved down to its first row.
/// A grid without georeferencing (the geolocation arrays) gets one in its own pixels,
/// x = column and y = -row, so that VRT mosaicking can place the part.
RasterSpec partSpec(const RasterSpec& whole, const PartRows& rows);

/// Writes the part's metadata (nothing for the whole grid).
void markPart(RasterWriter& writer, const OutputPart& part, const PartRows& rows);

/// What --skip-existing decided.
struct SkipDecision {
  bool skip = false;            ///< the output is there and complete: do nothing
  std::string description;      ///< what was found (for the user's line)
  std::vector<std::string> warnings;
};

/// With `skipExisting`, inspects `out` against `spec`: complete means skip; a file GDAL cannot
/// read is computed again (with a warning); a raster that is not this output is an error
/// (swath::Error, INVALID_USE, naming the file and what differs). Without it: never skips.
SkipDecision decideSkip(const std::filesystem::path& out, const RasterSpec& spec,
                        bool skipExisting);

}  // namespace swath::pipelines
