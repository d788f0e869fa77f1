// The strict reader: every real frame and line-scan ISD reads, with values that agree with the
// seed getters; every damaged ISD gives a swath::Error that names the source, the JSON pointer
// and what was expected, never a crash; JSON and MessagePack give the same result.

#include <swath/error.h>
#include <swath/isd.h>
#include <swath/isd_reader.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "isd_test_isds.h"
#include "reference.h"

namespace swath {
namespace {

using nlohmann::json;

std::vector<std::uint8_t> bytesOf(const std::string& text) {
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

// The error readIsd raises for `isd`, or "" when it reads.
std::string errorOf(const json& isd, std::string_view source = "damaged.json") {
  try {
    readIsd(isd, source);
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::ISD_NOT_SUPPORTED);
    return e.getMessage();
  }
  return "";
}

std::string errorOfBytes(const std::vector<std::uint8_t>& bytes) {
  try {
    readIsdFromBytes(bytes, "bytes.isd");
  } catch (const Error& e) {
    return e.getMessage();
  }
  return "";
}

void expectSame(const StateTable& a, const StateTable& b) {
  EXPECT_EQ(a.timesS, b.timesS);
  EXPECT_EQ(a.positionsM, b.positionsM);
  EXPECT_EQ(a.velocitiesMPerS, b.velocitiesMPerS);
  EXPECT_EQ(a.referenceFrame, b.referenceFrame);
}

void expectSame(const OrientationTable& a, const OrientationTable& b) {
  EXPECT_EQ(a.timesS, b.timesS);
  EXPECT_EQ(a.quatsXyzw, b.quatsXyzw);
  EXPECT_EQ(a.angularVelocitiesRadPerS, b.angularVelocitiesRadPerS);
  EXPECT_EQ(a.constantFrames, b.constantFrames);
  EXPECT_EQ(a.timeDependentFrames, b.timeDependentFrames);
  EXPECT_EQ(a.constantRotationRowMajor, b.constantRotationRowMajor);
}

void expectSame(const Isd& a, const Isd& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.imageId, b.imageId);
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.centerTimeS, b.centerTimeS);
  EXPECT_EQ(a.focalLengthMm, b.focalLengthMm);
  EXPECT_EQ(a.distortion, b.distortion);
  EXPECT_EQ(a.distortionCoefficients, b.distortionCoefficients);
  EXPECT_EQ(a.semiMajorM, b.semiMajorM);
  expectSame(a.instrumentPosition, b.instrumentPosition);
  expectSame(a.sunPosition, b.sunPosition);
  expectSame(a.instrumentPointing, b.instrumentPointing);
  expectSame(a.bodyRotation, b.bodyRotation);
}

// The reader and the seed getters read the same keys: on a good ISD they must agree exactly.
void expectAgreesWithGetters(const Isd& isd, const json& doc) {
  EXPECT_EQ(isd.lines, getTotalLines(doc));
  EXPECT_EQ(isd.samples, getTotalSamples(doc));
  EXPECT_EQ(isd.centerTimeS, getCenterTime(doc));
  EXPECT_EQ(isd.focalLengthMm, getFocalLength(doc));
  EXPECT_EQ(std::vector<double>(isd.focal2PixelLines.begin(), isd.focal2PixelLines.end()),
            getFocal2PixelLines(doc));
  EXPECT_EQ(std::vector<double>(isd.focal2PixelSamples.begin(), isd.focal2PixelSamples.end()),
            getFocal2PixelSamples(doc));
  EXPECT_EQ(isd.detectorCenterLine, getDetectorCenterLine(doc));
  EXPECT_EQ(isd.detectorCenterSample, getDetectorCenterSample(doc));
  EXPECT_EQ(isd.startingDetectorLine, getDetectorStartingLine(doc));
  EXPECT_EQ(isd.startingDetectorSample, getDetectorStartingSample(doc));
  EXPECT_EQ(isd.lineSumming, getLineSumming(doc));
  EXPECT_EQ(isd.sampleSumming, getSampleSumming(doc));
  EXPECT_EQ(isd.semiMajorM, getSemiMajorRadius(doc));
  EXPECT_EQ(isd.semiMinorM, getSemiMinorRadius(doc));
  EXPECT_EQ(isd.distortion, getDistortionModel(doc));
  EXPECT_EQ(isd.distortionCoefficients, getDistortionCoeffs(doc));
  EXPECT_EQ(isd.instrumentPosition.positionsM, getSensorPositions(doc));
  EXPECT_EQ(isd.instrumentPosition.velocitiesMPerS, getSensorVelocities(doc));
  EXPECT_EQ(isd.instrumentPointing.quatsXyzw, getSensorOrientations(doc));
  EXPECT_EQ(isd.sunPosition.positionsM, getSunPositions(doc));
  const auto rates = getIntegrationTimes(doc.value("line_scan_rate",
                                                   std::vector<std::vector<double>>{}));
  ASSERT_EQ(isd.lineScanRate.size(), rates.size());
  for (std::size_t i = 0; i < rates.size(); ++i) {
    EXPECT_EQ(isd.lineScanRate[i].integrationTimeS, rates[i]);
  }
}

