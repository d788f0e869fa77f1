#pragma once
/// The affine map between image pixels and the distorted focal plane of a detector, both ways:
/// the per-point formulas behind the seed's computeDistortedFocalPlaneCoordinates and
/// computePixel, shared with the batch face so that the two cannot drift apart.
///
/// Conventions (those of USGSCSM and of ALE's ISDs). Image pixel (line, sample) is detector
/// pixel
///   detLine   = line   * lineSumming   + startingLine
///   detSample = sample * sampleSumming + startingSample,
/// and the ISD's focal2pixel transforms give the detector position relative to the detector
/// centre (lineOrigin, sampleOrigin) from focal-plane coordinates (x, y) in mm:
///   detSample - sampleOrigin = iTransS[0] + iTransS[1] * x + iTransS[2] * y
///   detLine   - lineOrigin   = iTransL[0] + iTransL[1] * x + iTransL[2] * y.
/// pixelFromFocal evaluates these and undoes the summing; focalFromPixel solves the 2x2 system
/// with its inverse, which FocalPlaneAffine computes once for any number of points.

#include <array>
#include <cmath>
#include <limits>

namespace swath {

/// A detector's pixel geometry, as an ISD gives it (detector pixels, and pixels per mm).
struct DetectorParams {
  double sampleOrigin = 0.0;    ///< detector centre, samples from the detector's left edge
  double lineOrigin = 0.0;      ///< detector centre, lines from the detector's top edge
  double sampleSumming = 1.0;   ///< detector samples per image sample
  double lineSumming = 1.0;     ///< detector lines per image line
  double startingSample = 0.0;  ///< detector sample of image sample 0
  double startingLine = 0.0;    ///< detector line of image line 0
  std::array<double, 3> iTransS{};  ///< focal plane (mm) to detector sample: offset, per x, per y
  std::array<double, 3> iTransL{};  ///< focal plane (mm) to detector line: offset, per x, per y
};

/// DetectorParams resolved once for many points. Degenerate geometry is not an error here: it
/// makes the affected direction NaN for every point (the batch face reports it once), so the
/// per-point functions need no branch and never divide by zero.
struct FocalPlaneAffine {
  DetectorParams detector;
  /// Inverse of [[iTransL[1], iTransL[2]], [iTransS[1], iTransS[2]]], all NaN when singular.
  double p11 = 0.0, p12 = 0.0, p21 = 0.0, p22 = 0.0;
  /// The summing factors pixelFromFocal divides by; NaN where a summing factor is zero.
  double sampleDivisor = 1.0, lineDivisor = 1.0;
  /// False when the focal-plane-to-detector matrix is singular: focalFromPixel gives NaN.
  bool focalFromPixelDefined = true;
  /// False when a summing factor is zero: pixelFromFocal gives NaN.
  bool pixelFromFocalDefined = true;
};

/// Resolve `d` for focalFromPixel and pixelFromFocal. The matrix counts as singular when its
/// determinant is zero or lies within the rounding error of its two products
/// (|det| <= 4 eps (|m11 m22| + |m12 m21|)), i.e. when not even its sign is known.
inline FocalPlaneAffine makeFocalPlaneAffine(const DetectorParams& d) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  FocalPlaneAffine a;
  a.detector = d;
  const double m11 = d.iTransL[1], m12 = d.iTransL[2];
  const double m21 = d.iTransS[1], m22 = d.iTransS[2];
  const double det = m11 * m22 - m12 * m21;
  const double bound = 4.0 * kEps * (std::abs(m11 * m22) + std::abs(m12 * m21));
  // A NaN or infinite determinant fails the comparison too, and counts as singular.
  a.focalFromPixelDefined = std::abs(det) > bound;
  if (a.focalFromPixelDefined) {
    // The same divisions as the reference, so values agree to the last bit.
    a.p11 = m22 / det;
    a.p12 = -m12 / det;
    a.p21 = -m21 / det;
    a.p22 = m11 / det;
  } else {
    a.p11 = a.p12 = a.p21 = a.p22 = kNaN;
  }
  a.sampleDivisor = d.sampleSumming == 0.0 ? kNaN : d.sampleSumming;
  a.lineDivisor = d.lineSumming == 0.0 ? kNaN : d.lineSumming;
  a.pixelFromFocalDefined = d.sampleSumming != 0.0 && d.lineSumming != 0.0;
  return a;
}

/// Image pixel (line, sample) to distorted focal-plane coordinates (x, y), mm.
inline void focalFromPixel(const FocalPlaneAffine& a, double line, double sample, double& x,
                           double& y) {
  const DetectorParams& d = a.detector;
  const double detSample = sample * d.sampleSumming + d.startingSample;
  const double detLine = line * d.lineSumming + d.startingLine;
  const double t1 = detLine - d.lineOrigin - d.iTransL[0];
  const double t2 = detSample - d.sampleOrigin - d.iTransS[0];
  x = a.p11 * t1 + a.p12 * t2;
  y = a.p21 * t1 + a.p22 * t2;
}

/// Distorted focal-plane coordinates (x, y), mm, to image pixel (line, sample).
inline void pixelFromFocal(const FocalPlaneAffine& a, double x, double y, double& line,
                           double& sample) {
  const DetectorParams& d = a.detector;
  const double centredSample = d.iTransS[0] + d.iTransS[1] * x + d.iTransS[2] * y;
  const double centredLine = d.iTransL[0] + d.iTransL[1] * x + d.iTransL[2] * y;
  sample = (centredSample + d.sampleOrigin - d.startingSample) / a.sampleDivisor;
  line = (centredLine + d.lineOrigin - d.startingLine) / a.lineDivisor;
}

}  // namespace swath
