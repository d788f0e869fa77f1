// swath.dem2image, swath.ortho_grid, swath.ortho: the pipelines' entry functions with the
// options of their commands, writing the same files as the CLI; a dict summary back.
#include "bindings.h"
#include "isd_documents.h"
#include "python_progress.h"
#include "python_sensor_model.h"

#include <swath/pipelines/dem_to_image.h>
#include <swath/pipelines/geolocation_grid.h>
#include <swath/pipelines/orthoimage.h>

#include <pybind11/stl.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace swath::python {
namespace {

// -co KEY=VALUE: a mapping {KEY: VALUE} or strings "KEY=VALUE", as the CLI checks them.
std::vector<std::string> creationOptionsArgument(const py::handle& options) {
  std::vector<std::string> out;
  if (options.is_none()) return out;
  if (py::isinstance<py::dict>(options)) {
    for (const auto& [key, value] : options.cast<py::dict>()) {
      out.push_back(std::string(py::str(key)) + "=" + std::string(py::str(value)));
    }
    return out;
  }
  if (py::isinstance<py::str>(options)) {
    throw py::type_error("creation_options: expected a dict or a list of 'KEY=VALUE' strings");
  }
  for (const py::handle item : options) {
    const std::string text = py::str(item);
    if (!py::isinstance<py::str>(item) || text.find('=') == std::string::npos || text.front() == '=') {
      throw py::value_error("creation_options: '" + text + "' is not KEY=VALUE");
    }
    out.push_back(text);
  }
  return out;
}

// tile="I/N" (--tile): one part of the output grid; None: the whole.
OutputPart partArgument(const py::handle& tile) {
  if (tile.is_none()) return {};
  if (!py::isinstance<py::str>(tile)) throw py::type_error("tile: expected a string 'I/N' or None");
  return parseOutputPart(tile.cast<std::string>(), "tile");
}

// --error-threshold: a finite number of pixels, 0 or more.
double thresholdArgument(double pixels) {
  if (!(pixels >= 0.0 && pixels < std::numeric_limits<double>::infinity())) {
    throw py::value_error("error_threshold: expected a finite number of pixels, 0 or more, got " +
                          std::to_string(pixels));
  }
  return pixels;
}

// What every pipeline's dict says of --tile, --skip-existing and --error-threshold.
void addRunResults(py::dict& d, const PartRows& rows, bool skipped, double thresholdPx,
                   std::size_t interpolated, double largestCheckedErrorPx) {
  d["first_row"] = rows.firstRow;
  d["part_rows"] = rows.rows;
  d["skipped"] = skipped;
  d["error_threshold"] = thresholdPx;
  d["interpolated"] = interpolated;
  d["largest_checked_error_px"] = largestCheckedErrorPx;
}

py::dict statusCounts(const BatchSummary& s) {
  py::dict counts;
  for (int i = 0; i < kPointStatusCount; ++i) {
    const auto status = static_cast<PointStatus>(i);
    counts[py::str(std::string(pointStatusName(status)))] = s.count(status);
  }
  return counts;
}

// Runs `pipeline` with the GIL released, then raises KeyboardInterrupt (or the progress
// callback's exception) if that is what stopped it.
template <class Pipeline>
auto runReleased(PythonProgress& progress, Pipeline&& pipeline) {
  try {
    py::gil_scoped_release released;
    return pipeline();
  } catch (const Error&) {
    progress.raiseIfInterrupted();
    throw;
  }
}

py::dict dem2image(const py::handle& isd, const py::handle& demArgument,
                   const py::handle& outArgument, int threads, const std::string& type,
                   double nodata, const py::handle& creationOptions, double errorThreshold,
                   const py::handle& tile, bool skipExisting, py::object progressCallback) {
  std::optional<PythonSensorModel> storage;
  const PythonSensorModel& model = PythonSensorModel::of(isd, storage);
  const std::string dem = existingPathArgument(demArgument, "dem");
  const std::string out = pathArgument(outArgument, "out");
  DemToImageOptions options;
  if (type != "Float64" && type != "Float32") {
    throw py::value_error("type: expected 'Float64' or 'Float32', got '" + type + "'");
  }
  options.type = type == "Float32" ? BandType::float32 : BandType::float64;
  options.nodata = nodata;
  options.creationOptions = creationOptionsArgument(creationOptions);
  options.errorThresholdPx = thresholdArgument(errorThreshold);
  options.part = partArgument(tile);
  options.skipExisting = skipExisting;
  // The ISD's file name in the output's metadata, as the CLI writes it.
  if (model.source != kIsdDictSource) {
    options.isdName = std::filesystem::path(model.source).filename().string();
  }
  Executor executor = executorFor(threads);
  PythonProgress progress(std::move(progressCallback));
  const DemToImageSummary s = runReleased(progress, [&] {
    return demToImage(model.model, dem, out, options, executor, progress.progress());
  });
  py::dict d;
  d["pixels"] = s.pixels;
  d["valid"] = s.valid;
  d["dem_nodata"] = s.demNodata;
  d["outside_image"] = s.outsideImage;
  d["outside_skipped"] = s.outsideSkipped;
  d["model_failed"] = s.modelFailed;
  d["model_status"] = statusCounts(s.modelStatus);
  d["separable_grid"] = s.separableGrid;
  addRunResults(d, s.rows, s.skipped, s.errorThresholdPx, s.interpolated, s.largestCheckedErrorPx);
  d["threads"] = executor.threads();
  d["warnings"] = s.warnings;
  return d;
}

py::dict orthoGrid(const py::handle& isd, const py::handle& outArgument, const py::handle& dem,
                   double height, const py::handle& image, const py::handle& vrt, int step,
                   const py::handle& creationOptions, int threads, double errorThreshold,
                   const py::handle& tile, bool skipExisting, py::object progressCallback) {
  std::optional<PythonSensorModel> storage;
  const PythonSensorModel& model = PythonSensorModel::of(isd, storage);
  GeolocationGridOptions options;
  const std::string out = pathArgument(outArgument, "out");
  if (step < 1) throw py::value_error("step: expected 1 or more, got " + std::to_string(step));
  options.step = step;
  if (!dem.is_none()) {
    if (height != 0.0) throw py::value_error("height: excluded by dem (the rays meet the DEM)");
    options.dem = existingPathArgument(dem, "dem");
  }
  options.heightM = height;
  if (!image.is_none()) options.image = existingPathArgument(image, "image");
  if (!vrt.is_none()) options.vrtPath = pathArgument(vrt, "vrt");
  options.creationOptions = creationOptionsArgument(creationOptions);
  options.errorThresholdPx = thresholdArgument(errorThreshold);
  options.part = partArgument(tile);
  options.skipExisting = skipExisting;
  Executor executor = executorFor(threads);
  PythonProgress progress(std::move(progressCallback));
  const GeolocationGridResult r = runReleased(progress, [&] {
    return writeGeolocationGrid(model.model, out, options, executor, progress.progress());
  });
  py::dict d;
  d["columns"] = r.columns;
  d["rows"] = r.rows;
  d["points"] = statusCounts(r.points);
  d["srs_wkt"] = r.srs.wkt;
  d["vrt"] = r.vrt.empty() ? py::object(py::none()) : py::object(py::str(r.vrt.string()));
  addRunResults(d, r.partRows, r.skipped, r.errorThresholdPx, r.interpolated,
                r.largestCheckedErrorPx);
  d["threads"] = executor.threads();
  d["warnings"] = r.warnings;
  return d;
}

py::dict ortho(const py::handle& isd, const py::handle& imageArgument, const py::handle& demArgument,
               const py::handle& outArgument, std::optional<double> resolution,
               std::optional<std::string> targetSrs, const std::string& resampling,
               std::optional<double> nodata, const py::handle& creationOptions, int threads,
               double errorThreshold, const py::handle& tile, bool skipExisting,
               py::object progressCallback) {
  std::optional<PythonSensorModel> storage;
  const PythonSensorModel& model = PythonSensorModel::of(isd, storage);
  const std::string image = existingPathArgument(imageArgument, "image");
  const std::string demPath = existingPathArgument(demArgument, "dem");
  const std::string out = pathArgument(outArgument, "out");
  OrthoOptions options;
  if (targetSrs) options.grid.targetSrs = Srs::fromUserInput(*targetSrs);
  if (resolution && !(*resolution > 0.0 && *resolution < std::numeric_limits<double>::infinity())) {
    throw py::value_error("tr: expected a positive number, got " + std::to_string(*resolution));
  }
  options.grid.resolution = resolution;
  const std::optional<ResampleMethod> method = resampleMethodFromName(resampling);
  if (!method) {
    throw py::value_error("resampling: expected 'near', 'bilinear' or 'cubic', got '" + resampling + "'");
  }
  options.method = *method;
  options.nodata = nodata;
  options.creationOptions = creationOptionsArgument(creationOptions);
  options.errorThresholdPx = thresholdArgument(errorThreshold);
  options.part = partArgument(tile);
  options.skipExisting = skipExisting;
  options.modelLabel = model.source;  // the CLI names the ISD as given
  Executor executor = executorFor(threads);
  PythonProgress progress(std::move(progressCallback));
  const OrthoSummary r = runReleased(progress, [&] {
    const Progress p = progress.progress();
    const DemSurface dem =
        DemSurface::fromFile(demPath, p.scaled(0.0, 0.1), DemOpening::heightsOnly);
    return writeOrthoimage(model.model, image, dem, out, options, executor, p.scaled(0.1, 1.0));
  });
  py::dict d;
  d["width"] = r.grid.width;
  d["height"] = r.grid.height;
  const GeoTransform& gt = r.grid.geoTransform;
  d["geotransform"] = py::make_tuple(gt.originX, gt.pixelWidth, gt.rowRotation, gt.originY,
                                     gt.columnRotation, gt.pixelHeight);
  d["srs_wkt"] = r.grid.srs.wkt;
  d["pixels"] = r.pixels;
  d["valid"] = r.valid;
  d["dem_nodata"] = r.demNodata;
  d["outside_skipped"] = r.outsideSkipped;
  d["ground_to_image"] = statusCounts(r.groundToImage);
  addRunResults(d, r.rows, r.skipped, r.errorThresholdPx, r.interpolated, r.largestCheckedErrorPx);
  d["seconds"] = r.seconds;
  d["threads"] = executor.threads();
  d["warnings"] = r.warnings;
  return d;
}

}  // namespace

