// swath ortho's pipeline: output pixel centres -> DEM heights -> body-fixed points -> the
// sensor model's image coordinates -> the image resampled there, tile by tile under the
// Executor, each tile written as it is done (orthoimage.h states the rules).
#include "dem_to_image_approx.h"
#include "dem_to_image_body.h"
#include "dem_to_image_line_scan.h"
#include "pipelines/outside_tile.h"
#include "pipelines/part_output.h"
#include "pipelines/solved_points.h"
#include "pipelines/tile_writer.h"

#include <swath/pipelines/orthoimage.h>

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/pipelines/output_defaults.h>
#include <swath/execution/tiling.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

namespace swath {
namespace {

constexpr const char* kFunction = "writeOrthoimage";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A tile of a striped output (TILED=NO) is as many whole strips as make this many pixels: a
// one-row tile would spend more on the per-tile set-up than on its points.
constexpr std::size_t kMinTilePixels = 65536;
/// What every tile reads: built once, shared read-only by the workers.
struct Plan {
  const SensorModel* model = nullptr;
  // The line scanner's fast projector (line_scan_projector.h), when the model is one.
  std::optional<line_scan::LineScanProjector> lineScan;
  const DemSurface* dem = nullptr;
  DemGrid grid;                    // the output's
  bool onDemGrid = false;          // the output grid is the DEM's
  // bodyFromGeodetic's row and column terms, on the DEM's grid when its SRS is separable.
  std::optional<dem_to_image::SeparableTables> separable;
  std::optional<SrsTransform> toDem;       // output map -> DEM map, when the SRSs differ
  std::optional<SrsTransform> toBody;      // DEM map (x, y, h) -> body-fixed, unless separable
  std::filesystem::path image;
  int lines = 0;
  int samples = 0;
  std::optional<float> imageNodata;
  ResampleMethod method = ResampleMethod::bilinear;
  float nodata = std::numeric_limits<float>::quiet_NaN();
  // The exact groundToImage of every mode (the line scanner's fast projector when there is
  // one), and the bounded-error mode's map -> body path, on the DEM's own grid only.
  std::optional<dem_to_image::ModelSolver> solver;
  double errorThresholdPx = 0.0;
  std::optional<dem_to_image::MapToBody> approxBody;
  bool skipOutside = true;
};

/// One worker's buffers and handles, reused from tile to tile.
struct Scratch {
  std::vector<double> x, y, h, gx, gy, gz, line, sample;
  std::vector<PointStatus> status;
  std::vector<unsigned char> noHeight;
  std::vector<float> values, window, demHeights;
  std::optional<SrsTransform> toDem, toBody;
  std::optional<RasterReader> image;
  dem_to_image::ApproxScratch approx;
  dem_to_image::MapToBody::OgrScratch ogr;
  pipelines::OutsideTileScratch outside;
  std::vector<double> bx, by;  // map coordinates of a block's boundary
  std::vector<PointStatus> boundaryStatus;

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &h, &gx, &gy, &gz, &line, &sample}) v->resize(n);
    status.resize(n);
    noHeight.resize(n);
    values.resize(n);
  }
};

struct TileCounts {
  std::atomic<std::size_t> valid{0};
  std::atomic<std::size_t> demNodata{0};
  std::atomic<std::size_t> interpolated{0};
  std::atomic<std::size_t> outsideSkipped{0};
  std::atomic<double> largestCheckedErrorPx{0.0};

  void checked(double errorPx) {
    double seen = largestCheckedErrorPx.load();
    while (errorPx > seen && !largestCheckedErrorPx.compare_exchange_weak(seen, errorPx)) {
    }
  }
};

