// The line scanner against the reference's sensors/*.json (issue 6 §3), with its state taken
// from the reference's own model_state (so the model is checked by itself, apart from the
// ISD-to-state construction), and on a synthetic circular orbit that always runs.
#include <gtest/gtest.h>
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/sensors/line_scan_model.h>

#include "reference.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace swath {
namespace {

using test::num;
using test::nums;

constexpr double kPi = 3.14159265358979323846;

// ---- the reference's state ------------------------------------------------------------

std::array<double, 3> arr3(const nlohmann::json& j) { return {num(j[0]), num(j[1]), num(j[2])}; }

/// A LineScanState from the reference's model_state (field names as USGSCSM's).
LineScanState stateFromReference(const nlohmann::json& ms) {
  LineScanState s;
  s.imageId = ms.value("m_imageIdentifier", std::string());
  s.lines = static_cast<int>(num(ms["m_nLines"]));
  s.samples = static_cast<int>(num(ms["m_nSamples"]));
  DetectorParams& d = s.interior.detector;
  d.sampleOrigin = num(ms["m_detectorSampleOrigin"]);
  d.lineOrigin = num(ms["m_detectorLineOrigin"]);
  d.sampleSumming = num(ms["m_detectorSampleSumming"]);
  d.lineSumming = num(ms["m_detectorLineSumming"]);
  d.startingSample = num(ms["m_startingDetectorSample"]);
  d.startingLine = num(ms["m_startingDetectorLine"]);
  d.iTransS = arr3(ms["m_iTransS"]);
  d.iTransL = arr3(ms["m_iTransL"]);
  s.interior.focalLengthMm = num(ms["m_focalLength"]);
  s.interior.distortion = static_cast<DistortionType>(ms["m_distortionType"].get<int>());
  s.interior.distortionCoefficients = nums(ms["m_opticalDistCoeffs"]);
  s.ellipsoid = {num(ms["m_majorAxis"]), num(ms["m_minorAxis"])};
  s.minHeightM = num(ms["m_minElevation"]);
  s.maxHeightM = num(ms["m_maxElevation"]);
  s.centerTimeS = num(ms["m_centerEphemerisTime"]);
  const auto lines = nums(ms["m_intTimeLines"]);
  const auto starts = nums(ms["m_intTimeStartTimes"]);
  const auto times = nums(ms["m_intTimes"]);
  for (std::size_t i = 0; i < lines.size(); ++i) s.lineScanRate.push_back({lines[i], starts[i], times[i]});
  s.t0EphemS = num(ms["m_t0Ephem"]);
  s.dtEphemS = num(ms["m_dtEphem"]);
  s.positionsM = nums(ms["m_positions"]);
  s.velocitiesMPerS = nums(ms["m_velocities"]);
  s.t0QuatS = num(ms["m_t0Quat"]);
  s.dtQuatS = num(ms["m_dtQuat"]);
  s.quatsXyzw = nums(ms["m_quaternions"]);
  s.sunPositionsM = nums(ms["m_sunPosition"]);
  s.zDirection = num(ms["m_zDirection"]);
  return s;
}

constexpr const char* kLineScanner = "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL";

/// Every sensors/*.json with a line scanner built by the reference.
std::vector<std::string> lineScanIsds() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::sharedDir() / "reference" / "sensors")) {
    const std::string name = e.path().filename().string();
    if (name.front() == '_') continue;
    const nlohmann::json& j = test::reference("sensors/" + name);
    if (j.contains("results") && j["results"].contains(kLineScanner)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const nlohmann::json& resultsOf(const std::string& isd) {
  return test::reference("sensors/" + isd)["results"][kLineScanner];
}

const nlohmann::json& heightBlock(const nlohmann::json& r, double h) {
  for (const auto& b : r["heights"]) {
    if (num(b["height"]) == h) return b;
  }
  throw std::runtime_error("no height block");
}

/// Points whose reference imageToGround warned "Image ray does not intersect ellipsoid": it then
/// returns the ray's closest approach, not a point on the surface.
std::vector<bool> referenceMisses(const nlohmann::json& r, const nlohmann::json& block) {
  std::vector<bool> miss(r["image_points"].size(), false);
  for (const auto& entry : block["imageToGround_warnings"]) {
    for (const auto& w : entry["warnings"]) {
      if (w["message"].get<std::string>().find("does not intersect") != std::string::npos) {
        miss[entry["index"].get<std::size_t>()] = true;
      }
    }
  }
  return miss;
}

bool allFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

double dist(const std::array<double, 3>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// The reference grid contains pixels on the image border and sub-pixel positions; all must
// pass (issue 6 §3 rules).
TEST(LineScanReference, ImageToGroundAtZeroWithinOneMillimetre) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : lineScanIsds()) {
    const nlohmann::json& r = resultsOf(isd);
    const LineScanModel model(stateFromReference(r["model_state"]));
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    const std::vector<bool> miss = referenceMisses(r, h0);
    double worst = 0.0;
    int compared = 0, misses = 0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      if (!allFinite(ref)) continue;
      const auto& px = r["image_points"][i];
      const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), 0.0);
      if (miss[i]) {
        // The reference's "point" is the closest approach of a ray that misses; swath says
        // there is none.
        EXPECT_EQ(g.status, PointStatus::noIntersection) << isd << " point " << i;
        ++misses;
        continue;
      }
      ASSERT_EQ(g.status, PointStatus::ok) << isd << " point " << i;
      EXPECT_GE(g.achievedPrecisionM, 0.0);
      EXPECT_LT(g.achievedPrecisionM, 1e-6);
      worst = std::max(worst, dist(g.xyzM, ref));
      ++compared;
    }
    EXPECT_GT(compared + misses, 200) << isd;
    EXPECT_LT(worst, 1e-3) << isd;
    std::printf("  %-48s h=0: %3d points, max |swath - reference| %.2e m (%d not hit)\n",
                isd.c_str(), compared, worst, misses);
  }
}

