// The synthetic scene put together: the cameras' footprints on the sphere size the DEM, the
// DEM's height at its centre is what the cameras aim at, then the ISDs and the images.

#include <swath/error.h>
#include <swath/isd_reader.h>
#include <swath/srs_transform.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "synthetic_scene_parts.h"

namespace swath {
namespace {

using namespace synthetic;

constexpr const char* kFunction = "swath::makeSyntheticScene";
constexpr int kMinSize = 16;
/// The DEM's SRS is equirectangular with its standard parallel at the equator: within 30 deg of
/// it a map metre is at most 15 % off a ground metre east-west.
constexpr double kMaxLatitudeDeg = 30.0;
constexpr int kMaxRaysPerPixelSide = 4;
/// The share of the DEM's extent that the footprints, with their parallax, take.
constexpr double kFootprintShare = 0.8;
/// The synthetic DEM's heights stay within about this (synthetic_dem.h), m.
constexpr double kReliefBoundM = 5000.0;
/// DEM pixels are rounded up to this (m), and reference heights outwards to this (m).
constexpr double kPixelRoundingM = 0.1;
constexpr double kHeightRoundingM = 100.0;

void check(const SyntheticSceneOptions& o) {
  const auto refuse = [](const std::string& why) {
    throw Error(Error::INVALID_USE, "synthetic scene: " + why, kFunction);
  };
  if (o.size < kMinSize) refuse("the size must be at least " + std::to_string(kMinSize));
  if (!(std::abs(o.centreLatitudeDeg) <= kMaxLatitudeDeg)) {
    refuse("the centre latitude must be within +-30 degrees");
  }
  if (!std::isfinite(o.centreLongitudeDeg)) refuse("the centre longitude must be finite");
  if (!(o.sun.elevationDeg > 0.0 && o.sun.elevationDeg <= 90.0) ||
      !std::isfinite(o.sun.azimuthDeg)) {
    refuse("the sun must be above the horizon (elevation in (0, 90] degrees)");
  }
  if (o.raysPerPixelSide < 1 || o.raysPerPixelSide > kMaxRaysPerPixelSide) {
    refuse("rays per pixel side must be 1 to 4");
  }
}

SensorModel modelOf(const nlohmann::json& isd, const char* name) {
  return SensorModel::fromIsd(readIsd(isd, name));
}

/// The largest distance, along map x or y from (cx, cy), of the border of either image on the
/// sphere, at heights +-kReliefBoundM: the footprint with its parallax over any relief the DEM
/// can have.
double halfExtentOnSphere(const SceneDesign& design, const Srs& srs, double cx, double cy) {
  constexpr int kSteps = 32;
  double half = 0.0;
  for (const SensorModel& model : {modelOf(lineScanIsdJson(design), "linescan.json"),
                                   modelOf(frameIsdJson(design), "frame.json")}) {
    std::vector<double> x, y, z;
    for (int i = 0; i <= kSteps; ++i) {
      const double l = model.lines() * static_cast<double>(i) / kSteps;
      const double s = model.samples() * static_cast<double>(i) / kSteps;
      for (const auto& [line, sample] :
           {std::pair{l, 0.0}, {l, 1.0 * model.samples()}, {0.0, s}, {1.0 * model.lines(), s}}) {
        for (const double height : {-kReliefBoundM, kReliefBoundM}) {
          const SensorModel::Ground g = model.imageToGroundPoint(line, sample, height);
          if (g.status != PointStatus::ok) {
            throw Error(Error::ALGORITHM, "synthetic scene: an image corner sees no ground",
                        kFunction);
          }
          x.push_back(g.xyzM[0]);
          y.push_back(g.xyzM[1]);
          z.push_back(g.xyzM[2]);
        }
      }
    }
    std::vector<PointStatus> status(x.size());
    SrsTransform::mapFromBody(srs).transform(XyzIn{x, y, z}, XyzOut{x, y, z}, status);
    for (std::size_t i = 0; i < x.size(); ++i) {
      half = std::max({half, std::abs(x[i] - cx), std::abs(y[i] - cy)});
    }
  }
  return half;
}

std::size_t countNan(const std::vector<float>& image) {
  return static_cast<std::size_t>(
      std::count_if(image.begin(), image.end(), [](float v) { return std::isnan(v); }));
}

}  // namespace

SyntheticScene makeSyntheticScene(const SyntheticSceneOptions& options, Executor& executor,
                                  const Progress& progress) {
  check(options);
  SyntheticScene scene;
  scene.options = options;

  // The DEM's centre in its map coordinates, as makeSyntheticDem finds it.
  const Srs srs = Srs::fromUserInput(kDemSrs);
  std::vector<double> cx{options.centreLongitudeDeg}, cy{options.centreLatitudeDeg};
  std::vector<PointStatus> status(1);
  SrsTransform(geographicSrsOf(srs), srs).transform(XyIn{cx, cy}, XyOut{cx, cy}, status);

  const SceneDesign sphereDesign = designScene(options, 0.0, 0.0, 0.0);
  const double half = halfExtentOnSphere(sphereDesign, srs, cx[0], cy[0]);
  SyntheticDemOptions demOptions;
  demOptions.width = options.size;
  demOptions.height = options.size;
  demOptions.pixelSizeM =
      std::ceil(2.0 * half / (kFootprintShare * options.size) / kPixelRoundingM) * kPixelRoundingM;
  demOptions.centreLongitudeDeg = options.centreLongitudeDeg;
  demOptions.centreLatitudeDeg = options.centreLatitudeDeg;
  demOptions.srs = kDemSrs;
  demOptions.seed = options.seed;
  scene.dem = makeSyntheticDem(demOptions, executor);
  const DemSurface dem(scene.dem.grid, scene.dem.heightsM);

  const GeoTransform& gt = scene.dem.grid.geoTransform;
  SceneFacts& facts = scene.facts;
  facts.centreX = gt.originX + 0.5 * scene.dem.grid.width * gt.pixelWidth;
  facts.centreY = gt.originY + 0.5 * scene.dem.grid.height * gt.pixelHeight;
  facts.centreHeightM = dem.heightAt(facts.centreX, facts.centreY);
  const double minHeight = std::floor(dem.minHeightM() / kHeightRoundingM) * kHeightRoundingM;
  const double maxHeight = std::ceil(dem.maxHeightM() / kHeightRoundingM) * kHeightRoundingM;
  const SceneDesign design = designScene(options, facts.centreHeightM, minHeight, maxHeight);
  scene.lineScanIsd = lineScanIsdJson(design);
  scene.frameIsd = frameIsdJson(design);

  scene.shadedRelief = shadedRelief(scene.dem.grid, scene.dem.heightsM, options.sun, executor);
  const DemSurface shade(scene.dem.grid, scene.shadedRelief);
  const SensorModel lineScan = modelOf(scene.lineScanIsd, "linescan.json");
  const SensorModel frame = modelOf(scene.frameIsd, "frame.json");
  ProgressCounter counter(progress, static_cast<std::size_t>(lineScan.lines() + frame.lines()),
                          "rendering the synthetic images");
  scene.lineScanImage =
      renderImage(lineScan, dem, shade, options.raysPerPixelSide, executor, counter);
  scene.frameImage = renderImage(frame, dem, shade, options.raysPerPixelSide, executor, counter);
  counter.finish();

  facts.bodyRadiusM = kMarsRadiusM;
  facts.orbitRadiusM = design.orbit.radiusM;
  facts.altitudeM = design.altitudeM;
  facts.orbitalSpeedMPerS = design.orbit.speedMPerS();
  facts.orbitalPeriodS = 2.0 * std::numbers::pi / design.orbit.meanMotionRadPerS;
  facts.inclinationDeg = std::acos(design.orbit.planeToJ2000(2, 2)) * 180.0 / std::numbers::pi;
  facts.lineScanCentreTimeS = design.centreTimeS;
  facts.lineTimeS = design.lineTimeS;
  facts.frameTimeS = design.frameTimeS;
  facts.lineScanFocalLengthMm = design.lineScan.focalLengthMm;
  facts.frameFocalLengthMm = design.frame.focalLengthMm;
  facts.lineScanPixelPitchMm = design.lineScan.pixelPitchMm;
  facts.framePixelPitchMm = design.frame.pixelPitchMm;
  facts.designGsdM = design.designGsdM;
  facts.demPixelM = demOptions.pixelSizeM;
  facts.lineScan = measureFootprint(lineScan, dem, executor);
  facts.lineScan.pixelsWithoutGround = countNan(scene.lineScanImage);
  facts.frame = measureFootprint(frame, dem, executor);
  facts.frame.pixelsWithoutGround = countNan(scene.frameImage);
  return scene;
}

SyntheticDem sceneDemAtSize(const SyntheticScene& scene, int size, Executor& executor) {
  if (size < 2) {
    throw Error(Error::INVALID_USE, "a DEM needs at least 2 x 2 pixels, not " +
                                        std::to_string(size), "swath::sceneDemAtSize");
  }
  const DemGrid& grid = scene.dem.grid;
  SyntheticDemOptions o;
  o.width = o.height = size;
  o.pixelSizeM = grid.geoTransform.pixelWidth * grid.width / size;
  o.centreLongitudeDeg = scene.options.centreLongitudeDeg;
  o.centreLatitudeDeg = scene.options.centreLatitudeDeg;
  o.srs = kDemSrs;
  o.seed = scene.options.seed;
  return makeSyntheticDem(o, executor);
}

}  // namespace swath
