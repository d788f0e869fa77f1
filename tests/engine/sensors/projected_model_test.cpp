// The projected image (USGS_ASTRO_PROJECTED_SENSOR_MODEL) built from its ISD against the
// reference's sensors/*.json for constVelocityProj.json and marsLineScanProj.json: imageToGround
// at h = 0 (the reference's stored points happen to be at height 0, QUIRKS S10), at other heights
// above the same longitude and latitude, groundToImage of the reference's points, the facade and
// the faces.
#include <gtest/gtest.h>
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/projected_model.h>
#include <swath/sensors/sensor_model.h>
#include <swath/sensors/sensor_state_builder.h>

#include "reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace swath {
namespace {

using test::num;
using test::nums;

constexpr const char* kProjected = "USGS_ASTRO_PROJECTED_SENSOR_MODEL";
const std::vector<std::string> kIsds{"constVelocityProj.json", "marsLineScanProj.json"};

const nlohmann::json& resultsOf(const std::string& isd) {
  return test::reference("sensors/" + isd)["results"][kProjected];
}

const nlohmann::json& heightBlock(const nlohmann::json& r, double h) {
  for (const auto& b : r["heights"]) {
    if (num(b["height"]) == h) return b;
  }
  throw std::runtime_error("no height block");
}

ProjectedModel modelOf(const std::string& isd) {
  return ProjectedModel(buildProjectedState(readIsd(test::sharedDir() / "isds" / isd)));
}

double dist(const std::array<double, 3>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(ProjectedReference, TheIsdIsAProjectedImage) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const Isd read = readIsd(test::sharedDir() / "isds" / isd);
    ASSERT_TRUE(read.projected.present);
    const nlohmann::json& ms = resultsOf(isd)["model_state"];
    EXPECT_EQ(read.projected.projection, ms["m_projString"].get<std::string>());
    const std::vector<double> gt = nums(ms["m_geoTransform"]);
    EXPECT_EQ(std::vector<double>(read.projected.geoTransform.begin(),
                                  read.projected.geoTransform.end()),
              gt);
    const SensorModel m = SensorModel::fromIsd(read);
    EXPECT_EQ(m.kindName(), "projected image");
    EXPECT_EQ(m.lineScanModel(), nullptr);
    EXPECT_EQ(m.lines(), 16);
    EXPECT_EQ(m.samples(), 16);
  }
}

TEST(ProjectedReference, ImageToGroundAtZeroWithinOneMillimetre) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const ProjectedModel model = modelOf(isd);
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      const auto& px = r["image_points"][i];
      const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), 0.0);
      ASSERT_EQ(g.status, PointStatus::ok) << "point " << i;
      EXPECT_EQ(g.achievedPrecisionM, 0.0);
      worst = std::max(worst, dist(g.xyzM, ref));
    }
    EXPECT_LE(worst, 1e-3) << "worst " << worst << " m";
    std::printf("%s: imageToGround at h = 0, worst %.2e m from the reference\n", isd.c_str(),
                worst);
  }
}

// Away from 0 the reference's heights mean nothing (S10); swath's point is above the h = 0
// point's longitude and latitude, at geodetic height h.
TEST(ProjectedReference, OtherHeightsAreAboveTheSameLongitudeAndLatitude) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const ProjectedModel model = modelOf(isd);
    const EllipsoidRadii e = model.state().camera.ellipsoid;
    for (double line = 0.0; line <= 16.0; line += 2.5) {
      for (double sample = 0.0; sample <= 16.0; sample += 2.5) {
        const GroundResult g0 = model.imageToGround(line, sample, 0.0);
        for (const double h : {-1000.0, 2000.0}) {
          // A 10 m body (constVelocityProj) has no -1000 m.
          if (h < -e.semiMinorM) continue;
          const GroundResult g = model.imageToGround(line, sample, h);
          ASSERT_EQ(g.status, PointStatus::ok);
          const GeodeticPoint a =
              geodeticFromBody(g0.xyzM[0], g0.xyzM[1], g0.xyzM[2], e.semiMajorM, e.semiMinorM, 1e-9);
          const GeodeticPoint b =
              geodeticFromBody(g.xyzM[0], g.xyzM[1], g.xyzM[2], e.semiMajorM, e.semiMinorM, 1e-9);
          EXPECT_NEAR(b.heightM, h, 1e-6);
          EXPECT_NEAR(b.latitudeRad, a.latitudeRad, 1e-13);
          EXPECT_NEAR(b.longitudeRad, a.longitudeRad, 1e-13);
          const ImageResult p = model.groundToImage(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
          ASSERT_EQ(p.status, PointStatus::ok);
          EXPECT_NEAR(p.line, line, 1e-6);
          EXPECT_NEAR(p.sample, sample, 1e-6);
        }
      }
    }
  }
}

