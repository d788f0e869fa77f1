#pragma once
/// Orthoimages: an image resampled onto a map grid through a DEM and the image's sensor model
/// (swath ortho).
///
/// For every output pixel centre (x, y) in the output SRS:
///   1. (x, y) -> the DEM's map coordinates (batch SrsTransform, when the output SRS is not the
///      DEM's);
///   2. the DEM height there (DemSurface::heightAt, bilinear between DEM pixel centres; on the
///      DEM's own grid, the DEM pixel's height itself);
///   3. map (x, y, height) -> body-fixed (X, Y, Z) through the DEM's own ellipsoid: the closed
///      form bodyFromGeodetic over the grid's column longitudes and row latitudes when the
///      output grid is the DEM's and its SRS is separable (separableGeodeticGrid), otherwise
///      one batch OGR transformation per tile (SrsTransform::bodyFromMap, a clone per worker);
///   4. the sensor model's groundToImage: a line scanner's through dem2image's fast projector,
///      warm-started from pixel to pixel along the tile's rows (within 1e-8 px of the cold
///      solution), a frame camera's as a batch per tile;
///   5. the image resampled at that (line, sample) (resample.h: nearest, bilinear, cubic).
/// An output pixel is nodata where the DEM is nodata or off the DEM, the model's status is not
/// ok, the point is outside [0, lines] x [0, samples], or the resampling needs an image pixel
/// that is nodata.
///
/// The output grid (orthoGrid):
/// - neither a target SRS nor a resolution: the DEM's grid (size, geotransform, SRS);
/// - otherwise, in the target SRS (the DEM's when none is given): the bounding box of the DEM's
///   extent there, found by transforming 64 points along each of the DEM's four outer edges
///   and a 17 x 17 grid inside it (so that an extreme inside the DEM, such as a pole, is seen)
///   through OGR; pixels square, of the given resolution in target units, or, by default, the
///   DEM's pixel carried over: sqrt(|det J|) of the Jacobian of the DEM map -> target map
///   transformation at the DEM's centre times the DEM's pixel area (the side of a square of the
///   same area); the box snapped outwards to whole multiples of the resolution (as gdalwarp's
///   -tap), north up. Points OGR cannot transform are left out of the box; a box that crosses
///   the antimeridian of a geographic target is not split (it spans the longitudes between).
///
/// The image: band 1, read as Float32, its nodata value (when it has one) and NaNs as nodata;
/// its size must be the ISD's lines x samples. It is read by windows, not whole: each tile reads
/// the bounding box of its points' (line, sample) widened by the kernel's reach
/// (resampleSupport), through a RasterReader of its own worker thread, so memory stays that of
/// a few windows whatever the image's size (a window is about a tile's size times the ratio of
/// output to image pixel sizes, on each side).
///
/// Resampling is point sampling at the pixel centre's image point, with the kernel at the
/// image's own scale: an output pixel much larger than the image's takes no average over the
/// image pixels it covers (gdalwarp widens its kernels when it reduces; swath does not), so an
/// orthoimage coarser than its image aliases. Use an output resolution near the image's.
///
/// Output: one Float32 band (description "orthoimage"), GeoTIFF through RasterWriter
/// (temporary name, renamed on success; nothing under the final name on failure or
/// cancellation), written by tiles of the writer's block size by a writer thread fed through
/// a bounded queue while the workers compute (no lock on their path). Every pixel is computed on its own, so the file is the same bit for bit whatever
/// the thread count.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>
#include <swath/execution/output_part.h>
#include <swath/progress.h>
#include <swath/resample.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs.h>
#include <swath/surface/dem_grid.h>
#include <swath/surface/dem_surface.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swath {

struct OrthoGridOptions {
  /// The output SRS; none: the DEM's. Must be of the DEM's body.
  std::optional<Srs> targetSrs;
  /// The output pixel size in target units (metres, or degrees for a geographic SRS); none:
  /// the DEM's carried over.
  std::optional<double> resolution;
};

