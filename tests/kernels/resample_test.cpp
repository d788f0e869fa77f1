// Image resampling at CSM image coordinates against hand-computed values: nearest picks the
// containing pixel (floor, edges owned by the last row and column), bilinear is exact on planes,
// Keys' cubic (a = -0.5) has the published weights and reproduces quadratics away from the
// edges; nodata spreads only to the points that need it; windows read what the whole image
// would give; the batch equals the per-point face bit for bit.

#include <swath/error.h>
#include <swath/resample.h>

#include <gtest/gtest.h>

#include "bitwise.h"
#include "simd_targets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace swath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A lines x samples image with pixel (i, j) = f(i + 0.5, j + 0.5), i.e. f at its centre.
template <class F>
std::vector<float> imageOf(int lines, int samples, F f) {
  std::vector<float> v(static_cast<std::size_t>(lines) * samples);
  for (int i = 0; i < lines; ++i) {
    for (int j = 0; j < samples; ++j) v[static_cast<std::size_t>(i) * samples + j] = static_cast<float>(f(i + 0.5, j + 0.5));
  }
  return v;
}

/// Deterministic uniform numbers in [0, 1).
struct Lcg {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  double operator()() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1p-53;
  }
};

// 3 x 4 image, pixel (i, j) = 10 i + j.
std::vector<float> small() {
  return {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23};
}

TEST(Resample, NearestTakesTheContainingPixelAndTheLowerRightOnBoundaries) {
  const std::vector<float> px = small();
  const ImageWindow w = ImageWindow::whole(px, 3, 4);
  const auto at = [&](double l, double s) { return resampleAt<ResampleMethod::nearest>(w, l, s); };
  EXPECT_EQ(at(0.0, 0.0), 0.0);     // the top-left corner of the image
  EXPECT_EQ(at(0.5, 0.5), 0.0);     // pixel (0, 0)'s centre
  EXPECT_EQ(at(0.999, 1.999), 1.0); // still row 0, column 1
  EXPECT_EQ(at(1.0, 2.0), 12.0);    // on the boundary: row 1, column 2
  EXPECT_EQ(at(2.5, 3.5), 23.0);
  EXPECT_EQ(at(3.0, 4.0), 23.0);    // the bottom-right corner belongs to the last pixel
  EXPECT_EQ(at(3.0, 0.2), 20.0);
  EXPECT_TRUE(std::isnan(at(3.0 + 1e-12, 1.0)));
  EXPECT_TRUE(std::isnan(at(1.0, -1e-12)));
  EXPECT_TRUE(std::isnan(at(1.0, 4.0 + 1e-12)));
  EXPECT_TRUE(std::isnan(at(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(at(1.0, std::numeric_limits<double>::infinity())));
}

TEST(Resample, BilinearHandComputed) {
  const std::vector<float> px = small();
  const ImageWindow w = ImageWindow::whole(px, 3, 4);
  const auto at = [&](double l, double s) { return resampleAt<ResampleMethod::bilinear>(w, l, s); };
  // (1.25, 2.0): rows 0 and 1 with weights 0.25, 0.75; columns 1 and 2 with 0.5, 0.5:
  // 0.25 (0.5 * 1 + 0.5 * 2) + 0.75 (0.5 * 11 + 0.5 * 12) = 0.375 + 8.625 = 9.
  EXPECT_DOUBLE_EQ(at(1.25, 2.0), 9.0);
  // At a pixel centre: the pixel.
  EXPECT_EQ(at(1.5, 2.5), 12.0);
  // The outer half pixel is the edge pixel's (clamped), along either axis.
  EXPECT_EQ(at(0.2, 0.5), 0.0);
  EXPECT_EQ(at(0.0, 0.0), 0.0);
  EXPECT_EQ(at(3.0, 4.0), 23.0);
  EXPECT_DOUBLE_EQ(at(2.9, 1.0), 20.5);  // bottom row, halfway between columns 0 and 1
  EXPECT_TRUE(std::isnan(at(-0.01, 1.0)));
}

TEST(Resample, BilinearIsExactOnAPlane) {
  const int lines = 17, samples = 23;
  const auto f = [](double l, double s) { return 2.0 * l - 3.0 * s + 7.0; };
  const std::vector<float> px = imageOf(lines, samples, f);  // small integers-and-halves: exact
  const ImageWindow w = ImageWindow::whole(px, lines, samples);
  Lcg rnd;
  for (int k = 0; k < 2000; ++k) {
    const double l = rnd() * lines;
    const double s = rnd() * samples;
    // Outside the pixel centres' span the edge is replicated: f at the clamped point.
    const double expected = f(std::clamp(l, 0.5, lines - 0.5), std::clamp(s, 0.5, samples - 0.5));
    EXPECT_NEAR(resampleAt<ResampleMethod::bilinear>(w, l, s), expected, 1e-12 * 100.0)
        << l << ", " << s;
  }
}

TEST(Resample, KeysWeightsArePublishedKernelAndSumToOne) {
  // t = 0.25, by hand from W(1.25), W(0.25), W(0.75), W(1.75) with a = -0.5.
  double w[4];
  keysWeights(0.25, w);
  EXPECT_EQ(w[0], -0.0703125);
  EXPECT_EQ(w[1], 0.8671875);
  EXPECT_EQ(w[2], 0.2265625);
  EXPECT_EQ(w[3], -0.0234375);
  keysWeights(0.5, w);  // the midpoint: (-1, 9, 9, -1) / 16
  EXPECT_EQ(w[0], -1.0 / 16);
  EXPECT_EQ(w[1], 9.0 / 16);
  EXPECT_EQ(w[2], 9.0 / 16);
  EXPECT_EQ(w[3], -1.0 / 16);
  keysWeights(0.0, w);  // interpolating: only the centre tap
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 1.0);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_EQ(w[3], 0.0);
  EXPECT_EQ(keysKernel(0.0), 1.0);
  EXPECT_EQ(keysKernel(1.0), 0.0);
  EXPECT_EQ(keysKernel(2.0), 0.0);
  EXPECT_EQ(keysKernel(3.0), 0.0);
  Lcg rnd;
  for (int k = 0; k < 1000; ++k) {
    const double t = rnd();
    keysWeights(t, w);
    EXPECT_NEAR(w[0], keysKernel(1.0 + t), 1e-15);
    EXPECT_NEAR(w[1], keysKernel(t), 1e-15);
    EXPECT_NEAR(w[2], keysKernel(1.0 - t), 1e-15);
    EXPECT_NEAR(w[3], keysKernel(2.0 - t), 1e-15);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-15);
  }
}

