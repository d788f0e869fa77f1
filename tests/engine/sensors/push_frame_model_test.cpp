// The push-frame camera built from its ISD (readIsd, buildPushFrameState) against the
// reference's sensors/*.json for the four push-frame ISDs: its state, imageToGround at the three
// heights, groundToImage of the reference's points (QUIRKS S8), and its faces.
#include <gtest/gtest.h>
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/push_frame_model.h>
#include <swath/sensors/sensor_model.h>
#include <swath/sensors/sensor_state_builder.h>
#include <swath/utilities.h>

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

constexpr const char* kPushFrame = "USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL";
const std::vector<std::string> kIsds{"themisvis_isd.json", "lrolrocwac_isd.json",
                                     "lroWacPushFrame.json", "orbitalPushFrame.json"};

const nlohmann::json& resultsOf(const std::string& isd) {
  return test::reference("sensors/" + isd)["results"][kPushFrame];
}

const nlohmann::json& heightBlock(const nlohmann::json& r, double h) {
  for (const auto& b : r["heights"]) {
    if (num(b["height"]) == h) return b;
  }
  throw std::runtime_error("no height block");
}

PushFrameModel modelOf(const std::string& isd) {
  return PushFrameModel(buildPushFrameState(readIsd(test::sharedDir() / "isds" / isd)));
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double dist(const std::array<double, 3>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

TEST(PushFrameReference, StateFromTheIsdIsTheReferenceState) {
  SWATH_REQUIRE_SHARED();
  int compared = 0;
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    // The reference kept no state for lrolrocwac_isd.json.
    if (!resultsOf(isd).contains("model_state")) continue;
    ++compared;
    const nlohmann::json& ms = resultsOf(isd)["model_state"];
    const PushFrameState s = buildPushFrameState(readIsd(test::sharedDir() / "isds" / isd));
    EXPECT_EQ(s.camera.t0EphemS, num(ms["m_t0Ephem"]));
    EXPECT_EQ(s.camera.dtEphemS, num(ms["m_dtEphem"]));
    EXPECT_EQ(s.camera.t0QuatS, num(ms["m_t0Quat"]));
    EXPECT_EQ(s.camera.dtQuatS, num(ms["m_dtQuat"]));
    EXPECT_EQ(s.startingTimeS, num(ms["m_startingEphemerisTime"]));
    const std::vector<double> positions = nums(ms["m_positions"]);
    const std::vector<double> quats = nums(ms["m_quaternions"]);
    ASSERT_EQ(s.camera.positionsM.size(), positions.size());
    ASSERT_EQ(s.camera.quatsXyzw.size(), quats.size());
    EXPECT_LE(maxAbsDiff(s.camera.positionsM, positions), 1e-6);
    EXPECT_LE(maxAbsDiff(s.camera.velocitiesMPerS, nums(ms["m_velocities"])), 1e-8);
    EXPECT_LE(maxAbsDiff(s.camera.quatsXyzw, quats), 1e-12);
    EXPECT_EQ(s.timing.frameletHeight, num(ms["m_frameletHeight"]));
    EXPECT_EQ(s.timing.frameletsFlipped, ms["m_frameletsFlipped"].get<bool>());
    EXPECT_EQ(s.timing.frameletOrderReversed, ms["m_frameletsOrderReversed"].get<bool>());
    EXPECT_EQ(s.timing.exposureDurationS, num(ms["m_exposureDuration"]));
    EXPECT_EQ(s.timing.interframeDelayS, num(ms["m_interframeDelay"]));
    const PushFrameLayout l = pushFrameLayout(s);
    EXPECT_EQ(l.reducedFrameletHeight, num(ms["m_reducedframeletHeight"]));
    EXPECT_EQ(l.reducedLines, num(ms["m_nReducedLines"]));
  }
  EXPECT_EQ(compared, 3);
}

// imageToGround is the reference's own formula (framelet time, framelet line, flip): every grid
// point at h = 0 within 1 mm, flipped framelets and the last image line included.
TEST(PushFrameReference, ImageToGroundAtZeroWithinOneMillimetre) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const PushFrameModel model = modelOf(isd);
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    double worst = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      if (!allFinite(ref)) continue;
      const auto& px = r["image_points"][i];
      const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), 0.0);
      ASSERT_EQ(g.status, PointStatus::ok) << "point " << i;
      worst = std::max(worst, dist(g.xyzM, ref));
      EXPECT_GE(g.achievedPrecisionM, 0.0);
      ++compared;
    }
    EXPECT_EQ(compared, 210);
    EXPECT_LE(worst, 1e-3) << "worst " << worst << " m";
    std::printf("%s: imageToGround at h = 0, worst %.2e m from the reference\n", isd.c_str(),
                worst);
  }
}

