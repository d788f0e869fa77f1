#pragma once
// The options every raster command shares (--threads, -co, --quiet, --preview), parsed the
// same way everywhere.

#include <swath/block_cache.h>
#include <swath/execution/executor.h>
#include <swath/execution/output_part.h>
#include <swath/input_output_check.h>
#include <swath/preview.h>
#include <swath/progress.h>
#include <swath/sensors/sensor_model.h>

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace swath::cli {

struct RasterCommandOptions {
  int threads = 0;
  std::vector<std::string> creationOptions;
  bool quiet = false;
  std::string previewPng;
  std::size_t cacheMegabytes = kDefaultBlockCacheMegabytes;

  /// The executor of --threads, with GDAL's block cache set to --cache first (the commands
  /// make it before they open any raster).
  Executor executor() const {
    setBlockCacheMegabytes(cacheMegabytes);
    return Executor({threads});
  }
  Progress progress() const { return Progress::commandLine(quiet); }
  /// The --preview file, for refuseOutputsThatAreInputs (an empty path when not asked).
  CommandFile previewFile() const { return {"--preview", previewPng}; }
  /// Writes the preview of `raster` when --preview was given, and says where unless quiet.
  void writePreviewIfAsked(const std::string& raster, PreviewStyle style) const;
};

/// Adds --threads, --co (GDAL's -co: see gdalStyleArguments), --quiet, --preview and --cache to
/// `cmd`.
/// --co values are checked to be KEY=VALUE.
void addRasterOptions(CLI::App* cmd, RasterCommandOptions& options);

/// --tile I/N and --skip-existing, of the commands whose output grid splits into parts
/// (dem2image, ortho-grid, ortho).
struct PartOptions {
  std::string tile;  ///< "I/N" as given; empty: the whole grid
  bool skipExisting = false;

  /// The part --tile names (the whole grid without it). Throws swath::Error naming --tile.
  OutputPart part() const;
};

void addPartOptions(CLI::App* cmd, PartOptions& options);

/// The line --skip-existing prints for an output it leaves alone (even under --quiet: it says
/// what the run did).
void saySkipped(const std::string& command, const std::string& out, const OutputPart& part,
                const std::string& found);

/// " (part I/N, rows A to B of H)" for the summary line of a part; "" for the whole grid.
std::string partNote(const OutputPart& part, const PartRows& rows);

/// Refuses a DEM whose SRS is of another body than the ISD's (an Earth WGS 84 DEM under a Mars
/// ISD): its equatorial radius more than 2 % from the model's, where the sphere and the
/// ellipsoid of one body differ by well under 1 %. A DEM without an SRS is left to the
/// pipeline to report. Throws swath::Error (INVALID_USE) naming the DEM and both radii.
void refuseDemOfAnotherBody(const std::string& demPath, const SensorModel& model);

/// The command line with GDAL's single-dash multi-letter options ("-co") spelt as CLI11 wants
/// them ("--co"): CLI11 accepts one-letter short options only.
std::vector<std::string> gdalStyleArguments(int argc, char** argv);

}  // namespace swath::cli
