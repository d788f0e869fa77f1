// The SAR: construction, its per-point range-Doppler geometry, and the scalar and batch faces
// over it (the same inline functions per point, so that they agree bit for bit).
#include "sensors/batch_slices.h"

#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/lagrange.h>
#include <swath/sensors/sar_model.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace swath {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr const char* kConstructor = "SarModel";
constexpr const char* kImageToGround = "SarModel::imageToGroundBatch";
constexpr const char* kGroundToImage = "SarModel::groundToImageBatch";

// groundToImage: both roots to this fraction of a pixel (time in lines, range in samples).
constexpr double kTolerancePx = 1e-10;
constexpr int kMaxDopplerSteps = 100;
constexpr int kMaxRangeSteps = 50;
// The reference searches zero Doppler over the image's time padded by a quarter of it.
constexpr double kTimePadding = 0.25;

const SarState& checked(const SarState& s) {
  const auto bad = [](const std::string& what) {
    throw Error(Error::INVALID_SENSOR_MODEL_STATE, "SAR state: " + what, kConstructor);
  };
  if (s.lines <= 0 || s.samples <= 0) bad("the image has no pixels");
  if (!(s.exposureDurationS > 0.0) || !(s.scaledPixelWidthM > 0.0) || !(s.wavelengthM > 0.0)) {
    bad("line exposure, scaled pixel width and wavelength must be positive");
  }
  if (!(s.ellipsoid.semiMajorM > 0.0) || !(s.ellipsoid.semiMinorM > 0.0)) {
    bad("the radii must be positive");
  }
  if (s.positionsM.size() < 6 || s.positionsM.size() % 3 != 0 ||
      s.velocitiesMPerS.size() != s.positionsM.size()) {
    bad("at least two positions with as many velocities are needed");
  }
  if (!(s.dtEphemS > 0.0) || !std::isfinite(s.t0EphemS)) bad("the node spacing must be positive");
  if (s.rangeCoefficients.empty() || s.rangeCoefficients.size() != 4 * s.rangeTimesS.size()) {
    bad("range conversion coefficients need 4 per range conversion time");
  }
  if (s.rangeTimesS.size() > 1 && !(s.rangeTimesS.back() > s.rangeTimesS.front())) {
    bad("range conversion times must increase");
  }
  return s;
}

inline double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The zero-Doppler frame at a time: vHat along the velocity, tHat the position's part across
/// it (up), uHat = vHat x tHat (right of the track, looking down).
struct Track {
  double p[3], v[3];
  double vHat[3], tHat[3], uHat[3];
};

inline bool trackAt(const SarModel& m, double t, Track& k) {
  m.stateAt(t, k.p, k.v);
  const double speed = std::sqrt(dot(k.v, k.v));
  if (!(speed > 0.0)) return false;
  for (int i = 0; i < 3; ++i) k.vHat[i] = k.v[i] / speed;
  const double along = dot(k.p, k.vHat);
  double up[3];
  for (int i = 0; i < 3; ++i) up[i] = k.p[i] - along * k.vHat[i];
  const double upNorm = std::sqrt(dot(up, up));
  if (!(upNorm > 0.0)) return false;
  for (int i = 0; i < 3; ++i) k.tHat[i] = up[i] / upNorm;
  k.uHat[0] = k.vHat[1] * k.tHat[2] - k.vHat[2] * k.tHat[1];
  k.uHat[1] = k.vHat[2] * k.tHat[0] - k.vHat[0] * k.tHat[2];
  k.uHat[2] = k.vHat[0] * k.tHat[1] - k.vHat[1] * k.tHat[0];
  return true;
}

inline double evaluateCubic(const std::array<double, 4>& c, double g) {
  return c[0] + g * (c[1] + g * (c[2] + g * c[3]));
}

