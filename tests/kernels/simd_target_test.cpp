// The SIMD target switch (simd_target.h) and the lane kernels under every target this machine
// has: each gives the scalar face's bits, statuses included, for every length (whole vectors,
// partial tails, status blocks) and for NaN and infinite inputs.
#include <gtest/gtest.h>
#include <swath/batch_status.h>
#include <swath/distortion_batch.h>
#include <swath/ellipsoid_batch.h>
#include <swath/focal_plane_batch.h>
#include <swath/geo_transform_batch.h>
#include <swath/jitter_batch.h>
#include <swath/lagrange_batch.h>
#include <swath/utilities.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "bitwise.h"
#include "distortion_test_cameras.h"
#include "simd_targets.h"

namespace swath {
namespace {

using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SimdTarget, BaselineIsAlwaysThereAndEachTargetCanBeForced) {
  const auto targets = availableSimdTargets();
  ASSERT_FALSE(targets.empty());
  EXPECT_EQ(targets.back(), "baseline");
  test::forEachSimdTarget([](const std::string&) {});
}

TEST(SimdTarget, UnknownOrMissingTargetsAreRefusedByName) {
  try {
    setSimdTarget("avx1024");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.getMessage()).find("unknown SIMD target 'avx1024'"), std::string::npos)
        << e.getMessage();
  }
  const auto targets = availableSimdTargets();
  for (const char* name : {"sse4", "avx2", "avx512"}) {
    if (std::find(targets.begin(), targets.end(), name) != targets.end()) continue;
    EXPECT_THROW(setSimdTarget(name), Error) << name << " is not on this CPU";
  }
}

/// An ephemeris of `count` samples of (x, y, z) from t = 10 s every 0.5 s: a smooth orbit-like
/// curve for the Lagrange tests.
std::vector<double> testEphemeris(int count) {
  std::vector<double> values;
  for (int k = 0; k < count; ++k) {
    const double t = 10.0 + 0.5 * k;
    values.insert(values.end(), {3.4e6 * std::cos(1e-2 * t), -2e5 * std::sin(3e-2 * t), t * t});
  }
  return values;
}

/// Inputs with every kind of point: ordinary, NaN, infinite, huge, exact halves of lines.
std::vector<double> mixedInputs(std::size_t n, double lo, double hi, std::uint64_t seed) {
  auto v = test::uniform(n, lo, hi, seed);
  const double specials[] = {kNaN, kInf, -kInf, 1e300, -0.0, 2.5, -2.5, 0.49999999999999994};
  for (std::size_t i = 0; i < n; i += 7) v[i] = specials[(i / 7) % std::size(specials)];
  return v;
}

template <class Batch, class PerPoint>
void expectScalarBits(Batch&& batch, PerPoint&& perPoint, double lo, double hi) {
  for (std::size_t n : {0, 1, 2, 3, 5, 7, 8, 9, 15, 17, 31, 513, 1500}) {
    SCOPED_TRACE(n);
    const auto a = mixedInputs(n, lo, hi, n + 1), b = mixedInputs(n, lo, hi, n + 1000);
    std::vector<double> r0(n, 7.0), r1(n, 7.0);
    std::vector<PointStatus> st(n, PointStatus::singular);
    batch(a, b, r0, r1, st);
    for (std::size_t i = 0; i < n; ++i) {
      double e0, e1;
      PointStatus es;
      perPoint(a[i], b[i], e0, e1, es);
      ASSERT_TRUE(sameBits(e0, r0[i])) << "point " << i;
      ASSERT_TRUE(sameBits(e1, r1[i])) << "point " << i;
      ASSERT_EQ(es, st[i]) << "point " << i;
    }
  }
}