TEST(Resample, CubicHandComputed) {
  // One row of cubes 0, 1, 8, 27 at columns 0..3. At sample 1.75 (u = 1.25: t = 0.25 after
  // column 1) the taps are columns 0..3 with the weights above:
  // 0.8671875 * 1 + 0.2265625 * 8 - 0.0234375 * 27 = 2.046875 (Keys is not exact for cubics:
  // 1.25^3 = 1.953125).
  const std::vector<float> px = {0, 1, 8, 27};
  const ImageWindow w = ImageWindow::whole(px, 1, 4);
  EXPECT_EQ(resampleAt<ResampleMethod::cubic>(w, 0.5, 1.75), 2.046875);
  // Midway between columns 1 and 2: (-0 + 9 + 72 - 27) / 16 = 3.375.
  EXPECT_EQ(resampleAt<ResampleMethod::cubic>(w, 0.5, 2.0), 3.375);
  // Near the left edge the tap before column 0 is column 0 again: at sample 0.75 (u = 0.25,
  // i0 = 0) the taps are columns 0, 0, 1, 2: -0.0703125 * 0 + 0.8671875 * 0 + 0.2265625 * 1
  // - 0.0234375 * 8 = 0.0390625.
  EXPECT_EQ(resampleAt<ResampleMethod::cubic>(w, 0.5, 0.75), 0.0390625);
  EXPECT_EQ(resampleAt<ResampleMethod::cubic>(w, 0.5, 2.5), 8.0);
}

