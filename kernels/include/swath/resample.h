#pragma once
/// Interpolating a single-band float image at CSM image coordinates: nearest neighbour,
/// bilinear and cubic convolution, per point, for the orthoimage pipeline (and any other that
/// samples an image at the (line, sample) a sensor model gives).
///
/// Coordinates. CSM's: pixel (row i, column j) covers [i, i + 1) x [j, j + 1) and has its
/// centre at (line, sample) = (i + 0.5, j + 0.5), which is also GDAL's pixel/line convention.
/// A point is resampled when it lies in [0, lines] x [0, samples] (the image's outer edges
/// included); anywhere else, or for a non-finite coordinate, the result is NaN.
///
/// Methods (each separable: the same 1-D weights along lines and along samples):
/// - nearest: the pixel that contains the point, floor(line), floor(sample); a point on the
///   boundary between two pixels takes the lower-right one (floor), as GDAL's warper does.
///   The last row and column also own the image's bottom and right edges.
/// - bilinear: with u = coordinate - 0.5 = i0 + t (i0 = floor(u), 0 <= t < 1), weights
///   (1 - t, t) on pixels i0 and i0 + 1. Exact (to rounding) for an image that is a plane in
///   (line, sample).
/// - cubic: Keys' cubic convolution with a = -0.5 (R. G. Keys, "Cubic convolution
///   interpolation for digital image processing", IEEE Trans. ASSP 29(6), 1981), the kernel of
///   GDAL's "cubic" resampling:
///     W(x) = (a + 2)|x|^3 - (a + 3)|x|^2 + 1      for |x| <= 1,
///     W(x) = a|x|^3 - 5a|x|^2 + 8a|x| - 4a        for 1 < |x| < 2,  0 beyond;
///   on pixels i0 - 1 .. i0 + 2 with weights W(1 + t), W(t), W(1 - t), W(2 - t), which for
///   a = -0.5 are the polynomials in keysWeights below. They sum to 1 and reproduce every
///   polynomial of degree <= 2 exactly (Keys' third-order accuracy) wherever the four pixels
///   exist; it interpolates: at a pixel centre (t = 0) the value is the pixel's.
///
/// Edges. A pixel index outside the image is clamped to the nearest row or column (the edge
/// pixels are replicated), so that the outer half pixel, and the cubic's second ring, read the
/// edge. Hence bilinear is constant across the outer half pixel, and the cubic is exact for
/// quadratics only from 1.5 px inside the edges.
///
/// Nodata. A pixel is nodata when it is NaN (a reader turns the file's nodata value into NaN).
/// A result is NaN as soon as any pixel with a non-zero weight in it is nodata (terms whose
/// weight is exactly zero are skipped, so a point at a pixel centre needs only that pixel,
/// whatever the method): no renormalising over the valid neighbours, so nodata never leaks
/// values that were not observed and a nodata area grows by at most the kernel's reach.
///
/// Windows. The image may be held as a window of it (the part a tile of work needs); indices
/// are clamped to the window as well as to the image, so that memory outside the window is
/// never read. The result equals the whole image's wherever the window holds every pixel the
/// point needs, which resampleSupport() gives for a range of coordinates.

#include <swath/soa_views.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace swath {

enum class ResampleMethod { nearest, bilinear, cubic };

/// A window of a row-major float image of imageLines x imageSamples pixels: rows
/// [firstLine, firstLine + rows), columns [firstSample, firstSample + columns), `stride` floats
/// from one row to the next. The window must be non-empty and lie inside the image.
struct ImageWindow {
  const float* pixels = nullptr;
  std::ptrdiff_t stride = 0;
  int firstLine = 0;
  int firstSample = 0;
  int rows = 0;
  int columns = 0;
  int imageLines = 0;
  int imageSamples = 0;

  /// The whole image, `pixels` holding lines x samples values.
  static ImageWindow whole(std::span<const float> pixels, int lines, int samples) {
    return {pixels.data(), samples, 0, 0, lines, samples, lines, samples};
  }
};

/// Keys' a = -0.5: the kernel GDAL calls "cubic" (and that reproduces quadratics).
inline constexpr double kKeysA = -0.5;

/// The four cubic convolution weights for taps i0 - 1, i0, i0 + 1, i0 + 2 at fraction t in
/// [0, 1): W(1 + t), W(t), W(1 - t), W(2 - t) with a = -0.5, expanded in t.
inline void keysWeights(double t, double (&w)[4]) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}

/// Keys' kernel W(x) itself for any a (the weights above are it at a = -0.5).
inline double keysKernel(double x, double a = kKeysA) {
  const double ax = std::abs(x);
  if (ax <= 1.0) return ((a + 2.0) * ax - (a + 3.0)) * ax * ax + 1.0;
  if (ax < 2.0) return ((a * ax - 5.0 * a) * ax + 8.0 * a) * ax - 4.0 * a;
  return 0.0;
}

/// The pixel indices along one axis of n pixels that resampling coordinates in [lo, hi] reads
/// (clamped to [0, n - 1]): the window a batch of points needs, before the image's clamp.
struct IndexRange {
  int first = 0;
  int last = -1;  ///< inclusive; last < first when empty
};

