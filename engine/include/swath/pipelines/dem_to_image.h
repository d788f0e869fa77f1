#pragma once
/// The DEM-to-image lookup table (`swath dem2image`): for the centre of every pixel of a DEM,
/// the image line and sample that see it, as a GeoTIFF on the DEM's own grid (same size,
/// geotransform and SRS) with two bands, "line" and "sample".
///
/// Image coordinates are CSM's, which are GDAL's pixel/line convention: (line, sample) =
/// (0, 0) is the top-left CORNER of the image's first pixel, (0.5, 0.5) its centre, line
/// growing down the image and sample across it; a point is seen when 0 <= line <= lines and
/// 0 <= sample <= samples. The output says so in its metadata (SWATH_IMAGE_COORDINATES), with
/// the ISD's file name and the image size.
///
/// A pixel gets the nodata value in both bands when no image pixel sees its point: the DEM has
/// no height there (its nodata value, or NaN), the point is outside the image, or the sensor
/// model found no pixel for it (groundToImage's status is not ok: behind the camera, outside
/// the distortion's domain, no convergence). The summary counts each reason.
///
/// The DEM's heights are above the DEM's own ellipsoid or sphere, and its map coordinates go to
/// body-fixed X, Y, Z through that ellipsoid: in closed form (ellipsoid.h, bodyFromGeodetic)
/// on a separable grid (geographic or equirectangular, north-up: separableGeodeticGrid),
/// otherwise through OGR's batch transformation, one call per tile. When the DEM's radii are
/// not the ISD's the summary carries compareRadii's warning.
///
/// Work is cut into tiles aligned with the output's GeoTIFF blocks and run under the
/// Executor. No lock is on the workers' path: each worker reads its DEM windows through a
/// dataset of its own (a GDAL dataset is not thread-safe, separate ones are), and hands its
/// finished bands to a writer thread through a bounded queue (a few tiles a worker), which
/// alone touches the output's dataset; GDAL compresses with as many threads. Memory is then
/// GDAL's block cache (which the CLI bounds, --cache) plus a few tiles a thread, whatever the
/// DEM's size. The line scanner's
/// groundToImage goes through a fast projector (engine/src/sensors/line_scan_projector.h: the
/// model's pose as exact per-piece polynomials, Newton in the closed-form distortion plane), each
/// point warm-started from its neighbours in the same tile (neighbouring DEM pixels are seen
/// by neighbouring image lines), about one pose evaluation a point, within 1e-8 px of the
/// model's exact groundToImage, to which it hands any point it cannot settle. The chains never
/// leave a tile, so the output is identical bit for bit for any thread count. The frame
/// camera's groundToImage is closed-form up to its distortion and runs as a batch per tile.
///
/// Output is written under a temporary name and renamed on success (RasterWriter): a failed
/// or cancelled run throws swath::Error and leaves nothing under the output's name.

#include <swath/execution/executor.h>
#include <swath/execution/output_part.h>
#include <swath/progress.h>
#include <swath/raster.h>
#include <swath/sensors/sensor_model.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace swath {

/// How map coordinates become body-fixed points.
enum class MapToBodyPath {
  automatic,  ///< closed form on a separable grid, OGR otherwise
  ogr,        ///< OGR's batch transformation always (slower; for checks)
};

