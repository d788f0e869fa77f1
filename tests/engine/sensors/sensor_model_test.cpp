// SensorModel, the face the CLI and pipelines use, built from the ISD file itself (state with
// ALE's conventions, then the model) for every frame and line-scan ISD of the reference:
// imageToGround at h = 0 against the reference's points, and the round trip. The model tests
// check each model from the reference's own state; this one checks the whole chain.
#include <gtest/gtest.h>
#include <swath/sensors/sensor_model.h>

#include <cmath>
#include <set>

#include "reference.h"

namespace swath {
namespace {

using nlohmann::json;

std::set<int> warnedPoints(const json& heightCase) {
  std::set<int> out;
  for (const auto& w : heightCase.at("imageToGround_warnings")) out.insert(w.at("index").get<int>());
  return out;
}

TEST(SensorModel, LineScannersFromTheirIsdsAgreeWithTheReference) {
  SWATH_REQUIRE_SHARED();
  Executor executor({2, 64, Partitioner::automatic});
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::sharedDir() / "reference" / "sensors")) {
    if (entry.path().filename() == "_summary.json") continue;
    const json ref = test::loadJsonFile(entry.path());
    const auto& results = ref.at("results");
    if (!results.contains("USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL") ||
        ref.at("isd_name_model") != "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL") {
      continue;
    }
    const json& r = results.at("USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL");
    const SensorModel model =
        SensorModel::fromIsdFile(test::sharedDir() / "isds" / ref.at("isd").get<std::string>());
    // A line-scan ISD with a map is a projected image (projected_model_test.cpp).
    if (model.kindName() == "projected image") continue;
    ASSERT_EQ(model.kindName(), "line scanner");
    const json& h0 = r.at("heights").at(1);
    ASSERT_EQ(h0.at("height").get<double>(), 0.0);
    const auto& points = r.at("image_points");
    const std::size_t n = points.size();
    std::vector<double> line(n), sample(n), x(n), y(n), z(n), l2(n), s2(n);
    for (std::size_t k = 0; k < n; ++k) {
      line[k] = points[k][0].get<double>();
      sample[k] = points[k][1].get<double>();
    }
    std::vector<PointStatus> st(n), st2(n);
    const std::vector<double> height{0.0};
    model.imageToGround(executor, {line, sample}, height, {x, y, z}, {}, st);
    model.groundToImage(executor, XyzIn{x, y, z}, {l2, s2}, {}, st2);
    const std::set<int> warned = warnedPoints(h0);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& back = h0.at("groundToImage_line_sample")[k];
      const double refRoundTrip = std::max(std::abs(test::num(back[0]) - line[k]),
                                           std::abs(test::num(back[1]) - sample[k]));
      // QUIRKS S3: only where the reference's own round trip holds; its misses (closest
      // approach returned with a warning) are misses in swath.
      if (warned.count(static_cast<int>(k))) {
        EXPECT_EQ(st[k], PointStatus::noIntersection) << entry.path().filename() << " " << k;
        continue;
      }
      if (!(refRoundTrip <= 1e-3)) continue;
      const auto& xyz = h0.at("imageToGround_xyz")[k];
      ASSERT_EQ(st[k], PointStatus::ok) << entry.path().filename() << " point " << k;
      EXPECT_NEAR(x[k], test::num(xyz[0]), 1e-3) << entry.path().filename() << " point " << k;
      EXPECT_NEAR(y[k], test::num(xyz[1]), 1e-3) << entry.path().filename() << " point " << k;
      EXPECT_NEAR(z[k], test::num(xyz[2]), 1e-3) << entry.path().filename() << " point " << k;
      ASSERT_EQ(st2[k], PointStatus::ok);
      EXPECT_NEAR(l2[k], line[k], 1e-8) << entry.path().filename() << " point " << k;
      EXPECT_NEAR(s2[k], sample[k], 1e-8) << entry.path().filename() << " point " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
}

TEST(SensorModel, BuildsAFrameCameraAndRefusesWhatItCannotModel) {
  SWATH_REQUIRE_SHARED();
  const SensorModel frame = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "messmdis_isd.json");
  EXPECT_EQ(frame.kindName(), "frame camera");
  EXPECT_EQ(frame.lines(), 512);
  EXPECT_NEAR(frame.ellipsoid().semiMajorM, 2439400.0, 1e-6);
  try {
    SensorModel::fromIsdFile(test::sharedDir() / "isds" / "hello.json");
    ADD_FAILURE() << "a document that is not an ISD was accepted";
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("hello.json"), std::string::npos) << e.getMessage();
  }
}

}  // namespace
}  // namespace swath
