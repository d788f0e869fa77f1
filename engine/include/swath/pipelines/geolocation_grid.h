#pragma once
/// Orthorectification grids: for every step-th image pixel, the longitude, latitude and height
/// where its ray meets the terrain (a DEM, through DemIntersector) or the ISD's ellipsoid at a
/// constant height, written as GDAL geolocation arrays (GDAL RFC 4). With the image, a VRT
/// carrying the GEOLOCATION metadata makes `gdalwarp -geoloc` orthorectify the image with it.
///
/// The arrays: a GeoTIFF of ceil(samples / step) x ceil(lines / step) pixels, Float64 bands
/// "longitude", "latitude" (degrees, in the geographic CRS of the DEM's SRS, or of the ISD's
/// ellipsoid with --height) and "height" (metres above that CRS's ellipsoid), element (i, j) at
/// image position (sample, line) = ((i + 1/2) step, (j + 1/2) step), the centre of the block of
/// step x step pixels it stands for (GDAL's reading of PIXEL_CENTER geolocation; at step 1, the
/// pixel's own centre); nodata (kGeolocationNodata) where
/// the ray meets no ground. Longitudes are continuous across the footprint: a footprint over
/// the antimeridian gets longitudes in [0, 360) rather than a jump from +180 to -180.

#include <swath/batch_summary.h>
#include <swath/execution/executor.h>
#include <swath/execution/output_part.h>
#include <swath/progress.h>
#include <swath/sensors/sensor_model.h>
#include <swath/srs.h>
#include <swath/surface/dem_intersection.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swath {

/// The arrays' nodata: no longitude, latitude or planetary height comes near it.
inline constexpr double kGeolocationNodata = -1.0e30;

struct GeolocationGridOptions {
  /// Every step-th pixel, in both directions; step 1 gives one element per image pixel.
  int step = 1;
  /// The terrain; without one, the ISD's ellipsoid at heightM.
  std::optional<std::filesystem::path> dem;
  double heightM = 0.0;
  /// The image the arrays are for: with one, a VRT of it is written too (vrtPath).
  std::optional<std::filesystem::path> image;
  std::filesystem::path vrtPath;  ///< default: the arrays' path with extension .vrt
  std::vector<std::string> creationOptions;
  /// The part of the arrays' rows to compute and write (--tile I/N; output_part.h). A part
  /// carries a geotransform in the arrays' own pixels (x = column, y = -row; no SRS) so that
  /// `swath mosaic` and gdalbuildvrt can place it; it cannot take `image` (the VRT for
  /// gdalwarp describes the whole arrays: write it from the mosaic).
  OutputPart part;
  /// When `out` is already this output, complete: skip it (result.skipped).
  bool skipExisting = false;
  /// 0: every point's ray intersected (the default). Above 0, with a DEM, the bounded-error
  /// mode (gdalwarp's -et, in image pixels): exact intersections on a lattice of cells,
  /// interpolated between, each cell accepted only when exact checks inside it are within
  /// half this of the interpolation (engine/src/pipelines/geolocation_approx.h). Without a
  /// DEM every point is exact (the ellipsoid costs one imageToGround a point).
  double errorThresholdPx = 0.0;
};

struct GeolocationGridResult {
  int columns = 0;
  int rows = 0;                ///< of the whole arrays
  PartRows partRows;           ///< the rows written
  bool skipped = false;        ///< skipExisting found the output complete: nothing done
  std::string existing;        ///< what it found there
  BatchSummary points;
  Srs srs;                     ///< of the longitudes and latitudes
  std::filesystem::path vrt;   ///< "" when no image was given
  std::vector<std::string> warnings;  ///< e.g. DEM radii that are not the ISD's
  /// The bounded-error mode that ran (0: exact), the points it interpolated and the largest
  /// error its checks measured in the cells it accepted.
  double errorThresholdPx = 0.0;
  std::size_t interpolated = 0;
  double largestCheckedErrorPx = 0.0;
  /// With a DEM: what its searches cost (DEM samples per ray, rays warm-started).
  DemSearchCounts search;
};

/// Computes and writes the arrays to `out` (temporary name, renamed when complete; nothing under
/// the final names on failure or cancellation). Throws swath::Error naming the file or option
/// at fault: an unreadable DEM or image, a DEM without SRS, an image whose size is not the
/// ISD's, a step below 1, an unwritable output.
GeolocationGridResult writeGeolocationGrid(const SensorModel& model, const std::filesystem::path& out,
                               const GeolocationGridOptions& options, Executor& executor,
                               const Progress& progress = Progress::quiet());

}  // namespace swath
