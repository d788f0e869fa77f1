// The strict reader: the fields of the frame and line-scan sensor models, each validated where it
// is read, so that the first thing wrong in an ISD is the error a user sees.

#include <swath/error.h>
#include <swath/error_text.h>
#include <swath/isd_reader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "isd_json.h"
#include "isd_reader_parts.h"

namespace swath {
namespace {

using isd_reader::Node;

constexpr std::string_view kFrameModel = "USGS_ASTRO_FRAME_SENSOR_MODEL";
constexpr std::string_view kLineScanModel = "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";
constexpr std::string_view kPushFrameModel = "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL";
constexpr std::string_view kSarModel = "USGS_ASTRO_SAR_SENSOR_MODEL";
constexpr const char* kReader = "swath::readIsd";

// A line scanner or push frame interpolates its ephemerides, which takes two nodes; a frame is
// exposed at one instant and may carry a single one.
std::size_t minEphemerisPoints(SensorModelKind kind) {
  return kind == SensorModelKind::frame ? 1 : 2;
}

void readModel(const Node& root, Isd& isd) {
  const Node name = root.at("name_model");
  isd.modelName = name.string();
  if (isd.modelName == kFrameModel) {
    isd.kind = SensorModelKind::frame;
  } else if (isd.modelName == kLineScanModel) {
    isd.kind = SensorModelKind::lineScan;
  } else if (isd.modelName == kPushFrameModel) {
    isd.kind = SensorModelKind::pushFrame;
  } else if (isd.modelName == kSarModel) {
    isd.kind = SensorModelKind::sar;
  } else {
    name.fail("\"" + std::string(kFrameModel) + "\", \"" + std::string(kLineScanModel) +
              "\", \"" + std::string(kPushFrameModel) + "\" or \"" + std::string(kSarModel) +
              "\" (the models swath reads)");
  }
}

void readNames(const Node& root, std::string_view sourceName, Isd& isd) {
  if (const auto id = root.find("image_identifier")) {
    isd.imageId = id->string();
  } else {
    // ALE ISDs have no image identifier; the reference's plugin uses the file stem (QUIRKS G5).
    isd.imageId = std::filesystem::path(sourceName).stem().string();
  }
  if (const auto sensor = root.find("name_sensor")) isd.sensorName = sensor->string();
  if (const auto platform = root.find("name_platform")) isd.platformName = platform->string();
}

void readImage(const Node& root, Isd& isd) {
  isd.lines = root.at("image_lines").positiveInteger();
  isd.samples = root.at("image_samples").positiveInteger();
  isd.centerTimeS = root.at("center_ephemeris_time").number();
  const auto start = root.find("starting_ephemeris_time");
  if (isd.kind != SensorModelKind::frame || start) {
    isd.startingTimeS = root.at("starting_ephemeris_time").number();
  } else {
    isd.startingTimeS = isd.centerTimeS;
  }
  if (isd.kind != SensorModelKind::lineScan) return;

  const Node table = root.at("line_scan_rate");
  const std::vector<double> rows = table.rows(3);
  if (rows.empty()) {
    table.fail("at least one row (start line, start time, integration time)");
  }
  for (std::size_t i = 0; i < rows.size() / 3; ++i) {
    const LineScanRate rate{rows[3 * i], rows[3 * i + 1], rows[3 * i + 2]};
    // Lines read at one instant cannot be told apart; a negative time is a scan whose time
    // runs backwards over its lines, which the model handles as well as a forward one.
    if (rate.integrationTimeS == 0.0) {
      table.element(i).element(2).fail("a non-zero integration time (s)");
    }
    if (rate.integrationTimeS < 0.0) {
      isd.warnings.emplace_back(Warning::UNKNOWN_WARNING,
                                table.element(i).element(2).pointer() +
                                    ": negative integration time: the scan's time runs "
                                    "backwards over its lines",
                                kReader);
    }
    if (i > 0 && !(rate.startLine > isd.lineScanRate.back().startLine)) {
      table.element(i).element(0).fail("a start line after the previous row's");
    }
    isd.lineScanRate.push_back(rate);
  }
}

void readPushFrame(const Node& root, Isd& isd) {
  PushFrameTiming& p = isd.pushFrame;
  p.exposureDurationS = root.at("exposure_duration").positiveNumber();
  p.interframeDelayS = root.at("interframe_delay").positiveNumber();
  p.frameletHeight = root.at("framelet_height").positiveInteger();
  const auto flag = [](const Node& node) {
    if (!node.json().is_boolean()) node.fail("true or false");
    return node.json().get<bool>();
  };
  p.frameletsFlipped = flag(root.at("framelets_flipped"));
  p.frameletOrderReversed = flag(root.at("framelet_order_reversed"));
  if (const auto overlap = root.find("num_lines_overlap")) {
    p.numLinesOverlap = overlap->integer();
    // The reference removes half the overlap at each end of a framelet.
    if (p.numLinesOverlap < 0 || p.numLinesOverlap % 2 != 0 ||
        p.numLinesOverlap >= p.frameletHeight) {
      overlap->fail("an even number of lines, 0 or more and below framelet_height");
    }
  }
  if (isd.lines < p.frameletHeight) {
    root.at("image_lines").fail("at least one framelet (framelet_height " +
                                std::to_string(p.frameletHeight) + " lines)");
  }
}

void readSar(const Node& root, Isd& isd) {
  SarParams& p = isd.sar;
  p.exposureDurationS = root.at("line_exposure_duration").positiveNumber();
  p.scaledPixelWidthM = root.at("scaled_pixel_width").positiveNumber();
  p.wavelengthM = root.at("wavelength").positiveNumber();
  const Node look = root.at("look_direction");
  const std::string side = look.string();
  if (side != "left" && side != "right") look.fail("\"left\" or \"right\"");
  p.lookLeft = side == "left";
  const Node end = root.at("ending_ephemeris_time");
  p.endingTimeS = end.number();
  if (!(p.endingTimeS > isd.startingTimeS)) end.fail("a time after starting_ephemeris_time");

  const Node coefficients = root.at("range_conversion_coefficients");
  p.rangeCoefficients = coefficients.rows(4);
  if (p.rangeCoefficients.empty()) coefficients.fail("at least one row of 4 coefficients");
  const Node times = root.at("range_conversion_times");
  const std::size_t rows = p.rangeCoefficients.size() / 4;
  p.rangeTimesS = times.numbers(rows, rows, "times (s), one per coefficient row");
  for (std::size_t i = 1; i < rows; ++i) {
    if (!(p.rangeTimesS[i] > p.rangeTimesS[i - 1])) {
      times.element(i).fail("a time later than the one before it");
    }
  }
}

// The reference's plugin builds the projected model from any line-scan ISD with both keys; one
// without the other is a plain line scanner, said in a warning.
void readProjection(const Node& root, Isd& isd) {
  const auto transform = root.find("geotransform");
  const auto projection = root.find("projection");
  if (!transform && !projection) return;
  if (!transform || !projection) {
    isd.warnings.emplace_back(
        Warning::UNKNOWN_WARNING,
        std::string(transform ? "/geotransform" : "/projection") + " without " +
            (transform ? "/projection" : "/geotransform") +
            ": read as a line scanner, not as a projected image",
        kReader);
    return;
  }
  const std::vector<double> gt = transform->numbers(6, 6);
  std::copy(gt.begin(), gt.end(), isd.projected.geoTransform.begin());
  const double determinant = gt[1] * gt[5] - gt[2] * gt[4];
  if (!(std::abs(determinant) > 0.0) || !std::isfinite(determinant)) {
    transform->fail("an invertible geotransform (gt[1] gt[5] - gt[2] gt[4] != 0)");
  }
  isd.projected.projection = projection->string();
  if (isd.projected.projection.empty()) projection->fail("a map projection (a PROJ string)");
  isd.projected.present = true;
}

void readFocalPlaneTransform(const Node& root, Isd& isd) {
  const Node lines = root.at("focal2pixel_lines");
  const Node samples = root.at("focal2pixel_samples");
  const std::vector<double> l = lines.numbers(3, 3);
  const std::vector<double> s = samples.numbers(3, 3);
  std::copy(l.begin(), l.end(), isd.focal2PixelLines.begin());
  std::copy(s.begin(), s.end(), isd.focal2PixelSamples.begin());
  // Pixels back to the focal plane invert this 2 x 2 part (computeDistortedFocalPlaneCoordinates).
  const double determinant = l[1] * s[2] - l[2] * s[1];
  if (!(std::abs(determinant) > 0.0) || !std::isfinite(determinant)) {
    samples.fail("a focal-plane-to-sample transform that, with focal2pixel_lines, is invertible");
  }
}

void readDetector(const Node& root, Isd& isd) {
  const Node focal = root.at("focal_length_model");
  isd.focalLengthMm = focal.at("focal_length").positiveNumber();
  if (const auto epsilon = focal.find("focal_epsilon")) isd.focalLengthEpsilonMm = epsilon->number();
  readFocalPlaneTransform(root, isd);
  const Node center = root.at("detector_center");
  isd.detectorCenterLine = center.at("line").number();
  isd.detectorCenterSample = center.at("sample").number();
  isd.startingDetectorLine = root.at("starting_detector_line").number();
  isd.startingDetectorSample = root.at("starting_detector_sample").number();
  isd.lineSumming = root.at("detector_line_summing").positiveNumber();
  isd.sampleSumming = root.at("detector_sample_summing").positiveNumber();
  if (isd.kind == SensorModelKind::pushFrame) {
    const int reduced = isd.pushFrame.frameletHeight - isd.pushFrame.numLinesOverlap;
    if (reduced < isd.lineSumming) {
      root.at("detector_line_summing")
          .fail("at most the framelet's " + std::to_string(reduced) + " lines");
    }
  }
}

double metresPerUnit(const Node& group) {
  const Node unit = group.at("unit");
  const auto metres = isd_json::metresPerUnit(unit.string());
  if (!metres) unit.fail("a length unit (\"m\", \"km\", \"cm\" or \"mm\")");
  return *metres;
}

void readBody(const Node& root, Isd& isd) {
  const Node radii = root.at("radii");
  const double radiiScale = metresPerUnit(radii);
  isd.semiMajorM = radii.at("semimajor").positiveNumber() * radiiScale;
  isd.semiMinorM = radii.at("semiminor").positiveNumber() * radiiScale;
  if (const auto height = root.find("reference_height")) {
    const double heightScale = metresPerUnit(*height);
    isd.minHeightM = height->at("minheight").number() * heightScale;
    const Node max = height->at("maxheight");
    isd.maxHeightM = max.number() * heightScale;
    if (isd.maxHeightM < isd.minHeightM) max.fail("a maximum height not below the minimum");
  }
}

void readEphemerides(const Node& root, Isd& isd) {
  const std::size_t minPoints = minEphemerisPoints(isd.kind);
  isd.instrumentPosition = isd_reader::readStateTable(root.at("instrument_position"), minPoints,
                                                      /*requireVelocities=*/true);
  if (isd.kind == SensorModelKind::sar) {
    // A radar has no pointing, and its geometry needs no sun: only the body's rotation.
    isd.bodyRotation =
        isd_reader::readOrientationTable(root.at("body_rotation"), 1, isd.warnings);
    return;
  }
  isd.instrumentPointing = isd_reader::readOrientationTable(root.at("instrument_pointing"),
                                                            minPoints, isd.warnings);
  isd.bodyRotation =
      isd_reader::readOrientationTable(root.at("body_rotation"), 1, isd.warnings);
  isd.sunPosition = isd_reader::readStateTable(root.at("sun_position"), 1,
                                               /*requireVelocities=*/false);
}

void readJitter(const Node& root, Isd& isd) {
  const auto jitter = root.find("jitter");
  if (!jitter) return;
  constexpr std::size_t kAny = std::numeric_limits<std::size_t>::max();
  isd.jitter.lineCoefficients = jitter->at("lineJitterCoefficients").numbers(0, kAny);
  const Node sample = jitter->at("sampleJitterCoefficients");
  isd.jitter.sampleCoefficients = sample.numbers(0, kAny);
  if (isd.jitter.sampleCoefficients.size() != isd.jitter.lineCoefficients.size()) {
    sample.fail("as many coefficients as lineJitterCoefficients (" +
                std::to_string(isd.jitter.lineCoefficients.size()) + ")");
  }
  isd.jitter.lineTimesS = jitter->at("lineExposureTimes").numbers(1, kAny, "line times (s)");
}

/// A path as errors show it: a file name may hold any byte but '/' and NUL.
std::string shown(const std::filesystem::path& path) {
  return escapedControls(path.string());
}

}  // namespace

Isd readIsd(const nlohmann::json& document, std::string_view sourceName) {
  Isd isd;
  isd.source = std::string(sourceName);
  const Node root(&document, "", isd.source);
  root.requireObject("an ISD (a JSON object)");
  readModel(root, isd);
  readNames(root, sourceName, isd);
  readImage(root, isd);
  if (isd.kind == SensorModelKind::pushFrame) readPushFrame(root, isd);
  if (isd.kind == SensorModelKind::sar) {
    readSar(root, isd);
  } else {
    readDetector(root, isd);
    isd_reader::readDistortion(root, isd);
  }
  readBody(root, isd);
  readEphemerides(root, isd);
  if (isd.kind == SensorModelKind::lineScan) readProjection(root, isd);
  if (isd.kind == SensorModelKind::frame) readJitter(root, isd);
  return isd;
}

Isd readIsdFromBytes(std::span<const std::uint8_t> bytes, std::string_view sourceName) {
  return readIsd(parseIsdBytes(bytes, sourceName), sourceName);
}

std::vector<std::uint8_t> readIsdFileBytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(Error::FILE_READ, shown(path) + ": is a directory, not an ISD file.",
                "swath::readIsd");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(Error::FILE_READ, shown(path) + ": cannot open the ISD file.",
                "swath::readIsd");
  }
  const std::uintmax_t openedBytes = std::filesystem::file_size(path, ec);
  const bool sized = !ec;
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw Error(Error::FILE_READ, shown(path) + ": cannot read the ISD file.",
                "swath::readIsd");
  }
  // Another job rewriting the ISD, or a file system losing it, would otherwise read as a
  // JSON syntax error somewhere in the middle of the file.
  if (sized && bytes.size() != openedBytes) {
    throw Error(Error::FILE_READ,
                shown(path) + ": the ISD file changed while it was read (" +
                    std::to_string(openedBytes) + " bytes when opened, " +
                    std::to_string(bytes.size()) + " read)",
                "swath::readIsd");
  }
  return bytes;
}

Isd readIsd(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readIsdFileBytes(path);
  return readIsdFromBytes(bytes, path.string());
}

}  // namespace swath
