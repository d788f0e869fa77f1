// The DEM-to-image lookup table pipeline (dem_to_image.h): read a DEM tile, body-fixed points,
// groundToImage, classify, write the tile.
#include "dem_to_image_approx.h"
#include "dem_to_image_body.h"
#include "dem_to_image_line_scan.h"
#include "pipelines/outside_tile.h"
#include "pipelines/part_output.h"
#include "pipelines/tile_writer.h"

#include <swath/dem_heights.h>
#include <swath/error.h>
#include <swath/pipelines/output_defaults.h>
#include <swath/execution/tiling.h>
#include <swath/pipelines/dem_to_image.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <string>

namespace swath {
namespace {

constexpr const char* kFunction = "demToImage";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Tiles smaller than this (a strip-organised output) are grown to several whole block rows.
constexpr std::size_t kMinTilePixels = 65536;

struct Scratch {
  std::vector<double> heights, x, y, z, line, sample;
  std::vector<float> floatHeights;  // the DEM's window as read, when floats hold its type
  std::vector<PointStatus> status;
  std::vector<unsigned char> noHeight;
  dem_to_image::MapToBody::OgrScratch ogr;
  // This worker's own handle on the DEM: reads need no lock (a GDAL dataset is not
  // thread-safe, but separate datasets of one file are).
  std::optional<RasterReader> dem;
  dem_to_image::ApproxScratch approx;
  pipelines::OutsideTileScratch outside;

  void resize(std::size_t n) {
    for (auto* v : {&heights, &x, &y, &z, &line, &sample}) v->resize(n);
    status.resize(n);
    noHeight.resize(n);
  }
};

struct Counts {
  std::atomic<std::size_t> valid{0}, demNodata{0}, outsideImage{0}, modelFailed{0};
  std::atomic<std::size_t> evaluations{0}, coldStarts{0}, interpolated{0}, skippedOutside{0};
  std::atomic<double> largestCheckedErrorPx{0.0};

