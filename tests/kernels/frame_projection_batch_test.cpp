// The frame camera's fused groundToImage (frame_projection_batch.h), for every distortion
// model on its real detector: ground points made from pixels through the inverse chain come
// back to their pixels; every SIMD target gives projectFramePoint's bits and statuses (points
// behind and beside the camera, on it, non-finite, batches ending inside a lane value); and
// summing factors that are powers of two or not give the same bits as the division.
#include <gtest/gtest.h>
#include <swath/distortion_batch.h>
#include <swath/focal_plane.h>
#include <swath/frame_projection_batch.h>
#include <swath/rotation_matrix.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "distortion_test_cameras.h"
#include "simd_targets.h"

namespace swath {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class List>
struct AsGTestTypes;

template <class... Models>
struct AsGTestTypes<ModelList<Models...>> {
  using type = ::testing::Types<Models...>;
};

struct ModelName {
  template <class Model>
  static std::string GetName(int) {
    return std::string(Model::kIsdKey);
  }
};

/// A camera 1,000 km above a Mars-sized body on its +x axis, looking down at it, turned a
/// few degrees, with a 1024 x 1024 detector over the model's focal-plane extent.
template <class Model>
class FrameProjectionTest : public ::testing::Test {
 protected:
  FrameProjectionTest() {
    const double down[9] = {0, 1, 0, 0, 0, -1, -1, 0, 0};
    double q[4] = {0.03, -0.05, 0.02, 1.0};
    normalizeQuatXyzw(q);
    double tilt[9];
    rotationMatrixFromQuatXyzw(q, tilt);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        for (int k = 0; k < 3; ++k) {
          bodyToCamera_[3 * row + col] += tilt[3 * row + k] * down[3 * k + col];
        }
      }
    }
    setSumming(1.0);
  }

  void setSumming(double summing) {
    DetectorParams d;
    d.sampleOrigin = 512.0;
    d.lineOrigin = 512.0;
    d.sampleSumming = summing;
    d.lineSumming = summing;
    d.startingSample = 0.5;
    d.startingLine = -0.25;
    const double perMm = 512.0 / test::Camera<Model>::kHalfExtentMm;
    d.iTransS = {0.1, perMm, 0.002 * perMm};
    d.iTransL = {-0.2, -0.001 * perMm, perMm};
    affine_ = makeFocalPlaneAffine(d);
  }

  FrameProjection projection() const {
    return {center_.data(), &bodyToCamera_, test::Camera<Model>::kFocalLengthMm, &model_, solve_,
            &affine_};
  }

  /// The body-fixed point `range` metres along the ray of pixel (line, sample); false where
  /// the distortion's removal has no answer there.
  bool groundOf(double line, double sample, double range, double xyz[3]) const {
    double fx = 0.0, fy = 0.0;
    focalFromPixel(affine_, line, sample, fx, fy);
    const DistortionPoint u = removeDistortionPoint(model_, fx, fy, solve_);
    if (u.status != PointStatus::ok) return false;
    const double f = test::Camera<Model>::kFocalLengthMm;
    const double norm = std::sqrt(u.x * u.x + u.y * u.y + f * f);
    const double camera[3] = {u.x / norm, u.y / norm, f / norm};
    for (int i = 0; i < 3; ++i) {
      xyz[i] = center_[i];
      for (int k = 0; k < 3; ++k) xyz[i] += range * bodyToCamera_[3 * k + i] * camera[k];
    }
    return true;
  }

  DistortionModel model_ = test::cameraModel<Model>();
  distortion::SolveOptions solve_ = [] {
    distortion::SolveOptions o;
    o.precision = 1e-10;
    return o;
  }();
  std::array<double, 3> center_{4.4e6, 1.0e5, -2.0e5};
  std::array<double, 9> bodyToCamera_{};
  FocalPlaneAffine affine_;
};

TYPED_TEST_SUITE(FrameProjectionTest, AsGTestTypes<DistortionModels>::type, ModelName);

TYPED_TEST(FrameProjectionTest, GroundPointsComeBackToTheirPixels) {
  const auto lines = test::uniform(400, 0.0, 1024.0, 7);
  const auto samples = test::uniform(400, 0.0, 1024.0, 8);
  std::vector<double> x, y, z, wantLine, wantSample;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    double xyz[3];
    if (!this->groundOf(lines[i], samples[i], 1.0e6 + 1e3 * i, xyz)) continue;
    x.push_back(xyz[0]);
    y.push_back(xyz[1]);
    z.push_back(xyz[2]);
    wantLine.push_back(lines[i]);
    wantSample.push_back(samples[i]);
  }
  ASSERT_GT(x.size(), 300u);
  const std::size_t n = x.size();
  std::vector<double> line(n), sample(n);
  std::vector<PointStatus> status(n);
  const BatchSummary summary =
      projectFrameBatch(this->projection(), {x, y, z}, {line, sample}, status);
  EXPECT_EQ(summary.count(PointStatus::ok), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(status[i], PointStatus::ok) << "point " << i;
    EXPECT_NEAR(line[i], wantLine[i], 1e-6) << "point " << i;
    EXPECT_NEAR(sample[i], wantSample[i], 1e-6) << "point " << i;
  }
}

