#pragma once
// ISDs the io tests build themselves: a complete line-scan ISD (with every key a seed getter
// reads, SAR keys included) and a complete frame ISD, small enough to damage one key at a time.

#include <nlohmann/json.hpp>

namespace swath::test {

inline nlohmann::json completeLineScanIsd() {
  using nlohmann::json;
  json positions = json::array();
  json velocities = json::array();
  json quaternions = json::array();
  json rates = json::array();
  json times = json::array();
  // A circular orbit at 1100 km around a 1000 km sphere, 20 nodes 0.1 s apart.
  for (int i = 0; i < 20; ++i) {
    const double t = 0.1 * i;
    const double a = 0.001 * t;
    positions.push_back({1100.0 * std::cos(a), 0.0, 1100.0 * std::sin(a)});
    velocities.push_back({-1.1 * std::sin(a), 0.0, 1.1 * std::cos(a)});
    quaternions.push_back({0.0, std::sin(0.25 + 0.01 * i), 0.0, std::cos(0.25 + 0.01 * i)});
    rates.push_back({0.0, 0.0, 0.001});
    times.push_back(1000.0 + t);
  }
  return json{
      {"name_model", "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL"},
      {"image_identifier", "TEST_IMAGE"},
      {"name_sensor", "TEST_SENSOR"},
      {"name_platform", "TEST_PLATFORM"},
      {"log_file", "test.log"},
      {"image_lines", 1024},
      {"image_samples", 512},
      {"starting_ephemeris_time", 1000.1},
      {"center_ephemeris_time", 1000.6},
      {"ending_ephemeris_time", 1001.1},
      {"line_scan_rate", json::array({json::array({0.5, -0.5, 0.001})})},
      {"line_exposure_duration", 0.001},
      {"scaled_pixel_width", 7.5},
      {"look_direction", "right"},
      {"range_conversion_coefficients", json::array({json::array({1.0, 2.0, 3.0, 4.0}),
                                                     json::array({5.0, 6.0, 7.0, 8.0})})},
      {"range_conversion_times", json::array({1000.0, 1001.0})},
      {"wavelength", 0.126},
      {"detector_sample_summing", 2},
      {"detector_line_summing", 1.0},
      {"focal_length_model", {{"focal_length", 352.9}, {"focal_epsilon", 0.5}}},
      {"focal2pixel_lines", json::array({0.0, 142.857, 0.0})},
      {"focal2pixel_samples", json::array({0.0, 0.0, 142.857})},
      {"detector_center", {{"line", 0.43}, {"sample", 2542.96}}},
      {"starting_detector_line", 0.0},
      {"starting_detector_sample", 12.0},
      {"reference_height", {{"minheight", -1}, {"maxheight", 2}, {"unit", "km"}}},
      {"radii", {{"semimajor", 1000.0}, {"semiminor", 990.0}, {"unit", "km"}}},
      {"optical_distortion",
       {{"radial", {{"coefficients", json::array({-0.0073, 2.8e-05, 1.2e-08})}}}}},
      {"instrument_position",
       {{"positions", positions},
        {"velocities", velocities},
        {"ephemeris_times", times},
        {"reference_frame", 1}}},
      {"instrument_pointing",
       {{"quaternions", quaternions},
        {"angular_velocities", rates},
        {"ephemeris_times", times},
        {"time_dependent_frames", json::array({-74000, -74900, 1})},
        {"constant_frames", json::array({-74021, -74020})},
        {"constant_rotation", json::array({0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0})},
        {"reference_frame", 1}}},
      {"body_rotation",
       {{"quaternions", json::array({json::array({0.0, 0.0, 0.1, 0.995}),
                                     json::array({0.0, 0.0, 0.11, 0.994})})},
        {"angular_velocities", json::array({json::array({0.0, 0.0, 7e-5}),
                                            json::array({0.0, 0.0, 7e-5})})},
        {"ephemeris_times", json::array({1000.0, 1002.0})},
        {"time_dependent_frames", json::array({10014, 1})},
        {"reference_frame", 1}}},
      {"sun_position",
       {{"positions", json::array({json::array({2.0e8, 1.0e7, 3.0e6})})},
        {"velocities", json::array({json::array({-0.2, -23.9, -10.9})})},
        {"ephemeris_times", json::array({1000.6})},
        {"reference_frame", 1}}},
  };
}

inline nlohmann::json completeFrameIsd() {
  nlohmann::json isd = completeLineScanIsd();
  isd["name_model"] = "USGS_ASTRO_FRAME_SENSOR_MODEL";
  isd.erase("line_scan_rate");
  isd.erase("starting_ephemeris_time");
  for (const char* group : {"instrument_position", "instrument_pointing"}) {
    for (auto& [key, value] : isd[group].items()) {
      if (value.is_array() && value.size() == 20) value = nlohmann::json::array({value[10]});
    }
  }
  isd["optical_distortion"] = {
      {"transverse",
       {{"x", {0.0, 1.0, 0.0, 0.0, -5e-4, 0.0, 1e-5, 0.0, 1e-5, 0.0}},
        {"y", {0.0, 0.0, 1.0, 9e-4, 0.0, 3.5e-4, 0.0, 1e-5, 0.0, 1e-5}}}}};
  isd["jitter"] = {{"lineJitterCoefficients", {-0.0039, 0.0625}},
                   {"sampleJitterCoefficients", {0.0039, -0.0625}},
                   {"lineExposureTimes", {1, 2, 3, 4}}};
  return isd;
}

}  // namespace swath::test