TEST(SimdTarget, AffineKernelsGiveTheScalarBitsUnderEveryTarget) {
  DetectorParams d;
  d.sampleOrigin = 2500.5;
  d.lineOrigin = 0.430442527;
  d.sampleSumming = 2.0;
  d.lineSumming = 1.0;
  d.startingSample = 38.0;
  d.startingLine = 1.5;
  d.iTransS = {0.0, 142.857142857, 0.0013};
  d.iTransL = {0.02, -0.0011, 142.857142857};
  const FocalPlaneAffine affine = makeFocalPlaneAffine(d);
  const GeoTransform gt{-1.2e6, 6.0, 0.25, 3.4e6, -0.125, -6.0};
  const GeoTransformInverse inv = invertGeoTransform(gt);
  auto status = [](double a, double b, double r0, double r1) {
    return closedFormStatus(finite2(a, b), finite2(r0, r1));
  };
  test::forEachSimdTarget([&](const std::string&) {
    expectScalarBits(
        [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
          focalFromPixelBatch(affine, {a, b}, {r0, r1}, st);
        },
        [&](double l, double s, double& x, double& y, PointStatus& st) {
          focalFromPixel(affine, l, s, x, y);
          st = status(l, s, x, y);
        },
        -100.0, 5000.0);
    expectScalarBits(
        [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
          pixelFromFocalBatch(affine, {a, b}, {r0, r1}, st);
        },
        [&](double x, double y, double& l, double& s, PointStatus& st) {
          pixelFromFocal(affine, x, y, l, s);
          st = status(x, y, l, s);
        },
        -20.0, 20.0);
    expectScalarBits(
        [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
          mapFromPixelBatch(gt, {a, b}, {r0, r1}, st);
        },
        [&](double l, double s, double& x, double& y, PointStatus& st) {
          mapFromPixel(gt, l, s, x, y);
          st = status(l, s, x, y);
        },
        0.0, 4096.0);
    expectScalarBits(
        [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
          pixelFromMapBatch(inv, {a, b}, {r0, r1}, st);
        },
        [&](double x, double y, double& l, double& s, PointStatus& st) {
          pixelFromMap(inv, x, y, l, s);
          st = status(x, y, l, s);
        },
        -1.2e6, 3.4e6);
  });
}

TEST(SimdTarget, JitterBothWaysGivesTheScalarBitsUnderEveryTarget) {
  const std::vector<double> lineCoeffs = {1e-9, -2e-6, 4e-3}, sampleCoeffs = {-3e-9, 1e-6, 2e-3};
  std::vector<double> lineTimes(1024);
  for (std::size_t i = 0; i < lineTimes.size(); ++i) lineTimes[i] = 0.01 * static_cast<double>(i);
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  // One that cannot converge (the fixed point cycles) beside ordinary ones.
  const std::vector<double> cycling = {1.0}, none = {0.0};
  const std::vector<double> cyclingTimes = {0.0, 1.0, 0.0, 1.0, 0.0, 1.0};
  const JitterParams q{cycling, none, cyclingTimes};
  test::forEachSimdTarget([&](const std::string&) {
    expectScalarBits(
        [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
          removeJitterBatch(p, {a, b}, {r0, r1}, st);
        },
        [&](double l, double s, double& rl, double& rs, PointStatus& st) {
          removeJitterPoint(p, l, s, rl, rs);
          st = closedFormStatus(finite2(l, s), finite2(rl, rs));
        },
        -5.0, 1030.0);
    for (const JitterParams* params : {&p, &q}) {
      for (int maxIts : {0, 1, 2, 3, 30}) {
        SCOPED_TRACE(maxIts);
        expectScalarBits(
            [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
              addJitterBatch(*params, {a, b}, 1e-9, maxIts, {r0, r1}, st);
            },
            [&](double l, double s, double& rl, double& rs, PointStatus& st) {
              const bool converged = addJitterPoint(*params, l, s, 1e-9, maxIts, rl, rs);
              st = !finite2(l, s) ? PointStatus::invalidInput
                   : converged    ? PointStatus::ok
                                  : PointStatus::notConverged;
            },
            -5.0, 8.0);
      }
    }
  });
}

