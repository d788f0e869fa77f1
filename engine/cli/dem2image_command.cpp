// swath dem2image: the DEM-to-image lookup table, for every DEM pixel the image line and sample
// that see it.
#include "commands.h"
#include "error_threshold.h"
#include "raster_options.h"

#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/pipelines/dem_to_image.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace swath::cli {
namespace {

struct Dem2imageArgs {
  std::string isd;
  std::string dem;
  std::string out;
  std::string type = "Float64";
  double nodata = std::nan("");
  double errorThreshold = 0.0;
  RasterCommandOptions raster;
  PartOptions parts;
};

void run(const Dem2imageArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const OutputPart part = a.parts.part();
  refuseOutputsThatAreInputs({{"ISD", a.isd}, {"DEM", a.dem, true}},
                             {{"OUT", a.out}, a.raster.previewFile()});
  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  refuseDemOfAnotherBody(a.dem, model);
  DemToImageOptions options;
  options.type = a.type == "Float32" ? BandType::float32 : BandType::float64;
  options.nodata = a.nodata;
  options.creationOptions = a.raster.creationOptions;
  options.isdName = std::filesystem::path(a.isd).filename().string();
  options.errorThresholdPx = a.errorThreshold;
  options.part = part;
  options.skipExisting = a.parts.skipExisting;
  Executor executor = a.raster.executor();
  const Progress progress = a.raster.progress();
  const DemToImageSummary s = demToImage(model, a.dem, a.out, options, executor, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Warnings are printed even under --quiet: they change what the numbers mean.
  for (const std::string& w : s.warnings) std::cerr << "swath: warning: " << escapedControls(w) << "\n";
  if (s.skipped) {
    saySkipped("dem2image", a.out, part, s.existing);
    return;
  }
  // A part off the footprint is normal; the whole run's parts together say what one run does.
  if (s.valid == 0 && part.whole()) {
    std::cerr << "swath: warning: the image sees none of " << a.dem
              << "'s pixels: does the DEM cover the image's footprint?\n";
  }
  if (!a.raster.quiet) {
    const std::string mode =
        errorModeText(s.errorThresholdPx, s.interpolated, s.largestCheckedErrorPx);
    std::fprintf(stderr,
                 "dem2image: %zu pixels, %zu valid; nodata: %zu DEM nodata, %zu outside the "
                 "image (%zu in blocks it does not see, not solved), %zu without a pixel from "
                 "the model; %s; %.2f s, %.1f Mpx/s on %d thread%s; wrote %s%s\n",
                 s.pixels, s.valid, s.demNodata, s.outsideImage, s.outsideSkipped, s.modelFailed,
                 mode.c_str(), seconds,
                 seconds > 0.0 ? 1e-6 * static_cast<double>(s.pixels) / seconds : 0.0,
                 executor.threads(), executor.threads() == 1 ? "" : "s", a.out.c_str(),
                 partNote(part, s.rows).c_str());
  }
  a.raster.writePreviewIfAsked(a.out, PreviewStyle::falseColour);
}

}  // namespace

void addDem2imageCommand(CLI::App& app) {
  auto a = std::make_shared<Dem2imageArgs>();
  CLI::App* cmd = app.add_subcommand(
      "dem2image",
      "The DEM-to-image lookup table: for the centre of every DEM pixel, the image line and "
      "sample that see it, as a GeoTIFF on the DEM's grid (same size, geotransform, SRS) with "
      "bands 'line' and 'sample'. Image coordinates are CSM's (GDAL's pixel/line convention): "
      "(0, 0) is the top-left corner of the first image pixel, (0.5, 0.5) its centre. Nodata "
      "(NaN unless --nodata) where no image pixel sees the point: DEM nodata, outside the "
      "image, or no pixel from the sensor model. DEM heights are above the DEM's own "
      "ellipsoid or sphere (any geographic or projected SRS of the body); a warning says when "
      "its radii are not the ISD's.\n"
      "Example: swath dem2image ctx.json dem.tif lut.tif --preview lut.png");
  cmd->add_option("ISD", a->isd, "The ISD of the image (JSON or MessagePack)")->required();
  cmd->add_option("DEM", a->dem, "The DEM: a GDAL raster with an SRS, heights in band 1")
      ->required();
  cmd->add_option("OUT", a->out, "Output GeoTIFF (written under a temporary name, then renamed)")
      ->required();
  cmd->add_option("--type", a->type, "Band type of the output (default Float64)")
      ->check(CLI::IsMember({"Float64", "Float32"}));
  cmd->add_option("--nodata", a->nodata, "Value where no pixel sees the point (default NaN)");
  addErrorThresholdOption(cmd, a->errorThreshold);
  addRasterOptions(cmd, a->raster);
  addPartOptions(cmd, a->parts);
  cmd->callback([a] { run(*a); });
}

}  // namespace swath::cli
