// swath ortho-grid: GDAL geolocation arrays of an image (where every step-th pixel sees the
// DEM or the ellipsoid), and the VRT that lets gdalwarp -geoloc orthorectify the image.
#include "commands.h"
#include "error_threshold.h"
#include "raster_options.h"
#include "number_checks.h"

#include <swath/error_text.h>
#include <swath/pipelines/geolocation_grid.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace swath::cli {
namespace {

struct OrthoGridArgs {
  std::string isd;
  std::string out;
  std::string dem;
  double height = 0.0;
  int step = 1;
  std::string image;
  std::string vrt;
  double errorThreshold = 0.0;
  RasterCommandOptions raster;
  PartOptions parts;
};

void run(const OrthoGridArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const OutputPart part = a.parts.part();
  std::vector<CommandFile> outputs{{"OUT", a.out}, a.raster.previewFile()};
  if (!a.image.empty()) {
    outputs.push_back({"VRT", a.vrt.empty() ? std::filesystem::path(a.out).replace_extension(".vrt")
                                            : std::filesystem::path(a.vrt)});
  }
  refuseOutputsThatAreInputs({{"ISD", a.isd}, {"--dem", a.dem, true}, {"--image", a.image, true}},
                             outputs);
  const SensorModel model = SensorModel::fromIsdFile(a.isd);
  if (!a.dem.empty()) refuseDemOfAnotherBody(a.dem, model);
  GeolocationGridOptions options;
  options.step = a.step;
  if (!a.dem.empty()) options.dem = a.dem;
  options.heightM = a.height;
  if (!a.image.empty()) options.image = a.image;
  options.vrtPath = a.vrt;
  options.creationOptions = a.raster.creationOptions;
  options.part = part;
  options.skipExisting = a.parts.skipExisting;
  options.errorThresholdPx = a.errorThreshold;
  Executor executor = a.raster.executor();
  const Progress progress = a.raster.progress();
  const GeolocationGridResult r = writeGeolocationGrid(model, a.out, options, executor, progress);
  for (const std::string& w : r.warnings) std::cerr << "swath: warning: " << escapedControls(w) << "\n";
  if (r.skipped) {
    saySkipped("ortho-grid", a.out, part, r.existing);
    return;
  }
  if (!a.dem.empty() && r.points.count(PointStatus::ok) == 0 && part.whole()) {
    std::cerr << "swath: warning: no ray of the image meets " << a.dem
              << ": does the DEM cover the image's footprint?\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!a.raster.quiet) {
    const std::string mode =
        errorModeText(r.errorThresholdPx, r.interpolated, r.largestCheckedErrorPx);
    char search[96] = "";
    if (r.search.rays > 0) {
      std::snprintf(search, sizeof search, "; %.1f DEM samples a ray, %.0f%% of rays warm-started",
                    static_cast<double>(r.search.evaluations) / static_cast<double>(r.search.rays),
                    100.0 * static_cast<double>(r.search.warmStarted) /
                        static_cast<double>(r.search.rays));
    }
    std::fprintf(stderr,
                 "ortho-grid: %d x %d points (every %d pixels), %zu on the %s, %zu without%s; "
                 "%s; %.2f s; wrote %s%s%s%s\n",
                 r.columns, r.partRows.rows, a.step, r.points.count(PointStatus::ok),
                 a.dem.empty() ? "ellipsoid" : "DEM", r.points.failures(), search, mode.c_str(),
                 seconds, a.out.c_str(),
                 r.vrt.empty() ? "" : " and ", r.vrt.c_str(), partNote(part, r.partRows).c_str());
  }
  a.raster.writePreviewIfAsked(a.out, PreviewStyle::falseColour);
}

}  // namespace

void addOrthoGridCommand(CLI::App& app) {
  auto a = std::make_shared<OrthoGridArgs>();
  CLI::App* cmd = app.add_subcommand(
      "ortho-grid",
      "Geolocation arrays of an image: for every N-th pixel the longitude, latitude and height "
      "where its ray meets the DEM (first crossing) or the ellipsoid at a height, as a GeoTIFF "
      "of bands longitude,latitude,height; with --image, a VRT of the image carrying the "
      "GEOLOCATION metadata for gdalwarp -geoloc.\n"
      "Example: swath ortho-grid ctx.json grid.tif --dem dem.tif --image ctx.tif --step 4 && "
      "gdalwarp -geoloc grid.vrt ortho.tif");
  cmd->add_option("ISD", a->isd, "The ISD of the image (JSON or MessagePack)")->required();
  cmd->add_option("OUT", a->out, "Output GeoTIFF of the geolocation arrays")->required();
  auto* dem = cmd->add_option("--dem", a->dem, "DEM GeoTIFF (any SRS of the body) the rays meet");
  cmd->add_option("--height", a->height,
                  "Without --dem: height above the ISD's ellipsoid, metres (default 0)")
      ->excludes(dem);
  cmd->add_option("--step", a->step, "Sample every N-th pixel in both directions (default 1)")
      ->check(positiveNumber());
  cmd->add_option("--image", a->image,
                  "The image (same size as the ISD's): also write a VRT of it with the arrays");
  cmd->add_option("--vrt", a->vrt, "Where the VRT goes (default: OUT with extension .vrt)");
  addErrorThresholdOption(cmd, a->errorThreshold);
  addRasterOptions(cmd, a->raster);
  addPartOptions(cmd, a->parts);
  cmd->callback([a] { run(*a); });
}

}  // namespace swath::cli