TEST(Resample, CubicReproducesQuadraticsAwayFromTheEdges) {
  const int lines = 12, samples = 15;
  const auto q = [](double l, double s) {
    return 0.3 * l * l - 0.2 * l * s + 0.1 * s * s + l - 2.0 * s + 5.0;
  };
  // Stored as float, the pixels carry their rounding: the tolerance is that rounding.
  const std::vector<float> px = imageOf(lines, samples, q);
  const ImageWindow w = ImageWindow::whole(px, lines, samples);
  Lcg rnd;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double l = 1.5 + rnd() * (lines - 3.0);
    const double s = 1.5 + rnd() * (samples - 3.0);
    const double v = resampleAt<ResampleMethod::cubic>(w, l, s);
    worst = std::max(worst, std::abs(v - q(l, s)));
  }
  // Values reach about 70: float rounding is ~4e-6 and the weights' absolute values sum to
  // at most ~1.3 per axis; an interpolant that missed quadratics would be off by ~0.01-1.
  EXPECT_LT(worst, 1e-4);
  // A cubic is not reproduced: the test above can tell.
  const std::vector<float> cubic = imageOf(lines, samples, [](double l, double) { return l * l * l; });
  const ImageWindow wc = ImageWindow::whole(cubic, lines, samples);
  EXPECT_GT(std::abs(resampleAt<ResampleMethod::cubic>(wc, 5.75, 5.0) - 5.25 * 5.25 * 5.25), 1e-3);
}

TEST(Resample, BilinearMissesCurvature) {
  // Bilinear on a quadratic misses by the curvature: between pixel centres 0.5 and 1.5 of
  // l^2, at l = 1: (0.25 + 2.25) / 2 = 1.25, not 1.
  const std::vector<float> px = imageOf(4, 1, [](double l, double) { return l * l; });
  const ImageWindow w = ImageWindow::whole(px, 4, 1);
  EXPECT_DOUBLE_EQ(resampleAt<ResampleMethod::bilinear>(w, 1.0, 0.5), 1.25);
}

TEST(Resample, NodataReachesOnlyThePointsThatNeedIt) {
  std::vector<float> px = imageOf(6, 6, [](double l, double s) { return l + s; });
  px[2 * 6 + 3] = std::numeric_limits<float>::quiet_NaN();  // pixel (2, 3), centre (2.5, 3.5)
  const ImageWindow w = ImageWindow::whole(px, 6, 6);
  for (ResampleMethod m : {ResampleMethod::nearest, ResampleMethod::bilinear, ResampleMethod::cubic}) {
    EXPECT_TRUE(std::isnan(resampleAt(m, w, 2.5, 3.5)));
    // A neighbour's centre needs only that neighbour, whatever the method.
    EXPECT_EQ(resampleAt(m, w, 2.5, 4.5), 7.0);
    EXPECT_EQ(resampleAt(m, w, 1.5, 3.5), 5.0);
    EXPECT_EQ(resampleAt(m, w, 3.5, 2.5), 6.0);
  }
  // Between the nodata pixel and its neighbour: bilinear and cubic need it, nearest does not.
  EXPECT_TRUE(std::isnan(resampleAt(ResampleMethod::bilinear, w, 2.5, 4.0)));
  EXPECT_TRUE(std::isnan(resampleAt(ResampleMethod::cubic, w, 2.5, 4.0)));
  EXPECT_EQ(resampleAt(ResampleMethod::nearest, w, 2.5, 4.0), 7.0);
  // Bilinear does not reach two pixels away; cubic does (its second ring), bilinear not.
  EXPECT_DOUBLE_EQ(resampleAt(ResampleMethod::bilinear, w, 2.5, 5.0), 7.5);
  EXPECT_TRUE(std::isnan(resampleAt(ResampleMethod::cubic, w, 2.5, 5.0)));
  EXPECT_TRUE(std::isfinite(resampleAt(ResampleMethod::cubic, w, 2.5, 5.5)));
}