// QUIRKS S1: the reference intersects the inflated ellipsoid; swath the surface at geodetic
// height h. Both lie on the same ray, which the reference's three points of a pixel define.
TEST(LineScanReference, OtherHeightsOnTheReferenceRayAtTrueGeodeticHeight) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : lineScanIsds()) {
    const nlohmann::json& r = resultsOf(isd);
    const LineScanModel model(stateFromReference(r["model_state"]));
    const double a = model.state().ellipsoid.semiMajorM, b = model.state().ellipsoid.semiMinorM;
    const nlohmann::json& lowBlock = heightBlock(r, -1000.0);
    const nlohmann::json& highBlock = heightBlock(r, 2000.0);
    double worstRay = 0.0, worstHeight = 0.0;
    int compared = 0, belowCamera = 0;
    const std::vector<bool> missLow = referenceMisses(r, lowBlock);
    const std::vector<bool> missHigh = referenceMisses(r, highBlock);
    for (double h : {-1000.0, 2000.0}) {
      const nlohmann::json& block = heightBlock(r, h);
      // A body smaller than 1 km (constVelocity*: 10 m): the reference's inflated ellipsoid at
      // -1000 m has negative radii; there is no such surface.
      if (!(b + h > 0.0)) {
        EXPECT_EQ(model.imageToGround(1.0, 1.0, h).status, PointStatus::noIntersection);
        continue;
      }
      for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
        if (missLow[i] || missHigh[i]) continue;
        const auto lo = nums(lowBlock["imageToGround_xyz"][i]);
        const auto hi = nums(highBlock["imageToGround_xyz"][i]);
        const auto ref = nums(block["imageToGround_xyz"][i]);
        if (!allFinite(lo) || !allFinite(hi) || !allFinite(ref)) continue;
        const auto& px = r["image_points"][i];
        const GroundResult g = model.imageToGround(num(px[0]), num(px[1]), h);
        const ImageRay ray = model.imageRay(num(px[0]), num(px[1]));
        const auto& c = ray.originM;
        if (geodeticHeight(c[0], c[1], c[2], a, b, 0.0).heightM <= h) {
          // A camera below the surface asked for (constVelocity*: at 990 m over a 10 m body,
          // h = 2000 m): the reference intersects from inside; swath has no surface below.
          EXPECT_EQ(g.status, PointStatus::noIntersection) << isd << " point " << i;
          ++belowCamera;
          continue;
        }
        ASSERT_EQ(g.status, PointStatus::ok) << isd << " point " << i << " h " << h;
        EXPECT_GE(g.achievedPrecisionM, 0.0);
        // Distance of swath's point from the reference's ray (through hi, along hi - lo).
        Eigen::Vector3d p0(hi[0], hi[1], hi[2]), dir(lo[0] - hi[0], lo[1] - hi[1], lo[2] - hi[2]);
        dir.normalize();
        const Eigen::Vector3d p(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
        const Eigen::Vector3d off = (p - p0) - (p - p0).dot(dir) * dir;
        worstRay = std::max(worstRay, off.norm());
        const EllipsoidHeight eh = geodeticHeight(p[0], p[1], p[2], a, b, 0.0);
        worstHeight = std::max(worstHeight, std::abs(eh.heightM - h));
        // The same crossing as the reference's: its point is at true height
        // imageToGround_geodetic_height, a few metres from swath's at most.
        const double refHeight = num(block["imageToGround_geodetic_height"][i]);
        EXPECT_LT(dist(g.xyzM, ref), 20.0 * std::abs(refHeight - h) + 1e-3) << isd << " " << i;
        ++compared;
      }
    }
    EXPECT_LT(worstRay, 1e-3) << isd;
    EXPECT_LT(worstHeight, 1e-3) << isd;
    EXPECT_GT(compared + belowCamera, 0) << isd;
    std::printf("  %-48s h=-1000,2000: %3d points, off the ray %.2e m, height error %.2e m"
                " (%d from below)\n",
                isd.c_str(), compared, worstRay, worstHeight, belowCamera);
  }
}

