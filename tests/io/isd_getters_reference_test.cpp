// Every seed ISD getter on every ISD in ../shared/isds against the reference implementation's
// results (../shared/reference/isd_getters.json), with swath's recorded departures (QUIRKS G1-G9,
// D1, D9) checked as swath's own behaviour, derived from the ISD itself.

#include <swath/isd.h>

#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using nlohmann::json;

struct Outcome {
  json value;  // a string, number, array of numbers or DistortionType as an int
  WarningList warnings;
};

using Getter = std::function<Outcome(const json& isd)>;

std::vector<std::vector<double>> lineScanRateOf(const json& isd) {
  // As the reference harness did: the ISD's table when it parses as one, else empty.
  try {
    return isd.at("line_scan_rate").get<std::vector<std::vector<double>>>();
  } catch (const json::exception&) {
    return {};
  }
}

template <class F>
Getter wrap(F f) {
  return [f](const json& isd) {
    Outcome out;
    out.value = json(f(isd, &out.warnings));
    return out;
  };
}

template <class F>
Getter wrapRate(F f) {
  return [f](const json& isd) {
    Outcome out;
    out.value = json(f(lineScanRateOf(isd), &out.warnings));
    return out;
  };
}

const std::map<std::string, Getter>& getters() {
  static const std::map<std::string, Getter> table{
      {"getSensorModelName", wrap(getSensorModelName)},
      {"getImageId", wrap(getImageId)},
      {"getSensorName", wrap(getSensorName)},
      {"getPlatformName", wrap(getPlatformName)},
      {"getLogFile", wrap(getLogFile)},
      {"getTotalLines", wrap(getTotalLines)},
      {"getTotalSamples", wrap(getTotalSamples)},
      {"getStartingTime", wrap(getStartingTime)},
      {"getCenterTime", wrap(getCenterTime)},
      {"getEndingTime", wrap(getEndingTime)},
      {"getIntegrationStartLines", wrapRate(getIntegrationStartLines)},
      {"getIntegrationStartTimes", wrapRate(getIntegrationStartTimes)},
      {"getIntegrationTimes", wrapRate(getIntegrationTimes)},
      {"getExposureDuration", wrap(getExposureDuration)},
      {"getScaledPixelWidth", wrap(getScaledPixelWidth)},
      {"getLookDirection", wrap(getLookDirection)},
      {"getScaleConversionCoefficients", wrap(getScaleConversionCoefficients)},
      {"getScaleConversionTimes", wrap(getScaleConversionTimes)},
      {"getSampleSumming", wrap(getSampleSumming)},
      {"getLineSumming", wrap(getLineSumming)},
      {"getFocalLength", wrap(getFocalLength)},
      {"getFocalLengthEpsilon", wrap(getFocalLengthEpsilon)},
      {"getFocal2PixelLines", wrap(getFocal2PixelLines)},
      {"getFocal2PixelSamples", wrap(getFocal2PixelSamples)},
      {"getDetectorCenterLine", wrap(getDetectorCenterLine)},
      {"getDetectorCenterSample", wrap(getDetectorCenterSample)},
      {"getDetectorStartingLine", wrap(getDetectorStartingLine)},
      {"getDetectorStartingSample", wrap(getDetectorStartingSample)},
      {"getMinHeight", wrap(getMinHeight)},
      {"getMaxHeight", wrap(getMaxHeight)},
      {"getSemiMajorRadius", wrap(getSemiMajorRadius)},
      {"getSemiMinorRadius", wrap(getSemiMinorRadius)},
      {"getDistortionModel",
       [](const json& isd) {
         Outcome out;
         out.value = static_cast<int>(getDistortionModel(isd, &out.warnings));
         return out;
       }},
      {"getDistortionCoeffs", wrap(getDistortionCoeffs)},
      {"getRadialDistortion", wrap(getRadialDistortion)},
      {"getSunPositions", wrap(getSunPositions)},
      {"getSunVelocities", wrap(getSunVelocities)},
      {"getSensorPositions", wrap(getSensorPositions)},
      {"getSensorVelocities", wrap(getSensorVelocities)},
      {"getSensorOrientations", wrap(getSensorOrientations)},
      {"getWavelength", wrap(getWavelength)},
  };
  return table;
}

