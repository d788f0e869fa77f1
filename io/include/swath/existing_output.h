#pragma once
/// Whether a raster output is already there, complete (`--skip-existing`). swath's outputs
/// appear under their final name only by an atomic rename once complete (RasterWriter), so a
/// file under that name is a finished run's; it is opened all the same, to catch a file that is
/// not one (another program's, a different job's, a truncated copy).

#include <swath/raster.h>

#include <filesystem>
#include <string>

namespace swath {

enum class ExistingOutputState {
  absent,      ///< no file under the name
  complete,    ///< a GeoTIFF with the expected size, bands, type and georeferencing
  unreadable,  ///< something GDAL cannot open as a raster (to be computed again)
  different,   ///< a raster, but not the expected one
};

struct ExistingOutput {
  ExistingOutputState state = ExistingOutputState::absent;
  /// What was found: "512 x 256, 2 bands of Float64", or why it does not match / open.
  std::string description;
};

/// Compares the file at `path` with what a RasterWriter of `expected` would write: the GTiff
/// driver, width, height, band count, band type, and the geotransform when `expected` has one.
ExistingOutput inspectExistingOutput(const std::filesystem::path& path, const RasterSpec& expected);

}  // namespace swath