GroundResult imageToGroundPoint(const SarModel& m, double line, double sample, double h,
                                const ImageToGroundOptions& o) {
  GroundResult out;
  if (!(std::isfinite(line) && std::isfinite(sample) && std::isfinite(h))) return out;
  const SarState& st = m.state();
  const double t = m.lineTime(line);
  const double groundRange = (sample - 0.5) * st.scaledPixelWidthM;
  const double slant = evaluateCubic(m.rangeCoefficientsAt(t), groundRange);
  Track k;
  if (!(slant > 0.0) || !trackAt(m, t, k)) {
    out.status = PointStatus::outOfDomain;
    return out;
  }
  const double radius = std::sqrt(dot(k.p, k.p));
  const double nadir = dot(k.p, k.tHat);
  const double side = st.lookLeft ? -1.0 : 1.0;
  const double a = st.ellipsoid.semiMajorM;
  const double b = st.ellipsoid.semiMinorM;

  // The circle's point at distance r from the body's centre: |P + alpha tHat + beta uHat| = r
  // with alpha^2 + beta^2 = slant^2 (the reference's construction, its difference of squares
  // formed without cancellation).
  double g[3] = {kNaN, kNaN, kNaN};
  const auto pointAtRadius = [&](double r) {
    const double alpha = ((r - radius) * (r + radius) - slant * slant) / (2.0 * nadir);
    const double beta2 = (slant - alpha) * (slant + alpha);
    if (!(beta2 >= 0.0)) return false;
    const double beta = side * std::sqrt(beta2);
    for (int i = 0; i < 3; ++i) g[i] = k.p[i] + alpha * k.tHat[i] + beta * k.uHat[i];
    return true;
  };
  const auto heightError = [&]() {
    return geodeticHeight(g[0], g[1], g[2], a, b, o.precisionM).heightM - h;
  };

  // The radius whose point has geodetic height h: exact on a sphere at the first try; else
  // secant steps from the reference's start a + h (the height changes with the radius at a
  // rate near 1 on any planet). Converged at the tolerance, or at the rounding of the point.
  double r = a + h;
  if (!pointAtRadius(r)) {
    out.status = PointStatus::noIntersection;
    return out;
  }
  double f = heightError();
  const auto done = [&] {
    return std::abs(f) <= std::max(o.precisionM, 8.0 * kEpsilon * std::abs(r));
  };
  double rPrev = kNaN, fPrev = kNaN;
  int iterations = 0;
  while (!done() && iterations < o.maxIterations) {
    double slope = 1.0;
    if (iterations > 0 && f != fPrev) {
      slope = (f - fPrev) / (r - rPrev);
      if (!(slope > 0.1 && slope < 10.0)) slope = 1.0;
    }
    rPrev = r;
    fPrev = f;
    r -= f / slope;
    ++iterations;
    if (!pointAtRadius(r)) {
      out.status = PointStatus::noIntersection;
      return out;
    }
    f = heightError();
  }
  if (!(std::isfinite(g[0]) && std::isfinite(g[1]) && std::isfinite(g[2]))) {
    out.status = PointStatus::outOfDomain;
    return out;
  }
  out.xyzM = {g[0], g[1], g[2]};
  out.achievedPrecisionM = std::abs(f);
  out.iterations = iterations;
  out.status = done() ? PointStatus::ok : PointStatus::notConverged;
  return out;
}

