// The line scanner's detector curve (detector_curve.h) under every SIMD target, for every
// model whose removal is closed form: the one-point function's bits over the detector, beyond
// it and at NaN, a derivative that matches central differences, and a precise error for a
// model whose removal is not closed form.
#include <gtest/gtest.h>
#include <swath/detector_curve.h>
#include <swath/error.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bitwise.h"
#include "distortion_test_cameras.h"
#include "simd_targets.h"

namespace swath::line_scan {
namespace {

using test::sameBitsOrNaN;

/// A push-broom detector of 5000 samples along the focal plane's x, summed by 2 (CTX-like),
/// scaled to the model's camera so that the detector spans its half-extent.
FocalPlaneAffine detectorOf(double halfExtentMm) {
  DetectorParams d;
  d.sampleOrigin = 2500.0;
  d.lineOrigin = 0.5;
  d.sampleSumming = 2.0;
  d.startingSample = 0.5;
  const double pixelsPerMm = 2500.0 / halfExtentMm;
  d.iTransS = {0.0, pixelsPerMm, 1e-3 * pixelsPerMm};
  d.iTransL = {0.0, -1e-3 * pixelsPerMm, pixelsPerMm};
  return makeFocalPlaneAffine(d);
}

template <class M>
void expectCurveBits() {
  SCOPED_TRACE(std::string(M::kDisplayName));
  using Cam = test::Camera<M>;
  const DistortionModel model(M::kType, Cam::coeffs(), Cam::kFocalLengthMm);
  const auto& params = std::get<BoundDistortion<M>>(model.bound()).params;
  const FocalPlaneAffine a = detectorOf(Cam::kHalfExtentMm);
  std::vector<double> s;
  for (int k = 0; k <= 300; ++k) s.push_back(-300.0 + k * (3100.0 / 300.0));
  s.push_back(std::numeric_limits<double>::quiet_NaN());
  s.push_back(1250.25);
  const std::size_t n = s.size();
  test::forEachSimdTarget([&](const std::string&) {
    for (const std::size_t count : {n, std::size_t{0}, std::size_t{5}}) {
      std::vector<double> ux(count, 7.0), uy(count, 7.0), dux(count, 7.0), duy(count, 7.0);
      detectorCurvesBatch(model, a, s.data(), ux.data(), uy.data(), dux.data(), duy.data(),
                          count);
      for (std::size_t k = 0; k < count; ++k) {
        const DetectorCurveOf<double> one = detectorCurveOf<M>(params, a, s[k]);
        ASSERT_TRUE(sameBitsOrNaN(one.u[0], ux[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.u[1], uy[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.du[0], dux[k])) << k;
        ASSERT_TRUE(sameBitsOrNaN(one.du[1], duy[k])) << k;
      }
    }
  });
  // du/ds against central differences of u, inside the detector.
  for (double sample = 10.0; sample < 2500.0; sample += 123.0) {
    const double h = 1e-3;
    const DetectorCurveOf<double> at = detectorCurveOf<M>(params, a, sample);
    const DetectorCurveOf<double> plus = detectorCurveOf<M>(params, a, sample + h);
    const DetectorCurveOf<double> minus = detectorCurveOf<M>(params, a, sample - h);
    for (int j = 0; j < 2; ++j) {
      const double numeric = (plus.u[j] - minus.u[j]) / (2.0 * h);
      EXPECT_NEAR(at.du[j], numeric, 1e-7 * (1.0 + std::abs(numeric))) << sample;
    }
  }
}

TEST(DetectorCurve, BatchGivesTheOnePointBitsUnderEveryTargetForEveryRemoveClosedModel) {
  int models = 0;
  forEachDistortionModel([&](auto model) {
    using M = typename decltype(model)::type;
    if constexpr (M::kClosedForm == distortion::ClosedForm::remove) {
      expectCurveBits<M>();
      ++models;
    }
  });
  EXPECT_GE(models, 4);
}

TEST(DetectorCurve, AModelWithoutAClosedFormRemovalIsRefused) {
  using M = distortion::Transverse;
  const DistortionModel model(M::kType, test::Camera<M>::coeffs(),
                              test::Camera<M>::kFocalLengthMm);
  const FocalPlaneAffine a = detectorOf(test::Camera<M>::kHalfExtentMm);
  double s = 1.0, out[4];
  EXPECT_THROW(detectorCurvesBatch(model, a, &s, out, out + 1, out + 2, out + 3, 1), Error);
}

}  // namespace
}  // namespace swath::line_scan