// A NaN line beside a finite sample (mixedInputs pairs NaN with NaN): its jitter is the
// polynomials' at a NaN time, which the table keeps after the last line's, so its sample
// comes out NaN too; and a NaN sample beside a finite line. Both ways, from the table (1500
// points, 1024 lines) and from the polynomials (9 points), under every target.
TEST(SimdTarget, JitterOfANaNLineBesideAFiniteSampleIsTheScalarFacesUnderEveryTarget) {
  const std::vector<double> lineCoeffs = {1e-9, -2e-6, 4e-3}, sampleCoeffs = {-3e-9, 1e-6, 2e-3};
  std::vector<double> lineTimes(1024);
  for (std::size_t i = 0; i < lineTimes.size(); ++i) lineTimes[i] = 0.01 * static_cast<double>(i);
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  test::forEachSimdTarget([&](const std::string& target) {
    for (std::size_t n : {9, 1500}) {
      SCOPED_TRACE(::testing::Message() << target << ", " << n << " points");
      auto line = test::uniform(n, -5.0, 1030.0, n), sample = test::uniform(n, 0.0, 2048.0, n + 1);
      for (std::size_t i = 0; i < n; i += 3) line[i] = kNaN;
      for (std::size_t i = 1; i < n; i += 5) sample[i] = kNaN;
      std::vector<double> r0(n), r1(n), a0(n), a1(n);
      std::vector<PointStatus> st(n), ast(n);
      removeJitterBatch(p, {line, sample}, {r0, r1}, st);
      addJitterBatch(p, {line, sample}, 1e-9, 5, {a0, a1}, ast);
      for (std::size_t i = 0; i < n; ++i) {
        double e0, e1;
        removeJitterPoint(p, line[i], sample[i], e0, e1);
        ASSERT_TRUE(sameBits(e0, r0[i])) << "point " << i;
        ASSERT_TRUE(sameBits(e1, r1[i])) << "point " << i;
        ASSERT_EQ(st[i], closedFormStatus(finite2(line[i], sample[i]), finite2(e0, e1)));
        const bool converged = addJitterPoint(p, line[i], sample[i], 1e-9, 5, e0, e1);
        ASSERT_TRUE(sameBits(e0, a0[i])) << "point " << i;
        ASSERT_TRUE(sameBits(e1, a1[i])) << "point " << i;
        ASSERT_EQ(ast[i], !finite2(line[i], sample[i]) ? PointStatus::invalidInput
                          : converged                 ? PointStatus::ok
                                                      : PointStatus::notConverged);
      }
      EXPECT_TRUE(std::isnan(r1[0])) << "a NaN line's sample";
    }
  });
}

// Points that take more than the unchecked steps finish one by one (jitter_lanes.cpp); here
// every iterate after the first step lies on a half line (1.5, 2.5, 1.25, 1.5, ...: the
// jitter is the line time, 0.5, 1.5 and 0.25 on the three lines), so the nearest line's
// rounding of halves decides each later step, and the cycle never converges.
TEST(SimdTarget, AddJitterRoundsHalfLinesInItsLaterStepsAsTheScalarFaceUnderEveryTarget) {
  const std::vector<double> lineCoeffs = {1.0}, sampleCoeffs = {0.0};
  const std::vector<double> lineTimes = {0.5, 1.5, 0.25};
  const JitterParams p{lineCoeffs, sampleCoeffs, lineTimes};
  test::forEachSimdTarget([&](const std::string& target) {
    const std::size_t n = 40;
    std::vector<double> line(n, 1.0), sample(n, 10.0);
    for (int maxIts : {3, 4, 7}) {
      SCOPED_TRACE(::testing::Message() << target << ", maxIts " << maxIts);
      std::vector<double> r0(n), r1(n);
      std::vector<PointStatus> st(n);
      addJitterBatch(p, {line, sample}, 1e-9, maxIts, {r0, r1}, st);
      double e0, e1;
      const bool converged = addJitterPoint(p, 1.0, 10.0, 1e-9, maxIts, e0, e1);
      EXPECT_FALSE(converged);
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_TRUE(sameBits(e0, r0[i])) << "point " << i;
        ASSERT_TRUE(sameBits(e1, r1[i])) << "point " << i;
        ASSERT_EQ(st[i], PointStatus::notConverged) << "point " << i;
      }
    }
  });
}