TEST(ProjectedReference, GroundToImageReturnsTheGridPixel) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const ProjectedModel model = modelOf(isd);
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      const ImageResult p = model.groundToImage(ref[0], ref[1], ref[2]);
      ASSERT_EQ(p.status, PointStatus::ok) << "point " << i;
      EXPECT_GE(p.achievedPrecisionPx, 0.0);
      worst = std::max({worst, std::abs(p.line - num(r["image_points"][i][0])),
                        std::abs(p.sample - num(r["image_points"][i][1]))});
    }
    EXPECT_LE(worst, 1e-6) << "worst " << worst << " px";
    std::printf("%s: groundToImage of the reference's points, worst %.2e px from the grid\n",
                isd.c_str(), worst);
  }
}

TEST(ProjectedReference, BatchFacesEqualTheScalarOnesForAnyThreadCount) {
  SWATH_REQUIRE_SHARED();
  const ProjectedModel model = modelOf("marsLineScanProj.json");
  std::vector<double> line, sample;
  for (int i = 0; i < 997; ++i) {
    line.push_back(std::fmod(i * 3.13, 16.0));
    sample.push_back(std::fmod(i * 1.7, 16.0));
  }
  line.push_back(std::nan(""));
  sample.push_back(1.0);
  const std::size_t n = line.size();
  std::vector<double> x(n), y(n), z(n), precision(n);
  std::vector<PointStatus> status(n);
  const double h0 = 150.0;
  model.imageToGroundBatch({line, sample}, std::span<const double>(&h0, 1), {x, y, z},
                           precision, status);
  std::vector<double> l(n), s(n), lp(n);
  std::vector<PointStatus> ls(n);
  model.groundToImageBatch({x, y, z}, {l, s}, lp, ls);
  for (std::size_t i = 0; i < n; ++i) {
    const GroundResult g = model.imageToGround(line[i], sample[i], h0);
    EXPECT_EQ(status[i], g.status);
    EXPECT_EQ(std::memcmp(&x[i], &g.xyzM[0], sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&z[i], &g.xyzM[2], sizeof(double)), 0) << i;
    if (g.status != PointStatus::ok) continue;
    const ImageResult p = model.groundToImage(x[i], y[i], z[i]);
    EXPECT_EQ(std::memcmp(&l[i], &p.line, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&s[i], &p.sample, sizeof(double)), 0) << i;
  }
  EXPECT_EQ(status.back(), PointStatus::invalidInput);
  for (const int threads : {1, 2, 3}) {
    Executor executor({threads, 16, Partitioner::automatic});
    std::vector<double> x2(n), y2(n), z2(n), l2(n), s2(n);
    std::vector<PointStatus> st2(n), ls2(n);
    model.imageToGroundBatch(executor, {line, sample}, std::span<const double>(&h0, 1),
                             {x2, y2, z2}, {}, st2);
    model.groundToImageBatch(executor, {x2, y2, z2}, {l2, s2}, {}, ls2);
    EXPECT_EQ(std::memcmp(x2.data(), x.data(), n * sizeof(double)), 0) << threads;
    EXPECT_EQ(std::memcmp(l2.data(), l.data(), n * sizeof(double)), 0) << threads;
    EXPECT_EQ(st2, status);
    EXPECT_EQ(ls2, ls);
  }
}

TEST(ProjectedReference, AProjectionOgrCannotReadIsNamed) {
  SWATH_REQUIRE_SHARED();
  ProjectedState s =
      buildProjectedState(readIsd(test::sharedDir() / "isds" / "marsLineScanProj.json"));
  s.projection = "+proj=nonsense";
  try {
    const ProjectedModel m(s);
    FAIL() << "built";
  } catch (const Error& e) {
    EXPECT_NE(e.getMessage().find("+proj=nonsense"), std::string::npos) << e.getMessage();
  }
}

}  // namespace
}  // namespace swath
