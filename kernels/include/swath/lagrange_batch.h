#pragma once
/// The batch face of lagrangeInterp (lagrange.h): an ephemeris of equally spaced samples
/// interpolated at many times. Positions and velocities (3 components) go to an XyzOut;
/// attitudes (4 components, x, y, z, w) are interpolated component by component, as the
/// reference's line scanner does, then normalised (the seed leaves that to
/// calculateRotationMatrixFromQuaternions; here the output is a unit quaternion).

#include <swath/batch_summary.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

/// Samples at startTime + k * delTime, k < count, `components` values each, time-major.
struct EquallySpacedSamples {
  std::span<const double> values;  ///< count * components values
  int count = 0;
  int components = 3;
  double startTime = 0.0;
  double delTime = 1.0;
};

/// A unit quaternion per point, scalar last.
struct QuatXyzwOut {
  std::span<double> x, y, z, w;
  std::size_t size() const { return x.size(); }
  bool sizesAgree() const {
    return x.size() == y.size() && x.size() == z.size() && x.size() == w.size();
  }
};

/// Interpolates 3-component samples at `times` with order at most `order` (as lagrangeInterp:
/// odd orders are lowered, reduced near the ends, extrapolated outside). Throws swath::Error
/// for fewer than 2 samples, a zero or non-finite delTime, order < 2, or mismatched sizes.
BatchSummary lagrangeInterpBatch(const EquallySpacedSamples& samples, std::span<const double> times,
                                 int order, XyzOut out, std::span<PointStatus> status);

/// Interpolates 4-component quaternion samples (x, y, z, w) at `times`, then normalises; a
/// result of zero length is NaN with outOfDomain.
BatchSummary interpolateQuaternionsBatch(const EquallySpacedSamples& samples,
                                         std::span<const double> times, int order, QuatXyzwOut out,
                                         std::span<PointStatus> status);

}  // namespace swath