// Lagrange at every order limit (odd ones lowered), on ephemerides from 2 samples (order 2
// only) to 40, at times inside, at and beyond both ends (the lower orders near the ends, the
// last sample read), NaN, infinite and huge: the scalar face's bits and statuses.
// Inside the data the batch evaluates each interval's polynomial in powers of tau
// (lagrange_power_form.h), not the scalar face's Lagrange form: the same polynomial, so within
// 1e-12 relative of the scalar face (the rule; measured: a few ulps), and the same
// bits under every target. Beyond the data, and for non-finite times, the scalar face's bits.
TEST(SimdTarget, LagrangeAgreesWithTheScalarFaceUnderEveryTarget) {
  std::vector<std::vector<double>> firstTarget;
  bool first = true;
  test::forEachSimdTarget([&](const std::string& target) {
    std::size_t run = 0;
    for (int count : {2, 3, 5, 9, 40}) {
      const std::vector<double> values = testEphemeris(count);
      const EquallySpacedSamples samples{values, count, 3, 10.0, 0.5};
      const double end = 10.0 + 0.5 * (count - 1);
      for (int order : {2, 3, 4, 6, 7, 8, 12}) {
        SCOPED_TRACE(::testing::Message() << target << ", " << count << " samples, order " << order);
        for (std::size_t n : {0, 1, 3, 5, 8, 9, 17, 513}) {
          const auto t = mixedInputs(n, 9.0, end + 1.0, n + 77);
          std::vector<double> x(n, 7.0), y(n, 7.0), z(n, 7.0);
          std::vector<PointStatus> st(n, PointStatus::singular);
          lagrangeInterpBatch(samples, t, order, {x, y, z}, st);
          for (std::size_t i = 0; i < n; ++i) {
            double e[3];
            lagrangeInterp(count, values.data(), 10.0, 0.5, t[i], 3, order, e);
            const double got[3] = {x[i], y[i], z[i]};
            const bool inside = t[i] >= 10.0 && t[i] <= end;
            for (int c = 0; c < 3; ++c) {
              if (inside) {
                ASSERT_LE(std::abs(got[c] - e[c]), 1e-12 * std::abs(e[c]))
                    << "point " << i << " of " << n << ", t " << t[i] << ", component " << c;
              } else {
                ASSERT_TRUE(sameBits(e[c], got[c])) << "point " << i << " of " << n << ", t " << t[i];
              }
            }
            ASSERT_EQ(st[i], closedFormStatus(std::isfinite(t[i]), finite3(e[0], e[1], e[2])));
          }
          for (const auto* v : {&x, &y, &z}) {
            if (first) {
              firstTarget.push_back(*v);
            } else {
              const auto& expected = firstTarget[run];
              for (std::size_t i = 0; i < n; ++i) {
                ASSERT_TRUE(sameBits(expected[i], (*v)[i])) << "point " << i << " of " << n;
              }
            }
            ++run;
          }
        }
      }
    }
    first = false;
  });
}

// A batch whose table covers every interval runs blocks of times that all lie inside the data
// in two passes (every vector's powers and form addresses, then the polynomials, on AVX2 with
// the coordinates transposed in registers; lagrange_lanes.cpp), and any other block vector by
// vector. Both give the bits of slices smaller than the table (vector by vector only), under
// every target: whole blocks, blocks with one point beyond the data or NaN, a tail, and a
// batch large enough to prefetch its outputs (2^15 points and more).
TEST(SimdTarget, LagrangeBlocksGiveTheVectorPathsBitsUnderEveryTarget) {
  const int count = 40;
  const std::vector<double> values = testEphemeris(count);
  const EquallySpacedSamples samples{values, count, 3, 10.0, 0.5};
  const double end = 10.0 + 0.5 * (count - 1);
  test::forEachSimdTarget([&](const std::string& target) {
    for (std::size_t n : {std::size_t{64 * 6 + 9}, std::size_t{40000}}) {
      auto t = test::uniform(n, 10.0, end, n);
      t[70] = end + 1.0;
      t[200] = kNaN;
      t[n - 1] = end;
      for (int order : {2, 4, 6, 8}) {
        SCOPED_TRACE(::testing::Message() << target << ", " << n << " points, order " << order);
        std::vector<double> x(n), y(n), z(n), sx(n), sy(n), sz(n);
        std::vector<PointStatus> st(n), sst(n);
        lagrangeInterpBatch(samples, t, order, {x, y, z}, st);
        constexpr std::size_t kSlice = 16;  // fewer points than the 39 intervals: no table
        for (std::size_t b = 0; b < n; b += kSlice) {
          const std::size_t e = std::min(n, b + kSlice);
          const auto cut = [&](std::vector<double>& v) { return std::span(v).subspan(b, e - b); };
          lagrangeInterpBatch(samples, std::span<const double>(t).subspan(b, e - b), order,
                              {cut(sx), cut(sy), cut(sz)}, std::span(sst).subspan(b, e - b));
        }
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_TRUE(sameBits(sx[i], x[i])) << "point " << i << ", t " << t[i];
          ASSERT_TRUE(sameBits(sy[i], y[i])) << "point " << i << ", t " << t[i];
          ASSERT_TRUE(sameBits(sz[i], z[i])) << "point " << i << ", t " << t[i];
          ASSERT_EQ(sst[i], st[i]) << "point " << i;
          if (i % 97 != 0 || !(t[i] <= end)) continue;
          double e[3];
          lagrangeInterp(count, values.data(), 10.0, 0.5, t[i], 3, order, e);
          ASSERT_LE(std::abs(x[i] - e[0]), 1e-12 * std::abs(e[0])) << "point " << i;
          ASSERT_LE(std::abs(y[i] - e[1]), 1e-12 * std::abs(e[1])) << "point " << i;
          ASSERT_LE(std::abs(z[i] - e[2]), 1e-12 * std::abs(e[2])) << "point " << i;
        }
        EXPECT_EQ(st[200], PointStatus::invalidInput);
      }
    }
  });
}