TEST(IsdReader, CompleteSyntheticIsdsRead) {
  const Isd line = readIsd(test::completeLineScanIsd(), "dir/complete.json");
  EXPECT_EQ(line.kind, SensorModelKind::lineScan);
  EXPECT_EQ(line.source, "dir/complete.json");
  EXPECT_EQ(line.imageId, "TEST_IMAGE");
  EXPECT_EQ(line.semiMajorM, 1.0e6);
  EXPECT_EQ(line.minHeightM, -1000.0);
  EXPECT_EQ(line.maxHeightM, 2000.0);
  EXPECT_EQ(line.instrumentPosition.positionsM[0], 1.1e6);
  EXPECT_EQ(line.instrumentPosition.velocitiesMPerS[2], 1100.0);
  EXPECT_EQ(line.sunPosition.positionsM.size(), 3u);
  EXPECT_EQ(line.instrumentPointing.constantRotationRowMajor[1], -1.0);
  EXPECT_EQ(line.bodyRotation.constantRotationRowMajor,
            (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  ASSERT_EQ(line.lineScanRate.size(), 1u);
  EXPECT_EQ(line.lineScanRate[0].startTimeS, -0.5);
  EXPECT_EQ(line.startingTimeS, 1000.1);
  EXPECT_EQ(line.sampleSumming, 2.0);
  expectAgreesWithGetters(line, test::completeLineScanIsd());

  const Isd frame = readIsd(test::completeFrameIsd(), "frame.json");
  EXPECT_EQ(frame.kind, SensorModelKind::frame);
  EXPECT_EQ(frame.startingTimeS, frame.centerTimeS);
  EXPECT_EQ(frame.distortion, TRANSVERSE);
  EXPECT_EQ(frame.distortionCoefficients.size(), 20u);
  EXPECT_EQ(frame.instrumentPosition.timesS.size(), 1u);
  EXPECT_EQ(frame.jitter.lineTimesS.size(), 4u);
  expectAgreesWithGetters(frame, test::completeFrameIsd());
}

// What no model needs is read leniently, with a warning naming the key (issue 14): the
// reference loads and images such ISDs correctly.
TEST(IsdReader, NullAngularVelocitiesAreIgnoredWithAWarning) {
  json isd = test::completeLineScanIsd();
  isd["instrument_pointing"]["angular_velocities"] = nullptr;
  const Isd read = readIsd(isd, "dir/null_av.json");
  EXPECT_TRUE(read.instrumentPointing.angularVelocitiesRadPerS.empty());
  ASSERT_EQ(read.warnings.size(), 1u);
  const std::string message = read.warnings.front().getMessage();
  EXPECT_EQ(message.rfind("/instrument_pointing/angular_velocities: ignored (null", 0), 0u)
      << message;

  json body = test::completeLineScanIsd();
  body["body_rotation"]["angular_velocities"] = json::array({json::array({1, 2})});
  const Isd bodyRead = readIsd(body, "dir/short_av.json");
  EXPECT_TRUE(bodyRead.bodyRotation.angularVelocitiesRadPerS.empty());
  ASSERT_EQ(bodyRead.warnings.size(), 1u);
  EXPECT_NE(bodyRead.warnings.front().getMessage().find("body's rotation"), std::string::npos);
}

TEST(IsdReader, NegativeIntegrationTimeIsAScanBackwardsInTime) {
  json isd = test::completeLineScanIsd();
  isd["line_scan_rate"][0][2] = -std::abs(isd["line_scan_rate"][0][2].get<double>());
  const Isd read = readIsd(isd, "dir/backwards.json");
  EXPECT_LT(read.lineScanRate[0].integrationTimeS, 0.0);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings.front().getMessage().find("/line_scan_rate/0/2"), std::string::npos);
}

TEST(IsdReader, ImageIdIsTheFileStemWhenAbsent) {
  json isd = test::completeLineScanIsd();
  isd.erase("image_identifier");
  EXPECT_EQ(readIsd(isd, "/data/isds/ctx_isd.json").imageId, "ctx_isd");
  EXPECT_EQ(readIsd(isd, "").imageId, "");
}

TEST(IsdReader, UnitsAreNormalised) {
  json isd = test::completeLineScanIsd();
  isd["instrument_position"]["unit"] = "m";
  isd["sun_position"]["unit"] = "KM";
  isd["radii"]["unit"] = "m";
  isd["reference_height"]["unit"] = "m";
  const Isd read = readIsd(isd, "units.json");
  EXPECT_EQ(read.instrumentPosition.positionsM[0], 1100.0);
  EXPECT_EQ(read.sunPosition.positionsM[0], 2.0e11);
  EXPECT_EQ(read.semiMajorM, 1000.0);
  EXPECT_EQ(read.maxHeightM, 2.0);
}

struct Damage {
  const char* what;
  std::function<void(json&)> apply;
  const char* pointer;   // the JSON pointer the message must name
  const char* expected;  // words the message must contain
};

TEST(IsdReader, DamagedIsdsGiveErrorsNamingTheSourcePointerAndExpectation) {
  const std::vector<Damage> damages{
      {"quaternion of 3", [](json& j) { j["instrument_pointing"]["quaternions"][17] = {0, 0, 1}; },
       "/instrument_pointing/quaternions/17", "4 finite numbers"},
      {"zero quaternion",
       [](json& j) { j["instrument_pointing"]["quaternions"][3] = {0, 0, 0, 0}; },
       "/instrument_pointing/quaternions/3", "non-zero quaternion"},
      {"string in a position",
       [](json& j) { j["instrument_position"]["positions"][5][1] = "12.5"; },
       "/instrument_position/positions/5/1", "finite number"},
      {"positions shorter than times",
       [](json& j) { j["instrument_position"]["positions"].erase(19); },
       "/instrument_position/positions", "20 positions"},
      {"velocities longer than times",
       [](json& j) { j["instrument_position"]["velocities"].push_back({1, 2, 3}); },
       "/instrument_position/velocities", "20 velocities"},
      {"times not increasing",
       [](json& j) { j["instrument_pointing"]["ephemeris_times"][7] = 999.0; },
       "/instrument_pointing/ephemeris_times/7", "later than"},
      {"one ephemeris point for a line scanner",
       [](json& j) {
         for (const char* k : {"positions", "velocities", "ephemeris_times"}) {
           j["instrument_position"][k] = json::array({j["instrument_position"][k][0]});
         }
       },
       "/instrument_position/ephemeris_times", "at least 2"},
      {"unknown distortion model",
       [](json& j) { j["optical_distortion"] = {{"legendre", {{"coefficients", {1}}}}}; },
       "/optical_distortion", "legendre"},
      {"two distortion models",
       [](json& j) { j["optical_distortion"]["dawnfc"] = {{"coefficients", {1}}}; },
       "/optical_distortion", "one distortion model"},
      {"too many radial coefficients",
       [](json& j) { j["optical_distortion"]["radial"]["coefficients"] = {1, 2, 3, 4}; },
       "/optical_distortion/radial/coefficients", "1 to 3"},
      {"unknown radii unit", [](json& j) { j["radii"]["unit"] = "furlong"; }, "/radii/unit",
       "length unit"},
      {"negative focal length", [](json& j) { j["focal_length_model"]["focal_length"] = -3; },
       "/focal_length_model/focal_length", "positive number"},
      {"zero summing", [](json& j) { j["detector_sample_summing"] = 0; },
       "/detector_sample_summing", "positive number"},
      {"NaN time",
       [](json& j) { j["center_ephemeris_time"] = std::numeric_limits<double>::quiet_NaN(); },
       "/center_ephemeris_time", "finite number"},
      {"fractional lines", [](json& j) { j["image_lines"] = 10.5; }, "/image_lines", "integer"},
      {"singular focal plane transform",
       [](json& j) { j["focal2pixel_samples"] = {0.0, 142.857, 0.0}; }, "/focal2pixel_samples",
       "invertible"},
      {"constant rotation not a rotation",
       [](json& j) { j["instrument_pointing"]["constant_rotation"][0] = 2.0; },
       "/instrument_pointing/constant_rotation", "rotation matrix"},
      {"empty line scan rate", [](json& j) { j["line_scan_rate"] = json::array(); },
       "/line_scan_rate", "at least one row"},
      {"zero integration time", [](json& j) { j["line_scan_rate"][0][2] = 0.0; },
       "/line_scan_rate/0/2", "non-zero integration time"},
      {"unknown model", [](json& j) { j["name_model"] = "USGS_ASTRO_RADAR_MODEL"; },
       "/name_model", "USGS_ASTRO_SAR_SENSOR_MODEL"},
      {"SAR without its line time",
       [](json& j) {
         j["name_model"] = "USGS_ASTRO_SAR_SENSOR_MODEL";
         j.erase("line_exposure_duration");
       },
       "/line_exposure_duration", "the key is missing"},
      {"push frame without its framelet timing",
       [](json& j) { j["name_model"] = "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL"; },
       "/exposure_duration", "the key is missing"},
      {"push-frame overlap odd",
       [](json& j) {
         j["name_model"] = "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL";
         j["exposure_duration"] = 0.01;
         j["interframe_delay"] = 0.1;
         j["framelet_height"] = 10;
         j["framelets_flipped"] = false;
         j["framelet_order_reversed"] = false;
         j["num_lines_overlap"] = 3;
       },
       "/num_lines_overlap", "even number"},
      {"push-frame flag not a boolean",
       [](json& j) {
         j["name_model"] = "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL";
         j["exposure_duration"] = 0.01;
         j["interframe_delay"] = 0.1;
         j["framelet_height"] = 10;
         j["framelets_flipped"] = "no";
       },
       "/framelets_flipped", "true or false"},
      {"height range inverted", [](json& j) { j["reference_height"]["maxheight"] = -5; },
       "/reference_height/maxheight", "not below the minimum"},
      {"missing body rotation", [](json& j) { j.erase("body_rotation"); }, "/body_rotation",
       "the key is missing"},
  };
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.what);
    json isd = test::completeLineScanIsd();
    d.apply(isd);
    const std::string message = errorOf(isd, "dir/damaged.json");
    EXPECT_EQ(message.rfind("dir/damaged.json: " + std::string(d.pointer) + ": expected ", 0), 0u)
        << message;
    EXPECT_NE(message.find(d.expected), std::string::npos) << message;
  }
}

