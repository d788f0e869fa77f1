// The SAR built from its ISD (readIsd, buildSarState) against the reference's sensors/*.json for
// lrominirf_isd.json and orbitalSar.json: its state, imageToGround at the three heights (on the
// reference's range-Doppler circle away from h = 0), groundToImage of the reference's points
// (QUIRKS S9), the side the radar does not look at, and its faces.
#include <gtest/gtest.h>
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/isd_reader.h>
#include <swath/sensors/sar_model.h>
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

constexpr const char* kSar = "USGS_ASTRO_SAR_SENSOR_MODEL";
const std::vector<std::string> kIsds{"lrominirf_isd.json", "orbitalSar.json"};

const nlohmann::json& resultsOf(const std::string& isd) {
  return test::reference("sensors/" + isd)["results"][kSar];
}

const nlohmann::json& heightBlock(const nlohmann::json& r, double h) {
  for (const auto& b : r["heights"]) {
    if (num(b["height"]) == h) return b;
  }
  throw std::runtime_error("no height block");
}

SarModel modelOf(const std::string& isd) {
  return SarModel(buildSarState(readIsd(test::sharedDir() / "isds" / isd)));
}

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double dist(const double* a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

TEST(SarReference, StateFromTheIsdIsTheReferenceState) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& ms = resultsOf(isd)["model_state"];
    const SarState s = buildSarState(readIsd(test::sharedDir() / "isds" / isd));
    // The reference's times are absolute; swath's relative to the start (QUIRKS S9).
    EXPECT_EQ(s.startingTimeS, num(ms["m_startingEphemerisTime"]));
    EXPECT_EQ(s.startingTimeS + s.t0EphemS, num(ms["m_t0Ephem"]));
    EXPECT_EQ(s.dtEphemS, num(ms["m_dtEphem"]));
    EXPECT_NEAR(s.startingTimeS + s.endingTimeS, num(ms["m_endingEphemerisTime"]), 1e-7);
    EXPECT_EQ(s.exposureDurationS, num(ms["m_exposureDuration"]));
    EXPECT_EQ(s.scaledPixelWidthM, num(ms["m_scaledPixelWidth"]));
    EXPECT_EQ(s.wavelengthM, num(ms["m_wavelength"]));
    EXPECT_EQ(s.lookLeft, ms["m_lookDirection"].get<std::string>() == "left");
    EXPECT_EQ(s.ellipsoid.semiMajorM, num(ms["m_majorAxis"]));
    EXPECT_EQ(s.ellipsoid.semiMinorM, num(ms["m_minorAxis"]));
    EXPECT_EQ(s.minHeightM, num(ms["m_minElevation"]));
    EXPECT_EQ(s.maxHeightM, num(ms["m_maxElevation"]));
    const std::vector<double> positions = nums(ms["m_positions"]);
    ASSERT_EQ(s.positionsM.size(), positions.size());
    EXPECT_LE(maxAbsDiff(s.positionsM, positions), 1e-6);
    EXPECT_LE(maxAbsDiff(s.velocitiesMPerS, nums(ms["m_velocities"])), 1e-8);
    EXPECT_EQ(s.rangeCoefficients, nums(ms["m_scaleConversionCoefficients"]));
    const std::vector<double> times = nums(ms["m_scaleConversionTimes"]);
    ASSERT_EQ(s.rangeTimesS.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      EXPECT_NEAR(s.startingTimeS + s.rangeTimesS[i], times[i], 1e-7);
    }
  }
}

// Every grid point at h = 0 within 1 mm of the reference (its own round trip holds everywhere
// on these two ISDs, to its 1e-3 px).
TEST(SarReference, ImageToGroundAtZeroWithinOneMillimetre) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const SarModel model = modelOf(isd);
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    double worst = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      const auto refPixel = nums(h0["groundToImage_line_sample"][i]);
      const auto& px = r["image_points"][i];
      ASSERT_TRUE(allFinite(ref));
      ASSERT_LE(std::abs(refPixel[0] - num(px[0])), 1e-3);
      ASSERT_LE(std::abs(refPixel[1] - num(px[1])), 1e-3);
      const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), 0.0);
      ASSERT_EQ(g.status, PointStatus::ok) << "point " << i;
      EXPECT_GE(g.achievedPrecisionM, 0.0);
      EXPECT_LE(g.achievedPrecisionM, 1e-6);
      worst = std::max(worst, dist(g.xyzM.data(), ref));
      ++compared;
    }
    EXPECT_EQ(compared, 210);
    EXPECT_LE(worst, 1e-3) << "worst " << worst << " m";
    std::printf("%s: imageToGround at h = 0, worst %.2e m from the reference\n", isd.c_str(),
                worst);
  }
}