// Every distortion model both ways, at the default and the tight tolerances and with an
// iteration cap of 1 (lanes that stop at different steps), over the detector, far outside it,
// and non-finite points: the one-point face's bits and statuses under every target.
TEST(SimdTarget, DistortionBothWaysGivesTheScalarBitsUnderEveryTarget) {
  SolveOptions tight;
  tight.precision = 1e-12;
  tight.tolerance = 1e-12;
  SolveOptions capped;
  capped.maxIterations = 1;
  test::forEachSimdTarget([&](const std::string&) {
    forEachDistortionModel([&](auto tag) {
      using M = typename decltype(tag)::type;
      SCOPED_TRACE(std::string(M::kIsdKey));
      const DistortionModel model = test::cameraModel<M>();
      const double r = 3.0 * test::Camera<M>::kHalfExtentMm;
      for (const SolveOptions& options : {SolveOptions{}, tight, capped}) {
        for (const bool remove : {true, false}) {
          SCOPED_TRACE(remove ? "remove" : "apply");
          expectScalarBits(
              [&](auto& a, auto& b, auto& r0, auto& r1, auto& st) {
                if (remove) {
                  removeDistortionBatch(model, {a, b}, {r0, r1}, st, options);
                } else {
                  applyDistortionBatch(model, {a, b}, {r0, r1}, st, options);
                }
              },
              [&](double x, double y, double& rx, double& ry, PointStatus& st) {
                const DistortionPoint p = remove ? removeDistortionPoint(model, x, y, options)
                                                 : applyDistortionPoint(model, x, y, options);
                rx = p.x;
                ry = p.y;
                st = p.status;
              },
              -r, r);
        }
      }
    });
  });
}

/// Body-fixed points of every kind for an ellipsoid with semi-axes (a, b): a shell within 30 km
/// of a Mars-sized surface (scaled), deep inside, next to the centre, on the polar axis, in
/// the equatorial plane, tiny and huge magnitudes, NaN and infinities.
void mixedBodyPoints(std::size_t n, double a, double b, std::uint64_t seed,
                     std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) {
  const double r = std::max(a, b);
  x = test::uniform(n, -r, r, seed);
  y = test::uniform(n, -r, r, seed + 1);
  z = test::uniform(n, -r, r, seed + 2);
  const auto shell = test::uniform(n, -0.01 * r, 0.01 * r, seed + 3);
  for (std::size_t i = 0; i < n; ++i) {
    const double length = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
    if (i % 4 != 3 && length > 0.0) {
      const double scale = (a + shell[i]) / length;
      x[i] *= scale;
      y[i] *= scale;
      z[i] *= scale * (b / a);
    }
    switch (i % 23) {
      case 1: x[i] = 0.0; y[i] = -0.0; break;                  // on the polar axis
      case 5: z[i] = 0.0; break;                               // in the equatorial plane
      case 8: x[i] *= 1e-9; y[i] *= 1e-9; z[i] *= 1e-9; break;  // next to the centre
      case 10: x[i] = 1e-200; break;                           // a square that underflows
      case 12: y[i] = kNaN; break;
      case 14: z[i] = kInf; break;
      case 16: x[i] = 1e300; break;
      case 18: x[i] = 1e-16; y[i] = 0.0; break;                 // a femtometre off the axis
      case 20: z[i] = 1e-17; break;                            // just off the equator
      default: break;
    }
  }
}

