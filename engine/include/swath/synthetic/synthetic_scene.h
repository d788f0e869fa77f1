#pragma once
/// A synthetic but physically sensible scene that swath makes itself (`swath synth`, the demo,
/// the pipeline tests and benchmarks): a DEM of a Mars-sized body with its shaded relief, and
/// two cameras on a circular orbit that image it, a line scanner and a frame camera, each with
/// its ISD (as ALE writes them) and the image it would take of the shaded relief.
///
/// The body is the Mars sphere of IAU_2015:49910 (R = 3396190 m, GM = 4.2828e13 m^3/s^2), turning
/// about J2000 +z at Mars's rate (IAU: 350.89198226 deg/day, prime meridian 176.63 deg at J2000),
/// so that body-fixed and J2000 differ as in a real ISD. The spacecraft flies a circular,
/// near-polar (93 deg, like MRO) descending orbit 300 km up, over the DEM's centre at the line
/// scanner's centre time. The line scanner (7 um pixels, 105 mm) keeps a fixed attitude in the
/// local orbital frame, rolled and yawed slightly; the frame camera (10 um pixels, 150 mm) is
/// exposed a few seconds later, pointed back at the same centre. Both have a small mounting
/// misalignment (the ISD's constant_rotation), modest RADIAL distortion, a 20 m GSD and
/// north-up, east-right images. The sun stands at the options' azimuth and elevation above the
/// centre.
///
/// The DEM (makeSyntheticDem) is `size` x `size` pixels, its pixel chosen so that both
/// footprints, widened by their parallax over +-5 km of relief, take 80 % of its extent: the
/// footprints themselves take about 78 % at the default size (29.1 m DEM pixels, the image GSD
/// 0.69 of one), less on small scenes, where the parallax is a larger part.
/// Every image pixel is the shaded relief (bilinear) where the pixel's ray first meets the DEM
/// (DemIntersector). The same options give the same scene, bit for bit, whatever the thread
/// count.

#include <swath/execution/executor.h>
#include <swath/progress.h>
#include <swath/synthetic/synthetic_dem.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swath {

struct SyntheticSceneOptions {
  std::uint64_t seed = 1;  ///< of the DEM's relief
  int size = 1024;         ///< image lines = samples, and DEM width = height; at least 16
  double centreLongitudeDeg = 137.4;  ///< Gale crater, east-positive, planetocentric
  double centreLatitudeDeg = -4.6;    ///< within +-30 deg (the DEM's SRS is equirectangular)
  SunDirection sun;                   ///< above the centre; elevation in (0, 90]
  /// Rays per image pixel along each axis (1: the pixel centre; 2: 2 x 2 averaged). The image
  /// GSD is finer than the DEM pixel, so the shaded relief has no detail between pixel centres
  /// and one ray a pixel does not alias; it also makes a pixel exactly the shaded relief at its
  /// centre's ground point, which is what the orthoimage must give back.
  int raysPerPixelSide = 1;
};

/// What one camera of the scene sees.
struct SceneFootprint {
  double centreLongitudeDeg = 0.0;  ///< of the image centre's ray on the DEM
  double centreLatitudeDeg = 0.0;
  double centreHeightM = 0.0;
  double gsdM = 0.0;  ///< ground distance between the centre pixel's neighbours, per pixel
  /// Bounding box of the image border's rays on the DEM, map metres of the DEM's SRS.
  double minX = 0.0, maxX = 0.0, minY = 0.0, maxY = 0.0;
  std::size_t pixelsWithoutGround = 0;  ///< rays that met no DEM (NaN in the image)
};

/// The design figures of the scene, for people and tests.
struct SceneFacts {
  double bodyRadiusM = 0.0;
  double orbitRadiusM = 0.0;
  double altitudeM = 0.0;
  double orbitalSpeedMPerS = 0.0;  ///< sqrt(GM / r)
  double orbitalPeriodS = 0.0;
  double inclinationDeg = 0.0;       ///< of the orbit plane to the J2000 equator (the body's)
  double lineScanCentreTimeS = 0.0;  ///< ET
  double lineTimeS = 0.0;            ///< line scanner integration time
  double frameTimeS = 0.0;           ///< ET of the frame exposure
  double lineScanFocalLengthMm = 0.0;
  double frameFocalLengthMm = 0.0;
  double lineScanPixelPitchMm = 0.0;
  double framePixelPitchMm = 0.0;
  double designGsdM = 0.0;  ///< pitch x altitude / focal length
  double demPixelM = 0.0;
  double centreX = 0.0;  ///< the DEM's centre, map metres
  double centreY = 0.0;
  double centreHeightM = 0.0;  ///< DEM height there, which the cameras aim at
  SceneFootprint lineScan;
  SceneFootprint frame;
};

struct SyntheticScene {
  SyntheticSceneOptions options;
  SyntheticDem dem;
  std::vector<float> shadedRelief;   ///< on dem.grid
  nlohmann::json lineScanIsd;        ///< USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL
  nlohmann::json frameIsd;           ///< USGS_ASTRO_FRAME_SENSOR_MODEL
  std::vector<float> lineScanImage;  ///< size x size, row-major (line by line)
  std::vector<float> frameImage;     ///< size x size, row-major
  SceneFacts facts;
};

/// The scene for `options`. Throws swath::Error (INVALID_USE) for a size below 16, a centre
/// latitude beyond +-30 deg, a sun below the horizon or rays per pixel side outside 1-4.
/// `progress` follows the rendering (the bulk of the time); cancelling it throws.
SyntheticScene makeSyntheticScene(const SyntheticSceneOptions& options, Executor& executor,
                                  const Progress& progress = Progress::quiet());

/// The scene's DEM evaluated again on `size` x `size` pixels over the same extent: the same
/// relief (regional terrain and craters; the rough terrain's octaves reach down to the new
/// pixels), for benchmarks and tests that want a DEM larger or smaller than the images.
/// Throws swath::Error (INVALID_USE) for a size below 2.
SyntheticDem sceneDemAtSize(const SyntheticScene& scene, int size, Executor& executor);

/// The files writeSyntheticScene makes, in `outdir`.
struct SyntheticScenePaths {
  std::filesystem::path lineScanIsd, frameIsd, dem, shadedRelief, lineScanImage, frameImage;
  std::array<std::filesystem::path, 6> all() const {
    return {lineScanIsd, frameIsd, dem, shadedRelief, lineScanImage, frameImage};
  }
};
SyntheticScenePaths syntheticScenePaths(const std::filesystem::path& outdir);

/// Writes the scene into `outdir` (created, with its parents, when missing): linescan.json,
/// frame.json, dem.tif, shaded_relief.tif (GeoTIFFs on the DEM's grid and SRS), and
/// linescan_image.tif, frame_image.tif (Float32, lines x samples of the ISDs, no
/// georeferencing). Every file is written under a temporary name first and all are renamed only
/// once all six are complete, so that a failure leaves none of them (and removes `outdir` when
/// this call created it). `creationOptions` are GDAL GeoTIFF options over the tiled/DEFLATE
/// defaults. Throws swath::Error (FILE_WRITE) naming the path when `outdir` is a file or cannot
/// be created or written.
void writeSyntheticScene(const std::filesystem::path& outdir, const SyntheticScene& scene,
                         const std::vector<std::string>& creationOptions = {},
                         const Progress& progress = Progress::quiet());

}  // namespace swath