void bindPipelines(py::module_& m) {
  m.def("dem2image", &dem2image, py::arg("isd"), py::arg("dem"), py::arg("out"),
        py::kw_only(), py::arg("threads") = 0, py::arg("type") = "Float64",
        py::arg("nodata") = std::numeric_limits<double>::quiet_NaN(),
        py::arg("creation_options") = py::none(), py::arg("error_threshold") = 0.0,
        py::arg("tile") = py::none(), py::arg("skip_existing") = false,
        py::arg("progress") = py::none(), R"doc(
The DEM-to-image lookup table, as `swath dem2image ISD DEM OUT`: for the centre of every DEM
pixel the image line and sample that see it, a GeoTIFF on the DEM's grid with bands 'line' and
'sample', nodata where no pixel sees the point.

isd: a swath.SensorModel, or an ISD path or dict. dem: a GDAL raster with an SRS, heights in
band 1. out: the GeoTIFF to write (under a temporary name, renamed when complete).
threads: 0 for every core (--threads). type: 'Float64' or 'Float32' (--type). nodata:
(--nodata, default NaN). creation_options: GDAL GeoTIFF creation options (-co), a dict or
'KEY=VALUE' strings. error_threshold: image pixels of the bounded-error mode
(--error-threshold; 0, the default: exact). tile: 'I/N', one part of the output grid (--tile).
skip_existing: leave a complete output alone (--skip-existing). progress: None or
progress(fraction, message) -> bool | None, called with the GIL held; False cancels. Ctrl-C
cancels too (KeyboardInterrupt, nothing left under out).

Returns a dict: pixels, valid, dem_nodata, outside_image, outside_skipped (of those, not
solved: blocks the image does not see), model_failed, model_status (counts per swath.Status
word), separable_grid, first_row and part_rows (the rows written), skipped, error_threshold,
interpolated, largest_checked_error_px, threads, warnings (e.g. the DEM's radii are not the
ISD's). Raises swath.Error naming the file for an unreadable DEM, an SRS it cannot use, an
output it cannot write.
)doc");
  m.def("ortho_grid", &orthoGrid, py::arg("isd"), py::arg("out"), py::kw_only(),
        py::arg("dem") = py::none(), py::arg("height") = 0.0, py::arg("image") = py::none(),
        py::arg("vrt") = py::none(), py::arg("step") = 1, py::arg("creation_options") = py::none(),
        py::arg("threads") = 0, py::arg("error_threshold") = 0.0, py::arg("tile") = py::none(),
        py::arg("skip_existing") = false, py::arg("progress") = py::none(), R"doc(
GDAL geolocation arrays of an image, as `swath ortho-grid ISD OUT`: for every step-th pixel the
longitude, latitude and height where its ray first meets the DEM (dem=) or the ISD's ellipsoid
at `height` metres; with image=, a VRT of the image with the GEOLOCATION metadata, so that
`gdalwarp -geoloc` orthorectifies it (vrt= says where; default: out with extension .vrt).

isd, creation_options, threads, error_threshold (with dem only), tile, skip_existing, progress:
as dem2image. dem and height exclude each other; image excludes tile.

Returns a dict: columns, rows, points (counts per swath.Status word), srs_wkt (of the
longitudes and latitudes), vrt (its path, or None), first_row, part_rows, skipped,
error_threshold, interpolated, largest_checked_error_px, threads, warnings.
)doc");
  m.def("ortho", &ortho, py::arg("isd"), py::arg("image"), py::arg("dem"), py::arg("out"),
        py::kw_only(), py::arg("tr") = py::none(), py::arg("t_srs") = py::none(),
        py::arg("resampling") = "bilinear", py::arg("nodata") = py::none(),
        py::arg("creation_options") = py::none(), py::arg("threads") = 0,
        py::arg("error_threshold") = 0.0, py::arg("tile") = py::none(),
        py::arg("skip_existing") = false, py::arg("progress") = py::none(), R"doc(
An orthoimage, as `swath ortho ISD IMAGE DEM OUT`: every output map pixel's ground point on the
DEM through the sensor model to the image, resampled; one Float32 band.

isd: a swath.SensorModel, or an ISD path or dict. image: the image (band 1, the ISD's size).
dem: the DEM (an SRS, heights in band 1). out: the GeoTIFF to write.
tr: output pixel size in target units (--tr; default the DEM's carried over). t_srs: output SRS,
anything GDAL's SetFromUserInput takes (--t_srs; default the DEM's). resampling: 'near',
'bilinear' or 'cubic' (-r). nodata: output nodata (default NaN). creation_options, threads,
error_threshold (on the DEM's own grid), tile, skip_existing, progress: as dem2image.

Returns a dict: width, height, geotransform (GDAL's six terms), srs_wkt, pixels, valid,
dem_nodata, outside_skipped, ground_to_image (counts per swath.Status word), first_row,
part_rows, skipped, error_threshold, interpolated, largest_checked_error_px, seconds,
threads, warnings.
)doc");
}

}  // namespace swath::python