ImageResult groundToImagePoint(const SarModel& m, double x, double y, double z) {
  ImageResult out;
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return out;
  const SarState& st = m.state();
  int evaluations = 0;
  // Doppler is proportional to -(P - X).V: zero where the point is broadside.
  const auto doppler = [&](double t) {
    ++evaluations;
    double p[3], v[3];
    m.stateAt(t, p, v);
    const double w[3] = {p[0] - x, p[1] - y, p[2] - z};
    return dot(w, v);
  };
  const double span = st.lines * st.exposureDurationS;
  double lo = -kTimePadding * span;
  double hi = st.endingTimeS + kTimePadding * span;
  double fLo = doppler(lo);
  double fHi = doppler(hi);
  if (!(std::isfinite(fLo) && std::isfinite(fHi)) || (fLo > 0.0) == (fHi > 0.0)) {
    out.status = fLo == 0.0 || fHi == 0.0 ? PointStatus::ok : PointStatus::outOfDomain;
    if (out.status == PointStatus::outOfDomain) {
      out.iterations = evaluations;
      return out;
    }
  }
  // Illinois regula falsi on the bracket; converged once the estimated distance to the root
  // (value over the bracket's slope) is below the tolerance.
  const double toleranceS = kTolerancePx * st.exposureDurationS;
  double t = fLo == 0.0 ? lo : hi;
  double lastStepS = 0.0;
  int side = 0;
  bool converged = fLo == 0.0 || fHi == 0.0;
  for (int step = 0; !converged && step < kMaxDopplerSteps; ++step) {
    double next = (lo * fHi - hi * fLo) / (fHi - fLo);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double f = doppler(next);
    if (!std::isfinite(f)) break;
    const double slope = (fHi - fLo) / (hi - lo);
    lastStepS = std::abs(f / slope);
    t = next;
    if (lastStepS <= toleranceS || f == 0.0 || hi - lo <= 4.0 * toleranceS) {
      converged = true;
      break;
    }
    if ((f > 0.0) == (fLo > 0.0)) {
      lo = next;
      fLo = f;
      if (side == -1) fHi *= 0.5;
      side = -1;
    } else {
      hi = next;
      fHi = f;
      if (side == +1) fLo *= 0.5;
      side = +1;
    }
  }
  if (!converged) {
    out.status = PointStatus::notConverged;
    out.iterations = evaluations;
    return out;
  }

  Track k;
  if (!trackAt(m, t, k)) {
    out.status = PointStatus::outOfDomain;
    out.iterations = evaluations;
    return out;
  }
  const double w[3] = {x - k.p[0], y - k.p[1], z - k.p[2]};
  const double across = dot(w, k.uHat);
  // The other side of the track, or straight below it, is not what the radar looks at.
  if (!((st.lookLeft ? -across : across) > 0.0)) {
    out.status = PointStatus::outOfDomain;
    out.iterations = evaluations;
    return out;
  }
  const double slant = std::sqrt(dot(w, w));

  // Ground range: Newton on the cubic from mid-image (the reference's start), where its slope
  // is positive.
  const std::array<double, 4> c = m.rangeCoefficientsAt(t);
  const double toleranceM = kTolerancePx * st.scaledPixelWidthM;
  double g = 0.5 * st.samples * st.scaledPixelWidthM;
  double lastStepM = std::numeric_limits<double>::infinity();
  for (int step = 0; step < kMaxRangeSteps && !(lastStepM <= toleranceM); ++step) {
    ++evaluations;
    const double slope = c[1] + g * (2.0 * c[2] + g * 3.0 * c[3]);
    if (!(slope > 0.0)) break;
    const double delta = (evaluateCubic(c, g) - slant) / slope;
    g -= delta;
    lastStepM = std::abs(delta);
  }
  out.iterations = evaluations;
  if (!(lastStepM <= toleranceM) || !std::isfinite(g)) {
    out.status = PointStatus::notConverged;
    return out;
  }
  out.line = t / st.exposureDurationS + 0.5;
  out.sample = g / st.scaledPixelWidthM + 0.5;
  out.achievedPrecisionPx =
      std::max(lastStepS / st.exposureDurationS, lastStepM / st.scaledPixelWidthM);
  out.status = PointStatus::ok;
  return out;
}

}  // namespace

SarModel::SarModel(SarState state)
    : state_((checked(state), std::move(state))),
      nodes_(static_cast<int>(state_.positionsM.size() / 3)),
      rangeRows_(static_cast<int>(state_.rangeTimesS.size())),
      rangeT0S_(state_.rangeTimesS.front()),
      // The reference's spacing: the span over the row count, not over the gaps between rows.
      rangeDtS_(rangeRows_ > 1 ? (state_.rangeTimesS.back() - state_.rangeTimesS.front()) /
                                     rangeRows_
                               : 0.0) {}