/// Body-fixed points of output pixels (rows[i], columns[i]) at heightsM[i], by the steps of
/// orthoTile: map coordinates, the DEM's map, body-fixed (NaN where OGR fails).
void bodyOfPixels(const Plan& p, std::span<const int> rows, std::span<const int> columns,
                  std::span<const double> heightsM, XyzOut out, Scratch& s) {
  const std::size_t n = rows.size();
  if (p.separable) {
    for (std::size_t i = 0; i < n; ++i) {
      dem_to_image::bodyFromTables(*p.separable, rows[i], columns[i], heightsM[i], out.x[i],
                                   out.y[i], out.z[i]);
    }
    return;
  }
  s.bx.resize(n);
  s.by.resize(n);
  s.boundaryStatus.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    mapFromPixel(p.grid.geoTransform, rows[i] + 0.5, columns[i] + 0.5, s.bx[i], s.by[i]);
  }
  if (p.toDem) {
    if (!s.toDem) s.toDem.emplace(p.toDem->clone());
    s.toDem->transform(XyIn{s.bx, s.by}, XyOut{s.bx, s.by}, s.boundaryStatus);
  }
  if (!s.toBody) s.toBody.emplace(p.toBody->clone());
  s.toBody->transform(XyzIn{s.bx, s.by, heightsM}, out, s.boundaryStatus);
}

/// Steps 3 and 4 of orthoTile, every pixel solved exactly except those marked
/// kOutsideImage in s.noHeight: body-fixed points, then image coordinates.
void exactImagePoints(const Plan& p, const Tile& t, Scratch& s) {
  const std::size_t n = t.pixelCount();
  // 3. Body-fixed points.
  if (p.separable) {
    const auto w = static_cast<std::size_t>(t.width);
    for (int r = 0; r < t.height; ++r) {
      const std::size_t i = static_cast<std::size_t>(r) * w;
      dem_to_image::bodyFromTablesRow(*p.separable, t.y0 + r, t.x0, w, s.h.data() + i,
                                      s.gx.data() + i, s.gy.data() + i, s.gz.data() + i);
    }
  } else {
    if (!s.toBody) s.toBody.emplace(p.toBody->clone());
    s.toBody->transform(XyzIn{s.x, s.y, s.h}, XyzOut{s.gx, s.gy, s.gz}, s.status);
  }
  // A model without the line scanner's skipping of marked points sees no point there.
  {
    const unsigned char* const marks = s.noHeight.data();
    double* const gx = s.gx.data();
    for (std::size_t i = 0; i < n; ++i) gx[i] = marks[i] == pipelines::kOutsideImage ? kNaN : gx[i];
  }
  // 4. Image coordinates. A line scanner's through dem2image's fast projector, warm-started
  // along the tile's rows (dem_to_image_line_scan.h): neighbouring ground points are seen by
  // neighbouring lines. The chains stay within the tile, so tiles, not threads, decide them.
  p.solver->solve(XyzIn{s.gx, s.gy, s.gz}, s.noHeight, t.width, t.height,
                  LineSampleOut{s.line, s.sample}, s.status);
}