// The reference encodes arrays as {len, values} or, beyond 8 values, {len, first2, last2, sum}.
::testing::AssertionResult matchesSummary(const json& summary, const std::vector<double>& actual) {
  const auto len = summary.at("len").get<std::size_t>();
  if (actual.size() != len) {
    return ::testing::AssertionFailure() << "length " << actual.size() << ", expected " << len;
  }
  if (summary.contains("values")) {
    const std::vector<double> expected = test::nums(summary.at("values"));
    for (std::size_t i = 0; i < len; ++i) {
      if (expected[i] != actual[i]) {
        return ::testing::AssertionFailure() << "value " << i << " is " << actual[i]
                                             << ", expected " << expected[i];
      }
    }
    return ::testing::AssertionSuccess();
  }
  const std::vector<double> first2 = test::nums(summary.at("first2"));
  const std::vector<double> last2 = test::nums(summary.at("last2"));
  if (first2[0] != actual[0] || first2[1] != actual[1] || last2[0] != actual[len - 2] ||
      last2[1] != actual[len - 1]) {
    return ::testing::AssertionFailure() << "first or last values differ";
  }
  const double sum = std::accumulate(actual.begin(), actual.end(), 0.0);
  return test::closeRel(test::num(summary.at("sum")), sum, 1e-12);
}

::testing::AssertionResult matchesValue(const json& expected, const json& actual) {
  if (expected.is_object()) {
    if (expected.contains("enum")) {
      if (expected.at("enum") == actual) return ::testing::AssertionSuccess();
      return ::testing::AssertionFailure() << "model " << actual << ", expected " << expected;
    }
    return matchesSummary(expected, actual.get<std::vector<double>>());
  }
  if (expected.is_number() && actual.is_number()) {
    if (expected.get<double>() == actual.get<double>()) return ::testing::AssertionSuccess();
  } else if (expected == actual) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "value " << actual << ", expected " << expected;
}

::testing::AssertionResult matchesWarnings(const json& expected, const WarningList& actual) {
  const std::size_t count = expected.contains("warnings") ? expected.at("warnings").size() : 0;
  if (actual.size() != count) {
    return ::testing::AssertionFailure() << actual.size() << " warnings, expected " << count;
  }
  auto it = actual.begin();
  for (std::size_t i = 0; i < count; ++i, ++it) {
    const json& w = expected.at("warnings").at(i);
    if (it->getMessage() != w.at("message").get<std::string>() ||
        it->getFunction() != w.at("function").get<std::string>() ||
        static_cast<int>(it->getWarning()) != w.at("type").get<int>()) {
      return ::testing::AssertionFailure() << "warning \"" << it->getMessage() << "\" ("
                                           << it->getFunction() << "), expected " << w;
    }
  }
  return ::testing::AssertionSuccess();
}

// What swath returns where it departs from the reference, derived from the ISD by hand.

double metresPerUnit(const json& group) {
  if (!group.contains("unit")) return 1000.0;  // ALE: km without a unit key
  const auto unit = group.at("unit").get<std::string>();
  if (unit == "km") return 1000.0;
  if (unit == "m") return 1.0;
  throw std::runtime_error("unexpected unit " + unit);
}

std::vector<double> flatten(const json& rows, double scale) {
  std::vector<double> out;
  for (const auto& row : rows) {
    for (const auto& v : row) out.push_back(v.get<double>() * scale);
  }
  return out;
}