  void checked(double errorPx) {
    double seen = largestCheckedErrorPx.load();
    while (errorPx > seen && !largestCheckedErrorPx.compare_exchange_weak(seen, errorPx)) {
    }
  }
};

/// Hands `values` to the writer thread in the output's type; a Float64 band's buffer is swapped
/// with one of the pool's, not copied (`values` comes back stale).
void queueBand(pipelines::TileWriter& writer, int band, const RasterWindow& window,
               std::vector<double>& values, BandType type) {
  pipelines::TileWriter::Band b = writer.take();
  b.band = band;
  b.window = window;
  if (type == BandType::float32) {
    b.doubles.clear();
    b.floats.assign(values.begin(), values.end());
  } else {
    b.floats.clear();
    b.doubles.swap(values);
  }
  writer.push(std::move(b));
}

}  // namespace

DemToImageSummary demToImage(const SensorModel& model, const std::filesystem::path& demPath,
                             const std::filesystem::path& outPath,
                             const DemToImageOptions& options, Executor& executor,
                             const Progress& progress) {
  const double threshold = options.errorThresholdPx;
  if (!(std::isfinite(threshold) && threshold >= 0.0)) {
    throw Error(Error::INVALID_USE,
                "the error threshold must be a finite number of pixels, 0 or more, not " +
                    std::to_string(threshold),
                kFunction);
  }
  const RasterReader dem(demPath, SrsRequirement::required);
  const Srs& srs = dem.srs();
  if (srs.kind != SrsKind::geographic && srs.kind != SrsKind::projected) {
    throw Error(Error::FILE_READ,
                "cannot use " + demPath.string() + " as a DEM: its SRS ('" + srs.name +
                    "') is neither geographic nor projected",
                kFunction);
  }
  if (!dem.hasGeoTransform()) {
    throw Error(Error::FILE_READ,
                "cannot use " + demPath.string() + " as a DEM: it has no geotransform",
                kFunction);
  }
  const int width = dem.width();
  const int height = dem.height();

  DemToImageSummary summary;
  const EllipsoidRadii radii = model.ellipsoid();
  const RadiiComparison radiiCheck = compareRadii(srs, radii.semiMajorM, radii.semiMinorM);
  if (!radiiCheck.agree) summary.warnings.push_back(radiiCheck.warning);

  const dem_to_image::MapToBody mapToBody(srs, dem.geoTransform(), width, height,
                                          options.mapToBody == MapToBodyPath::ogr);
  summary.separableGrid = mapToBody.separable();
  const std::optional<double> demNodata = dem.nodata(1);
  // Heights a float holds exactly are read as floats and widened below: GDAL's conversion to
  // double costs more than the read itself.
  const std::string demType = dem.bandTypeName(1);
  const bool floatHeights = demType == "Byte" || demType == "Int8" || demType == "UInt16" ||
                            demType == "Int16" || demType == "Float32";

  RasterSpec spec;
  spec.width = width;
  spec.height = height;
  spec.geoTransform = dem.geoTransform();
  spec.srs = srs;
  spec.bandDescriptions = {"line", "sample"};
  spec.type = options.type;
  spec.nodata = options.nodata;
  spec.creationOptions = withUserOptions(kLutCreationOptions, options.creationOptions);
  spec.compressionThreads = executor.threads();

  // Tiles are the whole output's blocks, whatever part is written, so that a part computes
  // the whole run's tiles; blocks of a strip layout are grouped into taller tiles.
  const BlockSize block = blockSizeFor(spec);
  int tileWidth = std::max(1, std::min(block.width, width));
  int tileHeight = std::max(1, block.height);
  if (static_cast<std::size_t>(tileWidth) * static_cast<std::size_t>(tileHeight) <
      kMinTilePixels) {
    const std::size_t rows =
        (kMinTilePixels + static_cast<std::size_t>(tileWidth) - 1) / static_cast<std::size_t>(tileWidth);
    const std::size_t blocks = (rows + static_cast<std::size_t>(tileHeight) - 1) /
                               static_cast<std::size_t>(tileHeight);
    tileHeight = static_cast<int>(std::min<std::size_t>(blocks * static_cast<std::size_t>(tileHeight),
                                                        static_cast<std::size_t>(height)));
  }
  tileHeight = std::max(1, std::min(tileHeight, height));
  summary.rows = partRows(options.part, height, tileHeight);
  const int firstRow = summary.rows.firstRow;
  summary.pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(summary.rows.rows);
  const RasterSpec partSpec = options.part.whole() ? spec : pipelines::partSpec(spec, summary.rows);
  pipelines::SkipDecision skip = pipelines::decideSkip(outPath, partSpec, options.skipExisting);
  summary.warnings.insert(summary.warnings.end(), skip.warnings.begin(), skip.warnings.end());
  if (skip.skip) {
    summary.skipped = true;
    summary.existing = skip.description;
    return summary;
  }

  RasterWriter writer(outPath, partSpec);
  writer.setMetadataItem(kImageCoordinatesKey, kImageCoordinatesValue);
  if (!options.isdName.empty()) writer.setMetadataItem("SWATH_ISD", options.isdName);
  writer.setMetadataItem("SWATH_SENSOR_MODEL", model.kindName());
  writer.setMetadataItem("SWATH_IMAGE_LINES", std::to_string(model.lines()));
  writer.setMetadataItem("SWATH_IMAGE_SAMPLES", std::to_string(model.samples()));
  writer.setMetadataItem("SWATH_DEM", demPath.filename().string());
  pipelines::markPart(writer, options.part, summary.rows);
  // The part's tiles, in the part's rows; moved down by firstRow they are the whole's.
  const TileGrid grid(width, summary.rows.rows, tileWidth, tileHeight);

  const LineScanModel* lineScan = model.lineScanModel();
  std::optional<line_scan::LineScanProjector> projector;
  if (lineScan != nullptr) projector.emplace(*lineScan);
  const double lines = model.lines();
  const double samples = model.samples();
  const double nodataValue = options.nodata;
  // Two bands a tile, a few tiles a worker in flight: enough to keep the writer busy, and
  // memory a few tiles a thread whatever the raster's size.
  pipelines::TileWriter tileWriter(writer, 4 * static_cast<std::size_t>(executor.threads()));
  Counts counts;
  const dem_to_image::ModelSolver solver(model, projector ? &*projector : nullptr,
                                         &counts.evaluations, &counts.coldStarts);
  ProgressCounter counter(progress, summary.pixels, "dem2image");

  summary.modelStatus = forEachTile<Scratch>(executor, grid, [&](const Tile& partTile, Scratch& s) {
    BatchSummary tileStatus;
    if (counter.cancelled()) return tileStatus;
    Tile tile = partTile;  // in the whole DEM's rows
    tile.y0 += firstRow;
    const std::size_t n = tile.pixelCount();
    s.resize(n);
    const RasterWindow window{tile.x0, tile.y0, tile.width, tile.height};
    const RasterWindow outWindow{tile.x0, partTile.y0, tile.width, tile.height};
    if (!s.dem) s.dem.emplace(demPath);
    if (floatHeights) {
      s.floatHeights.resize(n);
      s.dem->read(1, window, s.floatHeights);
      std::copy(s.floatHeights.begin(), s.floatHeights.end(), s.heights.begin());
    } else {
      s.dem->read(1, window, s.heights);
    }
    // NaN where the DEM has no height (NaN compares equal to nothing: no nodata value).
    const std::size_t noHeight = markMissingHeights(s.heights.data(), s.noHeight.data(), n,
                                                    demNodata ? *demNodata : kNaN);
    const LineSampleOut pixels{s.line, s.sample};
    std::size_t skipped = 0;
    if (options.skipTilesOutsideImage && noHeight < n) {
      const auto toBody = [&](std::span<const int> rows, std::span<const int> columns,
                              std::span<const double> heightsM, XyzOut out) {
        mapToBody.pixels(rows, columns, heightsM, out, s.ogr);
      };
      // The bounded-error mode's cells take a tile whole or nothing.
      const int smallest = threshold > 0.0 ? std::max(tile.width, tile.height)
                                           : pipelines::kSmallestBlock;
      skipped = pipelines::markPixelsOutsideImage(toBody, solver, tile.x0, tile.y0, tile.width,
                                                  tile.height, s.heights, s.noHeight, lines,
                                                  samples, smallest, s.outside);
    }
    if (skipped == n - noHeight) {
      // Nothing left to solve; classified below as outside the image.
    } else if (threshold > 0.0) {
      dem_to_image::ApproxCounters ac;
      dem_to_image::approximateTile(mapToBody, solver, tile.x0, tile.y0, tile.width, tile.height,
                                    s.heights, s.noHeight, lines, samples, threshold, pixels,
                                    s.status, s.approx, s.ogr, ac);
      counts.interpolated += ac.interpolated;
      counts.checked(ac.largestCheckedErrorPx);
    } else {
      const XyzOut ground{s.x, s.y, s.z};
      mapToBody.tile(tile.x0, tile.y0, tile.width, tile.height, s.heights, ground, s.ogr);
      // A model without the line scanner's skipping of marked points sees no point there.
      if (skipped > 0) {
        for (std::size_t i = 0; i < n; ++i) {
          if (s.noHeight[i] == pipelines::kOutsideImage) s.x[i] = kNaN;
        }
      }
      solver.solve(XyzIn(ground), s.noHeight, tile.width, tile.height, pixels, s.status);
    }
    if (skipped > 0) {
      pipelines::settleMarkedPixels(s.noHeight, s.status, s.line);
      counts.skippedOutside += skipped;
    }

    // The image's size and the nodata value in locals: stores through double* could alias
    // the captured doubles, which would then be re-read at every pixel.
    std::size_t valid = 0, outside = 0, failed = 0;
    const unsigned char* const missingHeight = s.noHeight.data();
    const PointStatus* const pointStatus = s.status.data();
    double* const outLine = s.line.data();
    double* const outSample = s.sample.data();
    const double imageLines = lines, imageSamples = samples, outNodata = nodataValue;
    for (std::size_t i = 0; i < n; ++i) {
      bool seen = false;
      if (!missingHeight[i]) {
        const PointStatus st = pointStatus[i];
        if (st != PointStatus::ok) {
          ++tileStatus.counts[static_cast<std::size_t>(st)];
          ++failed;
          if (tileStatus.firstFailureIndex == BatchSummary::kNoFailure) {
            const std::size_t r = i / static_cast<std::size_t>(tile.width);
            const std::size_t c = i % static_cast<std::size_t>(tile.width);
            tileStatus.firstFailureIndex =
                (static_cast<std::size_t>(tile.y0) + r) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(tile.x0) + c;
            tileStatus.firstFailureStatus = st;
          }
        } else {
          const double line = outLine[i], sample = outSample[i];
          seen = line >= 0.0 && line <= imageLines && sample >= 0.0 && sample <= imageSamples;
          valid += seen ? 1 : 0;
          outside += seen ? 0 : 1;
        }
      }
      outLine[i] = seen ? outLine[i] : outNodata;
      outSample[i] = seen ? outSample[i] : outNodata;
    }
    // Counted here rather than in the loop: a counter in memory incremented pixel after pixel
    // is a chain of dependent loads and stores.
    tileStatus.counts[static_cast<std::size_t>(PointStatus::ok)] += valid + outside;
    counts.valid += valid;
    counts.demNodata += noHeight;
    counts.outsideImage += outside;
    counts.modelFailed += failed;

    queueBand(tileWriter, 1, outWindow, s.line, options.type);
    queueBand(tileWriter, 2, outWindow, s.sample, options.type);
    counter.add(n);
    return tileStatus;
  });

  tileWriter.finish();
  if (counter.cancelled()) {
    throw Error(Error::FILE_WRITE, "writing " + outPath.string() + " was cancelled", kFunction);
  }
  writer.commit();
  counter.finish();
  summary.valid = counts.valid;
  summary.demNodata = counts.demNodata;
  summary.outsideImage = counts.outsideImage;
  summary.modelFailed = counts.modelFailed;
  summary.residualEvaluations = counts.evaluations;
  summary.coldStarts = counts.coldStarts;
  summary.outsideSkipped = counts.skippedOutside;
  summary.errorThresholdPx = threshold;
  summary.interpolated = counts.interpolated;
  summary.largestCheckedErrorPx = counts.largestCheckedErrorPx;
  return summary;
}

}  // namespace swath
