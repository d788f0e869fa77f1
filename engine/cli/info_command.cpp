#include "commands.h"

#include <swath/distortion_catalog.h>
#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/isd.h>
#include <swath/isd_reader.h>
#include <swath/isd_warnings.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

namespace swath::cli {
namespace {

std::vector<std::uint8_t> readBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(Error::FILE_READ, path + " is a folder, not an ISD file", "swath info");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(Error::FILE_READ, "cannot open " + path, "swath info");
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
  if (in.bad()) throw Error(Error::FILE_READ, "cannot read " + path, "swath info");
  return bytes;
}

int runInfo(const std::string& path) {
  const std::vector<std::uint8_t> bytes = readBytes(path);
  const nlohmann::json isd = parseIsdBytes(bytes, path);
  if (!isd.is_object()) {
    throw Error(Error::ISD_NOT_SUPPORTED,
                path + " is not an ISD: its document is a " + std::string(isd.type_name()) +
                    ", not a JSON object",
                "swath info");
  }
  // swath's strict reader first: where it succeeds its values are the validated ones.
  std::optional<Isd> strict;
  std::string strictError;
  try {
    strict = readIsd(isd, path);
  } catch (const Error& e) {
    strictError = e.getMessage();
  }

  // The seed's getters, as the reference would read this ISD: every warning they raise.
  const WarningList warnings = isdGetterWarnings(isd);
  const std::string model = getSensorModelName(isd);
  const bool lineScan = model == "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";
  const std::string imageId = getImageId(isd);
  const std::string sensor = getSensorName(isd);
  const std::string platform = getPlatformName(isd);
  const int lines = getTotalLines(isd);
  const int samples = getTotalSamples(isd);
  const double start = getStartingTime(isd);
  const double center = getCenterTime(isd);
  const double a = getSemiMajorRadius(isd);
  const double b = getSemiMinorRadius(isd);
  const double focal = getFocalLength(isd);
  const DistortionType distortion = getDistortionModel(isd);
  const std::vector<double> coeffs = getDistortionCoeffs(isd);
  const double minHeight = getMinHeight(isd);
  const double maxHeight = getMaxHeight(isd);
  const std::vector<double> positions = getSensorPositions(isd);
  const std::vector<double> quats = getSensorOrientations(isd);
  double end = center;
  double shownStart = start;
  std::string shownId = imageId;
  if (strict) {
    shownStart = strict->startingTimeS;
    shownId = strict->imageId;
    if (strict->kind == SensorModelKind::pushFrame) {
      // The end of the last exposure (the reference's framelet count, whole framelets only).
      const PushFrameTiming& p = strict->pushFrame;
      const int framelets = strict->lines / p.frameletHeight;
      end = strict->startingTimeS + (framelets - 1) * p.interframeDelayS + p.exposureDurationS;
    } else if (strict->kind == SensorModelKind::sar) {
      end = strict->sar.endingTimeS;
    } else if (!strict->lineScanRate.empty()) {
      // The end of the last line from the rate table (times relative to the centre).
      const LineScanRate& last = strict->lineScanRate.back();
      end = strict->centerTimeS + last.startTimeS +
            last.integrationTimeS * (strict->lines - last.startLine + 0.5);
    }
  }
  if (lineScan && !strict) end = getEndingTime(isd);

  // The ISD's strings as the errors quote them: one printable line each, whatever they hold.
  std::printf("%s\n", escapedControls(path).c_str());
  std::printf("  model          %s\n", model.empty() ? "(none)" : escapedControls(model).c_str());
  std::printf("  image          %s, %d lines x %d samples\n", shownId.empty() ? "(no id)" : escapedControls(shownId).c_str(),
              lines, samples);
  std::printf("  sensor         %s on %s\n", escapedControls(sensor).c_str(),
              escapedControls(platform).c_str());
  std::printf("  time span      %.6f to %.6f s ET (%.6f s)\n", shownStart, end, end - shownStart);
  std::printf("  body radii     %.3f x %.3f m\n", a, b);
  std::printf("  heights        %.1f to %.1f m\n", minHeight, maxHeight);
  std::printf("  focal length   %.6f mm\n", focal);
  std::printf("  distortion     %s, %zu coefficients\n",
              std::string(distortionInfo(distortion).displayName).c_str(), coeffs.size());
  std::printf("  ephemeris      %zu positions, %zu orientations\n", positions.size() / 3,
              quats.size() / 4);
  std::printf("  warnings       %zu\n", warnings.size());
  for (const Warning& w : warnings) {
    std::printf("    %s: %s\n", escapedControls(w.getFunction()).c_str(),
                escapedControls(w.getMessage()).c_str());
  }

  if (strict) {
    const bool projected = strict->projected.present;
    const char* kind = strict->kind == SensorModelKind::frame       ? "frame camera"
                       : projected                                  ? "projected image"
                       : strict->kind == SensorModelKind::lineScan  ? "line scanner"
                       : strict->kind == SensorModelKind::pushFrame ? "push frame"
                                                                    : "SAR";
    if (projected) {
      // The model the reference's plugin builds from it (QUIRKS S10).
      const auto& gt = strict->projected.geoTransform;
      std::printf("  projected      USGS_ASTRO_PROJECTED_SENSOR_MODEL over the line scanner: "
                  "%s, geotransform [%.12g, %.12g, %.12g, %.12g, %.12g, %.12g]\n",
                  escapedControls(strict->projected.projection).c_str(), gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]);
    }
    if (strict->kind == SensorModelKind::sar) {
      const SarParams& r = strict->sar;
      std::printf("  radar          looks %s, wavelength %.6g m, line every %.6g s, %.6g m "
                  "ground range a sample, %zu range conversions\n",
                  r.lookLeft ? "left" : "right", r.wavelengthM, r.exposureDurationS,
                  r.scaledPixelWidthM, r.rangeTimesS.size());
    }
    if (strict->kind == SensorModelKind::pushFrame) {
      const PushFrameTiming& p = strict->pushFrame;
      std::printf("  framelets      %d lines each, exposure %.6g s every %.6g s%s%s\n",
                  p.frameletHeight, p.exposureDurationS, p.interframeDelayS,
                  p.frameletsFlipped ? ", flipped" : "",
                  p.frameletOrderReversed ? ", in reversed order" : "");
    }
    // What swath's own reader let through leniently: usable, but worth knowing.
    std::printf("  swath warnings %zu\n", strict->warnings.size());
    for (const Warning& w : strict->warnings) {
      std::printf("    %s\n", escapedControls(w.getMessage()).c_str());
    }
    std::printf("  swath model    ready (%s)\n", kind);
    return 0;
  }
  std::printf("  swath model    not buildable: %s\n", escapedControls(strictError).c_str());
  return 1;
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "What an ISD describes: model, image size, time span, body radii, distortion, and every "
      "warning that reading it with the seed's getters raised; then whether swath can build its "
      "sensor model (exit 1 if not).\nExample: swath info ctx_isd.json");
  cmd->add_option("ISD", *path, "The ISD (JSON or MessagePack)")->required();
  cmd->callback([path] {
    const int rc = runInfo(*path);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace swath::cli