TYPED_TEST(FrameProjectionTest, EveryTargetGivesTheOnePointBitsAndStatuses) {
  for (double summing : {1.0, 2.0, 3.0}) {
    SCOPED_TRACE(summing);
    this->setSumming(summing);
    const FrameProjection p = this->projection();
    test::forEachSimdTarget([&](const std::string&) {
      for (std::size_t n : {0, 1, 3, 4, 15, 16, 17, 33, 511, 1500}) {
        SCOPED_TRACE(n);
        const auto lines = test::uniform(n, -100.0, 1124.0, n + 1);
        const auto samples = test::uniform(n, -100.0, 1124.0, n + 2);
        std::vector<double> x(n), y(n), z(n);
        for (std::size_t i = 0; i < n; ++i) {
          double xyz[3] = {3.3e6, 0.0, 0.0};
          this->groundOf(lines[i], samples[i], 1.0e6, xyz);
          x[i] = xyz[0];
          y[i] = xyz[1];
          z[i] = xyz[2];
        }
        // Behind the camera, on it, non-finite, and far beyond the detector.
        if (n > 2) x[2] = 6.0e6;
        if (n > 3) {
          x[3] = this->center_[0];
          y[3] = this->center_[1];
          z[3] = this->center_[2];
        }
        if (n > 14) y[14] = kNaN;
        if (n > 16) z[16] = kInf;
        if (n > 30) y[30] += 9.0e5;
        std::vector<double> line(n, 7.0), sample(n, 7.0);
        std::vector<PointStatus> status(n, PointStatus::singular);
        const BatchSummary summary = projectFrameBatch(p, {x, y, z}, {line, sample}, status);
        std::size_t ok = 0;
        for (std::size_t i = 0; i < n; ++i) {
          double el = 0.0, es = 0.0;
          const PointStatus want = projectFramePoint(p, x[i], y[i], z[i], el, es);
          ASSERT_EQ(want, status[i]) << "point " << i;
          ASSERT_TRUE(sameBits(el, line[i])) << "point " << i << ": " << el << " " << line[i];
          ASSERT_TRUE(sameBits(es, sample[i])) << "point " << i;
          ok += want == PointStatus::ok;
        }
        EXPECT_EQ(summary.count(PointStatus::ok), ok);
        if (n > 16) {
          EXPECT_EQ(status[2], PointStatus::outOfDomain);
          EXPECT_EQ(status[3], PointStatus::outOfDomain);
          EXPECT_EQ(status[14], PointStatus::invalidInput);
          EXPECT_EQ(status[16], PointStatus::invalidInput);
          EXPECT_TRUE(std::isnan(line[2]) && std::isnan(sample[14]));
          // Summing 3 spreads the pixels over three times the detector, mostly beyond it.
          if (summing == 1.0) {
            EXPECT_GT(ok, n / 2);
          }
        }
      }
    });
  }
}

TEST(FrameProjection, OnePointIsTheThreeStepsComposed) {
  const DistortionModel model = test::cameraModel<distortion::Radial>();
  const std::array<double, 3> c{0.0, 0.0, -1.0e4};
  const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
  DetectorParams d;
  d.sampleOrigin = 100.0;
  d.lineOrigin = 50.0;
  d.sampleSumming = 2.0;
  d.lineSumming = 2.0;
  d.iTransS = {0.0, 10.0, 0.0};
  d.iTransL = {0.0, 0.0, 10.0};
  const FocalPlaneAffine affine = makeFocalPlaneAffine(d);
  distortion::SolveOptions solve;
  solve.precision = 1e-10;
  const FrameProjection p{c.data(), &identity, 4.0, &model, solve, &affine};
  // 1 km right and 2 km down at 10 km: focal (0.4, 0.8) mm undistorted.
  double line = 0.0, sample = 0.0;
  ASSERT_EQ(projectFramePoint(p, 1000.0, 2000.0, 0.0, line, sample), PointStatus::ok);
  const DistortionPoint distorted = applyDistortionPoint(model, 0.4, 0.8, solve);
  EXPECT_NEAR(sample, (10.0 * distorted.x + 100.0) / 2.0, 1e-12);
  EXPECT_NEAR(line, (10.0 * distorted.y + 50.0) / 2.0, 1e-12);
  // The distortion moved the point (RADIAL of LRO WAC is strong): not the pinhole's pixel.
  EXPECT_GT(std::abs(sample - (4.0 + 100.0) / 2.0), 1e-3);
}

}  // namespace
}  // namespace swath
