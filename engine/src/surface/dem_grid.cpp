#include <swath/surface/dem_grid.h>

#include <swath/error.h>

#include <algorithm>
#include <string>

namespace swath {

RasterSpec gridBandSpec(const DemGrid& grid, const std::string& description,
                        const std::vector<std::string>& creationOptions) {
  RasterSpec spec;
  spec.width = grid.width;
  spec.height = grid.height;
  spec.geoTransform = grid.geoTransform;
  spec.srs = grid.srs;
  spec.bandDescriptions = {description};
  spec.type = BandType::float32;
  spec.creationOptions = creationOptions;
  return spec;
}

void writeGridBand(const std::filesystem::path& path, const DemGrid& grid,
                   std::span<const float> values, const std::string& description,
                   const std::vector<std::string>& creationOptions, const Progress& progress) {
  if (values.size() != grid.pixelCount()) {
    throw Error(Error::INVALID_USE,
                "cannot write " + path.string() + ": " + std::to_string(values.size()) +
                    " values for a grid of " + std::to_string(grid.pixelCount()) + " pixels",
                "writeGridBand");
  }
  RasterWriter writer(path, gridBandSpec(grid, description, creationOptions));
  // Whole rows of blocks: contiguous in `values`, one RasterIO each.
  const int rows = std::max(1, writer.blockSize().height);
  ProgressCounter counter(progress, static_cast<std::size_t>(grid.height));
  for (int y0 = 0; y0 < grid.height; y0 += rows) {
    const RasterWindow window{0, y0, grid.width, std::min(rows, grid.height - y0)};
    writer.write(1, window,
                 values.subspan(static_cast<std::size_t>(y0) * grid.width, window.pixelCount()));
    if (!counter.add(static_cast<std::size_t>(window.height))) {
      throw Error(Error::FILE_WRITE, "writing " + path.string() + " was cancelled",
                  "writeGridBand");
    }
  }
  writer.commit();
  counter.finish();
}

}  // namespace swath
