#pragma once
// The parts of the synthetic scene: its geometry, the body's rotation, the orbit, the two
// cameras and their attitudes (synthetic_scene_orbit.cpp), the ISDs written from them
// (synthetic_scene_isd.cpp) and the rendering (synthetic_scene_render.cpp); put together in
// synthetic_scene.cpp, written in synthetic_scene_write.cpp.
//
// Frames. J2000 is inertial; the body-fixed frame turns about J2000 +z. The spacecraft frame
// of the line scanner is the local orbital frame (x backwards along the velocity, z to nadir,
// y = z x x, which is east on a descending pass) after a small roll and yaw; a camera frame
// has +z along the boresight and focal-plane x, y along its x, y (the ray of focal-plane point
// (x, y) is (x, y, f), as both USGSCSM models take it: docs/sensor_conventions.md §2).

#include <swath/progress.h>
#include <swath/sensors/sensor_model.h>
#include <swath/surface/dem_surface.h>
#include <swath/synthetic/synthetic_scene.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace swath::synthetic {

/// The Mars sphere of IAU_2015:49910 (the DEM's), m.
inline constexpr double kMarsRadiusM = 3396190.0;
/// Mars's GM (Konopliv et al. 2016, Icarus 274: 42828.37 km^3/s^2), m^3/s^2.
inline constexpr double kMarsGmM3PerS2 = 4.2828e13;
/// The DEM's SRS: equirectangular on that sphere.
inline constexpr const char* kDemSrs = "IAU_2015:49910";

/// Mars's rotation, simplified to a spin about J2000 +z (the real pole is tilted; only the rate
/// and prime meridian are Mars's, IAU WGCCRE 2009: W = 176.63 + 350.89198226 d).
struct BodyRotation {
  double primeMeridianAtJ2000Deg = 176.63;
  double rateDegPerDay = 350.89198226;

  double rateRadPerS() const;
  /// Prime-meridian angle W(t), radians, reduced to [0, 2 pi).
  double angleRad(double timeS) const;
  /// J2000 -> body-fixed: the rotation about z by -W(t).
  Eigen::Quaterniond j2000ToBody(double timeS) const;
  /// The body's angular velocity in J2000 (ALE's body_rotation.angular_velocities), rad/s.
  Eigen::Vector3d angularVelocity() const;
};

/// A circular Keplerian orbit: radius r, mean motion n = sqrt(GM / r^3), and the orbit plane's
/// axes in J2000 (columns: the direction at argument of latitude 0, the one at 90 deg, the
/// orbit normal).
struct CircularOrbit {
  Eigen::Matrix3d planeToJ2000 = Eigen::Matrix3d::Identity();
  double radiusM = 0.0;
  double meanMotionRadPerS = 0.0;
  double epochS = 0.0;              ///< ET at which the argument of latitude is latitudeAtEpochRad
  double latitudeAtEpochRad = 0.0;  ///< argument of latitude at epochS

  double speedMPerS() const { return radiusM * meanMotionRadPerS; }
  Eigen::Vector3d positionM(double timeS) const;
  Eigen::Vector3d velocityMPerS(double timeS) const;
  /// The local orbital frame's axes in J2000 (columns x backwards, y, z to nadir).
  Eigen::Matrix3d localFrameToJ2000(double timeS) const;
};

/// One camera's interior, as its ISD gives it.
struct CameraDesign {
  std::string sensorName;
  int naifCode = 0;
  int lines = 0;
  int samples = 0;
  double pixelPitchMm = 0.0;
  double focalLengthMm = 0.0;
  std::array<double, 3> focal2PixelLines{};
  std::array<double, 3> focal2PixelSamples{};
  double detectorCenterLine = 0.0;
  double detectorCenterSample = 0.0;
  std::array<double, 3> radialCoefficients{};  ///< RADIAL k0, k1, k2 (mm^0, mm^-2, mm^-4)
  /// Camera -> spacecraft axes: the mounting (a small misalignment). The ISD's
  /// constant_rotation is its transpose (spacecraft -> camera).
  Eigen::Matrix3d cameraToSpacecraft = Eigen::Matrix3d::Identity();
};

struct SceneDesign {
  BodyRotation body;
  CircularOrbit orbit;
  double altitudeM = 0.0;
  double inclinationDeg = 0.0;
  double designGsdM = 0.0;
  Eigen::Vector3d targetBodyM = Eigen::Vector3d::Zero();  ///< what both boresights meet
  double minHeightM = 0.0;                                ///< the ISDs' reference_height
  double maxHeightM = 0.0;

  CameraDesign lineScan;
  double centreTimeS = 0.0;  ///< the line scanner's centre line (the image centre)
  double lineTimeS = 0.0;    ///< integration time
  /// Start of the first line relative to centreTimeS (-lineTimeS x lines / 2), so that the
  /// centre line's time is centreTimeS exactly.
  double firstLineOffsetS = 0.0;
  std::vector<double> lineScanNodeTimesS;  ///< ephemeris and pointing nodes, over the image
  /// Line-scanner spacecraft axes in the local orbital frame (the roll and yaw).
  Eigen::Matrix3d lineScanSteering = Eigen::Matrix3d::Identity();

  CameraDesign frame;
  double frameTimeS = 0.0;
  /// Frame camera axes in J2000 at frameTimeS (boresight on the target).
  Eigen::Matrix3d frameCameraToJ2000 = Eigen::Matrix3d::Identity();

  Eigen::Vector3d sunAtCentreTimeM = Eigen::Vector3d::Zero();  ///< J2000, from the body centre
  Eigen::Vector3d sunVelocityMPerS = Eigen::Vector3d::Zero();  ///< J2000

  /// Spacecraft -> J2000 of the line scanner at t (local frame, then the steering).
  Eigen::Matrix3d lineScanSpacecraftToJ2000(double timeS) const;
  /// The same for the frame camera's spacecraft (its one attitude).
  Eigen::Matrix3d frameSpacecraftToJ2000() const;
  Eigen::Vector3d sunM(double timeS) const {
    return sunAtCentreTimeM + sunVelocityMPerS * (timeS - centreTimeS);
  }
};

/// The scene's geometry for `options`: the cameras aim at the point of the body at the DEM
/// centre's longitude and latitude, `aimHeightM` above the sphere; reference heights from
/// `minHeightM` to `maxHeightM`.
SceneDesign designScene(const SyntheticSceneOptions& options, double aimHeightM, double minHeightM,
                        double maxHeightM);

/// The two ISDs of a design, every key as ALE writes it.
nlohmann::json lineScanIsdJson(const SceneDesign& design);
nlohmann::json frameIsdJson(const SceneDesign& design);

/// The image `model` takes of the shaded relief `shade` (a DemSurface on the DEM's grid, read
/// as a bilinear sampler) over the terrain `dem`: each pixel the mean over its
/// raysPerPixelSide^2 rays of the shade where the ray first meets the DEM; NaN when one of them
/// meets none. Adds each image row done to `progress`; throws swath::Error when it cancels.
std::vector<float> renderImage(const SensorModel& model, const DemSurface& dem,
                               const DemSurface& shade, int raysPerPixelSide, Executor& executor,
                               ProgressCounter& progress);

/// What `model` sees of `dem`: the centre's ground point, the GSD there, the border's box.
SceneFootprint measureFootprint(const SensorModel& model, const DemSurface& dem,
                                Executor& executor);

}  // namespace swath::synthetic
