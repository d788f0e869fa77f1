#pragma once
/// `swath plan JOBS.csv`: a table of raster jobs (one a row) turned into the command lines that
/// run them, one line per job and part, for GNU parallel or a Slurm job array (line K + 1 is
/// array task K). Every row is checked before any line is given: the command, every input
/// (exists, a file, readable), the output's folder (exists, writable), every option's value,
/// no output twice; each problem is one message naming the file, line and column.
///
/// Columns (header row, any order, names case-insensitive; a blank field is "not given"):
///   command          dem2image | ortho-grid | ortho                      (required)
///   isd              the image's ISD                                      (required)
///   dem              the DEM (dem2image and ortho; ortho-grid: optional, else `height`)
///   image            the image (ortho; ortho-grid: optional, for its gdalwarp VRT, not with
///                    tiles above 1; not used by dem2image)
///   out              the output GeoTIFF                                   (required)
///   tiles            N parts of the output grid (--tile I/N), default 1
///   threads          --threads (default: none, so the runner's: SLURM_CPUS_PER_TASK in the
///                    Slurm script, every core otherwise)
///   error_threshold  --error-threshold (dem2image, ortho)
///   type             --type Float64|Float32 (dem2image)
///   nodata           --nodata (dem2image, ortho)
///   step, height     --step, --height (ortho-grid)
///   tr, t_srs, resampling   --tr, --t_srs, -r (ortho)
///   co               creation options KEY=VALUE separated by spaces (each becomes -co)
///   cache            --cache MB
/// Relative paths are relative to the CSV file's folder; the lines carry absolute paths, so
/// they run from any folder. With tiles N above 1, part I writes OUT's name with
/// ".part-I-of-N" before its extension (I and N zero-padded alike), and the job's mosaic is
/// OUT with extension ".vrt".

#include <filesystem>
#include <string>
#include <vector>

namespace swath {

struct JobPlanOptions {
  /// The program the lines run (absolute path of swath).
  std::string program = "swath";
  /// Add --skip-existing to every line, so that a resubmitted array redoes only what is missing.
  bool skipExisting = true;
};

struct JobPlan {
  std::vector<std::string> partLines;    ///< one per job and part
  std::vector<std::string> mosaicLines;  ///< one per job of several parts
  /// "JOBS.csv line 3, column dem: ..."; with any, both lists of lines are empty.
  std::vector<std::string> errors;
};

/// Reads and checks the table (rules above). Problems with the table's rows are in `errors`;
/// a file that cannot be read as a table throws swath::Error (FILE_READ).
JobPlan planJobs(const std::filesystem::path& csv, const JobPlanOptions& options);

/// `word` as one shell word: as is when it holds only safe characters, else in single quotes.
std::string shellQuoted(const std::string& word);

/// The output name of part `index` of `count` of `out` (out itself for a single part).
std::filesystem::path partOutputPath(const std::filesystem::path& out, int index, int count);

}  // namespace swath
