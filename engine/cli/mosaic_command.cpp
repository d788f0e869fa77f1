// swath mosaic: the parts of one raster job (--tile I/N) joined into one VRT by GDAL's own
// GDALBuildVRT, once they are checked to fit together (swath/part_mosaic.h).
#include "commands.h"

#include <swath/input_output_check.h>
#include <swath/part_mosaic.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace swath::cli {
namespace {

struct MosaicArgs {
  std::string out;
  std::vector<std::string> parts;
  bool quiet = false;
};

void run(const MosaicArgs& a) {
  std::vector<CommandFile> inputs;
  for (const std::string& p : a.parts) inputs.push_back({"PART", p, true});
  refuseOutputsThatAreInputs(inputs, {{"OUT", a.out}});
  std::vector<std::filesystem::path> parts(a.parts.begin(), a.parts.end());
  const PartMosaicSummary s = writePartMosaic(a.out, parts);
  if (!a.quiet) {
    std::fprintf(stderr, "mosaic: %d parts, %d x %d pixels, %d band%s; wrote %s\n", s.parts,
                 s.width, s.height, s.bands, s.bands == 1 ? "" : "s", a.out.c_str());
  }
}

}  // namespace

void addMosaicCommand(CLI::App& app) {
  auto a = std::make_shared<MosaicArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mosaic",
      "Join the parts of one raster job (dem2image, ortho-grid or ortho run with --tile I/N) "
      "into one VRT, by GDAL's GDALBuildVRT: the same file as gdalbuildvrt OUT.vrt PART..., "
      "after checking that the parts fit together (same width, bands, types, nodata, SRS and "
      "pixel size; rows stacked with no gap or overlap; every part of the split there). "
      "gdal_translate OUT.vrt OUT.tif makes one GeoTIFF of it.\n"
      "Example: swath mosaic lut.vrt lut.part-*-of-8.tif");
  cmd->add_option("OUT", a->out, "The VRT to write")->required();
  cmd->add_option("PART", a->parts, "The parts, in any order")->required();
  cmd->add_flag("-q,--quiet", a->quiet, "No summary on stderr");
  cmd->callback([a] { run(*a); });
}

}  // namespace swath::cli