// Every member of the complete ISDs, at every depth, removed and replaced by each wrong type:
// readIsd either reads (the key is optional, or not one it uses) or raises an Error that starts
// with the source and names a pointer on the damaged key's path. Never anything else.
void damageEverywhere(const json& complete, const std::set<std::string>& required, int& errors,
                      int& reads) {
  const json flat = complete.flatten();
  std::set<std::string> pointers;
  for (const auto& [leaf, value] : flat.items()) {
    // Every prefix of every leaf: objects, arrays, elements and leaves alike.
    for (std::size_t cut = leaf.find('/', 1); ; cut = leaf.find('/', cut + 1)) {
      pointers.insert(leaf.substr(0, cut));
      if (cut == std::string::npos) break;
    }
  }
  const std::vector<json> wrongs{nullptr, true, "text", 7.0, json::array(), json::object(),
                                 std::numeric_limits<double>::quiet_NaN()};
  for (const std::string& text : pointers) {
    const json::json_pointer pointer(text);
    const auto check = [&](const json& isd, const std::string& what) {
      SCOPED_TRACE(text + " " + what);
      const std::string message = errorOf(isd, "cat.json");
      if (message.empty()) {
        ++reads;
        EXPECT_FALSE(what == "removed" && required.count(text)) << "reads without " << text;
        return;
      }
      ++errors;
      ASSERT_EQ(message.rfind("cat.json: ", 0), 0u) << message;
      const std::size_t end = message.find(": expected ", 10);
      ASSERT_NE(end, std::string::npos) << message;
      const std::string named = message.substr(10, end - 10);
      // The key itself, a parent or child of it, or a sibling in the same group (positions
      // counted against their times; focal2pixel_samples inverted with focal2pixel_lines).
      const auto group = [](const std::string& p) {
        const std::string head = p.substr(0, p.find('/', 1));
        return head.rfind("/focal2pixel_", 0) == 0 ? std::string("/focal2pixel") : head;
      };
      const bool onPath = named == "the document root" || text.rfind(named, 0) == 0 ||
                          named.rfind(text, 0) == 0 || group(named) == group(text);
      EXPECT_TRUE(onPath) << message;
    };
    json removed = complete;
    const json::json_pointer parent = pointer.parent_pointer();
    if (removed.at(parent).is_object()) {
      removed.at(parent).erase(pointer.back());
    } else {
      removed.at(parent).erase(std::stoul(pointer.back()));
    }
    check(removed, "removed");
    for (const json& wrong : wrongs) {
      json replaced = complete;
      if (replaced.at(pointer).type() == wrong.type()) continue;
      replaced.at(pointer) = wrong;
      check(replaced, "= " + wrong.dump());
    }
  }
}