// At -1000 and 2000 m: on the reference's ray (through its two points at those heights, which
// share a pixel and therefore a ray), at true geodetic height (QUIRKS S1).
TEST(PushFrameReference, ImageToGroundAtOtherHeightsIsOnTheReferenceRay) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const PushFrameModel model = modelOf(isd);
    const EllipsoidRadii e = model.state().camera.ellipsoid;
    const nlohmann::json& low = heightBlock(r, -1000.0);
    const nlohmann::json& high = heightBlock(r, 2000.0);
    double worstOffRay = 0.0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto a = nums(low["imageToGround_xyz"][i]);
      const auto b = nums(high["imageToGround_xyz"][i]);
      if (!allFinite(a) || !allFinite(b)) continue;
      const auto& px = r["image_points"][i];
      for (const double h : {-1000.0, 2000.0}) {
        const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), h);
        ASSERT_EQ(g.status, PointStatus::ok) << "point " << i << " h " << h;
        EXPECT_NEAR(computeEllipsoidElevation(g.xyzM[0], g.xyzM[1], g.xyzM[2], e.semiMajorM,
                                              e.semiMinorM, 1e-9),
                    h, 1e-6);
        // Distance from the line through a and b.
        double u[3], w[3];
        for (int k = 0; k < 3; ++k) {
          u[k] = b[k] - a[k];
          w[k] = g.xyzM[k] - a[k];
        }
        const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        const double t = (w[0] * u[0] + w[1] * u[1] + w[2] * u[2]) / uu;
        double off = 0.0;
        for (int k = 0; k < 3; ++k) off += (w[k] - t * u[k]) * (w[k] - t * u[k]);
        worstOffRay = std::max(worstOffRay, std::sqrt(off));
      }
    }
    EXPECT_LE(worstOffRay, 1e-3) << "worst " << worstOffRay << " m";
    std::printf("%s: at -1000 and 2000 m, worst %.2e m off the reference ray\n", isd.c_str(),
                worstOffRay);
  }
}

// groundToImage of the reference's h = 0 points returns the grid pixel within 1e-6 px, or, where
// framelets overlap on the ground (THEMIS VIS: by about 40 lines), the pixel of the framelet
// whose centre line is closer (QUIRKS S8's rule), which must see the same point. The last image
// line belongs to no framelet (S8) and is left out.
TEST(PushFrameReference, GroundToImageReturnsTheGridPixelOrACloserFramelet) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const PushFrameModel model = modelOf(isd);
    const double h = model.layout().summedFrameletHeight;
    const bool flipped = model.state().timing.frameletsFlipped;
    // Distance of an image line from its framelet's centre line.
    const auto offCentre = [&](double line) {
      const double in = std::fmod(line, h);
      return std::abs((flipped ? h - in : in) - 0.5 * h);
    };
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    double worst = 0.0, worstOther = 0.0;
    int same = 0, other = 0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      const double line = num(r["image_points"][i][0]);
      const double sample = num(r["image_points"][i][1]);
      if (!allFinite(ref) || line >= model.state().camera.lines) continue;
      const ImageResult p = model.groundToImage(ref[0], ref[1], ref[2]);
      ASSERT_EQ(p.status, PointStatus::ok) << "point " << i;
      EXPECT_GE(p.achievedPrecisionPx, 0.0);
      EXPECT_LE(p.achievedPrecisionPx, 1e-6);
      const double err = std::max(std::abs(p.line - line), std::abs(p.sample - sample));
      if (err <= 1e-6) {
        worst = std::max(worst, err);
        ++same;
        continue;
      }
      // Another framelet: no further from its centre, and it sees the same point.
      EXPECT_LE(offCentre(p.line), offCentre(line) + 1e-6) << "point " << i;
      const GroundResult back = model.imageToGround(p.line, p.sample, 0.0);
      worstOther = std::max(worstOther, dist(back.xyzM, ref));
      ++other;
    }
    // LRO WAC's framelets overlap on most of their height: most points come back elsewhere.
    EXPECT_EQ(same + other, 196);
    EXPECT_GE(same, 25);
    EXPECT_LE(worst, 1e-6) << "worst " << worst << " px";
    EXPECT_LE(worstOther, 1e-3) << "worst " << worstOther << " m";
    std::printf("%s: %d grid pixels (worst %.2e px), %d in a closer framelet (worst %.2e m)\n",
                isd.c_str(), same, worst, other, worstOther);
  }
}

