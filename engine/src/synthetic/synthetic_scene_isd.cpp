// The synthetic scene's ISDs, written as ALE writes them (the keys, nesting, units and orders
// of ../shared/isds/ctx_isd.json for the line scanner and messmdis_isd.json for the frame):
// positions km and km/s in J2000, quaternions w, x, y, z, radii km, times ET seconds.

#include <string>

#include "synthetic_scene_parts.h"

namespace swath::synthetic {
namespace {

using nlohmann::json;

/// ALE's unit of length; divided by rather than multiplied by its inverse, so that 3396190 m
/// is written 3396.19 exactly as the kernels give it.
constexpr double kMPerKm = 1000.0;
/// NAIF codes: Mars, its IAU body-fixed frame, J2000, and the fictitious spacecraft's frame.
constexpr int kMarsCode = 499;
constexpr int kMarsFrameCode = 10014;
constexpr int kJ2000Code = 1;
constexpr int kSpacecraftFrameCode = -990000;
constexpr const char* kPlatform = "SWATH_SYNTHETIC_ORBITER";

json vector3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json kilometres(const Eigen::Vector3d& v) {
  return json::array({v.x() / kMPerKm, v.y() / kMPerKm, v.z() / kMPerKm});
}

json quaternionWxyz(const Eigen::Quaterniond& q) {
  return json::array({q.w(), q.x(), q.y(), q.z()});
}

/// Quaternions of the rotations `rotations`, each with the sign of the previous one's
/// hemisphere: the reference interpolates quaternion components without fixing signs, so a
/// sampled rotation must not flip sign between nodes (as ALE's never do).
std::vector<Eigen::Quaterniond> continuous(const std::vector<Eigen::Matrix3d>& rotations) {
  std::vector<Eigen::Quaterniond> out;
  for (const Eigen::Matrix3d& m : rotations) {
    Eigen::Quaterniond q(m);
    q.normalize();
    if (out.empty() ? q.w() < 0.0 : q.coeffs().dot(out.back().coeffs()) < 0.0) {
      q.coeffs() = -q.coeffs();
    }
    out.push_back(q);
  }
  return out;
}

json quaternionRows(const std::vector<Eigen::Quaterniond>& quaternions) {
  json rows = json::array();
  for (const Eigen::Quaterniond& q : quaternions) rows.push_back(quaternionWxyz(q));
  return rows;
}

json rowMajor(const Eigen::Matrix3d& m) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  }
  return out;
}

/// ALE's ck/spk table bookkeeping keys.
void tableSpan(json& block, const char* prefix, const std::vector<double>& times) {
  const std::string p(prefix);
  block[p + "_table_start_time"] = times.front();
  block[p + "_table_end_time"] = times.back();
  block[p + "_table_original_size"] = times.size();
  block["ephemeris_times"] = times;
}

json bodyRotation(const SceneDesign& d, const std::vector<double>& times) {
  std::vector<Eigen::Matrix3d> rotations;
  json rates = json::array();
  for (double t : times) {
    rotations.push_back(d.body.j2000ToBody(t).toRotationMatrix());
    rates.push_back(vector3(d.body.angularVelocity()));
  }
  json block;
  block["time_dependent_frames"] = {kMarsFrameCode, kJ2000Code};
  tableSpan(block, "ck", times);
  block["quaternions"] = quaternionRows(continuous(rotations));
  block["angular_velocities"] = rates;
  block["reference_frame"] = kJ2000Code;
  return block;
}

/// J2000 -> spacecraft at `times` (ALE's instrument_pointing, time-dependent part), with the
/// spacecraft's angular velocity (J2000) and the constant spacecraft -> camera rotation.
json pointing(const CameraDesign& camera, const std::vector<double>& times,
              const std::vector<Eigen::Matrix3d>& spacecraftToJ2000,
              const Eigen::Vector3d& angularVelocity) {
  std::vector<Eigen::Matrix3d> rotations;
  json rates = json::array();
  for (const Eigen::Matrix3d& m : spacecraftToJ2000) {
    rotations.push_back(m.transpose());
    rates.push_back(vector3(angularVelocity));
  }
  json block;
  block["time_dependent_frames"] = {kSpacecraftFrameCode, kJ2000Code};
  tableSpan(block, "ck", times);
  block["quaternions"] = quaternionRows(continuous(rotations));
  block["angular_velocities"] = rates;
  block["reference_frame"] = kJ2000Code;
  block["constant_frames"] = {camera.naifCode, kSpacecraftFrameCode};
  block["constant_rotation"] = rowMajor(camera.cameraToSpacecraft.transpose());
  return block;
}

json positions(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& p,
               const std::vector<Eigen::Vector3d>& v) {
  json block;
  tableSpan(block, "spk", times);
  json rows = json::array(), rates = json::array();
  for (std::size_t i = 0; i < times.size(); ++i) {
    rows.push_back(kilometres(p[i]));
    rates.push_back(kilometres(v[i]));
  }
  block["positions"] = rows;
  block["velocities"] = rates;
  block["reference_frame"] = kJ2000Code;
  return block;
}

json instrumentPosition(const SceneDesign& d, const std::vector<double>& times) {
  std::vector<Eigen::Vector3d> p, v;
  for (double t : times) {
    p.push_back(d.orbit.positionM(t));
    v.push_back(d.orbit.velocityMPerS(t));
  }
  return positions(times, p, v);
}

json sunPosition(const SceneDesign& d, const std::vector<double>& times) {
  std::vector<Eigen::Vector3d> p, v;
  for (double t : times) {
    p.push_back(d.sunM(t));
    v.push_back(d.sunVelocityMPerS);
  }
  return positions(times, p, v);
}