TEST(IsdReader, KeysWithControlCharactersGiveOneLineErrors) {
  // Keys are the document's own text; the error writes their control characters as escapes.
  json isd = test::completeLineScanIsd();
  isd["optical_distortion"] = {{"bad\nname\x01", {{"coefficients", {1}}}}};
  const std::string message = errorOf(isd);
  EXPECT_NE(message.find("not \"bad\\nname\\u0001\""), std::string::npos) << message;
  for (const char c : message) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << message;
}

TEST(IsdReader, SyntaxErrorsQuotingControlBytesGiveOneLineErrors) {
  // nlohmann quotes the bytes it last read: it escapes C0 controls itself, but not DEL (0x7f),
  // which a terminal would act on. Found by the ISD fuzzer.
  for (const std::string& text : {std::string("{\"name_model\": \"x\x7fy"), std::string("\x7f"),
                                  std::string("{\"a\": 1}\x7f\n\x01")}) {
    const std::string message = errorOfBytes(bytesOf(text));
    EXPECT_NE(message.find("not a valid JSON document"), std::string::npos) << message;
    EXPECT_NE(message.find("\\u007f"), std::string::npos) << message;
    for (const char c : message) {
      const auto byte = static_cast<unsigned char>(c);
      EXPECT_TRUE(byte >= 0x20 && byte != 0x7f) << message;
    }
  }
}

