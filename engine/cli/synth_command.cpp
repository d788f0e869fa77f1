// swath synth: the synthetic scene (ISDs, DEM, shaded relief, images) written into a folder,
// and a summary of what was made.
#include "commands.h"
#include "raster_options.h"

#include <swath/error.h>
#include <swath/synthetic/synthetic_scene.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace swath::cli {
namespace {

namespace fs = std::filesystem;

struct SynthArgs {
  std::string outdir;
  SyntheticSceneOptions scene;
  RasterCommandOptions raster;
};

std::string describeBytes(const fs::path& path) {
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  if (ec) return "?";
  char text[32];
  if (bytes >= 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  } else {
    std::snprintf(text, sizeof text, "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  }
  return text;
}

void printFootprint(const char* name, const SceneFootprint& f) {
  std::fprintf(stderr,
               "  %-19s centre %.5f E %.5f N at %.0f m, GSD %.2f m, footprint %.1f x %.1f km\n",
               name, f.centreLongitudeDeg, f.centreLatitudeDeg, f.centreHeightM, f.gsdM,
               (f.maxX - f.minX) / 1000.0, (f.maxY - f.minY) / 1000.0);
  if (f.pixelsWithoutGround > 0) {
    std::fprintf(stderr, "  %-19s %zu pixels see no DEM (NaN)\n", "", f.pixelsWithoutGround);
  }
}

void runSynth(const SynthArgs& a) {
  // An impossible folder is refused before the work, not after it (writeSyntheticScene checks
  // again, and also what cannot be seen beforehand).
  std::error_code ec;
  if (fs::exists(a.outdir, ec) && !fs::is_directory(a.outdir, ec)) {
    throw Error(Error::FILE_WRITE, a.outdir + ": exists and is not a folder", "swath synth");
  }
  std::vector<CommandFile> outputs{a.raster.previewFile()};
  for (const fs::path& path : syntheticScenePaths(a.outdir).all()) outputs.push_back({"OUTDIR's", path});
  refuseOutputsThatAreInputs({}, outputs);
  Executor executor = a.raster.executor();
  const Progress progress = a.raster.progress();
  const auto t0 = std::chrono::steady_clock::now();
  const SyntheticScene scene = makeSyntheticScene(a.scene, executor, progress.scaled(0.0, 0.9));
  writeSyntheticScene(a.outdir, scene, a.raster.creationOptions, progress.scaled(0.9, 1.0));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const SyntheticScenePaths paths = syntheticScenePaths(a.outdir);
  a.raster.writePreviewIfAsked(paths.lineScanImage.string(), PreviewStyle::grey);
  if (a.raster.quiet) return;
  // The summary, on stderr as every raster command's.
  const SceneFacts& f = scene.facts;
  const int n = a.scene.size;
  float lowest = scene.dem.heightsM.empty() ? 0.0f : scene.dem.heightsM.front();
  float highest = lowest;
  for (float h : scene.dem.heightsM) {
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
  }
  std::fprintf(stderr, "swath synth: %s (seed %llu, %d x %d, %d threads, %.1f s)\n",
               a.outdir.c_str(), static_cast<unsigned long long>(a.scene.seed), n, n,
               executor.threads(), seconds);
  const auto file = [](const fs::path& path, const std::string& what) {
    std::fprintf(stderr, "  %-19s %-9s %s\n", path.filename().c_str(), describeBytes(path).c_str(),
                 what.c_str());
  };
  char text[256];
  std::snprintf(text, sizeof text,
                "line-scan ISD, %d x %d, focal length %.1f mm, line time %.3f ms", n, n,
                f.lineScanFocalLengthMm, 1000.0 * f.lineTimeS);
  file(paths.lineScanIsd, text);
  std::snprintf(text, sizeof text, "frame ISD, %d x %d, focal length %.1f mm, exposed %.1f s later",
                n, n, f.frameFocalLengthMm, f.frameTimeS - f.lineScanCentreTimeS);
  file(paths.frameIsd, text);
  std::snprintf(text, sizeof text, "DEM, %d x %d of %.2f m, %s, heights %.0f to %.0f m",
                scene.dem.grid.width, scene.dem.grid.height, f.demPixelM,
                scene.dem.grid.srs.name.c_str(), lowest, highest);
  file(paths.dem, text);
  std::snprintf(text, sizeof text, "shaded relief, sun at azimuth %.1f, elevation %.1f deg",
                a.scene.sun.azimuthDeg, a.scene.sun.elevationDeg);
  file(paths.shadedRelief, text);
  std::snprintf(text, sizeof text, "line-scan image, Float32 %d x %d", n, n);
  file(paths.lineScanImage, text);
  std::snprintf(text, sizeof text, "frame image, Float32 %d x %d", n, n);
  file(paths.frameImage, text);
  std::fprintf(stderr,
               "  %-19s circular, %.0f km up, %.1f m/s, period %.0f min, inclination %.1f deg\n",
               "orbit", f.altitudeM / 1000.0, f.orbitalSpeedMPerS, f.orbitalPeriodS / 60.0,
               f.inclinationDeg);
  printFootprint("line scanner", f.lineScan);
  printFootprint("frame camera", f.frame);
}

}  // namespace

void addSynthCommand(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synth",
      "A synthetic scene that swath makes itself: a DEM of a Mars-sized body (equirectangular "
      "IAU_2015:49910, craters and rough terrain) with its shaded relief, and a line scanner and "
      "a frame camera on a circular orbit 300 km up that image it, each with an ISD as ALE "
      "writes it (line-scan: USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL, frame: "
      "USGS_ASTRO_FRAME_SENSOR_MODEL) and the image it takes of the shaded relief. Writes "
      "OUTDIR/linescan.json, frame.json, dem.tif, shaded_relief.tif, linescan_image.tif and "
      "frame_image.tif (created whole or not at all); the same options give the same files "
      "whatever the thread count.\n"
      "Example: swath synth scene --size 512 && swath camtest scene/linescan.json");
  cmd->add_option("OUTDIR", a->outdir, "Folder to write the scene into (created if missing)")
      ->required();
  cmd->add_option("--seed", a->scene.seed, "Seed of the DEM's relief (default 1)");
  cmd->add_option("--size", a->scene.size,
                  "Image lines = samples, and DEM width = height (default 1024)")
      ->check(CLI::Range(16, 16384));
  cmd->add_option("--lon", a->scene.centreLongitudeDeg,
                  "Longitude of the DEM centre, degrees east (default 137.4, Gale crater)");
  cmd->add_option("--lat", a->scene.centreLatitudeDeg,
                  "Latitude of the DEM centre, degrees, within +-30 (default -4.6)")
      ->check(CLI::Range(-30.0, 30.0));
  cmd->add_option("--sun-azimuth", a->scene.sun.azimuthDeg,
                  "Sun azimuth, degrees clockwise from north (default 315)");
  cmd->add_option("--sun-elevation", a->scene.sun.elevationDeg,
                  "Sun elevation above the horizon, degrees (default 45)")
      ->check(CLI::Range(0.1, 90.0));
  addRasterOptions(cmd, a->raster);
  cmd->callback([a] { runSynth(*a); });
}

}  // namespace swath::cli
