#include <swath/isd.h>
#include <swath/isd_warnings.h>

#include <string>
#include <vector>

namespace swath {
namespace {

// The integration table as the reference's callers hand it to getIntegration*: rows of
// numbers, a non-number read as 0 (the getters then warn about the row).
std::vector<std::vector<double>> lineScanRateTable(const nlohmann::json& isd) {
  std::vector<std::vector<double>> rows;
  const auto it = isd.is_object() ? isd.find("line_scan_rate") : isd.end();
  if (!isd.is_object() || it == isd.end() || !it->is_array()) return rows;
  for (const auto& row : *it) {
    std::vector<double> values;
    if (row.is_array()) {
      for (const auto& v : row) values.push_back(v.is_number() ? v.get<double>() : 0.0);
    }
    rows.push_back(values);
  }
  return rows;
}

}  // namespace

WarningList isdGetterWarnings(const nlohmann::json& isd) {
  WarningList w;
  const bool lineScan = getSensorModelName(isd, &w) == "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";
  getImageId(isd, &w);
  getSensorName(isd, &w);
  getPlatformName(isd, &w);
  getTotalLines(isd, &w);
  getTotalSamples(isd, &w);
  getStartingTime(isd, &w);
  getCenterTime(isd, &w);
  getSemiMajorRadius(isd, &w);
  getSemiMinorRadius(isd, &w);
  getFocalLength(isd, &w);
  getDistortionModel(isd, &w);
  getDistortionCoeffs(isd, &w);
  getFocal2PixelLines(isd, &w);
  getFocal2PixelSamples(isd, &w);
  getDetectorCenterLine(isd, &w);
  getDetectorCenterSample(isd, &w);
  getDetectorStartingLine(isd, &w);
  getDetectorStartingSample(isd, &w);
  getSampleSumming(isd, &w);
  getLineSumming(isd, &w);
  getMinHeight(isd, &w);
  getMaxHeight(isd, &w);
  getSensorPositions(isd, &w);
  getSensorVelocities(isd, &w);
  getSensorOrientations(isd, &w);
  getSunPositions(isd, &w);
  if (lineScan) {
    getEndingTime(isd, &w);
    const auto table = lineScanRateTable(isd);
    getIntegrationStartLines(table, &w);
    getIntegrationStartTimes(table, &w);
    getIntegrationTimes(table, &w);
  } else {
    getExposureDuration(isd, &w);
  }
  return w;
}

}  // namespace swath
