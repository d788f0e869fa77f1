// The seed getters on ISDs the test builds: complete, each key removed in turn, each key null or
// of the wrong type, non-finite numbers, empty arrays, any JSON at the root, units in km and m.
// Always one warning and the documented default, never an exception.

#include <swath/isd.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "isd_test_isds.h"
#include "reference.h"

namespace swath {
namespace {

using nlohmann::json;

// One getter: where it reads, what it returns when that is unusable, and what it returns on the
// complete ISD (derived by hand from completeLineScanIsd()).
struct Case {
  std::string name;
  std::vector<json::json_pointer> reads;
  std::function<json(const json&, WarningList*)> call;
  json fallback;
  json complete;
};

template <class F>
std::function<json(const json&, WarningList*)> as(F f) {
  return [f](const json& isd, WarningList* list) { return json(f(isd, list)); };
}

std::vector<Case> cases() {
  using P = json::json_pointer;
  return {
      {"getSensorModelName", {P("/name_model")}, as(getSensorModelName), "",
       "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL"},
      {"getImageId", {P("/image_identifier")}, as(getImageId), "", "TEST_IMAGE"},
      {"getSensorName", {P("/name_sensor")}, as(getSensorName), "", "TEST_SENSOR"},
      {"getPlatformName", {P("/name_platform")}, as(getPlatformName), "", "TEST_PLATFORM"},
      {"getLogFile", {P("/log_file")}, as(getLogFile), "", "test.log"},
      {"getTotalLines", {P("/image_lines")}, as(getTotalLines), 0, 1024},
      {"getTotalSamples", {P("/image_samples")}, as(getTotalSamples), 0, 512},
      {"getStartingTime", {P("/starting_ephemeris_time")}, as(getStartingTime), 0.0, 1000.1},
      {"getCenterTime", {P("/center_ephemeris_time")}, as(getCenterTime), 0.0, 1000.6},
      {"getEndingTime", {P("/ending_ephemeris_time")}, as(getEndingTime), 0.0, 1001.1},
      {"getExposureDuration", {P("/line_exposure_duration")}, as(getExposureDuration), 0.0,
       0.001},
      {"getScaledPixelWidth", {P("/scaled_pixel_width")}, as(getScaledPixelWidth), 0.0, 7.5},
      {"getLookDirection", {P("/look_direction")}, as(getLookDirection), "", "right"},
      {"getScaleConversionCoefficients",
       {P("/range_conversion_coefficients")},
       as(getScaleConversionCoefficients),
       json::array(),
       {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0}},
      {"getScaleConversionTimes", {P("/range_conversion_times")}, as(getScaleConversionTimes),
       json::array(), {1000.0, 1001.0}},
      {"getWavelength", {P("/wavelength")}, as(getWavelength), 0.0, 0.126},
      {"getSampleSumming", {P("/detector_sample_summing")}, as(getSampleSumming), 0, 2},
      {"getLineSumming", {P("/detector_line_summing")}, as(getLineSumming), 0, 1},
      {"getFocalLength",
       {P("/focal_length_model"), P("/focal_length_model/focal_length")},
       as(getFocalLength),
       0.0,
       352.9},
      {"getFocalLengthEpsilon",
       {P("/focal_length_model"), P("/focal_length_model/focal_epsilon")},
       as(getFocalLengthEpsilon),
       0.0,
       0.5},
      {"getFocal2PixelLines", {P("/focal2pixel_lines")}, as(getFocal2PixelLines), json::array(),
       {0.0, 142.857, 0.0}},
      {"getFocal2PixelSamples", {P("/focal2pixel_samples")}, as(getFocal2PixelSamples),
       json::array(), {0.0, 0.0, 142.857}},
      {"getDetectorCenterLine",
       {P("/detector_center"), P("/detector_center/line")},
       as(getDetectorCenterLine),
       0.0,
       0.43},
      {"getDetectorCenterSample",
       {P("/detector_center"), P("/detector_center/sample")},
       as(getDetectorCenterSample),
       0.0,
       2542.96},
      {"getDetectorStartingLine", {P("/starting_detector_line")}, as(getDetectorStartingLine),
       0.0, 0.0},
      {"getDetectorStartingSample", {P("/starting_detector_sample")},
       as(getDetectorStartingSample), 0.0, 12.0},
      // Heights and radii in km in the ISD: metres out.
      {"getMinHeight",
       {P("/reference_height"), P("/reference_height/minheight"), P("/reference_height/unit")},
       as(getMinHeight),
       0.0,
       -1000.0},
      {"getMaxHeight",
       {P("/reference_height"), P("/reference_height/maxheight"), P("/reference_height/unit")},
       as(getMaxHeight),
       0.0,
       2000.0},
      {"getSemiMajorRadius",
       {P("/radii"), P("/radii/semimajor"), P("/radii/unit")},
       as(getSemiMajorRadius),
       0.0,
       1.0e6},
      {"getSemiMinorRadius",
       {P("/radii"), P("/radii/semiminor"), P("/radii/unit")},
       as(getSemiMinorRadius),
       0.0,
       9.9e5},
      {"getDistortionModel",
       {P("/optical_distortion")},
       [](const json& isd, WarningList* list) {
         return json(static_cast<int>(getDistortionModel(isd, list)));
       },
       static_cast<int>(TRANSVERSE),
       static_cast<int>(RADIAL)},
      {"getRadialDistortion",
       {P("/optical_distortion"), P("/optical_distortion/radial"),
        P("/optical_distortion/radial/coefficients")},
       as(getRadialDistortion),
       json::array(),
       {-0.0073, 2.8e-05, 1.2e-08}},
      // ALE's positions in km without a unit key: metres out.
      {"getSunPositions",
       {P("/sun_position"), P("/sun_position/positions")},
       as(getSunPositions),
       json::array(),
       {2.0e11, 1.0e10, 3.0e9}},
      {"getSunVelocities",
       {P("/sun_position"), P("/sun_position/velocities")},
       as(getSunVelocities),
       json::array(),
       {-0.2 * 1000.0, -23.9 * 1000.0, -10.9 * 1000.0}},
      {"getSensorOrientations",
       {P("/instrument_pointing"), P("/instrument_pointing/quaternions")},
       as(getSensorOrientations),
       json::array(),
       nullptr},
      {"getSensorPositions",
       {P("/instrument_position"), P("/instrument_position/positions")},
       as(getSensorPositions),
       json::array(),
       nullptr},
      {"getSensorVelocities",
       {P("/instrument_position"), P("/instrument_position/velocities")},
       as(getSensorVelocities),
       json::array(),
       nullptr},
  };
}

// Values of the wrong type for a key, whatever it holds: null, a boolean, a number, a string,
// an array, an object, and NaN (which nlohmann can hold though JSON cannot).
std::vector<json> wrongTypesFor(const json& current) {
  std::vector<json> out{nullptr, true, json::object({{"k", 1}})};
  if (!current.is_string()) out.push_back("5");
  if (!current.is_number()) out.push_back(42.0);
  if (!current.is_array()) out.push_back(json::array({1.0, 2.0}));
  if (current.is_number()) {
    out.push_back(std::numeric_limits<double>::quiet_NaN());
    out.push_back(std::numeric_limits<double>::infinity());
  }
  if (current.is_array() && !current.empty()) {
    // An array whose elements are of the wrong type.
    out.push_back(json::array({"a", "b", "c"}));
  }
  return out;
}

TEST(IsdGettersDamaged, CompleteIsdGivesNoWarningsAndTheValues) {
  const json isd = test::completeLineScanIsd();
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    WarningList warnings;
    const json value = c.call(isd, &warnings);
    EXPECT_TRUE(warnings.empty());
    if (!c.complete.is_null()) {
      EXPECT_EQ(value, c.complete);
    }
  }
}

TEST(IsdGettersDamaged, EachKeyRemovedGivesOneWarningAndTheDefault) {
  int checked = 0;
  for (const Case& c : cases()) {
    for (const auto& pointer : c.reads) {
      SCOPED_TRACE(c.name + " without " + pointer.to_string());
      json isd = test::completeLineScanIsd();
      isd.at(pointer.parent_pointer()).erase(pointer.back());
      WarningList warnings;
      EXPECT_EQ(c.call(isd, &warnings), c.fallback);
      EXPECT_EQ(warnings.size(), 1u);
      EXPECT_EQ(c.call(isd, nullptr), c.fallback);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(IsdGettersDamaged, EachKeyOfTheWrongTypeGivesOneWarningAndTheDefault) {
  int checked = 0;
  for (const Case& c : cases()) {
    for (const auto& pointer : c.reads) {
      const json original = test::completeLineScanIsd().at(pointer);
      for (const json& wrong : wrongTypesFor(original)) {
        SCOPED_TRACE(c.name + " with " + pointer.to_string() + " = " + wrong.dump());
        json isd = test::completeLineScanIsd();
        isd.at(pointer) = wrong;
        WarningList warnings;
        EXPECT_EQ(c.call(isd, &warnings), c.fallback);
        EXPECT_EQ(warnings.size(), 1u);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(IsdGettersDamaged, AnyJsonAtTheRootGivesOneWarningAndTheDefault) {
  const std::vector<json> roots{nullptr,           true,     42,
                                -1.5,              "Hello",  json::array(),
                                json::array({1}),  json::object(),
                                std::numeric_limits<double>::quiet_NaN(),
                                json::binary({1, 2, 3})};
  for (const json& root : roots) {
    for (const Case& c : cases()) {
      SCOPED_TRACE(c.name + " on " + root.dump());
      WarningList warnings;
      EXPECT_EQ(c.call(root, &warnings), c.fallback);
      EXPECT_EQ(warnings.size(), 1u);
    }
    WarningList warnings;
    EXPECT_EQ(getDistortionCoeffs(root, &warnings),
              (std::vector<double>{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_EQ(warnings.size(), 1u) << "QUIRKS G8: one warning, not two";
  }
}

TEST(IsdGettersDamaged, NumbersThatAreNotIntegersAreRejectedByIntegerGetters) {
  json isd = test::completeLineScanIsd();
  isd["image_lines"] = 16.0;
  isd["image_samples"] = 16.5;
  isd["detector_sample_summing"] = 3.0e12;
  WarningList warnings;
  EXPECT_EQ(getTotalLines(isd, &warnings), 16);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(getTotalSamples(isd, &warnings), 0);
  EXPECT_EQ(getSampleSumming(isd, &warnings), 0);
  EXPECT_EQ(warnings.size(), 2u);
}

TEST(IsdGettersDamaged, EmptyArraysAreReadAsEmptyWithoutWarning) {
  json isd = test::completeLineScanIsd();
  isd["focal2pixel_lines"] = json::array();
  isd["range_conversion_times"] = json::array();
  isd["sun_position"]["positions"] = json::array();
  isd["instrument_pointing"]["quaternions"] = json::array();
  WarningList warnings;
  EXPECT_TRUE(getFocal2PixelLines(isd, &warnings).empty());
  EXPECT_TRUE(getScaleConversionTimes(isd, &warnings).empty());
  EXPECT_TRUE(getSunPositions(isd, &warnings).empty());
  EXPECT_TRUE(getSensorOrientations(isd, &warnings).empty());
  EXPECT_TRUE(warnings.empty());
}

TEST(IsdGettersDamaged, UnitsInKmAndMAndUnknown) {
  json isd = test::completeLineScanIsd();
  isd["radii"]["unit"] = "m";
  isd["reference_height"]["unit"] = "KM";
  isd["instrument_position"]["unit"] = "m";
  isd["sun_position"]["unit"] = "km";
  WarningList warnings;
  EXPECT_EQ(getSemiMajorRadius(isd, &warnings), 1000.0);
  EXPECT_EQ(getMaxHeight(isd, &warnings), 2000.0);
  const std::vector<double> positions = getSensorPositions(isd, &warnings);
  ASSERT_EQ(positions.size(), 60u);
  EXPECT_EQ(positions[0], 1100.0);
  EXPECT_EQ(getSunPositions(isd, &warnings)[0], 2.0e11);
  EXPECT_TRUE(warnings.empty());

  isd["radii"]["unit"] = "furlong";
  isd["instrument_position"]["unit"] = 3;
  EXPECT_EQ(getSemiMinorRadius(isd, &warnings), 0.0);
  EXPECT_TRUE(getSensorPositions(isd, &warnings).empty());
  EXPECT_TRUE(getSensorVelocities(isd, &warnings).empty());
  EXPECT_EQ(warnings.size(), 3u);
}

TEST(IsdGettersDamaged, ReferenceKeysAreTheFallbackForSensorEphemerides) {
  json isd = test::completeLineScanIsd();
  isd.erase("instrument_position");
  isd.erase("instrument_pointing");
  isd["sensor_position"] = {{"unit", "m"},
                            {"positions", {{1.0, 2.0, 3.0}}},
                            {"velocities", {{4.0, 5.0, 6.0}}}};
  isd["sensor_orientation"] = {{"quaternions", {{0.0, 0.0, 0.0, 1.0}}}};
  WarningList warnings;
  EXPECT_EQ(getSensorPositions(isd, &warnings), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_EQ(getSensorVelocities(isd, &warnings), (std::vector<double>{4.0, 5.0, 6.0}));
  EXPECT_EQ(getSensorOrientations(isd, &warnings), (std::vector<double>{0.0, 0.0, 0.0, 1.0}));
  EXPECT_TRUE(warnings.empty());
  // The reference's keys carry their unit; without it they are unreadable.
  isd["sensor_position"].erase("unit");
  EXPECT_TRUE(getSensorPositions(isd, &warnings).empty());
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(IsdGettersDamaged, RowsOfTheWrongWidthAreRejected) {
  json isd = test::completeLineScanIsd();
  isd["instrument_pointing"]["quaternions"][17] = {0.0, 0.0, 1.0};
  isd["sun_position"]["positions"][0] = {1.0, 2.0, 3.0, 4.0};
  isd["range_conversion_coefficients"][1] = {1.0, 2.0};
  WarningList warnings;
  EXPECT_TRUE(getSensorOrientations(isd, &warnings).empty());
  EXPECT_TRUE(getSunPositions(isd, &warnings).empty());
  EXPECT_TRUE(getScaleConversionCoefficients(isd, &warnings).empty());
  EXPECT_EQ(warnings.size(), 3u);
}

TEST(IsdGettersDamaged, LineScanRateTables) {
  const std::vector<std::vector<double>> good{{0.5, -0.85, 0.1}, {100.5, 9.15, 0.2}};
  WarningList warnings;
  EXPECT_EQ(getIntegrationStartLines(good, &warnings), (std::vector<double>{0.5, 100.5}));
  EXPECT_EQ(getIntegrationStartTimes(good, &warnings), (std::vector<double>{-0.85, 9.15}));
  EXPECT_EQ(getIntegrationTimes(good, &warnings), (std::vector<double>{0.1, 0.2}));
  EXPECT_TRUE(getIntegrationTimes({}, &warnings).empty());
  EXPECT_TRUE(warnings.empty());

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<std::vector<double>>> bad{
      {{0.5, -0.85}}, {{0.5, -0.85, 0.1}, {}}, {{nan, nan, nan}}, {{0.5, -0.85, 0.1, 7.0}}};
  for (const auto& table : bad) {
    WarningList list;
    EXPECT_TRUE(getIntegrationStartLines(table, &list).empty());
    EXPECT_TRUE(getIntegrationStartTimes(table, &list).empty());
    EXPECT_TRUE(getIntegrationTimes(table, &list).empty());
    EXPECT_EQ(list.size(), 3u);
  }
}

TEST(IsdGettersDamaged, DistortionModelByName) {
  const std::vector<std::pair<std::string, DistortionType>> names{
      {"radial", RADIAL},         {"transverse", TRANSVERSE},     {"kaguyalism", KAGUYALISM},
      {"dawnfc", DAWNFC},         {"lrolrocnac", LROLROCNAC},     {"cahvor", CAHVOR},
      {"lunarorbiter", LUNARORBITER}, {"radtan", RADTAN},         {"kplo_shadowcam", KPLOSHADOWCAM}};
  for (const auto& [name, type] : names) {
    WarningList warnings;
    const json isd{{"optical_distortion", {{name, json::object()}}}};
    EXPECT_EQ(getDistortionModel(isd, &warnings), type) << name;
    EXPECT_TRUE(warnings.empty());
  }
  // QUIRKS G6: the first name in sorted order.
  WarningList warnings;
  EXPECT_EQ(getDistortionModel(json{{"optical_distortion",
                                     {{"transverse", json::object()}, {"radial", json::object()}}}},
                               &warnings),
            RADIAL);
  // QUIRKS D9: an unknown name is TRANSVERSE plus a warning.
  for (const char* unknown : {"legendre", "themisir"}) {
    WarningList list;
    EXPECT_EQ(getDistortionModel(json{{"optical_distortion", {{unknown, json::object()}}}}, &list),
              TRANSVERSE);
    EXPECT_EQ(list.size(), 1u) << unknown;
  }
}

TEST(IsdGettersDamaged, DistortionModelFromAleEnum) {
  // QUIRKS G7: ALE's order puts TRANSVERSE first; the reference's data
  // (distortion.json getDistortionModel_int_mapping) has the whole table.
  const std::vector<DistortionType> ale{TRANSVERSE, RADIAL,       KAGUYALISM,
                                        DAWNFC,     LROLROCNAC,   CAHVOR,
                                        LUNARORBITER, RADTAN,     KPLOSHADOWCAM};
  for (int i = 0; i < static_cast<int>(ale.size()); ++i) {
    WarningList warnings;
    EXPECT_EQ(getDistortionModel(i, &warnings), ale[static_cast<std::size_t>(i)]) << i;
    EXPECT_TRUE(warnings.empty());
  }
  for (int unknown : {-1, 9, 10, std::numeric_limits<int>::max()}) {
    WarningList warnings;
    EXPECT_EQ(getDistortionModel(unknown, &warnings), TRANSVERSE);
    EXPECT_EQ(warnings.size(), 1u) << unknown;
  }
}

TEST(IsdGettersDamaged, DistortionModelFromAleEnumMatchesTheReferenceTable) {
  SWATH_REQUIRE_SHARED();
  const json& table = test::reference("distortion.json").at("getDistortionModel_int_mapping");
  const json& enumValues = test::reference("distortion.json").at("meta").at("enum");
  for (const json& row : table.at("table")) {
    const int ale = row.at("ale_int").get<int>();
    WarningList warnings;
    EXPECT_EQ(static_cast<int>(getDistortionModel(ale, &warnings)),
              enumValues.at(row.at("usgscsm_type").get<std::string>()).get<int>())
        << ale;
  }
}

TEST(IsdGettersDamaged, DistortionCoefficientLayouts) {
  WarningList warnings;
  // Transverse: x then y, each padded or cut to 10.
  const json transverse{
      {"optical_distortion",
       {{"transverse",
         {{"x", {1, 2, 3}}, {"y", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}}}}}}};
  EXPECT_EQ(getDistortionCoeffs(transverse, &warnings),
            (std::vector<double>{1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  // Kaguya LISM: boresight x, 4 x terms, boresight y, 4 y terms.
  const json kaguya{{"optical_distortion",
                     {{"kaguyalism",
                       {{"x", {1, 2}}, {"y", {5, 6, 7, 8, 9}}, {"boresight_x", -0.5},
                        {"boresight_y", 0.25}}}}}};
  EXPECT_EQ(getDistortionCoeffs(kaguya, &warnings),
            (std::vector<double>{-0.5, 1, 2, 0, 0, 0.25, 5, 6, 7, 8}));
  // Lunar Orbiter without naif_keywords: 4 values; with INS<ikid>_OD_K: 6 (QUIRKS D1).
  json lunar{{"optical_distortion",
              {{"lunarorbiter",
                {{"perspective_x", 1}, {"perspective_y", 2}, {"center_point_x", 3},
                 {"center_point_y", 4}}}}}};
  EXPECT_EQ(getDistortionCoeffs(lunar, &warnings), (std::vector<double>{1, 2, 3, 4}));
  lunar["naif_keywords"] = {{"INS-5_OD_K", {0.5, 0.25, 9.0}}, {"INS-6_OD_K", {7.0, 8.0}}};
  lunar["instrument_pointing"] = {{"constant_frames", {-5, -1}}};
  EXPECT_EQ(getDistortionCoeffs(lunar, &warnings), (std::vector<double>{1, 2, 3, 4, 0.5, 0.25}));
  lunar["naif_keywords"].erase("INS-5_OD_K");
  // Without the camera's own entry, the only INS*_OD_K entry.
  EXPECT_EQ(getDistortionCoeffs(lunar, &warnings), (std::vector<double>{1, 2, 3, 4, 7.0, 8.0}));
  EXPECT_TRUE(warnings.empty());
  lunar["naif_keywords"]["INS-6_OD_K"] = {7.0};
  EXPECT_EQ(getDistortionCoeffs(lunar, &warnings), (std::vector<double>{0, 0, 0, 0}));
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(IsdGettersDamaged, DistortionCoefficientDefaults) {
  const std::vector<std::pair<std::string, std::vector<double>>> defaults{
      {"radial", {0, 0, 0}},
      {"transverse", {0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}},
      {"kaguyalism", std::vector<double>(10, 0.0)},
      {"dawnfc", {0}},
      {"lrolrocnac", {0}},
      {"cahvor", std::vector<double>(6, 0.0)},
      {"lunarorbiter", {0, 0, 0, 0}},
      {"radtan", std::vector<double>(5, 0.0)},
      {"kplo_shadowcam", {0}}};
  for (const auto& [name, expected] : defaults) {
    for (const json& block : {json(nullptr), json::object(), json{{"coefficients", "x"}},
                              json{{"coefficients", {1.0, nullptr}}}, json{{"x", 1}}}) {
      WarningList warnings;
      const json isd{{"optical_distortion", {{name, block}}}};
      EXPECT_EQ(getDistortionCoeffs(isd, &warnings), expected) << name << " " << block;
      EXPECT_EQ(warnings.size(), 1u) << name << " " << block;
    }
  }
}

}  // namespace
}  // namespace swath