TEST(Resample, WindowsGiveTheWholeImagesValuesInsideTheirSupport) {
  const int lines = 40, samples = 50;
  const std::vector<float> px = imageOf(lines, samples, [](double l, double s) {
    return std::sin(0.3 * l) * std::cos(0.2 * s) + 0.01 * l * s;
  });
  const ImageWindow whole = ImageWindow::whole(px, lines, samples);
  Lcg rnd;
  for (ResampleMethod m : {ResampleMethod::nearest, ResampleMethod::bilinear, ResampleMethod::cubic}) {
    for (int trial = 0; trial < 50; ++trial) {
      // A random box of points, possibly touching the image's edges.
      double l0 = rnd() * lines, l1 = rnd() * lines, s0 = rnd() * samples, s1 = rnd() * samples;
      if (trial % 5 == 0) l0 = 0.0;
      if (trial % 7 == 0) s1 = samples;
      if (l0 > l1) std::swap(l0, l1);
      if (s0 > s1) std::swap(s0, s1);
      const IndexRange rows = resampleSupport(m, l0, l1, lines);
      const IndexRange cols = resampleSupport(m, s0, s1, samples);
      ASSERT_LE(rows.first, rows.last);
      ASSERT_LE(cols.first, cols.last);
      // The window as its own buffer, so that reading outside it would read garbage or fault.
      const int wr = rows.last - rows.first + 1, wc = cols.last - cols.first + 1;
      std::vector<float> buf(static_cast<std::size_t>(wr) * wc);
      for (int i = 0; i < wr; ++i) {
        for (int j = 0; j < wc; ++j) {
          buf[static_cast<std::size_t>(i) * wc + j] =
              px[static_cast<std::size_t>(rows.first + i) * samples + cols.first + j];
        }
      }
      const ImageWindow win{buf.data(), wc, rows.first, cols.first, wr, wc, lines, samples};
      for (int k = 0; k < 40; ++k) {
        const double l = l0 + rnd() * (l1 - l0);
        const double s = s0 + rnd() * (s1 - s0);
        const double a = resampleAt(m, whole, l, s);
        const double b = resampleAt(m, win, l, s);
        EXPECT_EQ(a, b) << static_cast<int>(m) << " at " << l << ", " << s;
      }
    }
  }
  // A window smaller than the support is still only read inside (clamped), never outside.
  const ImageWindow one{px.data() + 10 * samples + 10, samples, 10, 10, 1, 1, lines, samples};
  EXPECT_EQ(resampleAt(ResampleMethod::cubic, one, 30.0, 30.0), px[10 * samples + 10]);
}

TEST(Resample, SupportOfEachMethod) {
  // Nearest: the containing pixels; bilinear: one more below the upper; cubic: one more each side.
  IndexRange r = resampleSupport(ResampleMethod::nearest, 2.3, 5.0, 10);
  EXPECT_EQ(r.first, 2);
  EXPECT_EQ(r.last, 5);
  r = resampleSupport(ResampleMethod::bilinear, 2.3, 5.0, 10);
  EXPECT_EQ(r.first, 1);
  EXPECT_EQ(r.last, 5);
  r = resampleSupport(ResampleMethod::cubic, 2.3, 5.0, 10);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 6);
  r = resampleSupport(ResampleMethod::cubic, 0.0, 10.0, 10);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 9);
  r = resampleSupport(ResampleMethod::bilinear, kNaN, 3.0, 10);
  EXPECT_LT(r.last, r.first);
}