TEST(IsdReader, FileNamesWithControlCharactersGiveOneLineErrors) {
  const std::filesystem::path missing =
      std::filesystem::path(::testing::TempDir()) / "no\nsuch\x7f.json";
  try {
    readIsd(missing);
    FAIL() << "read a missing file";
  } catch (const Error& e) {
    const std::string& message = e.getMessage();
    EXPECT_NE(message.find("no\\nsuch\\u007f.json: cannot open the ISD file."), std::string::npos)
        << message;
  }
}

TEST(IsdReader, CatalogueOfDamagedIsdsNeverCrashes) {
  const std::set<std::string> required{
      "/name_model", "/image_lines", "/image_samples", "/starting_ephemeris_time",
      "/center_ephemeris_time", "/line_scan_rate", "/detector_sample_summing",
      "/detector_line_summing", "/focal_length_model", "/focal_length_model/focal_length",
      "/focal2pixel_lines", "/focal2pixel_samples", "/detector_center", "/detector_center/line",
      "/detector_center/sample", "/starting_detector_line", "/starting_detector_sample",
      "/optical_distortion", "/optical_distortion/radial",
      "/optical_distortion/radial/coefficients", "/radii", "/radii/unit", "/radii/semimajor",
      "/radii/semiminor", "/reference_height/unit", "/instrument_position",
      "/instrument_position/positions", "/instrument_position/velocities",
      "/instrument_position/ephemeris_times", "/instrument_pointing",
      "/instrument_pointing/quaternions", "/instrument_pointing/ephemeris_times",
      "/body_rotation", "/body_rotation/quaternions", "/body_rotation/ephemeris_times",
      "/sun_position", "/sun_position/positions", "/sun_position/ephemeris_times"};
  int errors = 0;
  int reads = 0;
  damageEverywhere(test::completeLineScanIsd(), required, errors, reads);
  damageEverywhere(test::completeFrameIsd(), {}, errors, reads);
  std::cout << "[ catalogue ] " << errors << " damaged ISDs raised an error, " << reads
            << " read (optional or unused keys)\n";
  EXPECT_GT(errors, 1000);
}