// QUIRKS G4: positions, velocities and orientations from ALE's keys.
std::optional<std::vector<double>> aleEphemeris(const std::string& getter, const json& isd) {
  const auto from = [&](const char* group, const char* key,
                        bool metric) -> std::optional<std::vector<double>> {
    if (!isd.is_object() || !isd.contains(group) || !isd.at(group).contains(key)) {
      return std::nullopt;
    }
    const json& g = isd.at(group);
    return flatten(g.at(key), metric ? metresPerUnit(g) : 1.0);
  };
  if (getter == "getSunPositions") return from("sun_position", "positions", true);
  if (getter == "getSunVelocities") return from("sun_position", "velocities", true);
  if (getter == "getSensorPositions") return from("instrument_position", "positions", true);
  if (getter == "getSensorVelocities") return from("instrument_position", "velocities", true);
  if (getter == "getSensorOrientations") {
    // ALE writes (w, x, y, z); the seed's getter returns (x, y, z, w).
    auto q = from("instrument_pointing", "quaternions", false);
    if (q) {
      for (std::size_t i = 0; i + 3 < q->size(); i += 4) {
        const double w = (*q)[i];
        (*q)[i] = (*q)[i + 1];
        (*q)[i + 1] = (*q)[i + 2];
        (*q)[i + 2] = (*q)[i + 3];
        (*q)[i + 3] = w;
      }
    }
    return q;
  }
  return std::nullopt;
}

// QUIRKS D1: the Lunar Orbiter coefficients plus the first two INS<ikid>_OD_K terms.
std::vector<double> lunarOrbiterCoefficients(const json& isd) {
  const json& lo = isd.at("optical_distortion").at("lunarorbiter");
  std::vector<double> out{lo.at("perspective_x").get<double>(), lo.at("perspective_y").get<double>(),
                          lo.at("center_point_x").get<double>(),
                          lo.at("center_point_y").get<double>()};
  const int ikid = isd.at("instrument_pointing").at("constant_frames").at(0).get<int>();
  const json& k = isd.at("naif_keywords").at("INS" + std::to_string(ikid) + "_OD_K");
  out.push_back(k.at(0).get<double>());
  out.push_back(k.at(1).get<double>());
  return out;
}

struct Tally {
  int compared = 0;
  int departures = 0;
};

void checkGetter(const std::string& file, const std::string& name, const json& isd,
                 const json& expected, Tally& tally) {
  SCOPED_TRACE(file + " " + name);
  const Outcome got = getters().at(name)(isd);
  ++tally.compared;

  if (expected.contains("not_callable")) {
    // QUIRKS G1: the reference never defined getRadialDistortion.
    ++tally.departures;
    const json* coefficients = isd.is_object() && isd.contains("optical_distortion") &&
                                       isd.at("optical_distortion").contains("radial")
                                   ? &isd.at("optical_distortion").at("radial").at("coefficients")
                                   : nullptr;
    if (coefficients != nullptr) {
      EXPECT_EQ(got.value, *coefficients);
      EXPECT_TRUE(got.warnings.empty());
    } else {
      EXPECT_EQ(got.value, json::array());
      EXPECT_EQ(got.warnings.size(), 1u);
    }
    return;
  }

  const json& value = expected.at("value");
  if (value.is_null()) {
    // QUIRKS G2: the reference returned an uninitialised value; swath the seed's 0.0.
    ++tally.departures;
    EXPECT_EQ(got.value.get<double>(), 0.0);
    EXPECT_TRUE(matchesWarnings(expected, got.warnings));
    return;
  }

  if (name == "getLookDirection" && expected.at("warning_count") == 1) {
    // QUIRKS G3: swath's warning names the look direction.
    ++tally.departures;
    EXPECT_TRUE(matchesValue(value, got.value));
    ASSERT_EQ(got.warnings.size(), 1u);
    EXPECT_EQ(got.warnings.front().getMessage(), "Could not parse the look direction.");
    return;
  }

  if (const auto ale = aleEphemeris(name, isd);
      ale && expected.at("warning_count") == 1 && value.at("len") == 0) {
    // QUIRKS G4: the reference read keys no ALE ISD has; swath returns the data.
    ++tally.departures;
    EXPECT_EQ(got.value.get<std::vector<double>>(), *ale);
    EXPECT_TRUE(got.warnings.empty());
    return;
  }

  if (name == "getDistortionCoeffs" && isd.is_object() &&
      isd.contains("optical_distortion") && isd.at("optical_distortion").contains("lunarorbiter")) {
    // QUIRKS D1: the reference had no Lunar Orbiter case and returned {}.
    ++tally.departures;
    EXPECT_EQ(got.value.get<std::vector<double>>(), lunarOrbiterCoefficients(isd));
    EXPECT_TRUE(got.warnings.empty());
    return;
  }

  EXPECT_TRUE(matchesValue(value, got.value));
  if (name == "getDistortionCoeffs" && expected.at("warning_count") == 2) {
    // QUIRKS G8: one warning per failure, the first of the reference's two.
    ++tally.departures;
    ASSERT_EQ(got.warnings.size(), 1u);
    EXPECT_EQ(got.warnings.front().getMessage(),
              expected.at("warnings").at(0).at("message").get<std::string>());
    return;
  }
  EXPECT_TRUE(matchesWarnings(expected, got.warnings));
}