void SarModel::stateAt(double timeS, double positionM[3], double velocityMPerS[3]) const {
  const LagrangeStencil s =
      lagrangeStencil(nodes_, state_.t0EphemS, state_.dtEphemS, timeS, kLagrangeMaxOrder);
  lagrangeCombine(s, state_.positionsM.data(), 3, positionM);
  lagrangeCombine(s, state_.velocitiesMPerS.data(), 3, velocityMPerS);
}

std::array<double, 4> SarModel::rangeCoefficientsAt(double timeS) const {
  std::array<double, 4> c{};
  if (rangeRows_ == 1) {
    std::copy_n(state_.rangeCoefficients.begin(), 4, c.begin());
    return c;
  }
  lagrangeInterpPoint(rangeRows_, state_.rangeCoefficients.data(), rangeT0S_, rangeDtS_, timeS,
                      4, kLagrangeMaxOrder, c.data());
  return c;
}

GroundResult SarModel::imageToGround(double line, double sample, double heightM,
                                     const ImageToGroundOptions& options) const {
  return imageToGroundPoint(*this, line, sample, heightM, options);
}

ImageResult SarModel::groundToImage(double x, double y, double z) const {
  return groundToImagePoint(*this, x, y, z);
}

BatchSummary SarModel::imageToGroundBatch(LineSampleIn pixels, std::span<const double> heightsM,
                                          XyzOut ground, std::span<double> precisionM,
                                          std::span<PointStatus> status,
                                          const ImageToGroundOptions& options) const {
  const std::size_t n = status.size();
  batch_slices::checkImageToGround(kImageToGround, n, pixels, heightsM, ground, precisionM);
  const bool oneHeight = heightsM.size() == 1;
  for (std::size_t i = 0; i < n; ++i) {
    const GroundResult g = imageToGroundPoint(*this, pixels.line[i], pixels.sample[i],
                                              heightsM[oneHeight ? 0 : i], options);
    ground.x[i] = g.xyzM[0];
    ground.y[i] = g.xyzM[1];
    ground.z[i] = g.xyzM[2];
    if (!precisionM.empty()) precisionM[i] = g.achievedPrecisionM;
    status[i] = g.status;
  }
  return BatchSummary::of(status);
}

BatchSummary SarModel::groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                          std::span<double> precisionPx,
                                          std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes(kGroundToImage, n, ground, pixels);
  batch_slices::checkOptional(kGroundToImage, n, precisionPx.size(), "precision");
  for (std::size_t i = 0; i < n; ++i) {
    const ImageResult r = groundToImagePoint(*this, ground.x[i], ground.y[i], ground.z[i]);
    pixels.line[i] = r.line;
    pixels.sample[i] = r.sample;
    if (!precisionPx.empty()) precisionPx[i] = r.achievedPrecisionPx;
    status[i] = r.status;
  }
  return BatchSummary::of(status);
}

BatchSummary SarModel::imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                          std::span<const double> heightsM, XyzOut ground,
                                          std::span<double> precisionM,
                                          std::span<PointStatus> status,
                                          const ImageToGroundOptions& options) const {
  batch_slices::checkImageToGround(kImageToGround, status.size(), pixels, heightsM, ground,
                                   precisionM);
  return batch_slices::sliceImageToGround(
      executor, pixels, heightsM, ground, precisionM, status,
      [&](LineSampleIn p, std::span<const double> h, XyzOut g, std::span<double> pr,
          std::span<PointStatus> st) { return imageToGroundBatch(p, h, g, pr, st, options); });
}

BatchSummary SarModel::groundToImageBatch(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                          std::span<double> precisionPx,
                                          std::span<PointStatus> status) const {
  checkBatchSizes(kGroundToImage, status.size(), ground, pixels);
  batch_slices::checkOptional(kGroundToImage, status.size(), precisionPx.size(), "precision");
  return batch_slices::sliceGroundToImage(
      executor, ground, pixels, precisionPx, status,
      [&](XyzIn g, LineSampleOut p, std::span<double> pr, std::span<PointStatus> st,
          std::size_t, std::size_t) { return groundToImageBatch(g, p, pr, st); });
}

}  // namespace swath