/// The orthoimage values of tile `t` into s.values; returns the groundToImage summary of its
/// pixels with a DEM height (indices of the whole output raster).
BatchSummary orthoTile(const Plan& p, const Tile& t, Scratch& s, TileCounts& counts) {
  const std::size_t n = t.pixelCount();
  s.resize(n);
  const GeoTransform& gt = p.grid.geoTransform;
  const auto outputWidth = static_cast<std::size_t>(p.grid.width);

  // 1-2. Map coordinates of the pixel centres (wanted by OGR's paths only: the separable
  // tables take rows and columns) and the DEM's heights there.
  if (!p.separable) {
    for (int r = 0; r < t.height; ++r) {
      for (int c = 0; c < t.width; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * t.width + c;
        mapFromPixel(gt, t.y0 + r + 0.5, t.x0 + c + 0.5, s.x[i], s.y[i]);
      }
    }
  }
  if (p.onDemGrid) {
    s.demHeights.resize(n);
    p.dem->readHeights(RasterWindow{t.x0, t.y0, t.width, t.height}, s.demHeights);
    std::copy(s.demHeights.begin(), s.demHeights.end(), s.h.begin());
  } else {
    if (p.toDem) {
      if (!s.toDem) s.toDem.emplace(p.toDem->clone());
      // In place; a point OGR cannot transform becomes NaN, and so its height.
      s.toDem->transform(XyIn{s.x, s.y}, XyOut{s.x, s.y}, s.status);
    }
    DemSurface::Sampler heights = p.dem->sampler();
    for (std::size_t i = 0; i < n; ++i) s.h[i] = heights.heightAt(s.x[i], s.y[i]);
  }

  {
    // Pointers in locals: a store through unsigned char may alias the vectors' fields.
    const double* __restrict const heights = s.h.data();
    unsigned char* __restrict const missingHeight = s.noHeight.data();
    for (std::size_t i = 0; i < n; ++i) missingHeight[i] = heights[i] != heights[i] ? 1 : 0;
  }
  // Blocks no image pixel sees (outside_tile.h); the bounded-error mode's cells take a tile
  // whole or nothing.
  std::size_t skipped = 0;
  if (p.skipOutside) {
    const auto toBody = [&](std::span<const int> rows, std::span<const int> columns,
                            std::span<const double> heightsM, XyzOut out) {
      bodyOfPixels(p, rows, columns, heightsM, out, s);
    };
    const int smallest =
        p.approxBody ? std::max(t.width, t.height) : pipelines::kSmallestBlock;
    skipped = pipelines::markPixelsOutsideImage(toBody, *p.solver, t.x0, t.y0, t.width,
                                                t.height, s.h, s.noHeight, p.lines, p.samples,
                                                smallest, s.outside);
  }
  std::size_t withHeight = 0;
  {
    const unsigned char* const marks = s.noHeight.data();
    for (std::size_t i = 0; i < n; ++i) withHeight += marks[i] != 1 ? 1 : 0;
  }
  // 3-4. The bounded-error mode on the DEM's grid: body-fixed points and image coordinates
  // together, interpolated on a checked lattice (dem_to_image_approx.h).
  if (skipped == withHeight) {
    // Nothing left to solve.
  } else if (p.approxBody) {
    dem_to_image::ApproxCounters ac;
    dem_to_image::approximateTile(*p.approxBody, *p.solver, t.x0, t.y0, t.width, t.height, s.h,
                                  s.noHeight, p.lines, p.samples, p.errorThresholdPx,
                                  LineSampleOut{s.line, s.sample}, s.status, s.approx, s.ogr,
                                  ac);
    counts.interpolated += ac.interpolated;
    counts.checked(ac.largestCheckedErrorPx);
  } else {
    exactImagePoints(p, t, s);
  }
  if (skipped > 0) {
    pipelines::settleMarkedPixels(s.noHeight, s.status, s.line);
    counts.outsideSkipped += skipped;
  }

  // The points that are resampled, and the box of image coordinates they need.
  BatchSummary summary;
  const std::size_t demNodata = pipelines::keepSolvedPoints(
      s.h, s.status, s.line, t.x0, t.y0, t.width, outputWidth, summary);
  counts.demNodata += demNodata;
  const pipelines::ImageBox box = pipelines::imageBoxOf(s.line, s.sample, p.lines, p.samples);
  const double lineMin = box.lineMin, lineMax = box.lineMax;
  const double sampleMin = box.sampleMin, sampleMax = box.sampleMax;

  // 5. The image's window for those points, and the resampling.
  const IndexRange rows = resampleSupport(p.method, lineMin, lineMax, p.lines);
  const IndexRange cols = resampleSupport(p.method, sampleMin, sampleMax, p.samples);
  if (rows.last < rows.first || cols.last < cols.first) {
    std::fill(s.values.begin(), s.values.end(), p.nodata);
    return summary;
  }
  const RasterWindow window{cols.first, rows.first, cols.last - cols.first + 1,
                            rows.last - rows.first + 1};
  s.window.resize(window.pixelCount());
  if (!s.image) s.image.emplace(p.image);
  s.image->read(1, window, std::span<float>(s.window));
  for (float& v : s.window) {
    if (p.imageNodata && v == *p.imageNodata) v = std::numeric_limits<float>::quiet_NaN();
  }
  const ImageWindow view{s.window.data(), window.width, window.y0, window.x0,
                         window.height,   window.width, p.lines,   p.samples};
  resampleBatch(p.method, view, LineSampleIn{s.line, s.sample}, s.values, p.nodata);
  std::size_t valid = 0;
  const bool nanNodata = std::isnan(p.nodata);
  for (float v : s.values) valid += nanNodata ? !std::isnan(v) : v != p.nodata;
  counts.valid += valid;
  return summary;
}

