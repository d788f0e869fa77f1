#include <swath/pipelines/geolocation_grid.h>

#include "pipelines/geolocation_approx.h"
#include "pipelines/parallel_transform.h"
#include "pipelines/part_output.h"
#include "pipelines/tile_writer.h"

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/pipelines/output_defaults.h>
#include <swath/geolocation_vrt.h>
#include <swath/output_file.h>
#include <swath/raster.h>
#include <swath/srs_transform.h>
#include <swath/surface/dem_intersection.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

namespace swath {

namespace {

constexpr const char* kFunction = "writeGeolocationGrid";
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

Srs srsOfEllipsoid(const EllipsoidRadii& r) {
  std::ostringstream definition;
  definition.precision(17);
  definition << "+proj=longlat +a=" << r.semiMajorM << " +b=" << r.semiMinorM << " +no_defs";
  return Srs::fromUserInput(definition.str());
}

/// One band of rows of the arrays: the pixels they sample and where those see the ground.
struct RowBand {
  std::vector<double> line, sample, x, y, z, mapX, mapY, height;
  std::vector<PointStatus> status, transformStatus;

  void resize(std::size_t n) {
    for (auto* v : {&line, &sample, &x, &y, &z, &mapX, &mapY, &height}) v->resize(n);
    status.resize(n);
  }
};

/// Whether the image's footprint (a 33 x 33 grid of its pixels on the ellipsoid at heightM)
/// has longitudes on both sides of +-180 degrees, spanning more than half a turn: the
/// antimeridian, not a view of half the planet.
bool straddlesAntimeridian(const SensorModel& model, double heightM, Executor& executor) {
  constexpr int kAcross = 33;
  std::vector<double> line, sample;
  for (int j = 0; j < kAcross; ++j) {
    for (int i = 0; i < kAcross; ++i) {
      line.push_back(model.lines() * (j / (kAcross - 1.0)));
      sample.push_back(model.samples() * (i / (kAcross - 1.0)));
    }
  }
  const std::size_t n = line.size();
  std::vector<double> x(n), y(n), z(n);
  std::vector<PointStatus> status(n);
  const double h[1] = {heightM};
  model.imageToGround(executor, {line, sample}, h, {x, y, z}, {}, status);
  double west = 360.0, east = -360.0;
  bool nearMinus180 = false, nearPlus180 = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (status[k] != PointStatus::ok) continue;
    const double lon = std::atan2(y[k], x[k]) * kDegPerRad;
    west = std::min(west, lon);
    east = std::max(east, lon);
    nearMinus180 |= lon < -90.0;
    nearPlus180 |= lon > 90.0;
  }
  return nearMinus180 && nearPlus180 && east - west > 180.0;
}

}  // namespace