// At -1000 and 2000 m: at that geodetic height, and on the reference's range-Doppler circle:
// at the reference point's distance from the sensor, in the plane through the sensor normal to
// its velocity (the reference's sensor state, at the line's time).
TEST(SarReference, ImageToGroundAtOtherHeightsIsOnTheReferenceCircle) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const SarModel model = modelOf(isd);
    const EllipsoidRadii e = model.state().ellipsoid;
    double worstRange = 0.0, worstPlane = 0.0;
    for (const double h : {-1000.0, 2000.0}) {
      const nlohmann::json& b = heightBlock(r, h);
      for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
        const auto ref = nums(b["imageToGround_xyz"][i]);
        ASSERT_TRUE(allFinite(ref));
        const auto& px = r["image_points"][i];
        const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), h);
        ASSERT_EQ(g.status, PointStatus::ok) << "point " << i << " h " << h;
        EXPECT_NEAR(computeEllipsoidElevation(g.xyzM[0], g.xyzM[1], g.xyzM[2], e.semiMajorM,
                                              e.semiMinorM, 1e-9),
                    h, 1e-6);
        double p[3], v[3];
        model.stateAt(model.lineTime(num(px[0])), p, v);
        double ws[3], wr[3];
        for (int k = 0; k < 3; ++k) {
          ws[k] = g.xyzM[k] - p[k];
          wr[k] = ref[k] - p[k];
        }
        const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        worstRange = std::max(
            worstRange, std::abs(std::sqrt(ws[0] * ws[0] + ws[1] * ws[1] + ws[2] * ws[2]) -
                                 std::sqrt(wr[0] * wr[0] + wr[1] * wr[1] + wr[2] * wr[2])));
        worstPlane =
            std::max(worstPlane, std::abs(ws[0] * v[0] + ws[1] * v[1] + ws[2] * v[2]) / speed);
      }
    }
    EXPECT_LE(worstRange, 1e-3) << "worst " << worstRange << " m";
    EXPECT_LE(worstPlane, 1e-3) << "worst " << worstPlane << " m";
    std::printf("%s: at -1000 and 2000 m, worst %.2e m off the reference's range, %.2e m off "
                "its zero-Doppler plane\n",
                isd.c_str(), worstRange, worstPlane);
  }
}

// groundToImage of the reference's points at every height returns the grid pixel within
// 2e-5 px: the reference's line times, absolute ETs of 3e8 s, are rounded to 6e-8 s (QUIRKS S9).
TEST(SarReference, GroundToImageReturnsTheGridPixel) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : kIsds) {
    SCOPED_TRACE(isd);
    const nlohmann::json& r = resultsOf(isd);
    const SarModel model = modelOf(isd);
    double worst = 0.0;
    for (const double h : {-1000.0, 0.0, 2000.0}) {
      const nlohmann::json& b = heightBlock(r, h);
      for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
        const auto ref = nums(b["imageToGround_xyz"][i]);
        const ImageResult p = model.groundToImage(ref[0], ref[1], ref[2]);
        ASSERT_EQ(p.status, PointStatus::ok) << "point " << i;
        EXPECT_GE(p.achievedPrecisionPx, 0.0);
        EXPECT_LE(p.achievedPrecisionPx, 1e-9);
        worst = std::max({worst, std::abs(p.line - num(r["image_points"][i][0])),
                          std::abs(p.sample - num(r["image_points"][i][1]))});
      }
    }
    EXPECT_LE(worst, 2e-5) << "worst " << worst << " px";
    std::printf("%s: groundToImage of the reference's points, worst %.2e px from the grid\n",
                isd.c_str(), worst);
  }
}

