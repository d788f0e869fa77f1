// libFuzzer target: arbitrary bytes through the strict ISD reader and, when they parse, through
// every seed getter. Anything but a swath::Error escaping, an error that is not one printable
// line, and any crash or sanitizer report, is a failure. `-swath_write_seeds=DIR` (handled before libFuzzer sees the flags) writes the
// generated seed ISDs, JSON and MessagePack, and exits.

#include <swath/error.h>
#include <swath/isd.h>
#include <swath/isd_reader.h>
#include <swath/text.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>

#include "isd_test_isds.h"
#include "one_line_error.h"

namespace {

void writeFile(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void writeSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::pair<const char*, nlohmann::json> seeds[] = {
      {"generated_line_scan", swath::test::completeLineScanIsd()},
      {"generated_frame", swath::test::completeFrameIsd()}};
  for (const auto& [name, isd] : seeds) {
    const std::string text = isd.dump();
    writeFile(dir / (std::string(name) + ".json"), std::vector<std::uint8_t>(text.begin(), text.end()));
    writeFile(dir / (std::string(name) + ".msgpack"), nlohmann::json::to_msgpack(isd));
  }
}

void runGetters(const nlohmann::json& isd) {
  swath::WarningList warnings;
  swath::getSensorModelName(isd, &warnings);
  swath::getImageId(isd, &warnings);
  swath::getSensorName(isd, &warnings);
  swath::getPlatformName(isd, &warnings);
  swath::getLogFile(isd, &warnings);
  swath::getTotalLines(isd, &warnings);
  swath::getTotalSamples(isd, &warnings);
  swath::getStartingTime(isd, &warnings);
  swath::getCenterTime(isd, &warnings);
  swath::getEndingTime(isd, &warnings);
  swath::getExposureDuration(isd, &warnings);
  swath::getScaledPixelWidth(isd, &warnings);
  swath::getLookDirection(isd, &warnings);
  swath::getScaleConversionCoefficients(isd, &warnings);
  swath::getScaleConversionTimes(isd, &warnings);
  swath::getSampleSumming(isd, &warnings);
  swath::getLineSumming(isd, &warnings);
  swath::getFocalLength(isd, &warnings);
  swath::getFocalLengthEpsilon(isd, &warnings);
  swath::getFocal2PixelLines(isd, &warnings);
  swath::getFocal2PixelSamples(isd, &warnings);
  swath::getDetectorCenterLine(isd, &warnings);
  swath::getDetectorCenterSample(isd, &warnings);
  swath::getDetectorStartingLine(isd, &warnings);
  swath::getDetectorStartingSample(isd, &warnings);
  swath::getMinHeight(isd, &warnings);
  swath::getMaxHeight(isd, &warnings);
  swath::getSemiMajorRadius(isd, &warnings);
  swath::getSemiMinorRadius(isd, &warnings);
  swath::getDistortionModel(isd, &warnings);
  swath::getDistortionCoeffs(isd, &warnings);
  swath::getRadialDistortion(isd, &warnings);
  swath::getSunPositions(isd, &warnings);
  swath::getSunVelocities(isd, &warnings);
  swath::getSensorPositions(isd, &warnings);
  swath::getSensorVelocities(isd, &warnings);
  swath::getSensorOrientations(isd, &warnings);
  swath::getWavelength(isd, &warnings);
  std::vector<std::vector<double>> rate;
  if (const auto it = isd.is_object() ? isd.find("line_scan_rate") : isd.end();
      it != isd.end() && it->is_array()) {
    for (const auto& row : *it) {
      std::vector<double> values;
      if (row.is_array()) {
        for (const auto& v : row) values.push_back(v.is_number() ? v.get<double>() : 0.0);
      }
      rate.push_back(std::move(values));
    }
  }
  swath::getIntegrationStartLines(rate, &warnings);
  swath::getIntegrationStartTimes(rate, &warnings);
  swath::getIntegrationTimes(rate, &warnings);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  constexpr std::string_view kFlag = "-swath_write_seeds=";
  for (int i = 1; i < *argc; ++i) {
    const std::string_view arg = (*argv)[i];
    if (arg.substr(0, kFlag.size()) == kFlag) {
      writeSeeds(std::filesystem::path(arg.substr(kFlag.size())));
      std::exit(0);
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    (void)swath::readIsdFromBytes(bytes, "fuzz.isd");
  } catch (const swath::Error& e) {
    swath::fuzz::checkOneLine(e);
  }
  try {
    runGetters(swath::parseIsdBytes(bytes, "fuzz.isd"));
  } catch (const swath::Error& e) {
    swath::fuzz::checkOneLine(e);
  }
  try {
    (void)swath::stateAsJson(std::string(bytes.begin(), bytes.end()));
  } catch (const nlohmann::json::exception&) {
  }
  return 0;
}