// QUIRKS S5: compare with the grid pixel, not with the reference's own 1e-3 px results;
// S3: only where the reference's round trip holds to 1e-3 px.
TEST(LineScanReference, GroundToImageOfReferencePointsReturnsTheGridPixel) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : lineScanIsds()) {
    const nlohmann::json& r = resultsOf(isd);
    const LineScanModel model(stateFromReference(r["model_state"]));
    const nlohmann::json& h0 = heightBlock(r, 0.0);
    const std::vector<bool> miss = referenceMisses(r, h0);
    double worst = 0.0;
    int compared = 0, maxIts = 0;
    for (std::size_t i = 0; i < r["image_points"].size(); ++i) {
      const auto ref = nums(h0["imageToGround_xyz"][i]);
      const auto refPixel = nums(h0["groundToImage_line_sample"][i]);
      if (!allFinite(ref) || !allFinite(refPixel) || miss[i]) continue;
      const double line = num(r["image_points"][i][0]), sample = num(r["image_points"][i][1]);
      if (std::max(std::abs(refPixel[0] - line), std::abs(refPixel[1] - sample)) > 1e-3) continue;
      const ImageResult p = model.groundToImage(ref[0], ref[1], ref[2]);
      ASSERT_EQ(p.status, PointStatus::ok) << isd << " point " << i;
      EXPECT_GE(p.achievedPrecisionPx, 0.0);
      // 1e-10 px, or the residual's rounding noise where the search stalls there.
      EXPECT_LE(p.achievedPrecisionPx, 1e-9);
      worst = std::max({worst, std::abs(p.line - line), std::abs(p.sample - sample)});
      maxIts = std::max(maxIts, p.iterations);
      ++compared;
    }
    EXPECT_LT(worst, 1e-6) << isd;
    std::printf("  %-48s groundToImage: %3d points, max |pixel - grid| %.2e px, <= %d evaluations\n",
                isd.c_str(), compared, worst, maxIts);
  }
}

/// Max pixel error of image -> ground (h) -> image over an n x n grid covering the image,
/// corners and edges included, and the largest evaluation count.
struct RoundTrip {
  double worst = 0.0;
  int maxIterations = 0;
  double meanIterations = 0.0;
  int points = 0;
};

RoundTrip roundTrip(const LineScanModel& model, int n, double h, bool allowMisses = false) {
  RoundTrip rt;
  const double lines = model.state().lines, samples = model.state().samples;
  for (int i = 0; i <= n; ++i) {
    for (int k = 0; k <= n; ++k) {
      const double line = lines * i / n, sample = samples * k / n;
      const GroundResult g = model.imageToGround(line, sample, h);
      if (allowMisses && g.status == PointStatus::noIntersection) continue;
      EXPECT_EQ(g.status, PointStatus::ok) << line << " " << sample;
      if (g.status != PointStatus::ok) continue;
      const ImageResult p = model.groundToImage(g.xyzM[0], g.xyzM[1], g.xyzM[2]);
      EXPECT_EQ(p.status, PointStatus::ok) << line << " " << sample;
      rt.worst = std::max({rt.worst, std::abs(p.line - line), std::abs(p.sample - sample)});
      rt.maxIterations = std::max(rt.maxIterations, p.iterations);
      rt.meanIterations += p.iterations;
      ++rt.points;
    }
  }
  rt.meanIterations /= std::max(1, rt.points);
  return rt;
}

