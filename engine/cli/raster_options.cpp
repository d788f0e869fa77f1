#include "raster_options.h"

#include "number_checks.h"

#include <swath/error.h>
#include <swath/raster.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace swath::cli {

void RasterCommandOptions::writePreviewIfAsked(const std::string& raster, PreviewStyle style) const {
  if (previewPng.empty()) return;
  writePreview(raster, previewPng, style);
  if (!quiet) std::cerr << "preview: " << previewPng << "\n";
}

void addRasterOptions(CLI::App* cmd, RasterCommandOptions& options) {
  cmd->add_option("--threads", options.threads, "Worker threads (default 0: every core)")
      ->check(nonNegativeNumber());
  cmd->add_option("--co", options.creationOptions,
                  "GDAL GeoTIFF creation option KEY=VALUE (also spelt -co, as in GDAL), repeatable; over "
                  "the defaults "
                  "TILED=YES BIGTIFF=IF_SAFER and the lossless COMPRESS=ZSTD ZSTD_LEVEL=1 (with "
                  "PREDICTOR=3 for dem2image and ortho-grid; COMPRESS=DEFLATE for swath synth)")
      ->check([](const std::string& value) -> std::string {
        const auto equals = value.find('=');
        if (equals == std::string::npos || equals == 0) {
          return "creation option '" + value + "' is not KEY=VALUE";
        }
        return {};
      })
      ->allow_extra_args(false);
  cmd->add_flag("-q,--quiet", options.quiet, "No progress bar and no summary on stderr");
  cmd->add_option("--preview", options.previewPng,
                  "Also write a quick-look PNG of the output to this path");
  cmd->add_option("--cache", options.cacheMegabytes,
                  "GDAL's block cache in MB (default " +
                      std::to_string(kDefaultBlockCacheMegabytes) +
                      "): bounds the memory a run takes, whatever the raster's size")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30));
}

OutputPart PartOptions::part() const {
  return tile.empty() ? OutputPart{} : parseOutputPart(tile, "--tile");
}

void addPartOptions(CLI::App* cmd, PartOptions& options) {
  cmd->add_option("--tile", options.tile,
                  "Compute and write only part I of N of the output grid (0 <= I < N): whole "
                  "rows of output blocks, as even as they divide, georeferenced as that part of "
                  "the whole; `swath mosaic` (or gdalbuildvrt) joins the parts")
      ->type_name("I/N");
  cmd->add_flag("--skip-existing", options.skipExisting,
                "Do nothing when OUT already exists and is this output, complete (a resubmitted "
                "array redoes only what is missing); a different raster under OUT is an error");
}

void saySkipped(const std::string& command, const std::string& out, const OutputPart& part,
                const std::string& found) {
  std::cerr << "swath: " << command << ": skipped " << out
            << (part.whole() ? "" : " (part " + part.text() + ")")
            << ": it exists and is complete (" << found << ")\n";
}

std::string partNote(const OutputPart& part, const PartRows& rows) {
  if (part.whole()) return {};
  std::string note = " (part ";
  note += part.text();
  note += ", rows ";
  note += std::to_string(rows.firstRow);
  note += " to ";
  note += std::to_string(rows.firstRow + rows.rows - 1);
  note += " of ";
  note += std::to_string(rows.wholeRows);
  note += ")";
  return note;
}

void refuseDemOfAnotherBody(const std::string& demPath, const SensorModel& model) {
  constexpr double kOtherBody = 0.02;
  const RasterReader dem(demPath);
  if (!dem.hasSrs()) return;
  const Srs& srs = dem.srs();
  const double isdRadiusM = model.ellipsoid().semiMajorM;
  const double relative = std::abs(srs.semiMajorM - isdRadiusM) / isdRadiusM;
  if (!(relative <= kOtherBody)) {
    char line[400];
    std::snprintf(line, sizeof line,
                  "DEM %s is not of the ISD's body: its SRS '%s' has an equatorial radius of "
                  "%.0f m, the ISD's body %.0f m (%.0f %% apart)",
                  demPath.c_str(), srs.name.c_str(), srs.semiMajorM, isdRadiusM, 100.0 * relative);
    throw Error(Error::INVALID_USE, line, "refuseDemOfAnotherBody");
  }
}

std::vector<std::string> gdalStyleArguments(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-co" || arg.rfind("-co=", 0) == 0) {
      out.push_back("-" + arg);
    } else {
      out.push_back(arg);
    }
  }
  // CLI11 parses a vector of arguments from its back.
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace swath::cli