TEST(IsdGettersReference, EveryGetterOnEveryReferenceIsd) {
  SWATH_REQUIRE_SHARED();
  const json& reference = test::reference("isd_getters.json");
  Tally tally;
  int isds = 0;
  for (const auto& [file, entry] : reference.at("isds").items()) {
    const json isd = test::loadJsonFile(test::sharedDir() / "isds" / file);
    ++isds;
    for (const auto& [name, expected] : entry.at("getters").items()) {
      ASSERT_TRUE(getters().count(name)) << "no swath getter for " << name;
      checkGetter(file, name, isd, expected, tally);
    }
    EXPECT_EQ(entry.at("getters").size(), getters().size()) << file;
  }
  EXPECT_EQ(isds, 28);
  EXPECT_EQ(tally.compared, 28 * 41);
  RecordProperty("comparisons", tally.compared);
  RecordProperty("departures", tally.departures);
  std::cout << "[ reference ] " << tally.compared << " getter results compared, "
            << tally.departures << " of them recorded departures (QUIRKS G1-G4, G8, D1)\n";
}

TEST(IsdGettersReference, EveryIsdFileHasAReferenceEntryOrIsSynthetic) {
  SWATH_REQUIRE_SHARED();
  const json& reference = test::reference("isd_getters.json").at("isds");
  for (const auto& entry : std::filesystem::directory_iterator(test::sharedDir() / "isds")) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("synthetic_", 0) == 0) continue;
    EXPECT_TRUE(reference.contains(file)) << file;
  }
}

// The synthetic ISDs (distortion block replaced) have no reference entry: their coefficients are
// checked against the ISD itself.
TEST(IsdGettersReference, SyntheticDistortionIsds) {
  SWATH_REQUIRE_SHARED();
  const std::map<std::string, DistortionType> models{
      {"synthetic_cahvor_from_msl_isd.json", CAHVOR},
      {"synthetic_kplo_shadowcam_from_lrolroc_isd.json", KPLOSHADOWCAM},
      {"synthetic_radtan_from_dawnfc_isd.json", RADTAN}};
  for (const auto& [file, type] : models) {
    SCOPED_TRACE(file);
    const json isd = test::loadJsonFile(test::sharedDir() / "isds" / file);
    WarningList warnings;
    EXPECT_EQ(getDistortionModel(isd, &warnings), type);
    const std::vector<double> coeffs = getDistortionCoeffs(isd, &warnings);
    const json& block = isd.at("optical_distortion").begin().value();
    EXPECT_EQ(coeffs, block.at("coefficients").get<std::vector<double>>());
    EXPECT_TRUE(warnings.empty());
    for (const auto& [name, getter] : getters()) getter(isd);
  }
}

}  // namespace
}  // namespace swath