std::string instrumentKey(const CameraDesign& camera, const char* what) {
  return "INS" + std::to_string(camera.naifCode) + "_" + what;
}

/// What ALE copies from the kernels: the body's constants (the pole at J2000 +z, as the scene
/// turns it) and the instrument's.
json naifKeywords(const SceneDesign& d, const CameraDesign& camera) {
  const double radiusKm = kMarsRadiusM / kMPerKm;
  json k;
  k["BODY_CODE"] = kMarsCode;
  k["BODY_FRAME_CODE"] = kMarsFrameCode;
  k["BODY499_RADII"] = {radiusKm, radiusKm, radiusKm};
  k["BODY499_POLE_RA"] = {0.0, 0.0, 0.0};
  k["BODY499_POLE_DEC"] = {90.0, 0.0, 0.0};
  k["BODY499_PM"] = {d.body.primeMeridianAtJ2000Deg, d.body.rateDegPerDay, 0.0};
  const double p = camera.pixelPitchMm;
  k[instrumentKey(camera, "FOCAL_LENGTH")] = camera.focalLengthMm;
  k[instrumentKey(camera, "PIXEL_PITCH")] = p;
  k[instrumentKey(camera, "PIXEL_LINES")] = camera.lines;
  k[instrumentKey(camera, "PIXEL_SAMPLES")] = camera.samples;
  k[instrumentKey(camera, "ITRANSL")] = camera.focal2PixelLines;
  k[instrumentKey(camera, "ITRANSS")] = camera.focal2PixelSamples;
  k[instrumentKey(camera, "BORESIGHT")] = {0.0, 0.0, 1.0};
  k[instrumentKey(camera, "BORESIGHT_LINE")] = camera.detectorCenterLine;
  k[instrumentKey(camera, "BORESIGHT_SAMPLE")] = camera.detectorCenterSample;
  k[instrumentKey(camera, "OD_K")] = camera.radialCoefficients;
  return k;
}

/// The keys both models share.
json common(const SceneDesign& d, const CameraDesign& camera) {
  const double radiusKm = kMarsRadiusM / kMPerKm;
  json isd;
  isd["isis_camera_version"] = 1;
  isd["image_lines"] = camera.lines;
  isd["image_samples"] = camera.samples;
  isd["name_platform"] = kPlatform;
  isd["name_sensor"] = camera.sensorName;
  isd["reference_height"] = {
      {"maxheight", d.maxHeightM}, {"minheight", d.minHeightM}, {"unit", "m"}};
  isd["radii"] = {{"semimajor", radiusKm}, {"semiminor", radiusKm}, {"unit", "km"}};
  isd["naif_keywords"] = naifKeywords(d, camera);
  isd["detector_sample_summing"] = 1;
  isd["detector_line_summing"] = 1;
  isd["focal_length_model"] = {{"focal_length", camera.focalLengthMm}};
  isd["detector_center"] = {{"line", camera.detectorCenterLine},
                            {"sample", camera.detectorCenterSample}};
  isd["focal2pixel_lines"] = camera.focal2PixelLines;
  isd["focal2pixel_samples"] = camera.focal2PixelSamples;
  isd["optical_distortion"] = {{"radial", {{"coefficients", camera.radialCoefficients}}}};
  isd["starting_detector_line"] = 0;
  isd["starting_detector_sample"] = 0;
  return isd;
}

}  // namespace

json lineScanIsdJson(const SceneDesign& d) {
  const CameraDesign& camera = d.lineScan;
  json isd = common(d, camera);
  isd["name_model"] = "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";
  isd["interpolation_method"] = "lagrange";
  // One rate for the whole image: line L (centre 0.5 of the first) starts at T0 + dt (L - 0.5)
  // relative to the centre time, T0 so that the centre line is the centre time.
  const std::vector<double>& times = d.lineScanNodeTimesS;
  isd["line_scan_rate"] = json::array({json::array({0.5, d.firstLineOffsetS, d.lineTimeS})});
  isd["starting_ephemeris_time"] = times.front();
  isd["center_ephemeris_time"] = d.centreTimeS;
  // The body's rotation is uniform, which slerp reproduces exactly: two nodes, as ALE writes.
  isd["body_rotation"] = bodyRotation(d, {times.front(), times.back()});
  std::vector<Eigen::Matrix3d> attitude;
  for (double t : times) attitude.push_back(d.lineScanSpacecraftToJ2000(t));
  // The local orbital frame turns about the orbit normal at the mean motion.
  const Eigen::Vector3d rate = d.orbit.meanMotionRadPerS * d.orbit.planeToJ2000.col(2);
  isd["instrument_pointing"] = pointing(camera, times, attitude, rate);
  isd["instrument_position"] = instrumentPosition(d, times);
  isd["sun_position"] = sunPosition(d, {times.front(), times.back()});
  return isd;
}

json frameIsdJson(const SceneDesign& d) {
  const CameraDesign& camera = d.frame;
  json isd = common(d, camera);
  isd["name_model"] = "USGS_ASTRO_FRAME_SENSOR_MODEL";
  isd["center_ephemeris_time"] = d.frameTimeS;
  const std::vector<double> times{d.frameTimeS};
  isd["body_rotation"] = bodyRotation(d, times);
  const Eigen::Vector3d rate = d.orbit.meanMotionRadPerS * d.orbit.planeToJ2000.col(2);
  isd["instrument_pointing"] = pointing(camera, times, {d.frameSpacecraftToJ2000()}, rate);
  isd["instrument_position"] = instrumentPosition(d, times);
  isd["sun_position"] = sunPosition(d, times);
  return isd;
}

}  // namespace swath::synthetic
