// The synthetic scene's images: every pixel's rays through the sensor model to their first
// crossing of the DEM (DemIntersector), the shaded relief read there (bilinear, a DemSurface on
// the shaded-relief grid), the rays of a pixel averaged. And what each camera sees: its
// footprint on the DEM and its GSD.

#include <swath/error.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_intersection.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "synthetic_scene_parts.h"

namespace swath::synthetic {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Image rows rendered per batch: enough points for every thread, little memory.
constexpr int kRowsPerBatch = 16;
/// A ray crosses the terrain once when tan(off-nadir) tan(slope) stays below 1; below this
/// bound, with room for the sphere's curvature along the ray (a few cm over the segment).
constexpr double kSingleCrossingBound = 0.5;
/// A march step longer than any ray's segment: the search is one step, the refinement the rest.
constexpr double kWholeSegmentPixels = 1.0e6;

/// The steepest slope (tangent) of the DEM's bilinear surface: in a cell, the gradient's x part
/// lies between the cell's two row differences and its y part between its two column
/// differences, so the largest of each bound it.
double steepestSlope(const DemSurface& dem) {
  const DemGrid& g = dem.grid();
  const std::span<const float> h = dem.heights();
  const auto at = [&](int row, int col) {
    return static_cast<double>(h[static_cast<std::size_t>(row) * g.width + col]);
  };
  double steepest = 0.0;
  for (int row = 0; row + 1 < g.height; ++row) {
    for (int col = 0; col + 1 < g.width; ++col) {
      const double gx = std::max(std::abs(at(row, col + 1) - at(row, col)),
                                 std::abs(at(row + 1, col + 1) - at(row + 1, col))) /
                        std::abs(g.geoTransform.pixelWidth);
      const double gy = std::max(std::abs(at(row + 1, col) - at(row, col)),
                                 std::abs(at(row + 1, col + 1) - at(row, col + 1))) /
                        std::abs(g.geoTransform.pixelHeight);
      // A NaN (nodata) cell fails the comparison and counts as infinitely steep.
      const double slope = std::hypot(gx, gy);
      steepest = slope <= steepest ? steepest : (std::isnan(slope) ? kInfinity : slope);
    }
  }
  return steepest;
}

/// The largest tangent of the angle between a ray and the vertical where it meets the
/// ground, over the image's corners, edge middles and centre (the off-nadir angle grows
/// towards the border).
double steepestRay(const SensorModel& model, double lowM, double highM) {
  double steepest = 0.0;
  for (const double l : {0.0, 0.5 * model.lines(), 1.0 * model.lines()}) {
    for (const double s : {0.0, 0.5 * model.samples(), 1.0 * model.samples()}) {
      const SensorModel::Ground low = model.imageToGroundPoint(l, s, lowM);
      const SensorModel::Ground high = model.imageToGroundPoint(l, s, highM);
      if (low.status != PointStatus::ok || high.status != PointStatus::ok) return kInfinity;
      const Eigen::Vector3d down =
          (Eigen::Vector3d(low.xyzM.data()) - Eigen::Vector3d(high.xyzM.data())).normalized();
      const double c = -down.dot(Eigen::Vector3d(low.xyzM.data()).normalized());
      steepest = std::max(steepest, std::sqrt(std::max(0.0, 1.0 - c * c)) / c);
    }
  }
  return steepest;
}

/// DemIntersector's options for `model` over `dem`. Its march finds the FIRST of several
/// crossings; a ray that descends faster than the terrain can rise crosses it once, and the
/// refinement finds that crossing from the whole segment. The scene's near-nadir rays (within
/// 6 deg) over the synthetic relief (slopes within about 60 deg) are that case, which saves
/// most of the march (the frame image renders 3x faster).
DemIntersectionOptions intersectionOptions(const SensorModel& model, const DemSurface& dem) {
  DemIntersectionOptions options;
  const double slope = steepestSlope(dem);
  const double ray = steepestRay(model, dem.minHeightM(), dem.maxHeightM());
  if (slope * ray < kSingleCrossingBound) options.stepPixels = kWholeSegmentPixels;
  return options;
}

struct Hits {
  std::vector<double> x, y, z, mapX, mapY, height;
  std::vector<PointStatus> status;

  explicit Hits(std::size_t n) : x(n), y(n), z(n), mapX(n), mapY(n), height(n), status(n) {}
  DemHitsOut out() { return {{x, y, z}, mapX, mapY, height}; }
};

Hits intersect(const DemIntersector& intersector, Executor& executor,
               const std::vector<double>& lines, const std::vector<double>& samples) {
  Hits hits(lines.size());
  intersector.intersect(executor, {lines, samples}, hits.out(), hits.status);
  return hits;
}

/// `fast`'s hits, and `thorough`'s for the rays `fast` found none for. A one-step search fails
/// where a ray's upper end lies off the DEM (near its edges, on small scenes); the march from
/// there finds the crossing if there is one.
Hits intersect(const DemIntersector& fast, const DemIntersector& thorough, Executor& executor,
               const std::vector<double>& lines, const std::vector<double>& samples) {
  Hits hits = intersect(fast, executor, lines, samples);
  std::vector<std::size_t> missed;
  std::vector<double> l, s;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (hits.status[i] == PointStatus::ok) continue;
    missed.push_back(i);
    l.push_back(lines[i]);
    s.push_back(samples[i]);
  }
  if (missed.empty()) return hits;
  const Hits again = intersect(thorough, executor, l, s);
  for (std::size_t k = 0; k < missed.size(); ++k) {
    const std::size_t i = missed[k];
    hits.x[i] = again.x[k];
    hits.y[i] = again.y[k];
    hits.z[i] = again.z[k];
    hits.mapX[i] = again.mapX[k];
    hits.mapY[i] = again.mapY[k];
    hits.height[i] = again.height[k];
    hits.status[i] = again.status[k];
  }
  return hits;
}

}  // namespace