struct DemToImageOptions {
  BandType type = BandType::float64;
  /// Written where no pixel sees the point, and declared as the bands' nodata value.
  double nodata = std::numeric_limits<double>::quiet_NaN();
  /// GDAL GeoTIFF creation options "KEY=VALUE", over RasterWriter's tiled/DEFLATE defaults.
  std::vector<std::string> creationOptions;
  /// The ISD's file name, for the output's metadata (SWATH_ISD); empty: not written.
  std::string isdName;
  MapToBodyPath mapToBody = MapToBodyPath::automatic;
  /// 0: every pixel solved exactly (the default). Above 0, the bounded-error mode (gdalwarp's
  /// -et, in image pixels): exact solutions on a lattice of cells, interpolated between, each
  /// cell accepted only when exact checks inside it are within half this of the
  /// interpolation, else subdivided; cells with DEM nodata or no solution, and pixels within
  /// this of the image's edge, solved exactly (engine/src/pipelines/dem_to_image_approx.h).
  double errorThresholdPx = 0.0;
  /// The part of the DEM's grid to compute and write (--tile I/N; output_part.h): whole rows
  /// of the output's tiles, georeferenced as that part of the whole.
  OutputPart part;
  /// When `outPath` is already this output, complete: skip it (summary.skipped).
  bool skipExisting = false;
  /// Blocks of pixels whose boundary shows that no image pixel sees them are written as nodata
  /// without solving their pixels (engine/src/pipelines/outside_tile.h); false solves every
  /// pixel (for tests that compare).
  bool skipTilesOutsideImage = true;
};

struct DemToImageSummary {
  std::size_t pixels = 0;           ///< DEM pixels computed (the part's, with --tile)
  PartRows rows;                    ///< the DEM rows written
  bool skipped = false;             ///< skipExisting found the output complete: nothing done
  std::string existing;             ///< what it found there
  std::size_t valid = 0;            ///< with a line and sample
  std::size_t demNodata = 0;        ///< DEM's nodata value or NaN height
  std::size_t outsideImage = 0;     ///< a pixel was found, outside [0, lines] x [0, samples]
  std::size_t modelFailed = 0;      ///< groundToImage's status not ok (or no body-fixed point)
  /// groundToImage's status of the points that have one (DEM nodata excluded).
  BatchSummary modelStatus;
  /// Line-scanner solves: the fast projector's pose evaluations, and how many points it
  /// handed to the model's exact, cold-started groundToImage.
  std::size_t residualEvaluations = 0;
  std::size_t coldStarts = 0;
  bool separableGrid = false;       ///< the closed-form map -> body-fixed path was taken
  /// Of outsideImage, the pixels told from the boundary of a block of them, not solved.
  std::size_t outsideSkipped = 0;
  /// The bounded-error mode's threshold (0: the exact mode ran), how many pixels it
  /// interpolated, and the largest error its checks measured in the cells it accepted.
  double errorThresholdPx = 0.0;
  std::size_t interpolated = 0;
  double largestCheckedErrorPx = 0.0;
  std::vector<std::string> warnings;
};

/// Writes the lookup table of `model` over the DEM at `demPath` (band 1; SRS required) to
/// `outPath`. Throws swath::Error naming the file: FILE_READ (DEM unreadable, no SRS),
/// FILE_WRITE (output not writable, or the run cancelled through `progress`), INVALID_USE (no
/// transformation between the DEM's SRS and its body-fixed frame).
DemToImageSummary demToImage(const SensorModel& model, const std::filesystem::path& demPath,
                             const std::filesystem::path& outPath,
                             const DemToImageOptions& options, Executor& executor,
                             const Progress& progress = Progress::quiet());

/// The body-fixed points (m) of the pixel centres of `window` of band 1 of `dem`, as the
/// pipeline computes them (NaN where the DEM has no height), row-major; `separable` says
/// whether the closed form was used. For checks and tools: the pipeline itself works a tile
/// at a time.
struct DemBodyPoints {
  std::vector<double> x, y, z;
  bool separable = false;
};
DemBodyPoints demBodyPoints(const RasterReader& dem, const RasterWindow& window,
                            MapToBodyPath path = MapToBodyPath::automatic);

/// The metadata key of the image-coordinate convention, and its value.
inline constexpr const char* kImageCoordinatesKey = "SWATH_IMAGE_COORDINATES";
inline constexpr const char* kImageCoordinatesValue =
    "CSM/GDAL pixel-is-area: (line, sample) = (0, 0) is the top-left corner of the first "
    "image pixel, (0.5, 0.5) its centre; line down, sample across";

}  // namespace swath
