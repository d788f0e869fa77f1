// swath ortho: the orthoimage, every output map pixel's ground point through the DEM to the
// image, resampled (engine/include/swath/pipelines/orthoimage.h has the rules).
#include "commands.h"
#include "error_threshold.h"
#include "raster_options.h"
#include "number_checks.h"

#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/pipelines/orthoimage.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace swath::cli {
namespace {

struct OrthoArgs {
  std::string isd;
  std::string image;
  std::string dem;
  std::string out;
  std::optional<double> resolution;
  std::string targetSrs;
  std::string method = "bilinear";
  std::optional<double> nodata;
  double errorThreshold = 0.0;
  RasterCommandOptions raster;
  PartOptions parts;
};

void run(const OrthoArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const OutputPart part = a.parts.part();
  refuseOutputsThatAreInputs({{"ISD", a.isd}, {"IMAGE", a.image, true}, {"DEM", a.dem, true}},
                             {{"OUT", a.out}, a.raster.previewFile()});
  OrthoOptions options;
  if (!a.targetSrs.empty()) {
    try {
      options.grid.targetSrs = Srs::fromUserInput(a.targetSrs);
    } catch (const Error& e) {
      throw Error(Error::INVALID_USE, "--t_srs: " + e.getMessage(), "ortho");
    }
  }
  options.grid.resolution = a.resolution;
  options.method = *resampleMethodFromName(a.method);  // CLI11 checked the name
  options.nodata = a.nodata;
  options.creationOptions = a.raster.creationOptions;
  options.modelLabel = a.isd;
  options.errorThresholdPx = a.errorThreshold;
  options.part = part;
  options.skipExisting = a.parts.skipExisting;

  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  refuseDemOfAnotherBody(a.dem, model);
  const Progress progress = a.raster.progress();
  Executor executor = a.raster.executor();  // sets the block cache before any raster is read
  // ortho reads heights and needs no bounds on them: the DEM is decoded once, by tiles.
  const DemSurface dem =
      DemSurface::fromFile(a.dem, progress.scaled(0.0, 0.1), DemOpening::heightsOnly);
  OrthoSummary r;
  try {
    r = writeOrthoimage(model, a.image, dem, a.out, options, executor, progress.scaled(0.1, 1.0));
  } catch (const Error& e) {
    // orthoGrid's errors are about --t_srs or --tr: say so.
    if (e.getFunction() != "orthoGrid") throw;
    throw Error(e.getError(), (a.targetSrs.empty() ? "--tr: " : "--t_srs: ") + e.getMessage(),
                "ortho");
  }
  for (const std::string& w : r.warnings) std::cerr << "swath: warning: " << escapedControls(w) << "\n";
  if (r.skipped) {
    saySkipped("ortho", a.out, part, r.existing);
    return;
  }
  if (r.pixels > 0 && r.valid == 0 && part.whole()) {
    std::cerr << "swath: warning: no pixel of " << a.out << " sees the image: does " << a.dem
              << " cover the image's footprint?\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.raster.quiet) {
    std::fprintf(stderr,
                 "ortho: %d x %d pixels, %zu valid (%.1f %%), %s, %s, %d thread%s, %.2f s, "
                 "%.2f Mpx/s; wrote %s%s\n",
                 r.grid.width, r.rows.rows, r.valid,
                 r.pixels ? 100.0 * static_cast<double>(r.valid) / static_cast<double>(r.pixels) : 0.0,
                 resampleMethodName(options.method),
                 errorModeText(r.errorThresholdPx, r.interpolated, r.largestCheckedErrorPx).c_str(),
                 executor.threads(),
                 executor.threads() == 1 ? "" : "s", seconds,
                 static_cast<double>(r.pixels) / seconds * 1e-6, a.out.c_str(),
                 partNote(part, r.rows).c_str());
  }
  a.raster.writePreviewIfAsked(a.out, PreviewStyle::grey);
}

}  // namespace

void addOrthoCommand(CLI::App& app) {
  auto a = std::make_shared<OrthoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ortho",
      "The orthoimage: for the centre of every output map pixel, the DEM's height there, the "
      "image point that sees that ground point, and the image resampled at it (Float32 "
      "GeoTIFF, nodata where the DEM has no height, the point is outside the image or the "
      "image has no value).\n"
      "Output grid: the DEM's (size, geotransform, SRS) by default. With --t_srs and/or --tr: "
      "the bounding box of the DEM's extent in the target SRS (the DEM's when no --t_srs), "
      "square pixels of --tr target units (default: the DEM's pixel carried over, the side of "
      "the square of the same area at the DEM's centre), snapped outwards to whole multiples "
      "of the pixel size, north up.\n"
      "Example: swath ortho ctx.json ctx.tif dem.tif ortho.tif -r cubic --preview ortho.png");
  cmd->add_option("ISD", a->isd, "The ISD of the image (JSON or MessagePack)")->required();
  cmd->add_option("IMAGE", a->image,
                  "The image (band 1, any type, read as Float32; its nodata honoured); "
                  "its size must be the ISD's lines x samples")
      ->required();
  cmd->add_option("DEM", a->dem,
                  "DEM GeoTIFF with an SRS of the ISD's body (heights above its own ellipsoid "
                  "or sphere, metres)")
      ->required();
  cmd->add_option("OUT", a->out, "Output GeoTIFF (written under a temporary name, then renamed)")
      ->required();
  cmd->add_option("--tr", a->resolution,
                  "Output pixel size in target SRS units (metres, or degrees for a geographic "
                  "SRS)")
      ->check(positiveNumber());
  cmd->add_option("--t_srs", a->targetSrs,
                  "Output SRS of the DEM's body: an authority code (IAU_2015:49900), a PROJ "
                  "string, WKT or PROJJSON (default: the DEM's)");
  cmd->add_option("-r", a->method,
                  "Resampling: near (or nearest, as GDAL's near), bilinear (default) or cubic "
                  "(Keys, as GDAL's)")
      ->check(CLI::IsMember({"near", "nearest", "bilinear", "cubic"}));
  cmd->add_option("--nodata", a->nodata, "Output nodata value (default NaN)");
  addErrorThresholdOption(cmd, a->errorThreshold);
  addRasterOptions(cmd, a->raster);
  addPartOptions(cmd, a->parts);
  cmd->callback([a] { run(*a); });
}

}  // namespace swath::cli