TEST(SimdTarget, EllipsoidHeightsGiveTheScalarBitsUnderEveryTarget) {
  struct Body {
    double a, b;
  };
  // Mars (m), the Moon (a sphere), Mars in km, a very oblate body and a prolate one.
  const Body bodies[] = {{3396190.0, 3376200.0}, {1737400.0, 1737400.0}, {3396.19, 3376.2},
                         {1.0e6, 5.0e5},         {2.0e5, 3.0e5}};
  test::forEachSimdTarget([&](const std::string&) {
    for (const Body& body : bodies) {
      for (const double precision : {1e-3, 1e-9, 0.0}) {
        for (const int maxIterations : {kEllipsoidMaxIterations, 1, 0}) {
          for (std::size_t n : {0, 1, 3, 5, 8, 9, 17, 1500}) {
            SCOPED_TRACE(::testing::Message() << "a " << body.a << " b " << body.b << " precision "
                                              << precision << " maxIterations " << maxIterations
                                              << " n " << n);
            std::vector<double> x, y, z;
            mixedBodyPoints(n, body.a, body.b, n + 7, x, y, z);
            std::vector<double> h(n, 7.0), achieved(n, 7.0);
            std::vector<PointStatus> st(n, PointStatus::singular);
            ellipsoidHeightBatch({body.a, body.b}, {x, y, z}, precision, h, achieved, st,
                                 maxIterations);
            for (std::size_t i = 0; i < n; ++i) {
              const EllipsoidHeight e =
                  geodeticHeight(x[i], y[i], z[i], body.a, body.b, precision, maxIterations);
              ASSERT_TRUE(sameBits(e.heightM, h[i])) << "point " << i;
              ASSERT_TRUE(sameBits(e.achievedPrecisionM, achieved[i])) << "point " << i;
              ASSERT_EQ(e.status, st[i]) << "point " << i;
            }
          }
        }
      }
    }
  });
}

TEST(SimdTarget, BodyFromGeodeticGivesTheScalarBitsUnderEveryTarget) {
  const double specials[] = {kNaN, kInf, -kInf, -0.0, 1.5707963267948966, -1.5707963267948966,
                             kSinCosPolynomialRange, 2.0 * kSinCosPolynomialRange, 1e300};
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 2, 3, 5, 8, 9, 17, 513, 1500}) {
      SCOPED_TRACE(n);
      auto lat = test::uniform(n, -1.5707963267948966, 1.5707963267948966, n + 1);
      auto lon = test::uniform(n, -7.0, 7.0, n + 2);
      auto h = test::uniform(n, -8e3, 2.1e4, n + 3);
      for (std::size_t i = 0; i < n; i += 5) {
        const double special = specials[(i / 5) % std::size(specials)];
        if ((i / 5) % 3 == 0) lat[i] = special;
        if ((i / 5) % 3 == 1) lon[i] = special;
        if ((i / 5) % 3 == 2) h[i] = special;
      }
      std::vector<double> x(n, 7.0), y(n, 7.0), z(n, 7.0);
      std::vector<PointStatus> st(n, PointStatus::singular);
      bodyFromGeodeticBatch({3396190.0, 3376200.0}, lat, lon, h, {x, y, z}, st);
      for (std::size_t i = 0; i < n; ++i) {
        const EcefVector p = bodyFromGeodetic(lat[i], lon[i], h[i], 3396190.0, 3376200.0);
        ASSERT_TRUE(sameBits(p.x, x[i])) << "point " << i;
        ASSERT_TRUE(sameBits(p.y, y[i])) << "point " << i;
        ASSERT_TRUE(sameBits(p.z, z[i])) << "point " << i;
        ASSERT_EQ(closedFormStatus(finite3(lat[i], lon[i], h[i]), finite3(p.x, p.y, p.z)), st[i])
            << "point " << i;
      }
    }
  });
}

}  // namespace
}  // namespace swath