TEST(LineScanReference, RoundTripWithinOneHundredMillionthPixelOverTheWholeImage) {
  SWATH_REQUIRE_SHARED();
  for (const std::string& isd : lineScanIsds()) {
    const nlohmann::json& r = resultsOf(isd);
    const LineScanModel model(stateFromReference(r["model_state"]));
    // Only where the reference itself saw rays miss the body may swath's rays miss.
    const auto miss = referenceMisses(r, heightBlock(r, 0.0));
    const bool allowMisses = std::find(miss.begin(), miss.end(), true) != miss.end();
    for (double h : {0.0, 1500.0}) {
      const RoundTrip rt = roundTrip(model, 24, h, allowMisses);
      if (!allowMisses) {
        EXPECT_GT(rt.points, 600) << isd;
      }
      EXPECT_LT(rt.worst, 1e-8) << isd << " h " << h;
      std::printf("  %-48s round trip h=%-6g: max %.2e px, evaluations mean %.2f max %d\n",
                  isd.c_str(), h, rt.worst, rt.meanIterations, rt.maxIterations);
    }
  }
}

/// Random pixels over the image (a fixed linear congruential sequence, no library RNG).
struct Pixels {
  std::vector<double> line, sample;
};

Pixels randomPixels(const LineScanModel& m, std::size_t n) {
  Pixels p;
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  auto next = [&s] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1p-53;
  };
  for (std::size_t i = 0; i < n; ++i) {
    p.line.push_back(next() * m.state().lines);
    p.sample.push_back(next() * m.state().samples);
  }
  return p;
}

struct Batches {
  std::vector<double> x, y, z, gPrec, line, sample, pPrec;
  std::vector<PointStatus> gStatus, pStatus;
  std::vector<int> its;
  BatchSummary gSummary, pSummary;
};

Batches runBatches(const LineScanModel& m, const Pixels& px, std::vector<double> heights,
                   Executor* executor) {
  const std::size_t n = px.line.size();
  Batches b;
  b.x.resize(n), b.y.resize(n), b.z.resize(n), b.gPrec.resize(n), b.gStatus.resize(n);
  b.line.resize(n), b.sample.resize(n), b.pPrec.resize(n), b.pStatus.resize(n), b.its.resize(n);
  const LineSampleIn in{px.line, px.sample};
  const XyzOut ground{b.x, b.y, b.z};
  const XyzIn groundIn{b.x, b.y, b.z};
  const LineSampleOut pixels{b.line, b.sample};
  if (executor) {
    b.gSummary = m.imageToGroundBatch(*executor, in, heights, ground, b.gPrec, b.gStatus);
    b.pSummary = m.groundToImageBatch(*executor, groundIn, pixels, b.pPrec, b.pStatus, b.its);
  } else {
    b.gSummary = m.imageToGroundBatch(in, heights, ground, b.gPrec, b.gStatus);
    b.pSummary = m.groundToImageBatch(groundIn, pixels, b.pPrec, b.pStatus, b.its);
  }
  return b;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSameBits(const Batches& a, const Batches& b) {
  EXPECT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z));
  EXPECT_TRUE(sameBits(a.gPrec, b.gPrec));
  EXPECT_TRUE(sameBits(a.line, b.line) && sameBits(a.sample, b.sample));
  EXPECT_TRUE(sameBits(a.pPrec, b.pPrec));
  EXPECT_EQ(a.gStatus, b.gStatus);
  EXPECT_EQ(a.pStatus, b.pStatus);
  EXPECT_EQ(a.its, b.its);
  EXPECT_EQ(a.gSummary.counts, b.gSummary.counts);
  EXPECT_EQ(a.pSummary.counts, b.pSummary.counts);
  EXPECT_EQ(a.gSummary.firstFailureIndex, b.gSummary.firstFailureIndex);
}