std::vector<float> renderImage(const SensorModel& model, const DemSurface& dem,
                               const DemSurface& shade, int raysPerPixelSide, Executor& executor,
                               ProgressCounter& progress) {
  const DemIntersector intersector(model, dem, intersectionOptions(model, dem));
  const DemIntersector thorough(model, dem);
  const int lines = model.lines();
  const int samples = model.samples();
  const int k = raysPerPixelSide;
  const std::size_t raysPerPixel = static_cast<std::size_t>(k) * static_cast<std::size_t>(k);
  std::vector<float> image(static_cast<std::size_t>(lines) * static_cast<std::size_t>(samples));
  for (int row0 = 0; row0 < lines; row0 += kRowsPerBatch) {
    const int rows = std::min(kRowsPerBatch, lines - row0);
    const std::size_t pixels = static_cast<std::size_t>(rows) * static_cast<std::size_t>(samples);
    std::vector<double> rayLine(pixels * raysPerPixel), raySample(pixels * raysPerPixel);
    for (std::size_t p = 0; p < pixels; ++p) {
      const double line = row0 + static_cast<double>(p / samples);
      const double sample = static_cast<double>(p % samples);
      // Sub-pixel ray centres (i + 0.5) / k of the pixel, the pixel centre itself for k = 1.
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
          const std::size_t r = p * raysPerPixel + static_cast<std::size_t>(i * k + j);
          rayLine[r] = line + (i + 0.5) / k;
          raySample[r] = sample + (j + 0.5) / k;
        }
      }
    }
    const Hits hits = intersect(intersector, thorough, executor, rayLine, raySample);
    float* out = image.data() + static_cast<std::size_t>(row0) * static_cast<std::size_t>(samples);
    executor.forEachSlice(pixels, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        double sum = 0.0;
        std::size_t seen = 0;
        for (std::size_t r = p * raysPerPixel; r < (p + 1) * raysPerPixel; ++r) {
          if (hits.status[r] != PointStatus::ok) continue;
          const double value = shade.heightAt(hits.mapX[r], hits.mapY[r]);
          if (std::isnan(value)) continue;
          sum += value;
          ++seen;
        }
        out[p] = seen == raysPerPixel ? static_cast<float>(sum / static_cast<double>(seen))
                                      : std::numeric_limits<float>::quiet_NaN();
      }
    });
    if (!progress.add(static_cast<std::size_t>(rows))) {
      throw Error(Error::UNKNOWN_ERROR, "making the synthetic scene was cancelled",
                  "swath::makeSyntheticScene");
    }
  }
  return image;
}

SceneFootprint measureFootprint(const SensorModel& model, const DemSurface& dem,
                                Executor& executor) {
  const DemIntersector intersector(model, dem);
  const double lines = model.lines();
  const double samples = model.samples();
  const double cl = 0.5 * lines;
  const double cs = 0.5 * samples;
  // The centre, then the border every 1/64th of a side.
  std::vector<double> l{cl};
  std::vector<double> s{cs};
  constexpr int kBorderSteps = 64;
  for (int i = 0; i <= kBorderSteps; ++i) {
    const double fl = lines * i / kBorderSteps;
    const double fs = samples * i / kBorderSteps;
    l.insert(l.end(), {fl, fl, 0.0, lines});
    s.insert(s.end(), {0.0, samples, fs, fs});
  }
  const Hits hits = intersect(intersector, executor, l, s);

  SceneFootprint f;
  f.centreHeightM = hits.height[0];
  // The GSD on the level surface through the centre's ground point (the terrain's own slopes
  // would stretch it): the mean of the half-pixel neighbours' distances along both axes.
  const auto ground = [&](double line, double sample) {
    const SensorModel::Ground g = model.imageToGroundPoint(line, sample, f.centreHeightM);
    return Eigen::Vector3d(g.xyzM.data());
  };
  f.gsdM = 0.5 * ((ground(cl, cs + 0.5) - ground(cl, cs - 0.5)).norm() +
                  (ground(cl + 0.5, cs) - ground(cl - 0.5, cs)).norm());
  f.minX = f.minY = kInfinity;
  f.maxX = f.maxY = -kInfinity;
  for (std::size_t i = 1; i < l.size(); ++i) {
    if (hits.status[i] != PointStatus::ok) continue;
    f.minX = std::min(f.minX, hits.mapX[i]);
    f.maxX = std::max(f.maxX, hits.mapX[i]);
    f.minY = std::min(f.minY, hits.mapY[i]);
    f.maxY = std::max(f.maxY, hits.mapY[i]);
  }
  std::vector<double> lon{hits.mapX[0]}, lat{hits.mapY[0]};
  std::vector<PointStatus> status(1);
  SrsTransform(dem.grid().srs, geographicSrsOf(dem.grid().srs))
      .transform(XyIn{lon, lat}, XyOut{lon, lat}, status);
  f.centreLongitudeDeg = lon[0];
  f.centreLatitudeDeg = lat[0];
  return f;
}

}  // namespace swath::synthetic