TEST(Resample, BatchEqualsPerPointAndWritesNodata) {
  const int lines = 20, samples = 30;
  std::vector<float> px = imageOf(lines, samples, [](double l, double s) { return l * 0.7 - s * s * 0.01; });
  px[5 * samples + 7] = std::numeric_limits<float>::quiet_NaN();
  const ImageWindow w = ImageWindow::whole(px, lines, samples);
  Lcg rnd;
  std::vector<double> l(500), s(500);
  for (std::size_t i = 0; i < l.size(); ++i) {
    l[i] = -1.0 + rnd() * (lines + 2.0);
    s[i] = -1.0 + rnd() * (samples + 2.0);
  }
  l[3] = 5.5;
  s[3] = 7.5;  // the nodata pixel
  s[4] = kNaN;
  std::vector<float> out(l.size());
  for (ResampleMethod m : {ResampleMethod::nearest, ResampleMethod::bilinear, ResampleMethod::cubic}) {
    resampleBatch(m, w, LineSampleIn{l, s}, out, -9999.0f);
    std::size_t nodata = 0;
    for (std::size_t i = 0; i < l.size(); ++i) {
      const double v = resampleAt(m, w, l[i], s[i]);
      if (std::isnan(v)) {
        EXPECT_EQ(out[i], -9999.0f);
        ++nodata;
      } else {
        EXPECT_EQ(out[i], static_cast<float>(v));
      }
    }
    EXPECT_GE(nodata, 2u);
    EXPECT_LT(nodata, l.size() / 4);
  }
  std::vector<float> shortOut(3);
  EXPECT_THROW(resampleBatch(ResampleMethod::nearest, w, LineSampleIn{l, s}, shortOut, 0.0f),
               Error);
}

TEST(Resample, BilinearBatchGivesThePerPointBitsUnderEveryTarget) {
  const int lines = 37, samples = 53;
  std::vector<float> px =
      imageOf(lines, samples, [](double l, double s) { return 1e3 + l * 0.7 - s * s * 0.01; });
  px[5 * samples + 7] = std::numeric_limits<float>::quiet_NaN();
  px[36 * samples + 52] = std::numeric_limits<float>::quiet_NaN();  // the last pixel
  // The whole image, and a window of it (rows 4 to 29, columns 6 to 45) read through a stride.
  const ImageWindow whole = ImageWindow::whole(px, lines, samples);
  const ImageWindow window = [&] {
    ImageWindow w = whole;
    w.firstLine = 4;
    w.firstSample = 6;
    w.rows = 26;
    w.columns = 40;
    w.pixels = px.data() + 4 * samples + 6;
    return w;
  }();
  Lcg rnd;
  test::forEachSimdTarget([&](const std::string&) {
    for (std::size_t n : {0, 1, 3, 4, 5, 17, 1000}) {
      SCOPED_TRACE(n);
      std::vector<double> l(n), s(n);
      for (std::size_t i = 0; i < n; ++i) {
        l[i] = -1.0 + rnd() * (lines + 2.0);
        s[i] = -1.0 + rnd() * (samples + 2.0);
      }
      // Pixel centres (zero weights beside a nodata pixel), the edges, outside, NaN.
      if (n > 4) {
        l[0] = 5.5;
        s[0] = 6.5;  // pixel (5, 6), with (5, 7) beside it at weight 0
        l[1] = 5.5;
        s[1] = 7.5;
        l[2] = 0.0;
        s[2] = samples;
        l[3] = lines;
        s[3] = 0.25;
        l[4] = std::nan("");
      }
      if (n > 16) {
        l[16] = lines + 1e-9;
        s[15] = -1e-300;
      }
      for (const ImageWindow* w : {&whole, &window}) {
        std::vector<float> out(n, 7.0f);
        resampleBatch(ResampleMethod::bilinear, *w, LineSampleIn{l, s}, out, -9999.0f);
        for (std::size_t i = 0; i < n; ++i) {
          const double v = resampleAt<ResampleMethod::bilinear>(*w, l[i], s[i]);
          const float want = std::isnan(v) ? -9999.0f : static_cast<float>(v);
          ASSERT_TRUE(test::sameBits(want, out[i])) << "point " << i << ": " << want << " "
                                                    << out[i];
        }
        if (n > 4) {
          EXPECT_NE(out[0], -9999.0f);  // beside the nodata pixel, not needing it
          EXPECT_EQ(out[1], -9999.0f);  // on it
          EXPECT_EQ(out[4], -9999.0f);
        }
      }
    }
  });
}

}  // namespace
}  // namespace swath