TEST(IsdReader, NonIsdDocuments) {
  for (const json& root : {json(nullptr), json(3), json("Hello"), json::array(), json::object()}) {
    const std::string message = errorOf(root, "x.json");
    EXPECT_EQ(message.rfind("x.json: ", 0), 0u) << message;
  }
  EXPECT_NE(errorOf(json("Hello"), "x.json").find("x.json: the document root: expected"),
            std::string::npos);
  EXPECT_NE(errorOf(json::object(), "x.json").find("/name_model"), std::string::npos);
}

TEST(IsdReader, BadBytes) {
  EXPECT_NE(errorOfBytes({}).find("bytes.isd: the ISD file is empty"), std::string::npos);
  EXPECT_NE(errorOfBytes(bytesOf("{\"a\": ")).find("bytes.isd: not a valid JSON document"),
            std::string::npos);
  EXPECT_NE(errorOfBytes(bytesOf("Hello")).find("not a valid JSON"), std::string::npos);
  // A MessagePack map of one key whose value is cut short.
  EXPECT_NE(errorOfBytes({0x81, 0xa1, 'a', 0xcb, 0x00}).find("not a valid MessagePack"),
            std::string::npos);
  // Nesting far deeper than an ISD: refused, not a stack overflow.
  EXPECT_NE(errorOfBytes(bytesOf(std::string(100000, '[') + std::string(100000, ']')))
                .find("nested deeper than"),
            std::string::npos);
  std::vector<std::uint8_t> deepPack{0x81, 0xa1, 'a'};
  deepPack.insert(deepPack.end(), 200000, 0x91);
  deepPack.push_back(0xc0);
  EXPECT_NE(errorOfBytes(deepPack).find("nested deeper than"), std::string::npos);
}

TEST(IsdReader, FileErrors) {
  try {
    readIsd(std::filesystem::path("/nonexistent/none.json"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.getError(), Error::FILE_READ);
    EXPECT_NE(e.getMessage().find("/nonexistent/none.json"), std::string::npos);
  }
  EXPECT_THROW(readIsd(std::filesystem::temp_directory_path()), Error);
}

TEST(IsdReader, MessagePackRoundTrip) {
  const json complete = test::completeLineScanIsd();
  const std::vector<std::uint8_t> pack = json::to_msgpack(complete);
  ASSERT_EQ(pack.front(), 0xde);  // a map16 (more than 15 keys): what the reader detects
  const Isd fromPack = readIsdFromBytes(pack, "complete.msgpack");
  const Isd fromJson = readIsdFromBytes(bytesOf(complete.dump()), "complete.json");
  expectSame(fromPack, fromJson);
  EXPECT_EQ(fromPack.imageId, "TEST_IMAGE");

  const std::filesystem::path dir = SWATH_TEST_TMP_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "round_trip.msgpack";
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(pack.data()), static_cast<std::streamsize>(pack.size()));
  }
  expectSame(readIsd(file), fromJson);
}

const std::set<std::string>& sensorModelIsds() {
  static const std::set<std::string> names{"USGS_ASTRO_FRAME_SENSOR_MODEL",
                                           "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL",
                                           "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL",
                                           "USGS_ASTRO_SAR_SENSOR_MODEL"};
  return names;
}

// A SAR's keys, read by the strict reader and by the seed's SAR getters alike.
void expectSarAgreesWithGetters(const Isd& isd, const json& doc) {
  EXPECT_EQ(isd.lines, getTotalLines(doc));
  EXPECT_EQ(isd.samples, getTotalSamples(doc));
  EXPECT_EQ(isd.startingTimeS, getStartingTime(doc));
  EXPECT_EQ(isd.sar.endingTimeS, getEndingTime(doc));
  EXPECT_EQ(isd.sar.exposureDurationS, getExposureDuration(doc));
  EXPECT_EQ(isd.sar.scaledPixelWidthM, getScaledPixelWidth(doc));
  EXPECT_EQ(isd.sar.wavelengthM, getWavelength(doc));
  EXPECT_EQ(isd.sar.lookLeft, getLookDirection(doc) == "left");
  EXPECT_EQ(isd.sar.rangeCoefficients, getScaleConversionCoefficients(doc));
  EXPECT_EQ(isd.sar.rangeTimesS, getScaleConversionTimes(doc));
  EXPECT_EQ(isd.semiMajorM, getSemiMajorRadius(doc));
  EXPECT_EQ(isd.instrumentPosition.positionsM, getSensorPositions(doc));
}