void checkBatchAgainstScalar(const LineScanModel& m, std::size_t n) {
  const Pixels px = randomPixels(m, n);
  std::vector<double> heights(n);
  for (std::size_t i = 0; i < n; ++i) heights[i] = (i % 3 == 0) ? 0.0 : -500.0 + 0.37 * i;
  const Batches serial = runBatches(m, px, heights, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    const GroundResult g = m.imageToGround(px.line[i], px.sample[i], heights[i]);
    ASSERT_EQ(std::memcmp(&g.xyzM[0], &serial.x[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&g.xyzM[1], &serial.y[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&g.xyzM[2], &serial.z[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&g.achievedPrecisionM, &serial.gPrec[i], sizeof(double)), 0) << i;
    ASSERT_EQ(g.status, serial.gStatus[i]);
    const ImageResult p = m.groundToImage(serial.x[i], serial.y[i], serial.z[i]);
    ASSERT_EQ(std::memcmp(&p.line, &serial.line[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&p.sample, &serial.sample[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&p.achievedPrecisionPx, &serial.pPrec[i], sizeof(double)), 0) << i;
    ASSERT_EQ(p.status, serial.pStatus[i]);
    ASSERT_EQ(p.iterations, serial.its[i]);
  }
  EXPECT_EQ(serial.gSummary.total(), n);
  EXPECT_EQ(serial.pSummary.count(PointStatus::ok), n);
  // One height for all points is the same as that height repeated.
  const Batches one = runBatches(m, px, {250.0}, nullptr);
  const Batches repeated = runBatches(m, px, std::vector<double>(n, 250.0), nullptr);
  expectSameBits(one, repeated);
  // 1 thread == 2 threads == the serial face, with slices small enough to be split.
  Executor single({1, 257, Partitioner::automatic});
  Executor two({2, 257, Partitioner::simple});
  expectSameBits(serial, runBatches(m, px, heights, &single));
  expectSameBits(serial, runBatches(m, px, heights, &two));
}

TEST(LineScanReference, BatchEqualsScalarAndThreadCountDoesNotMatter) {
  SWATH_REQUIRE_SHARED();
  for (const char* isd : {"ctxLineScan.json", "ctx_isd.json", "kaguyatc_isd.json"}) {
    SCOPED_TRACE(isd);
    checkBatchAgainstScalar(LineScanModel(stateFromReference(resultsOf(isd)["model_state"])), 3000);
  }
}

TEST(LineScanReference, LineTimeAndPoseFollowTheReferenceConventions) {
  SWATH_REQUIRE_SHARED();
  const nlohmann::json& ms = resultsOf("ctx_isd.json")["model_state"];
  const LineScanModel model(stateFromReference(ms));
  // Rate row [0.5, T0, dt]: line L is read at T0 + dt (L - 0.5 + 0.5) (notes §2.2).
  const double t0 = num(ms["m_intTimeStartTimes"][0]), dt = num(ms["m_intTimes"][0]);
  EXPECT_EQ(model.lineTime(0.5), t0 + dt * 0.5);
  EXPECT_DOUBLE_EQ(model.lineTime(200.0), t0 + dt * 200.0);
  // At a node time the interpolation returns the node (weights 1 and 0).
  const double tNode = num(ms["m_t0Ephem"]) + 100 * num(ms["m_dtEphem"]);
  const LineScanPose pose = model.poseAt(tNode);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(pose.positionM[c], num(ms["m_positions"][300 + c]));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(pose.quatXyzw[c], num(ms["m_quaternions"][400 + c]));
}

// ---- a synthetic line scanner on a circular orbit ---------------------------------------

struct OrbitSpec {
  double radiusM = 1.0e6;         // spherical body
  double altitudeM = 1.0e5;
  double angularRate = 1.0e-3;    // rad/s of the orbit
  int lines = 2000;
  int samples = 1000;
  double lineTimeS = 0.02;        // one GSD (20 m) of ground track per line
  double forwardTiltRad = 0.0;    // boresight tilted forward along the track
  bool flipped = false;           // the image's lines run against the flight direction
  bool backwards = false;         // a negative integration time: line 0 read last
};

/// A nadir (or forward-tilted) pushbroom on a circular orbit in the x-z plane: detector across
/// the track (focal-plane y, 100 px/mm, 50 mm focal length), one rate row, positions every
/// 0.5 s and attitudes every 0.25 s over the image's time span and 10 s on either side.
LineScanState syntheticOrbit(const OrbitSpec& o) {
  LineScanState s;
  s.imageId = "synthetic";
  s.lines = o.lines;
  s.samples = o.samples;
  DetectorParams& d = s.interior.detector;
  d.sampleOrigin = o.samples / 2.0;
  d.lineOrigin = 0.0;
  d.iTransL = {0.0, o.flipped ? -100.0 : 100.0, 0.0};
  d.iTransS = {0.0, 0.0, 100.0};
  s.interior.focalLengthMm = 50.0;
  s.interior.distortion = RADIAL;
  s.interior.distortionCoefficients = {0.0};
  s.ellipsoid = {o.radiusM, o.radiusM};
  const double imageSpan = o.lines * o.lineTimeS;
  const double start = -0.5 * imageSpan;
  s.lineScanRate = o.backwards ? std::vector<LineScanRate>{{0.5, start + imageSpan, -o.lineTimeS}}
                               : std::vector<LineScanRate>{{0.5, start, o.lineTimeS}};
  const double t0 = start - 10.0, t1 = start + imageSpan + 10.0;
  const double rho = o.radiusM + o.altitudeM;
  auto frame = [&](double t) {
    const double th = o.angularRate * t;
    const Eigen::Vector3d up(std::cos(th), 0.0, std::sin(th)), along(-std::sin(th), 0.0, std::cos(th));
    // Camera z points away from the boresight; x along the track (against it when flipped,
    // where the detector's line axis is reversed too, so the image is mirrored in line).
    const Eigen::Vector3d z = std::cos(o.forwardTiltRad) * up - std::sin(o.forwardTiltRad) * along;
    Eigen::Vector3d x = std::cos(o.forwardTiltRad) * along + std::sin(o.forwardTiltRad) * up;
    if (o.flipped) x = -x;
    Eigen::Matrix3d r;
    r.col(0) = x;
    r.col(2) = z;
    r.col(1) = z.cross(x);
    return std::make_pair(Eigen::Vector3d(rho * up), r);
  };
  s.t0EphemS = t0;
  s.dtEphemS = 0.5;
  for (double t = t0; t <= t1 + 1e-9; t += s.dtEphemS) {
    const Eigen::Vector3d c = frame(t).first;
    s.positionsM.insert(s.positionsM.end(), {c[0], c[1], c[2]});
    s.velocitiesMPerS.insert(s.velocitiesMPerS.end(), {0.0, 0.0, 0.0});
  }
  s.t0QuatS = t0;
  s.dtQuatS = 0.25;
  Eigen::Quaterniond previous(1, 0, 0, 0);
  for (double t = t0; t <= t1 + 1e-9; t += s.dtQuatS) {
    Eigen::Quaterniond q(frame(t).second);
    if (q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // sign-continuous, as ALE's SLERP
    previous = q;
    s.quatsXyzw.insert(s.quatsXyzw.end(), {q.x(), q.y(), q.z(), q.w()});
  }
  return s;
}

TEST(LineScanSynthetic, CentreSampleLooksAtNadirAtEveryHeight) {
  OrbitSpec spec;
  const LineScanModel model(syntheticOrbit(spec));
  for (double line : {0.0, 517.25, 2000.0}) {
    const double th = spec.angularRate * model.lineTime(line);
    for (double h : {0.0, -1000.0, 2000.0}) {
      const GroundResult g = model.imageToGround(line, spec.samples / 2.0, h);
      ASSERT_EQ(g.status, PointStatus::ok);
      const double r = spec.radiusM + h;
      EXPECT_NEAR(g.xyzM[0], r * std::cos(th), 1e-6);
      EXPECT_NEAR(g.xyzM[1], 0.0, 1e-6);
      EXPECT_NEAR(g.xyzM[2], r * std::sin(th), 1e-6);
      // A sphere: the surface at every height is the inflated one, solved in closed form.
      EXPECT_EQ(g.iterations, 0) << h;
    }
  }
}

TEST(LineScanSynthetic, LinesAdvanceAlongTheTrackAndSamplesAcrossIt) {
  for (bool flipped : {false, true}) {
    OrbitSpec spec;
    spec.flipped = flipped;
    const LineScanModel model(syntheticOrbit(spec));
    const GroundResult a = model.imageToGround(100.0, 300.0, 0.0);
    const GroundResult b = model.imageToGround(101.0, 300.0, 0.0);
    const GroundResult c = model.imageToGround(100.0, 301.0, 0.0);
    // Along the track (+z near the equator) by about one 20 m GSD per line, whichever way the
    // detector is mounted: the time of a line decides where it looks.
    EXPECT_NEAR(b.xyzM[2] - a.xyzM[2], 20.0, 0.5) << flipped;
    // Samples: 1 px is 0.01 mm on a 50 mm lens at 100 km, 20 m across. The camera's y axis
    // is z x x = -y of the body (+y when flipped), and the look vector (-x, -y, -f) turns
    // focal-plane +y into camera -y.
    EXPECT_NEAR(c.xyzM[1] - a.xyzM[1], 20.0 * (flipped ? -1.0 : 1.0), 0.5) << flipped;
  }
}

TEST(LineScanSynthetic, RoundTripIncludingAFlippedScanAndAForwardTilt) {
  for (bool flipped : {false, true}) {
    for (double tilt : {0.0, 0.5}) {
      OrbitSpec spec;
      spec.flipped = flipped;
      spec.forwardTiltRad = tilt;
      const LineScanModel model(syntheticOrbit(spec));
      for (double h : {0.0, 3000.0}) {
        const RoundTrip rt = roundTrip(model, 20, h);
        EXPECT_LT(rt.worst, 1e-8) << flipped << " " << tilt << " " << h;
        EXPECT_LE(rt.maxIterations, 6);
      }
    }
  }
}

// A scan whose time runs backwards over its lines (a negative integration time, as some real
// ISDs have, issue 14): the same geometry, read in the other order.
TEST(LineScanSynthetic, RoundTripOfAScanBackwardsInTime) {
  OrbitSpec spec;
  spec.backwards = true;
  const LineScanModel model(syntheticOrbit(spec));
  EXPECT_GT(model.lineTime(0.0), model.lineTime(2000.0));
  const GroundResult a = model.imageToGround(100.0, 300.0, 0.0);
  const GroundResult b = model.imageToGround(101.0, 300.0, 0.0);
  EXPECT_NEAR(b.xyzM[2] - a.xyzM[2], -20.0, 0.5);
  for (double h : {0.0, 3000.0}) {
    const RoundTrip rt = roundTrip(model, 20, h);
    EXPECT_LT(rt.worst, 1e-8) << h;
    EXPECT_LE(rt.maxIterations, 6);
  }
}

TEST(LineScanSynthetic, BatchEqualsScalarAndThreadCountDoesNotMatter) {
  checkBatchAgainstScalar(LineScanModel(syntheticOrbit({})), 2000);
}

/// The reference's search (UsgsAstroLsSensorModel::groundToImage): a secant on the line offset
/// from the start line, deltas 0 and 0.1, at most 15 steps, stopping at |offset| <= precision
/// (or silently when two offsets are equal); then line = start + delta + offset there.
double referenceStyleSecant(const LineScanModel& m, const std::array<double, 3>& x, double start,
                            double precision) {
  auto err = [&](double delta) { return m.lineResidual(x[0], x[1], x[2], start + delta).offset; };
  double d0 = 0.0, d1 = 0.1, e0 = err(d0), e1 = err(d1);
  for (int it = 0; std::abs(e1) > precision && it < 15 && e1 != e0; ++it) {
    const double d2 = d1 - e1 * (d1 - d0) / (e1 - e0);
    d0 = d1;
    e0 = e1;
    d1 = d2;
    e1 = err(d1);
  }
  return start + d1 + err(d1);
}

// Steep geometry: a camera tilted 45 degrees forward, a 400 km long image, and the search
// started where the reference starts without a projective approximation, at the image's
// centre line. Far from the root the offset is the tangent of a large angle; for the far end
// of the strip the reference's 15-step secant overshoots past the pole of the tangent onto
// the imaging line's extension behind the camera and ends 2 to 12000 lines off (and 1e-4 px
// off elsewhere: the secant stops at 1e-3). swath's bracketed, trust-region search converges
// from the same start, and from its own first guess in three evaluations.
TEST(LineScanSynthetic, ConvergesWhereTheReferenceSecantFails) {
  OrbitSpec spec;
  spec.forwardTiltRad = 45.0 * kPi / 180.0;
  spec.lines = 20000;
  const LineScanModel model(syntheticOrbit(spec));
  int referenceFailures = 0, checked = 0;
  for (double line : {0.0, 1000.0, 3000.0, 17000.0, 19000.0, 20000.0}) {
    for (double sample : {0.0, 500.0, 1000.0}) {
      const GroundResult g = model.imageToGround(line, sample, 0.0);
      ASSERT_EQ(g.status, PointStatus::ok);
      const double ref = referenceStyleSecant(model, g.xyzM, spec.lines / 2.0, 1e-3);
      if (!(std::abs(ref - line) < 1e-3)) ++referenceFailures;
      GroundToImageOptions fromCentre;
      fromCentre.initialLine = spec.lines / 2.0;
      for (const GroundToImageOptions& o : {GroundToImageOptions{}, fromCentre}) {
        const ImageResult p = model.groundToImage(g.xyzM[0], g.xyzM[1], g.xyzM[2], o);
        ASSERT_EQ(p.status, PointStatus::ok) << line << " " << sample;
        EXPECT_NEAR(p.line, line, 1e-8);
        EXPECT_NEAR(p.sample, sample, 1e-8);
        EXPECT_LE(p.iterations, std::isnan(o.initialLine) ? 4 : 30);
      }
      ++checked;
    }
  }
  std::printf("  reference-style secant from the centre line: %d of %d points off by > 1e-3 px\n",
              referenceFailures, checked);
  EXPECT_GE(referenceFailures, 6);
}

// The batch's points the scalar face stops before the intersection (non-finite line, sample
// or height): its NaN point, NaN precision and invalidInput, in chunks among good points and
// in chunks without any, with one height and with heights per point.
TEST(LineScanSynthetic, BatchGivesTheScalarAnswersForNonFiniteInputs) {
  const LineScanModel model(syntheticOrbit({}));
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = 700;
  Pixels px = randomPixels(model, n);
  std::vector<double> heights(n, 100.0);
  px.line[3] = kNaN;
  px.sample[130] = kInf;
  px.line[400] = -kInf;
  heights[650] = kNaN;
  for (const std::vector<double>& h : {heights, std::vector<double>{100.0},
                                       std::vector<double>{kNaN}}) {
    std::vector<double> x(n), y(n), z(n), precision(n);
    std::vector<PointStatus> status(n);
    model.imageToGroundBatch({px.line, px.sample}, h, {x, y, z}, precision, status);
    for (std::size_t i = 0; i < n; ++i) {
      const double height = h[h.size() == 1 ? 0 : i];
      const GroundResult g = model.imageToGround(px.line[i], px.sample[i], height);
      ASSERT_EQ(std::memcmp(&g.xyzM[0], &x[i], sizeof(double)), 0) << i;
      ASSERT_EQ(std::memcmp(&g.xyzM[1], &y[i], sizeof(double)), 0) << i;
      ASSERT_EQ(std::memcmp(&g.xyzM[2], &z[i], sizeof(double)), 0) << i;
      ASSERT_EQ(std::memcmp(&g.achievedPrecisionM, &precision[i], sizeof(double)), 0) << i;
      ASSERT_EQ(g.status, status[i]) << i;
    }
  }
}

TEST(LineScanSynthetic, StatusesForBadInputAndRaysThatMiss) {
  const LineScanModel model(syntheticOrbit({}));
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(model.imageToGround(kNaN, 1.0, 0.0).status, PointStatus::invalidInput);
  EXPECT_EQ(model.imageToGround(1.0, 1.0, kNaN).status, PointStatus::invalidInput);
  EXPECT_EQ(model.groundToImage(kNaN, 0.0, 0.0).status, PointStatus::invalidInput);
  // 2000 mm off axis on a 50 mm lens: 88.6 degrees off nadir, past the limb of the body.
  const GroundResult miss = model.imageToGround(10.0, 500.0 + 200000.0, 0.0);
  EXPECT_EQ(miss.status, PointStatus::noIntersection);
  EXPECT_TRUE(std::isnan(miss.xyzM[0]));
  // A height the ray cannot reach from a camera at 100 km, and one below the body's centre.
  EXPECT_EQ(model.imageToGround(10.0, 500.0, 2.0e5).status, PointStatus::noIntersection);
  EXPECT_EQ(model.imageToGround(10.0, 500.0, -2.0e6).status, PointStatus::noIntersection);
}

TEST(LineScanSynthetic, RefusesStatesWithoutGeometry) {
  auto expectBad = [](LineScanState s) {
    EXPECT_THROW({ LineScanModel m(std::move(s)); }, Error);
  };
  LineScanState s = syntheticOrbit({});
  s.interior.focalLengthMm = 0.0;
  expectBad(s);
  s = syntheticOrbit({});
  s.interior.detector.lineSumming = 0.0;
  expectBad(s);
  s = syntheticOrbit({});
  s.lineScanRate.clear();
  expectBad(s);
  s = syntheticOrbit({});
  s.positionsM.pop_back();
  expectBad(s);
  s = syntheticOrbit({});
  s.dtQuatS = 0.0;
  expectBad(s);
  s = syntheticOrbit({});
  s.interior.distortionCoefficients = {0.0, 0.0, 0.0, 0.0};
  expectBad(s);
  s = syntheticOrbit({});
  s.ellipsoid.semiMinorM = -1.0;
  expectBad(s);
}

TEST(LineScanSynthetic, BatchRefusesViewsOfDifferentLengths) {
  const LineScanModel model(syntheticOrbit({}));
  std::vector<double> a(4), b(3), h(2);
  std::vector<PointStatus> st(4);
  EXPECT_THROW(model.imageToGroundBatch(LineSampleIn{a, a}, h, XyzOut{a, a, a}, {}, st), Error);
  EXPECT_THROW(model.imageToGroundBatch(LineSampleIn{a, b}, std::vector<double>{0.0},
                                        XyzOut{a, a, a}, {}, st),
               Error);
  EXPECT_THROW(model.groundToImageBatch(XyzIn{a, a, a}, LineSampleOut{a, a}, b, st), Error);
}

}  // namespace
}  // namespace swath
