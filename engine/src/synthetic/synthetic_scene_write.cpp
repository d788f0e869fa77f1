// The synthetic scene's files: all six written under temporary names, then all renamed, so that
// a failure leaves none of them under its final name.

#include <swath/error.h>
#include <swath/output_file.h>
#include <swath/raster.h>

#include <algorithm>
#include <fstream>
#include <memory>

#include "synthetic_scene_parts.h"

namespace swath {
namespace {

namespace fs = std::filesystem;
constexpr const char* kFunction = "swath::writeSyntheticScene";

[[noreturn]] void fail(const std::string& message) {
  throw Error(Error::FILE_WRITE, message, kFunction);
}

/// A text file written under a temporary name beside its final path (temporaryPathFor),
/// moved into place by commit(), removed otherwise: writeTextFile in two steps, so that
/// several files can be renamed together.
class TemporaryTextFile {
 public:
  TemporaryTextFile(fs::path finalPath, const std::string& text)
      : finalPath_(std::move(finalPath)), temporaryPath_(temporaryPathFor(finalPath_)) {
    std::ofstream out(temporaryPath_, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      discardTemporary(temporaryPath_);
      fail("cannot write " + finalPath_.string());
    }
  }
  ~TemporaryTextFile() {
    if (!committed_) discardTemporary(temporaryPath_);
  }
  TemporaryTextFile(const TemporaryTextFile&) = delete;
  TemporaryTextFile& operator=(const TemporaryTextFile&) = delete;

  void commit() {
    committed_ = true;  // moveIntoPlace removes the temporary file itself when it fails
    moveIntoPlace(temporaryPath_, finalPath_);
  }

 private:
  fs::path finalPath_;
  fs::path temporaryPath_;
  bool committed_ = false;
};

/// One Float32 band written whole, by rows of blocks, not yet committed.
std::unique_ptr<RasterWriter> writeBand(const fs::path& path, RasterSpec spec,
                                        std::span<const float> values, ProgressCounter& progress) {
  auto writer = std::make_unique<RasterWriter>(path, std::move(spec));
  const int width = writer->width();
  const int height = writer->height();
  const int rows = std::max(1, writer->blockSize().height);
  for (int y0 = 0; y0 < height; y0 += rows) {
    const RasterWindow window{0, y0, width, std::min(rows, height - y0)};
    writer->write(1, window,
                  values.subspan(static_cast<std::size_t>(y0) * static_cast<std::size_t>(width),
                                 window.pixelCount()));
    if (!progress.add(static_cast<std::size_t>(window.height))) {
      fail("writing " + path.string() + " was cancelled");
    }
  }
  return writer;
}

/// An image in the camera's own pixels: no SRS and no geotransform.
RasterSpec imageSpec(const nlohmann::json& isd, const std::vector<std::string>& creationOptions) {
  RasterSpec spec;
  spec.width = isd.at("image_samples").get<int>();
  spec.height = isd.at("image_lines").get<int>();
  spec.geoTransform = std::nullopt;
  spec.bandDescriptions = {"radiance"};
  spec.type = BandType::float32;
  spec.creationOptions = creationOptions;
  return spec;
}

/// Makes `outdir` when missing; true when this call made it (then a failure removes it).
bool prepareFolder(const fs::path& outdir) {
  std::error_code ec;
  const fs::file_status st = fs::status(outdir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) fail(outdir.string() + ": exists and is not a folder");
    return false;
  }
  const bool made = fs::create_directories(outdir, ec);
  if (ec) fail("cannot create the folder " + outdir.string() + ": " + ec.message());
  return made;
}

}  // namespace

SyntheticScenePaths syntheticScenePaths(const fs::path& outdir) {
  return {outdir / "linescan.json",     outdir / "frame.json",         outdir / "dem.tif",
          outdir / "shaded_relief.tif", outdir / "linescan_image.tif", outdir / "frame_image.tif"};
}

void writeSyntheticScene(const fs::path& outdir, const SyntheticScene& scene,
                         const std::vector<std::string>& creationOptions,
                         const Progress& progress) {
  const bool madeFolder = prepareFolder(outdir);
  const SyntheticScenePaths paths = syntheticScenePaths(outdir);
  std::vector<fs::path> renamed;
  try {
    TemporaryTextFile lineScanIsd(paths.lineScanIsd, scene.lineScanIsd.dump(2) + "\n");
    TemporaryTextFile frameIsd(paths.frameIsd, scene.frameIsd.dump(2) + "\n");
    const DemGrid& grid = scene.dem.grid;
    const RasterSpec lineScanSpec = imageSpec(scene.lineScanIsd, creationOptions);
    const RasterSpec frameSpec = imageSpec(scene.frameIsd, creationOptions);
    if (scene.lineScanImage.size() !=
            lineScanSpec.width * static_cast<std::size_t>(lineScanSpec.height) ||
        scene.frameImage.size() != frameSpec.width * static_cast<std::size_t>(frameSpec.height)) {
      throw Error(Error::INVALID_USE, "the scene's images are not the size its ISDs give",
                  kFunction);
    }
    ProgressCounter counter(
        progress,
        static_cast<std::size_t>(2 * grid.height + lineScanSpec.height + frameSpec.height),
        "writing the synthetic scene");
    const auto dem = writeBand(paths.dem, gridBandSpec(grid, "height", creationOptions),
                               scene.dem.heightsM, counter);
    const auto shade =
        writeBand(paths.shadedRelief, gridBandSpec(grid, "shaded relief", creationOptions),
                  scene.shadedRelief, counter);
    const auto lineScanImage =
        writeBand(paths.lineScanImage, lineScanSpec, scene.lineScanImage, counter);
    const auto frameImage = writeBand(paths.frameImage, frameSpec, scene.frameImage, counter);
    for (RasterWriter* writer : {dem.get(), shade.get(), lineScanImage.get(), frameImage.get()}) {
      writer->commit();
      renamed.push_back(writer->finalPath());
    }
    lineScanIsd.commit();
    renamed.push_back(paths.lineScanIsd);
    frameIsd.commit();
    counter.finish();
  } catch (...) {
    // A rename that failed after others succeeded: take those back too, so that the scene is
    // there whole or not at all.
    for (const fs::path& path : renamed) withdrawOutput(path);
    if (madeFolder) {
      std::error_code ec;
      fs::remove(outdir, ec);  // only when empty: every temporary file is gone by now
    }
    throw;
  }
}

}  // namespace swath