TEST(IsdReader, SarKeysAreChecked) {
  SWATH_REQUIRE_SHARED();
  const json good = test::loadJsonFile(test::sharedDir() / "isds" / "lrominirf_isd.json");
  const std::vector<Damage> damages{
      {"look direction", [](json& j) { j["look_direction"] = "up"; }, "/look_direction",
       "\"left\" or \"right\""},
      {"zero pixel width", [](json& j) { j["scaled_pixel_width"] = 0; }, "/scaled_pixel_width",
       "positive number"},
      {"negative wavelength", [](json& j) { j["wavelength"] = -0.1; }, "/wavelength",
       "positive number"},
      {"end before start",
       [](json& j) { j["ending_ephemeris_time"] = j["starting_ephemeris_time"]; },
       "/ending_ephemeris_time", "after starting_ephemeris_time"},
      {"range row of 3", [](json& j) { j["range_conversion_coefficients"][2] = {1, 2, 3}; },
       "/range_conversion_coefficients/2", "4 finite numbers"},
      {"range times short", [](json& j) { j["range_conversion_times"].erase(3); },
       "/range_conversion_times", "one per coefficient row"},
      {"range times not increasing", [](json& j) { j["range_conversion_times"][4] = 0.0; },
       "/range_conversion_times/4", "later than"},
      {"no exposure", [](json& j) { j.erase("line_exposure_duration"); },
       "/line_exposure_duration", "the key is missing"},
  };
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.what);
    json isd = good;
    d.apply(isd);
    const std::string message = errorOf(isd, "dir/damaged.json");
    EXPECT_EQ(message.rfind("dir/damaged.json: " + std::string(d.pointer) + ": expected ", 0), 0u)
        << message;
    EXPECT_NE(message.find(d.expected), std::string::npos) << message;
  }
  // What a radar does not use is not read: no pointing, no sun, no detector.
  json bare = good;
  for (const char* key : {"instrument_pointing", "sun_position", "naif_keywords"}) bare.erase(key);
  EXPECT_EQ(readIsd(bare, "bare.json").kind, SensorModelKind::sar);
}

TEST(IsdReader, EveryRealIsdOfASensorModelReads) {
  SWATH_REQUIRE_SHARED();
  int frames = 0;
  int lineScans = 0;
  int pushFrames = 0;
  int sars = 0;
  int refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sharedDir() / "isds")) {
    const std::string file = entry.path().filename().string();
    SCOPED_TRACE(file);
    const json doc = test::loadJsonFile(entry.path());
    if (!doc.is_object() || !sensorModelIsds().count(doc.value("name_model", ""))) {
      // The two non-ISDs: a clear error, not a crash.
      EXPECT_THROW(readIsd(entry.path()), Error);
      ++refused;
      continue;
    }
    const Isd isd = readIsd(entry.path());
    (isd.kind == SensorModelKind::frame       ? frames
     : isd.kind == SensorModelKind::lineScan  ? lineScans
     : isd.kind == SensorModelKind::pushFrame ? pushFrames
                                              : sars)++;
    // Nothing in a real ISD is read leniently but the cases the warnings name.
    EXPECT_TRUE(isd.warnings.empty()) << isd.warnings.front().getMessage();
    EXPECT_EQ(isd.imageId, doc.value("image_identifier", entry.path().stem().string()));
    if (isd.kind == SensorModelKind::sar) {
      expectSarAgreesWithGetters(isd, doc);
    } else {
      expectAgreesWithGetters(isd, doc);
    }
    // MessagePack of the same ISD reads the same.
    expectSame(readIsdFromBytes(json::to_msgpack(doc), file), isd);
  }
  EXPECT_EQ(frames, 12);
  EXPECT_EQ(lineScans, 11);
  EXPECT_EQ(pushFrames, 4);
  EXPECT_EQ(sars, 2);
  EXPECT_EQ(refused, 2);
}

}  // namespace
}  // namespace swath