// swath's own round trip, far tighter than S9's allowance; a point mirrored to the other side of
// the track is not seen (the reference returns the pixel of its mirror image).
TEST(SarReference, RoundTripAndTheSideTheRadarDoesNotSee) {
  SWATH_REQUIRE_SHARED();
  const SarModel model = modelOf("lrominirf_isd.json");
  double worst = 0.0;
  for (double line = 0.0; line <= 700.0; line += 35.0) {
    for (double sample = 0.0; sample <= 2367.0; sample += 118.35) {
      const GroundResult g = model.imageToGround(line, sample, 350.0);
      ASSERT_EQ(g.status, PointStatus::ok);
      const ImageResult p = model.groundToImage(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
      ASSERT_EQ(p.status, PointStatus::ok);
      worst = std::max({worst, std::abs(p.line - line), std::abs(p.sample - sample)});
      // The mirror image across the plane of the track (sensor position and velocity).
      double c[3], v[3];
      model.stateAt(model.lineTime(line), c, v);
      double n[3] = {c[1] * v[2] - c[2] * v[1], c[2] * v[0] - c[0] * v[2],
                     c[0] * v[1] - c[1] * v[0]};
      const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      double d = 0.0;
      for (int k = 0; k < 3; ++k) d += (g.xyzM[k] - c[k]) * n[k] / nn;
      const ImageResult mirrored = model.groundToImage(g.xyzM[0] - 2 * d * n[0] / nn,
                                                       g.xyzM[1] - 2 * d * n[1] / nn,
                                                       g.xyzM[2] - 2 * d * n[2] / nn);
      EXPECT_EQ(mirrored.status, PointStatus::outOfDomain);
      EXPECT_TRUE(std::isnan(mirrored.line));
    }
  }
  EXPECT_LE(worst, 1e-8) << worst;
  // Far from the track in time: no zero Doppler in the window searched.
  double c[3], v[3];
  model.stateAt(-1000.0, c, v);
  const ImageResult far = model.groundToImage(c[0] * 0.99, c[1] * 0.99, c[2] * 0.99);
  EXPECT_EQ(far.status, PointStatus::outOfDomain);
  // A height the range circle cannot reach.
  EXPECT_EQ(model.imageToGround(350.0, 1000.0, 2.0e5).status, PointStatus::noIntersection);
  EXPECT_EQ(model.imageToGround(std::nan(""), 1000.0, 0.0).status, PointStatus::invalidInput);
}

// On a flattened body (Mini-RF's orbit about a Moon squashed by 1/100) the point is at true
// geodetic height, where the reference's sphere-radius iteration stops within 1 mm.
TEST(SarReference, TrueGeodeticHeightOnAFlattenedBody) {
  SWATH_REQUIRE_SHARED();
  SarState s = buildSarState(readIsd(test::sharedDir() / "isds" / "lrominirf_isd.json"));
  s.ellipsoid.semiMinorM = s.ellipsoid.semiMajorM * 0.99;
  const SarModel model(s);
  double worst = 0.0;
  for (const double h : {-1000.0, 0.0, 2000.0}) {
    for (double line = 0.0; line <= 700.0; line += 70.0) {
      for (double sample = 0.0; sample <= 2367.0; sample += 236.7) {
        const GroundResult g = model.imageToGround(line, sample, h);
        ASSERT_EQ(g.status, PointStatus::ok) << line << " " << sample << " " << h;
        EXPECT_NEAR(computeEllipsoidElevation(g.xyzM[0], g.xyzM[1], g.xyzM[2],
                                              s.ellipsoid.semiMajorM, s.ellipsoid.semiMinorM,
                                              1e-9),
                    h, 1e-6);
        EXPECT_LE(g.achievedPrecisionM, 1e-6);
        const ImageResult p = model.groundToImage(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
        ASSERT_EQ(p.status, PointStatus::ok);
        worst = std::max({worst, std::abs(p.line - line), std::abs(p.sample - sample)});
      }
    }
  }
  EXPECT_LE(worst, 1e-8) << worst;
}

TEST(SarReference, BatchFacesEqualTheScalarOnesForAnyThreadCount) {
  SWATH_REQUIRE_SHARED();
  const SarModel model = modelOf("orbitalSar.json");
  const int lines = model.state().lines, samples = model.state().samples;
  std::vector<double> line, sample;
  for (int i = 0; i < 997; ++i) {
    line.push_back(std::fmod(i * 637.13, lines));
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
    EXPECT_EQ(ls2, ls);
  }
}

TEST(SarReference, TheFacadeBuildsItFromTheIsd) {
  SWATH_REQUIRE_SHARED();
  const SensorModel m = SensorModel::fromIsdFile(test::sharedDir() / "isds" / "lrominirf_isd.json");
  EXPECT_EQ(m.kindName(), "SAR");
  EXPECT_EQ(m.lines(), 700);
  EXPECT_EQ(m.samples(), 2367);
  ASSERT_NE(m.sarModel(), nullptr);
  const SensorModel::Ground g = m.imageToGroundPoint(350.5, 1200.5, 0.0);
  ASSERT_EQ(g.status, PointStatus::ok);
  const SensorModel::Pixel p = m.groundToImagePoint(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
  ASSERT_EQ(p.status, PointStatus::ok);
  EXPECT_NEAR(p.line, 350.5, 1e-8);
  EXPECT_NEAR(p.sample, 1200.5, 1e-8);
}

}  // namespace
}  // namespace swath