GeolocationGridResult writeGeolocationGrid(const SensorModel& model, const std::filesystem::path& out,
                               const GeolocationGridOptions& options, Executor& executor,
                               const Progress& progress) {
  if (options.step < 1) {
    throw Error(Error::INVALID_USE, "--step must be at least 1, not " + std::to_string(options.step),
                kFunction);
  }
  if (!(std::isfinite(options.errorThresholdPx) && options.errorThresholdPx >= 0.0)) {
    throw Error(Error::INVALID_USE,
                "the error threshold must be a finite number of pixels, 0 or more, not " +
                    std::to_string(options.errorThresholdPx),
                kFunction);
  }
  if (!std::isfinite(options.heightM)) {
    throw Error(Error::INVALID_USE, "--height must be a finite number of metres", kFunction);
  }
  if (options.image && !options.part.whole()) {
    throw Error(Error::INVALID_USE,
                "--image cannot go with --tile " + options.part.text() +
                    ": the image's VRT for gdalwarp describes the whole arrays; run the parts "
                    "without --image, mosaic them, and write the VRT from the mosaic",
                kFunction);
  }
  if (options.image) {
    if (!options.vrtPath.empty() ? options.vrtPath == out
                                 : std::filesystem::path(out).replace_extension(".vrt") == out) {
      throw Error(Error::INVALID_USE,
                  "the arrays " + out.string() + " and the image's VRT would be the same file",
                  kFunction);
    }
    const RasterReader image(*options.image);
    if (image.width() != model.samples() || image.height() != model.lines()) {
      throw Error(Error::INVALID_USE,
                  "image " + options.image->string() + ": it is " +
                      std::to_string(image.height()) + " lines x " +
                      std::to_string(image.width()) + " samples, but the ISD describes " +
                      std::to_string(model.lines()) + " lines x " +
                      std::to_string(model.samples()) + " samples",
                  kFunction);
    }
  }

  GeolocationGridResult result;
  result.columns = (model.samples() + options.step - 1) / options.step;
  result.rows = (model.lines() + options.step - 1) / options.step;

  RasterSpec spec;
  spec.width = result.columns;
  spec.height = result.rows;
  spec.bandDescriptions = {"longitude", "latitude", "height"};
  spec.type = BandType::float64;
  spec.nodata = kGeolocationNodata;
  spec.creationOptions = withUserOptions(kGeolocationCreationOptions, options.creationOptions);
  spec.compressionThreads = executor.threads();
  // Row bands are the whole arrays' blocks, whatever part is written.
  const int rowsPerBand = std::max(1, std::min(blockSizeFor(spec).height, result.rows));
  result.partRows = partRows(options.part, result.rows, rowsPerBand);
  const int firstRow = result.partRows.firstRow;
  const int endRow = firstRow + result.partRows.rows;
  if (!options.part.whole()) spec = pipelines::partSpec(spec, result.partRows);
  // Before the DEM is read: a skipped part costs nothing.
  pipelines::SkipDecision skip = pipelines::decideSkip(out, spec, options.skipExisting);
  if (skip.skip) {
    result.skipped = true;
    result.existing = skip.description;
    return result;
  }
  result.warnings = skip.warnings;

  std::optional<DemSurface> dem;
  std::unique_ptr<DemIntersector> intersector;
  std::optional<pipelines::ParallelTransform> toGeographic;
  const EllipsoidRadii radii = model.ellipsoid();
  if (options.dem) {
    dem = DemSurface::fromFile(*options.dem, progress.scaled(0.0, 0.05));
    const RadiiComparison radiiCheck =
        compareRadii(dem->grid().srs, radii.semiMajorM, radii.semiMinorM);
    if (!radiiCheck.agree) result.warnings.push_back(radiiCheck.warning);
    intersector = std::make_unique<DemIntersector>(model, *dem);
    result.srs = geographicSrsOf(dem->grid().srs);
    if (dem->grid().srs.kind != SrsKind::geographic) {
      toGeographic.emplace(SrsTransform(dem->grid().srs, result.srs));
    }
  } else {
    result.srs = srsOfEllipsoid(radii);
  }

  RasterWriter writer(out, spec);
  pipelines::markPart(writer, options.part, result.partRows);
  writer.setMetadataItem("SWATH_GEOLOCATION_SRS", result.srs.wkt);
  writer.setMetadataItem("SWATH_STEP", std::to_string(options.step));
  writer.setMetadataItem("SWATH_SURFACE", options.dem ? "DEM " + options.dem->filename().string()
                                                      : "ellipsoid height " + std::to_string(options.heightM));

  const bool overAntimeridian = straddlesAntimeridian(model, options.heightM, executor);
  const bool approximate = intersector && options.errorThresholdPx > 0.0;
  pipelines::GeolocationApproxCounters approx;
  // Row bands are written by a thread of their own while the next band computes.
  pipelines::TileWriter tileWriter(writer, 6);
  RowBand band;
  const Progress computing = progress.scaled(options.dem ? 0.05 : 0.0, 0.95);
  for (int row0 = firstRow; row0 < endRow; row0 += rowsPerBand) {
    const int rows = std::min(rowsPerBand, endRow - row0);
    const std::size_t n = static_cast<std::size_t>(rows) * result.columns;
    band.resize(n);
    for (int j = 0; j < rows; ++j) {
      for (int i = 0; i < result.columns; ++i) {
        const std::size_t k = static_cast<std::size_t>(j) * result.columns + i;
        band.line[k] = (row0 + j + 0.5) * options.step;
        band.sample[k] = (i + 0.5) * options.step;
      }
    }
    BatchSummary s;
    if (intersector) {
      const DemHitsOut hits{XyzOut{band.x, band.y, band.z}, band.mapX, band.mapY, band.height};
      if (approximate) {
        s = pipelines::approximateBand(*intersector, *dem, executor, rows, result.columns,
                                       options.step, options.errorThresholdPx,
                                       {band.line, band.sample}, hits, band.status, approx);
      } else {
        s = intersector->intersect(executor, {band.line, band.sample}, hits, band.status);
      }
      // On an equirectangular DEM the longitudes and latitudes come in closed form, as the
      // search itself found them; elsewhere by OGR.
      if (toGeographic && !intersector->geographicFromMap(band.mapX, band.mapY)) {
        // A point the transformation fails on is NaN, written as nodata below.
        band.transformStatus.resize(n);
        toGeographic->transform(executor, XyIn{band.mapX, band.mapY},
                                XyOut{band.mapX, band.mapY}, band.transformStatus);
      }
    } else {
      const double h[1] = {options.heightM};
      s = model.imageToGround(executor, {band.line, band.sample}, h, {band.x, band.y, band.z}, {},
                              band.status);
      executor.forEachSlice(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          if (band.status[k] != PointStatus::ok) continue;
          const GeodeticPoint g = geodeticFromBody(band.x[k], band.y[k], band.z[k],
                                                   radii.semiMajorM, radii.semiMinorM, 1e-9);
          band.mapX[k] = g.longitudeRad * kDegPerRad;
          band.mapY[k] = g.latitudeRad * kDegPerRad;
          band.height[k] = g.heightM;
        }
      });
    }
    result.points.merge(s.offsetBy(static_cast<std::size_t>(row0) * result.columns));
    for (std::size_t k = 0; k < n; ++k) {
      if (band.status[k] != PointStatus::ok || !std::isfinite(band.mapX[k]) ||
          !std::isfinite(band.mapY[k])) {
        band.mapX[k] = band.mapY[k] = band.height[k] = kGeolocationNodata;
      } else if (overAntimeridian && band.mapX[k] < 0.0) {
        band.mapX[k] += 360.0;
      }
    }
    const RasterWindow window{0, row0 - firstRow, result.columns, rows};
    int index = 1;
    for (std::vector<double>* values : {&band.mapX, &band.mapY, &band.height}) {
      pipelines::TileWriter::Band out = tileWriter.take();
      out.band = index++;
      out.window = window;
      out.floats.clear();
      out.doubles.swap(*values);  // the pool's buffer comes back, resized for the next band
      tileWriter.push(std::move(out));
    }
    if (!computing(static_cast<double>(row0 + rows - firstRow) / result.partRows.rows,
                   "ortho-grid")) {
      throw Error(Error::FILE_WRITE, "ortho-grid was cancelled; nothing written to " + out.string(),
                  kFunction);
    }
  }

  tileWriter.finish();
  // The VRT first, the arrays it names second: a failure of either leaves neither.
  if (options.image) {
    result.vrt = options.vrtPath.empty() ? std::filesystem::path(out).replace_extension(".vrt")
                                         : options.vrtPath;
    writeGeolocationVrt(*options.image,
                        GeolocationLayout{out, 1, 2, options.step, result.srs}, result.vrt);
  }
  try {
    writer.commit();
  } catch (const Error&) {
    if (!result.vrt.empty()) withdrawOutput(result.vrt);
    throw;
  }
  progress(1.0, "ortho-grid");
  if (intersector) result.search = intersector->counts();
  if (approximate) {
    result.errorThresholdPx = options.errorThresholdPx;
    result.interpolated = approx.interpolated;
    result.largestCheckedErrorPx = approx.largestCheckedErrorPx;
  }
  return result;
}

}  // namespace swath