/// The output grid for `dem` (rule above). Throws swath::Error (INVALID_USE) naming the SRS when
/// OGR finds no transformation between the DEM's SRS and the target (another body), when no
/// point of the DEM's extent transforms, or for a resolution that is not positive and finite
/// or gives a grid of more than 2^31 pixels a side.
DemGrid orthoGrid(const DemSurface& dem, const OrthoGridOptions& options);

struct OrthoOptions {
  OrthoGridOptions grid;
  ResampleMethod method = ResampleMethod::bilinear;
  /// The output's nodata value; none: NaN.
  std::optional<double> nodata;
  /// GeoTIFF creation options (RasterSpec::creationOptions).
  std::vector<std::string> creationOptions;
  /// What the message calls the model when the image's size is not its (the CLI: the ISD).
  std::string modelLabel = "the sensor model";
  /// 0: every pixel's image point solved exactly (the default). Above 0, on the DEM's own
  /// grid, dem2image's bounded-error mode (DemToImageOptions::errorThresholdPx) gives the image
  /// points, within this many image pixels of the exact ones; on any other grid every pixel is
  /// still solved exactly (the summary's interpolated count says 0).
  double errorThresholdPx = 0.0;
  /// The part of the output grid to compute and write (--tile I/N; output_part.h): whole rows
  /// of the output's tiles, georeferenced as that part of the whole grid.
  OutputPart part;
  /// When `out` is already this output, complete: skip it (summary.skipped).
  bool skipExisting = false;
  /// Blocks of output pixels whose boundary shows that no image pixel sees them are written
  /// as nodata without solving their pixels (engine/src/pipelines/outside_tile.h); false
  /// solves every pixel (for tests that compare).
  bool skipTilesOutsideImage = true;
};

struct OrthoSummary {
  DemGrid grid;              ///< the whole output grid
  PartRows rows;             ///< its rows written
  bool skipped = false;      ///< skipExisting found the output complete: nothing done
  std::string existing;      ///< what it found there
  std::size_t pixels = 0;    ///< computed (the part's, with --tile)
  std::size_t valid = 0;     ///< pixels with a value (not nodata)
  std::size_t demNodata = 0; ///< pixels without a DEM height
  /// Pixels with a height told outside the image from the boundary of a block of them, not
  /// solved (their status counted ok, as solving them would).
  std::size_t outsideSkipped = 0;
  /// The model's groundToImage statuses over the pixels that had a ground point.
  BatchSummary groundToImage;
  double seconds = 0.0;  ///< wall time of the whole run, I/O included
  /// The bounded-error mode's threshold (0: exact), the pixels whose image point it
  /// interpolated, and the largest error its checks measured in the cells it accepted.
  double errorThresholdPx = 0.0;
  std::size_t interpolated = 0;
  double largestCheckedErrorPx = 0.0;
  /// For the user: the DEM's radii not being the model's (compareRadii).
  std::vector<std::string> warnings;
};

/// "near" (GDAL's -r name) or "nearest", "bilinear", "cubic"; nothing for any other name.
std::optional<ResampleMethod> resampleMethodFromName(std::string_view name);
const char* resampleMethodName(ResampleMethod method);

/// Writes the orthoimage of `image` (seen by `model`) on `dem` to `out` (rules above).
/// Throws swath::Error naming the file: FILE_READ when the image cannot be read or its size is
/// not the model's; FILE_WRITE when `out` cannot be written or the run was cancelled through
/// `progress`; INVALID_USE from orthoGrid. Nothing is left under `out` when it throws.
OrthoSummary writeOrthoimage(const SensorModel& model, const std::filesystem::path& image,
                             const DemSurface& dem, const std::filesystem::path& out,
                             const OrthoOptions& options, Executor& executor,
                             const Progress& progress = Progress::quiet());

}  // namespace swath
