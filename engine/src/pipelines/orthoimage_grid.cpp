// The orthoimage's output grid: the DEM's, or the DEM's extent in another SRS of the same body
// at a given or carried-over resolution, snapped to whole pixels (orthoimage.h states the rule).
#include <swath/pipelines/orthoimage.h>

#include <swath/error.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace swath {
namespace {

constexpr const char* kFunction = "orthoGrid";
// Points along each outer edge of the DEM, and the side of the grid of points inside it.
constexpr int kEdgePoints = 64;
constexpr int kInteriorSide = 17;

/// Map coordinates of raster positions (line, sample) of the DEM, appended to x and y.
void addPixel(const GeoTransform& gt, double line, double sample, std::vector<double>& x,
              std::vector<double>& y) {
  double mx, my;
  mapFromPixel(gt, line, sample, mx, my);
  x.push_back(mx);
  y.push_back(my);
}

}  // namespace

std::optional<ResampleMethod> resampleMethodFromName(std::string_view name) {
  if (name == "nearest" || name == "near") return ResampleMethod::nearest;  // GDAL says near
  if (name == "bilinear") return ResampleMethod::bilinear;
  if (name == "cubic") return ResampleMethod::cubic;
  return std::nullopt;
}

const char* resampleMethodName(ResampleMethod method) {
  switch (method) {
    case ResampleMethod::nearest: return "nearest";
    case ResampleMethod::bilinear: return "bilinear";
    case ResampleMethod::cubic: return "cubic";
  }
  return "unknown";
}

DemGrid orthoGrid(const DemSurface& dem, const OrthoGridOptions& options) {
  const DemGrid& demGrid = dem.grid();
  if (options.resolution && !(std::isfinite(*options.resolution) && *options.resolution > 0.0)) {
    throw Error(Error::INVALID_USE,
                "the output resolution must be positive and finite, not " +
                    std::to_string(*options.resolution),
                kFunction);
  }
  const bool demSrs = !options.targetSrs || options.targetSrs->wkt == demGrid.srs.wkt;
  if (demSrs && !options.resolution) return demGrid;
  const Srs target = options.targetSrs ? *options.targetSrs : demGrid.srs;

  // The DEM's extent: its outer edges densely, and a grid inside.
  const GeoTransform& gt = demGrid.geoTransform;
  const double lines = demGrid.height, samples = demGrid.width;
  std::vector<double> x, y;
  for (int k = 0; k <= kEdgePoints; ++k) {
    const double f = static_cast<double>(k) / kEdgePoints;
    addPixel(gt, 0.0, f * samples, x, y);
    addPixel(gt, lines, f * samples, x, y);
    addPixel(gt, f * lines, 0.0, x, y);
    addPixel(gt, f * lines, samples, x, y);
  }
  for (int i = 0; i < kInteriorSide; ++i) {
    for (int j = 0; j < kInteriorSide; ++j) {
      addPixel(gt, lines * i / (kInteriorSide - 1), samples * j / (kInteriorSide - 1), x, y);
    }
  }
  // The DEM's centre pixel's corner and its neighbours one pixel along each axis, last.
  const double cl = std::floor(lines / 2), cs = std::floor(samples / 2);
  addPixel(gt, cl, cs, x, y);
  addPixel(gt, cl, cs + 1.0, x, y);
  addPixel(gt, cl + 1.0, cs, x, y);
  std::vector<PointStatus> status(x.size(), PointStatus::ok);
  if (!demSrs) {
    std::optional<SrsTransform> toTarget;
    try {
      toTarget.emplace(demGrid.srs, target);
    } catch (const Error&) {
      // SrsTransform's message carries both WKTs; the names say enough on one line.
      throw Error(Error::INVALID_USE,
                  "no transformation from the DEM's SRS (" + demGrid.srs.name + ") to " +
                      target.name + " (another body?)",
                  kFunction);
    }
    toTarget->transform(XyIn{x, y}, XyOut{x, y}, status);
  }

  double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin;
  double yMin = xMin, yMax = -xMin;
  const std::size_t extentPoints = x.size() - 3;
  for (std::size_t i = 0; i < extentPoints; ++i) {
    if (status[i] != PointStatus::ok) continue;
    xMin = std::min(xMin, x[i]);
    xMax = std::max(xMax, x[i]);
    yMin = std::min(yMin, y[i]);
    yMax = std::max(yMax, y[i]);
  }
  if (!(xMin <= xMax && yMin <= yMax)) {
    throw Error(Error::INVALID_USE,
                "no point of the DEM's extent has coordinates in " + target.name, kFunction);
  }

  double res = 0.0;
  if (options.resolution) {
    res = *options.resolution;
  } else {
    // The side of the square of the area one DEM pixel covers in the target, at the centre.
    const std::size_t c = extentPoints;
    const bool ok = status[c] == PointStatus::ok && status[c + 1] == PointStatus::ok &&
                    status[c + 2] == PointStatus::ok;
    const double ax = x[c + 1] - x[c], ay = y[c + 1] - y[c];
    const double bx = x[c + 2] - x[c], by = y[c + 2] - y[c];
    res = ok ? std::sqrt(std::abs(ax * by - ay * bx)) : 0.0;
    // Where the centre does not transform, the box shared among the DEM's pixels.
    if (!(std::isfinite(res) && res > 0.0)) {
      res = std::sqrt((xMax - xMin) * (yMax - yMin) / (lines * samples));
    }
    if (!(std::isfinite(res) && res > 0.0)) {
      throw Error(Error::INVALID_USE,
                  "the DEM's extent in " + target.name + " has no area: give --tr", kFunction);
    }
  }
  // Snapped outwards to multiples of the resolution, as gdalwarp -tap.
  const double x0 = std::floor(xMin / res) * res, x1 = std::ceil(xMax / res) * res;
  const double y0 = std::floor(yMin / res) * res, y1 = std::ceil(yMax / res) * res;
  const double width = std::max(1.0, std::round((x1 - x0) / res));
  const double height = std::max(1.0, std::round((y1 - y0) / res));
  constexpr double kMaxSide = std::numeric_limits<int>::max();
  if (!(width <= kMaxSide && height <= kMaxSide)) {
    throw Error(Error::INVALID_USE,
                "a resolution of " + std::to_string(res) + " in " + target.name +
                    " gives more than 2^31 pixels a side",
                kFunction);
  }
  DemGrid grid;
  grid.width = static_cast<int>(width);
  grid.height = static_cast<int>(height);
  grid.geoTransform = GeoTransform{x0, res, 0.0, y1, 0.0, -res};
  grid.srs = target;
  return grid;
}

}  // namespace swath