inline IndexRange resampleSupport(ResampleMethod method, double lo, double hi, int n) {
  if (!(lo <= hi) || n < 1) return {};
  lo = std::clamp(lo, 0.0, static_cast<double>(n));
  hi = std::clamp(hi, 0.0, static_cast<double>(n));
  double first = 0.0, last = 0.0;
  switch (method) {
    case ResampleMethod::nearest:
      first = std::floor(lo);
      last = std::floor(hi);
      break;
    case ResampleMethod::bilinear:
      first = std::floor(lo - 0.5);
      last = std::floor(hi - 0.5) + 1.0;
      break;
    case ResampleMethod::cubic:
      first = std::floor(lo - 0.5) - 1.0;
      last = std::floor(hi - 0.5) + 2.0;
      break;
  }
  const double top = static_cast<double>(n - 1);
  return {static_cast<int>(std::clamp(first, 0.0, top)), static_cast<int>(std::clamp(last, 0.0, top))};
}

namespace detail {

/// One axis of a resampling: up to four taps (index into the window, weight).
struct Taps {
  int index[4];
  double weight[4];
  int count;
};

/// Index i of the image, clamped to the image's [0, n - 1] and then to the window's
/// [first, first + size - 1], relative to the window.
inline int clampedTap(long long i, int n, int first, int size) {
  const long long inImage = std::clamp<long long>(i, 0, n - 1);
  return static_cast<int>(std::clamp<long long>(inImage - first, 0, size - 1));
}

/// The taps of `method` at coordinate c along an axis of n pixels of which the window holds
/// [first, first + size). c must lie in [0, n].
template <ResampleMethod method>
inline Taps axisTaps(double c, int n, int first, int size) {
  Taps taps{};
  if constexpr (method == ResampleMethod::nearest) {
    taps.index[0] = clampedTap(static_cast<long long>(std::floor(c)), n, first, size);
    taps.weight[0] = 1.0;
    taps.count = 1;
  } else if constexpr (method == ResampleMethod::bilinear) {
    const double u = c - 0.5;
    const double f = std::floor(u);
    const double t = u - f;
    const auto i0 = static_cast<long long>(f);
    taps.index[0] = clampedTap(i0, n, first, size);
    taps.weight[0] = 1.0 - t;
    taps.index[1] = clampedTap(i0 + 1, n, first, size);
    taps.weight[1] = t;
    taps.count = 2;
  } else {
    const double u = c - 0.5;
    const double f = std::floor(u);
    const auto i0 = static_cast<long long>(f);
    keysWeights(u - f, taps.weight);
    for (int k = 0; k < 4; ++k) taps.index[k] = clampedTap(i0 - 1 + k, n, first, size);
    taps.count = 4;
  }
  return taps;
}

}  // namespace detail

/// The image in `window` resampled by `method` at (line, sample); NaN outside
/// [0, lines] x [0, samples], for a non-finite coordinate, or where a pixel it needs is NaN.
template <ResampleMethod method>
inline double resampleAt(const ImageWindow& window, double line, double sample) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Written so that NaN coordinates fail the test too.
  if (!(line >= 0.0 && line <= window.imageLines && sample >= 0.0 &&
        sample <= window.imageSamples)) {
    return kNaN;
  }
  const detail::Taps rows =
      detail::axisTaps<method>(line, window.imageLines, window.firstLine, window.rows);
  const detail::Taps cols =
      detail::axisTaps<method>(sample, window.imageSamples, window.firstSample, window.columns);
  double sum = 0.0;
  for (int r = 0; r < rows.count; ++r) {
    if (rows.weight[r] == 0.0) continue;
    const float* row = window.pixels + rows.index[r] * window.stride;
    double rowSum = 0.0;
    for (int c = 0; c < cols.count; ++c) {
      // A zero weight is skipped rather than multiplied, so that 0 * NaN does not make a
      // point that does not need a nodata pixel nodata.
      if (cols.weight[c] == 0.0) continue;
      rowSum += cols.weight[c] * static_cast<double>(row[cols.index[c]]);
    }
    sum += rows.weight[r] * rowSum;
  }
  return sum;  // NaN when any term was NaN
}

/// The same with the method chosen at run time (one switch; batch loops use the template).
inline double resampleAt(ResampleMethod method, const ImageWindow& window, double line,
                         double sample) {
  switch (method) {
    case ResampleMethod::nearest: return resampleAt<ResampleMethod::nearest>(window, line, sample);
    case ResampleMethod::bilinear: return resampleAt<ResampleMethod::bilinear>(window, line, sample);
    case ResampleMethod::cubic: return resampleAt<ResampleMethod::cubic>(window, line, sample);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Resamples every point of `pixels` into `out` (as float), writing `nodata` where the result
/// is NaN: resampleAt's values, bilinear as SIMD lanes (the same bits under every target).
/// Throws swath::Error (INVALID_USE) only when the lengths disagree.
void resampleBatch(ResampleMethod method, const ImageWindow& window, LineSampleIn pixels,
                   std::span<float> out, float nodata);

}  // namespace swath