// Where flipping plays no part, both pick the same framelet and the reference's own round trip
// holds to 1e-3 px (its RADIAL apply returns its input where its fixed point fails, QUIRKS D3,
// as on LRO WAC), its groundToImage (at its 1e-3 px precision, QUIRKS S5) agrees with swath's.
TEST(PushFrameReference, GroundToImageAgreesWithTheReferenceWithoutFlipping) {
  SWATH_REQUIRE_SHARED();
  int compared = 0, otherFramelet = 0, referenceOff = 0;
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const PushFrameModel model = modelOf(isd);
    if (model.state().timing.frameletsFlipped) continue;
    const nlohmann::json& r = resultsOf(isd);
    const double h = model.layout().summedFrameletHeight;
    for (const double height : {-1000.0, 0.0, 2000.0}) {
      const nlohmann::json& b = heightBlock(r, height);
      for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
        const auto ref = nums(b["imageToGround_xyz"][i]);
        const auto refPixel = nums(b["groundToImage_line_sample"][i]);
        if (!allFinite(ref) || !allFinite(refPixel)) continue;
        const double line = num(r["image_points"][i][0]);
        const double sample = num(r["image_points"][i][1]);
        if (std::abs(refPixel[0] - line) > 1e-3 || std::abs(refPixel[1] - sample) > 1e-3) {
          ++referenceOff;
          continue;
        }
        // On a framelet edge either framelet is right, and a hair's breadth above the edge is
        // the other framelet's line.
        if (std::fmod(line, h) == 0.0) continue;
        const ImageResult p = model.groundToImage(ref[0], ref[1], ref[2]);
        ASSERT_EQ(p.status, PointStatus::ok);
        if (std::floor(p.line / h) != std::floor(refPixel[0] / h)) {
          ++otherFramelet;
          continue;
        }
        EXPECT_NEAR(p.line, refPixel[0], 2e-3) << "point " << i << " h " << height;
        EXPECT_NEAR(p.sample, refPixel[1], 2e-3) << "point " << i << " h " << height;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 600);
  std::printf("%d compared, %d in another framelet than the reference's, %d where the "
              "reference misses its own pixel\n",
              compared, otherFramelet, referenceOff);
}

TEST(PushFrameReference, BatchFacesEqualTheScalarOnesForAnyThreadCount) {
  SWATH_REQUIRE_SHARED();
  const PushFrameModel model = modelOf("themisvis_isd.json");
  const int lines = model.state().camera.lines, samples = model.state().camera.samples;
  std::vector<double> line, sample;
  for (int i = 0; i < 997; ++i) {
    line.push_back(std::fmod(i * 37.13, lines));
    sample.push_back(std::fmod(i * 11.7, samples));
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
  }
}

TEST(PushFrameReference, TheFacadeBuildsItFromTheIsd) {
  SWATH_REQUIRE_SHARED();
  const SensorModel m = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "lrolrocwac_isd.json");
  EXPECT_EQ(m.kindName(), "push frame");
  EXPECT_EQ(m.lines(), 1040);
  EXPECT_EQ(m.samples(), 128);
  const SensorModel::Ground g = m.imageToGroundPoint(500.5, 60.5, 0.0);
  ASSERT_EQ(g.status, PointStatus::ok);
  // The pixel, or one of an overlapping framelet that sees the same point.
  const SensorModel::Pixel p = m.groundToImagePoint(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
  ASSERT_EQ(p.status, PointStatus::ok);
  const SensorModel::Ground back = m.imageToGroundPoint(p.line, p.sample, 0.0);
  EXPECT_LE(std::hypot(back.xyzM[0] - g.xyzM[0], back.xyzM[1] - g.xyzM[1],
                       back.xyzM[2] - g.xyzM[2]),
            1e-3);
}

}  // namespace
}  // namespace swath
