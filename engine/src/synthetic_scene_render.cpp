// The synthetic scene's images: every pixel's rays through the sensor model to their first
// crossing of the DEM (DemIntersector), the shaded relief read there (bilinear, a DemSurface on
// the shaded-relief grid), the rays of a pixel averaged. And what each camera sees: its
// footprint on the DEM and its GSD.

#include <swath/dem_intersection.h>
#include <swath/error.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "synthetic_scene_parts.h"

namespace swath::synthetic {
namespace {

/// Image rows rendered per batch: enough points for every thread, little memory.
constexpr int kRowsPerBatch = 16;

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

}  // namespace

std::vector<float> renderImage(const SensorModel& model, const DemSurface& dem,
                               const DemSurface& shade, int raysPerPixelSide, Executor& executor,
                               ProgressCounter& progress) {
  const DemIntersector intersector(model, dem);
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
    const Hits hits = intersect(intersector, executor, rayLine, raySample);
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
  // The centre, its four half-pixel neighbours, then the border every 1/64th of a side.
  std::vector<double> l{cl, cl, cl, cl - 0.5, cl + 0.5};
  std::vector<double> s{cs, cs - 0.5, cs + 0.5, cs, cs};
  constexpr int kBorderSteps = 64;
  for (int i = 0; i <= kBorderSteps; ++i) {
    const double fl = lines * i / kBorderSteps;
    const double fs = samples * i / kBorderSteps;
    l.insert(l.end(), {fl, fl, 0.0, lines});
    s.insert(s.end(), {0.0, samples, fs, fs});
  }
  const Hits hits = intersect(intersector, executor, l, s);

  SceneFootprint f;
  const auto distance = [&](std::size_t a, std::size_t b) {
    return std::hypot(hits.x[a] - hits.x[b], hits.y[a] - hits.y[b], hits.z[a] - hits.z[b]);
  };
  f.gsdM = 0.5 * (distance(1, 2) + distance(3, 4));
  f.centreHeightM = hits.height[0];
  f.minX = f.minY = std::numeric_limits<double>::infinity();
  f.maxX = f.maxY = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 5; i < l.size(); ++i) {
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
