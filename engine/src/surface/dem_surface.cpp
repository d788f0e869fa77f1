#include <swath/surface/dem_surface.h>

#include <swath/error.h>
#include <swath/raster.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <string>
#include <unistd.h>

namespace swath {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool rotated(const GeoTransform& gt) { return gt.rowRotation != 0.0 || gt.columnRotation != 0.0; }

// Rows are read a band of rows at a time so that a progress bar can move on a large DEM.
constexpr int kRowsPerRead = 256;

// a + f (b - a), leaving out a term whose weight is zero: at a pixel centre the height is the
// pixel's own, even when its neighbour is nodata.
double lerp(double a, double b, double f) {
  if (f == 0.0) return a;
  if (f == 1.0) return b;
  return a + f * (b - a);
}

double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(pages) * static_cast<double>(pageSize);
}

std::string gibibytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return text;
}

}  // namespace

DemSurface DemSurface::fromFile(const std::filesystem::path& path, const Progress& progress) {
  constexpr const char* kFunction = "DemSurface::fromFile";
  RasterReader reader(path, SrsRequirement::required);
  const std::string name = path.string();
  if (!reader.hasGeoTransform()) {
    throw Error(Error::FILE_READ, "DEM " + name + " has no geotransform", kFunction);
  }
  if (rotated(reader.geoTransform())) {
    throw Error(Error::FILE_READ, "DEM " + name + " has a rotated geotransform, which swath does not support", kFunction);
  }
  const SrsKind kind = reader.srs().kind;
  if (kind != SrsKind::geographic && kind != SrsKind::projected) {
    throw Error(Error::FILE_READ,
                "DEM " + name + " has an SRS that is neither geographic nor projected (" +
                    reader.srs().name + ")",
                kFunction);
  }
  DemGrid grid{reader.width(), reader.height(), reader.geoTransform(), reader.srs()};
  // Held whole: a DEM larger than the machine's memory is refused, not swapped to death or
  // ended by the kernel's OOM killer.
  const double bytes = static_cast<double>(grid.pixelCount()) * sizeof(float);
  const double memory = physicalMemoryBytes();
  if (bytes > memory) {
    throw Error(Error::FILE_READ,
                "DEM " + name + " is " + std::to_string(grid.width) + " x " +
                    std::to_string(grid.height) + " pixels: holding it takes " +
                    gibibytes(bytes) + ", more than this machine's " + gibibytes(memory),
                kFunction);
  }
  std::vector<float> heights;
  try {
    heights.resize(grid.pixelCount());
  } catch (const std::bad_alloc&) {
    throw Error(Error::FILE_READ,
                "DEM " + name + ": not enough memory to hold its " + gibibytes(bytes), kFunction);
  }
  const std::optional<double> nodata = reader.nodata(1);
  for (int y0 = 0; y0 < grid.height; y0 += kRowsPerRead) {
    const int rows = std::min(kRowsPerRead, grid.height - y0);
    const RasterWindow window{0, y0, grid.width, rows};
    const auto offset = static_cast<std::size_t>(y0) * static_cast<std::size_t>(grid.width);
    reader.read(1, window, std::span<float>(heights).subspan(offset, window.pixelCount()));
    if (!progress(static_cast<double>(y0 + rows) / grid.height, "reading DEM")) {
      throw Error(Error::FILE_READ, "reading DEM " + name + " was cancelled", kFunction);
    }
  }
  if (nodata) {
    // GDAL compares a Float32 band's nodata after conversion to the band's type; so does this.
    const auto nodataValue = static_cast<float>(*nodata);
    for (float& h : heights) {
      if (h == nodataValue) h = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return DemSurface(std::move(grid), std::move(heights), path);
}

DemSurface::DemSurface(DemGrid grid, std::vector<float> heightsM, std::filesystem::path source)
    : grid_(std::move(grid)),
      heights_(std::move(heightsM)),
      source_(std::move(source)),
      minHeightM_(kNaN),
      maxHeightM_(kNaN) {
  constexpr const char* kFunction = "DemSurface::DemSurface";
  if (grid_.width < 1 || grid_.height < 1 || heights_.size() != grid_.pixelCount()) {
    throw Error(Error::INVALID_USE,
                "a DEM of " + std::to_string(grid_.width) + " x " + std::to_string(grid_.height) +
                    " pixels needs as many heights, not " + std::to_string(heights_.size()),
                kFunction);
  }
  if (rotated(grid_.geoTransform)) {
    throw Error(Error::INVALID_USE, "a DEM with a rotated geotransform is not supported", kFunction);
  }
  inverse_ = invertGeoTransform(grid_.geoTransform);
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  for (float& h : heights_) {
    if (!std::isfinite(h)) {
      h = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    lowest = std::min(lowest, static_cast<double>(h));
    highest = std::max(highest, static_cast<double>(h));
  }
  if (lowest <= highest) {
    minHeightM_ = lowest;
    maxHeightM_ = highest;
  }
}

double DemSurface::heightAt(double x, double y) const {
  double line = 0.0;
  double sample = 0.0;
  pixelFromMap(inverse_, x, y, line, sample);
  return heightAtPixel(line, sample);
}

double DemSurface::heightAtPixel(double line, double sample) const {
  // NaN input fails both comparisons and lands here too.
  if (!(line >= 0.0 && line <= grid_.height && sample >= 0.0 && sample <= grid_.width)) {
    return kNaN;
  }
  // Position among pixel centres, clamped to the outermost centres within the border half pixel.
  const double u = std::clamp(sample - 0.5, 0.0, static_cast<double>(grid_.width - 1));
  const double v = std::clamp(line - 0.5, 0.0, static_cast<double>(grid_.height - 1));
  const int i0 = std::min(static_cast<int>(u), std::max(grid_.width - 2, 0));
  const int j0 = std::min(static_cast<int>(v), std::max(grid_.height - 2, 0));
  const int i1 = std::min(i0 + 1, grid_.width - 1);
  const int j1 = std::min(j0 + 1, grid_.height - 1);
  const double fu = u - i0;
  const double fv = v - j0;
  const auto at = [&](int i, int j) {
    return static_cast<double>(
        heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid_.width) +
                 static_cast<std::size_t>(i)]);
  };
  const double top = lerp(at(i0, j0), at(i1, j0), fu);
  if (fv == 0.0) return top;
  return lerp(top, lerp(at(i0, j1), at(i1, j1), fu), fv);
}

}  // namespace swath
