#include <swath/workloads/side_by_side.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>

namespace swath {
namespace {

/// The reference's name for a swath kernel that is not a sensor model (throughput.md's rows).
std::string referenceName(const std::string& kernel) {
  static const std::pair<const char*, const char*> names[] = {
      {"focal_from_pixel", "computeDistortedFocalPlaneCoordinates"},
      {"remove_jitter", "removeJitter"},
      {"add_jitter", "addJitter"},
      {"lagrange_interp", "lagrangeInterp order 8, vectorLength 3"},
      {"pixel_to_meter", "pixelToMeter"},
      {"meter_to_pixel", "meterToPixel"},
  };
  for (const auto& [ours, theirs] : names) {
    if (kernel == ours) return theirs;
  }
  for (const auto& [prefix, theirs] : {std::pair{"remove_distortion/", "removeDistortion "},
                                       std::pair{"apply_distortion/", "applyDistortion "}}) {
    if (kernel.rfind(prefix, 0) == 0) return theirs + kernel.substr(std::string(prefix).size());
  }
  return {};
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

std::string loadAverage() {
  double load[3] = {};
  if (getloadavg(load, 3) != 3) return "unknown";
  return fixed(load[0], 2) + " " + fixed(load[1], 2) + " " + fixed(load[2], 2);
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

/// reference.meta[key] (or reference[key]) as text.
std::string jsonText(const nlohmann::json& reference, const char* key) {
  const nlohmann::json& j =
      reference.contains("meta") && reference["meta"].is_object() ? reference["meta"] : reference;
  if (!j.contains(key)) return "not recorded";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

}  // namespace

std::optional<double> referencePointsPerS(const nlohmann::json& reference,
                                          const std::string& kernel) {
  if (!reference.contains("results") || !reference["results"].is_array()) return std::nullopt;
  const std::string name = referenceName(kernel);
  // Sensor models: "image_to_ground/messmdis_isd" is the row timing imageToGround on that ISD.
  std::string sensorFace, isd;
  for (const auto& [prefix, face] : {std::pair{"image_to_ground/", "imageToGround"},
                                     std::pair{"ground_to_image/", "groundToImage"},
                                     std::pair{kReferenceToleranceKernel, "groundToImage"}}) {
    if (kernel.rfind(prefix, 0) == 0) {
      sensorFace = face;
      isd = kernel.substr(std::string(prefix).size()) + ".json";
    }
  }
  for (const auto& r : reference["results"]) {
    const std::string theirs = r.value("kernel", "");
    const std::string detail = r.value("detail", "");
    const bool match = !name.empty() ? theirs == name
                       : !sensorFace.empty()
                           ? theirs.size() >= sensorFace.size() &&
                                 theirs.compare(theirs.size() - sensorFace.size(),
                                                sensorFace.size(), sensorFace) == 0 &&
                                 detail.rfind(isd, 0) == 0
                           : false;
    if (match && r.contains("median_points_per_s") && r["median_points_per_s"].is_number()) {
      return r["median_points_per_s"].get<double>();
    }
  }
  return std::nullopt;
}

std::string sideBySideMarkdown(const ThroughputReport& report, const nlohmann::json& reference) {
  std::ostringstream out;
  out << "# swath beside the reference (USGSCSM 2.1.0), one machine, back to back\n\n"
      << "- date: " << utcNow() << "; host `" << report.host << "`, " << cpuModel() << "\n"
      << "- load average after swath bench: " << loadAverage()
      << "; during the reference run: start " << jsonText(reference, "loadavg_start") << ", end "
      << jsonText(reference, "loadavg_end") << "; reference memcpy "
      << jsonText(reference, "memcpy_256MiB_GBps_median") << " GB/s\n"
      << "- swath SIMD target " << report.simd << ", " << report.threads
      << " threads for the threaded column; " << (report.kernels.empty() ? 0 : report.kernels[0].points)
      << " points per kernel; single-thread memcpy " << fixed(report.memcpyBytesPerS / 1e9, 2)
      << " GB/s, " << report.threads << "-thread memcpy "
      << fixed(report.memcpyThreadsBytesPerS / 1e9, 2) << " GB/s (the ceiling of the threaded "
      << "column's memory-bound kernels)\n\n"
      << "Mpts/s = million points per second; the reference runs one thread.\n\n"
      << "| kernel | reference | swath scalar | swath batch, 1 thread | swath threads | batch / "
         "reference |\n"
      << "|---|---:|---:|---:|---:|---:|\n";
  for (const auto& r : report.kernels) {
    const auto ref = referencePointsPerS(reference, r.kernel);
    out << "| " << r.kernel << " | " << (ref ? fixed(*ref / 1e6, 1) : "-") << " | "
        << fixed(r.scalarPerS / 1e6, 1) << " | " << fixed(r.batchPerS / 1e6, 1) << " | "
        << fixed(r.threadsPerS / 1e6, 1) << " | "
        << (ref && *ref > 0 ? fixed(r.batchPerS / *ref, 1) + "x" : "-") << " |\n";
  }
  return out.str();
}

}  // namespace swath