/// Tiles of whole output blocks; whole strips up to kMinTilePixels for a striped output.
TileGrid tilesFor(const DemGrid& grid, BlockSize block) {
  int w = std::clamp(block.width, 1, grid.width);
  int h = std::clamp(block.height, 1, grid.height);
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (pixels < kMinTilePixels) {
    const std::size_t blocks = (kMinTilePixels + pixels - 1) / pixels;
    h = static_cast<int>(std::min<std::size_t>(grid.height, blocks * h));
  }
  return TileGrid(grid.width, grid.height, w, h);
}

}  // namespace

OrthoSummary writeOrthoimage(const SensorModel& model, const std::filesystem::path& image,
                             const DemSurface& dem, const std::filesystem::path& out,
                             const OrthoOptions& options, Executor& executor,
                             const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  Plan plan;
  plan.model = &model;
  if (const LineScanModel* lineScan = model.lineScanModel()) plan.lineScan.emplace(*lineScan);
  plan.dem = &dem;
  plan.method = options.method;
  if (options.nodata) plan.nodata = static_cast<float>(*options.nodata);

  // The image first: it is the cheapest thing to get wrong.
  {
    const RasterReader reader(image);
    if (reader.width() != model.samples() || reader.height() != model.lines()) {
      throw Error(Error::FILE_READ,
                  "cannot orthorectify " + image.string() + ": it is " +
                      std::to_string(reader.height()) + " lines x " +
                      std::to_string(reader.width()) + " samples, " + options.modelLabel +
                      " describes " + std::to_string(model.lines()) + " lines x " +
                      std::to_string(model.samples()) + " samples",
                  kFunction);
    }
    if (const auto nd = reader.nodata(1)) plan.imageNodata = static_cast<float>(*nd);
  }
  plan.image = image;
  plan.lines = model.lines();
  plan.samples = model.samples();
  plan.grid = orthoGrid(dem, options.grid);

  const DemGrid& demGrid = dem.grid();
  const bool demSrs = plan.grid.srs.wkt == demGrid.srs.wkt;
  const GeoTransform& a = plan.grid.geoTransform;
  const GeoTransform& b = demGrid.geoTransform;
  plan.onDemGrid = demSrs && plan.grid.width == demGrid.width &&
                   plan.grid.height == demGrid.height && a.originX == b.originX &&
                   a.originY == b.originY && a.pixelWidth == b.pixelWidth &&
                   a.pixelHeight == b.pixelHeight && a.rowRotation == b.rowRotation &&
                   a.columnRotation == b.columnRotation;
  if (!demSrs) plan.toDem.emplace(plan.grid.srs, demGrid.srs);
  if (plan.onDemGrid) {
    if (auto g = separableGeodeticGrid(demGrid.srs, b, demGrid.width, demGrid.height)) {
      plan.separable = dem_to_image::makeSeparableTables(*g, demGrid.srs.semiMajorM,
                                                         demGrid.srs.semiMinorM);
    }
  }
  if (!plan.separable) plan.toBody.emplace(SrsTransform::bodyFromMap(demGrid.srs));
  if (!(std::isfinite(options.errorThresholdPx) && options.errorThresholdPx >= 0.0)) {
    throw Error(Error::INVALID_USE,
                "the error threshold must be a finite number of pixels, 0 or more, not " +
                    std::to_string(options.errorThresholdPx),
                kFunction);
  }
  plan.errorThresholdPx = options.errorThresholdPx;
  plan.solver.emplace(model, plan.lineScan ? &*plan.lineScan : nullptr);
  if (plan.errorThresholdPx > 0.0 && plan.onDemGrid) {
    plan.approxBody.emplace(demGrid.srs, b, demGrid.width, demGrid.height, false);
  }
  plan.skipOutside = options.skipTilesOutsideImage;

  RasterSpec spec;
  spec.width = plan.grid.width;
  spec.height = plan.grid.height;
  spec.geoTransform = plan.grid.geoTransform;
  spec.srs = plan.grid.srs;
  spec.bandDescriptions = {"orthoimage"};
  spec.type = BandType::float32;
  spec.nodata = options.nodata ? *options.nodata : kNaN;
  spec.creationOptions = withUserOptions(kOrthoimageCreationOptions, options.creationOptions);
  spec.compressionThreads = executor.threads();
  // Tiles are the whole grid's, whatever part is written: a part computes the whole run's
  // tiles there.
  const TileGrid wholeTiles = tilesFor(plan.grid, blockSizeFor(spec));
  OrthoSummary result;
  result.grid = plan.grid;
  result.rows = partRows(options.part, plan.grid.height, wholeTiles.tileHeight());
  const int firstRow = result.rows.firstRow;
  if (!options.part.whole()) spec = pipelines::partSpec(spec, result.rows);
  pipelines::SkipDecision skip = pipelines::decideSkip(out, spec, options.skipExisting);
  result.warnings = skip.warnings;
  if (skip.skip) {
    result.skipped = true;
    result.existing = skip.description;
    return result;
  }
  RasterWriter writer(out, spec);
  pipelines::markPart(writer, options.part, result.rows);
  const TileGrid tiles(plan.grid.width, result.rows.rows, wholeTiles.tileWidth(),
                       wholeTiles.tileHeight());
  result.pixels = static_cast<std::size_t>(plan.grid.width) * static_cast<std::size_t>(result.rows.rows);
  ProgressCounter counter(progress, result.pixels);
  TileCounts counts;
  // A few tiles a worker in flight: memory stays a few tiles a thread, whatever the grid.
  pipelines::TileWriter tileWriter(writer, 4 * static_cast<std::size_t>(executor.threads()));
  const BatchSummary summary =
      forEachTile<Scratch>(executor, tiles, [&](const Tile& partTile, Scratch& s) {
        if (counter.cancelled()) return BatchSummary{};
        Tile t = partTile;  // in the whole grid's rows
        t.y0 += firstRow;
        const BatchSummary tileSummary = orthoTile(plan, t, s, counts);
        pipelines::TileWriter::Band band = tileWriter.take();
        band.band = 1;
        band.window = RasterWindow{t.x0, partTile.y0, t.width, t.height};
        band.doubles.clear();
        s.values.resize(t.pixelCount());
        band.floats.swap(s.values);  // the pool's buffer comes back for the next tile
        tileWriter.push(std::move(band));
        counter.add(t.pixelCount());
        return tileSummary;
      });
  tileWriter.finish();
  if (counter.cancelled()) {
    throw Error(Error::FILE_WRITE, "writing " + out.string() + " was cancelled", kFunction);
  }
  writer.commit();
  counter.finish();

  const EllipsoidRadii radii = model.ellipsoid();
  const RadiiComparison radiiCheck = compareRadii(demGrid.srs, radii.semiMajorM, radii.semiMinorM);
  if (!radiiCheck.agree) result.warnings.push_back(radiiCheck.warning);
  result.valid = counts.valid;
  result.demNodata = counts.demNodata;
  result.outsideSkipped = counts.outsideSkipped;
  result.groundToImage = summary;
  result.errorThresholdPx = options.errorThresholdPx;
  result.interpolated = counts.interpolated;
  result.largestCheckedErrorPx = counts.largestCheckedErrorPx;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace swath
