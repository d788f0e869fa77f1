#pragma once
// The push-frame camera's per-point geometry, shared by its scalar and batch faces: templates on
// the distortion model, chosen once per call or batch. Built on the line scanner's pose,
// distortion and intersection (line_scan_model_point.h). Internal to the engine; the API is
// push_frame_model.h.

#include <swath/sensors/push_frame_model.h>

#include <cmath>
#include <cstdlib>

#include "sensors/line_scan_model_point.h"

namespace swath::push_frame {

using line_scan::kNaN;

/// Lines further out than this are not an image's: the framelet number would overflow an int.
inline constexpr double kMaxAbsLine = 1.0e9;

/// The focal-plane line within its framelet of image line `line` (the reference's losToEcf).
inline double frameletLine(const PushFrameModel& m, double line) {
  const double h = m.layout().summedFrameletHeight;
  double inFramelet = std::fmod(line, h);
  if (m.state().timing.frameletsFlipped) inFramelet = h - inFramelet;
  return inFramelet + m.state().timing.numLinesOverlap / 2;
}

template <class M>
inline GroundResult imageToGroundPoint(const PushFrameModel& m, const typename M::Params& params,
                                       double line, double sample, double h,
                                       const ImageToGroundOptions& o) {
  GroundResult out;
  if (!(std::isfinite(line) && std::isfinite(sample) && std::isfinite(h))) return out;
  if (!(std::abs(line) < kMaxAbsLine)) {
    out.status = PointStatus::outOfDomain;
    return out;
  }
  const LineScanModel& camera = m.camera();
  const LineScanState& st = camera.state();
  line_scan::Pose pose;
  line_scan::poseAt(camera, m.exposureTime(m.exposureOfLine(line)), pose);
  double fx = 0.0, fy = 0.0;
  focalFromPixel(camera.focalPlane(), frameletLine(m, line), sample, fx, fy);
  double ux = 0.0, uy = 0.0;
  if (!line_scan::removeOne<M>(params, fx, fy, ux, uy)) {
    out.status = PointStatus::outOfDomain;
    return out;
  }
  double dir[3];
  line_scan::bodyLookOf(st, pose, ux, uy, dir);
  return line_scan::intersectAtHeight(pose.c, dir, st.ellipsoid.semiMajorM,
                                      st.ellipsoid.semiMinorM, h, o);
}

/// A ground point seen in one exposure, as a frame camera sees it: its line within the
/// framelet (overlap removed, before any flip) and its sample.
struct ExposureView {
  double line = kNaN;
  double sample = kNaN;
  bool valid = false;  ///< in front of the camera, distortion applied, finite
};

template <class M>
inline ExposureView viewIn(const PushFrameModel& m, const typename M::Params& params,
                           const double x[3], int exposure) {
  ExposureView out;
  const LineScanModel& camera = m.camera();
  const LineScanState& st = camera.state();
  line_scan::Pose pose;
  line_scan::poseAt(camera, m.exposureTime(exposure), pose);
  const double w[3] = {x[0] - pose.c[0], x[1] - pose.c[1], x[2] - pose.c[2]};
  const double* r = pose.r;
  // v = R^T w: the point in sensor coordinates; only the side the camera sees counts.
  const double vx = r[0] * w[0] + r[3] * w[1] + r[6] * w[2];
  const double vy = r[1] * w[0] + r[4] * w[1] + r[7] * w[2];
  const double vz = r[2] * w[0] + r[5] * w[1] + r[8] * w[2];
  if (!(vz * camera.tables().viewSide > 0.0)) return out;
  const double scale = st.interior.focalLengthMm * st.zDirection / vz;
  double dx = 0.0, dy = 0.0;
  if (!line_scan::applyOne<M>(params, vx * scale, vy * scale, dx, dy)) return out;
  double line = 0.0;
  pixelFromFocal(camera.focalPlane(), dx, dy, line, out.sample);
  out.line = line - m.state().timing.numLinesOverlap / 2;
  out.valid = std::isfinite(out.line) && std::isfinite(out.sample);
  return out;
}

/// groundToImage: the exposure whose framelet centre is closest to the point's line in it.
/// The point's line in exposure k moves by about the same number of lines from one exposure to
/// the next, so Newton steps over exposure numbers (the slope from neighbouring exposures) find
/// the neighbourhood from a first guess: the line scanner's groundToImage on the camera's
/// trajectory, or the image's middle exposure. A step onto an exposure that cannot see the
/// point (behind the camera, outside the distortion's domain) is halved. Then steps to the
/// neighbour while that is closer, so that the answer is the closest exposure.
template <class M>
inline ImageResult groundToImagePoint(const PushFrameModel& m, const typename M::Params& params,
                                      double x, double y, double z) {
  ImageResult out;
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return out;
  const double p[3] = {x, y, z};
  const PushFrameLayout& layout = m.layout();
  const int last = layout.framelets - 1;
  const double centre = 0.5 * layout.summedFrameletHeight;
  int evaluations = 0;
  const auto distance = [&](int k, ExposureView& view) {
    ++evaluations;
    view = viewIn<M>(m, params, p, k);
    return view.valid ? view.line - centre : kNaN;
  };
  const auto clampExposure = [&](double k) {
    return static_cast<int>(std::max(0.0, std::min(static_cast<double>(last), std::round(k))));
  };

  // First guess: when the camera's detector line sees the point.
  int best = last / 2;
  GroundToImageOptions rough;
  rough.tolerancePx = 1e-2;  // a guess of the exposure needs no more
  const ImageResult onTrack = m.camera().groundToImage(x, y, z, rough);
  if (onTrack.status == PointStatus::ok) {
    const double t = m.camera().lineTime(onTrack.line);
    best = clampExposure((t - m.exposureTime(0)) / m.state().timing.interframeDelayS);
  }
  ExposureView vBest;
  double dBest = distance(best, vBest);
  // No view there: look along the image for one.
  constexpr int kScan = 16;
  for (int j = 0; !std::isfinite(dBest) && j <= kScan; ++j) {
    best = clampExposure(static_cast<double>(last) * j / kScan);
    dBest = distance(best, vBest);
  }
  if (!std::isfinite(dBest)) {
    out.status = PointStatus::noIntersection;
    out.iterations = evaluations;
    return out;
  }

  // Newton over exposure numbers, the slope from a neighbour.
  constexpr int kMaxSteps = 12;
  for (int step = 0; step < kMaxSteps && last > 0; ++step) {
    const int other = best < last ? best + 1 : best - 1;
    ExposureView vOther;
    const double dOther = distance(other, vOther);
    if (!std::isfinite(dOther) || dOther == dBest) break;
    const double slope = (dOther - dBest) / (other - best);
    double target = best - dBest / slope;
    int next = clampExposure(target);
    if (next == best || next == other) break;
    ExposureView vNext;
    double dNext = distance(next, vNext);
    for (int halve = 0; halve < 8 && !(std::isfinite(dNext) && std::abs(dNext) < std::abs(dBest));
         ++halve) {
      target = 0.5 * (target + best);
      next = clampExposure(target);
      if (next == best) break;
      dNext = distance(next, vNext);
    }
    if (next == best || !(std::isfinite(dNext) && std::abs(dNext) < std::abs(dBest))) break;
    best = next;
    dBest = dNext;
    vBest = vNext;
  }
  // Down the slope of |distance| to the closest exposure.
  for (bool moved = true; moved;) {
    moved = false;
    for (const int k : {best - 1, best + 1}) {
      if (k < 0 || k > last) continue;
      ExposureView v;
      const double d = distance(k, v);
      if (std::isfinite(d) && std::abs(d) < std::abs(dBest)) {
        best = k;
        dBest = d;
        vBest = v;
        moved = true;
        break;
      }
    }
  }

  const double h = layout.summedFrameletHeight;
  const bool flipped = m.state().timing.frameletsFlipped;
  const int framelet = m.state().timing.frameletOrderReversed ? last - best : best;
  out.line = framelet * h + (flipped ? h - vBest.line : vBest.line);
  out.sample = vBest.sample;
  // Closed form but for the distortion, applied to the solver's precision (mm) in pixels.
  const DetectorParams& d = m.camera().state().interior.detector;
  const double pxPerMm = std::max({std::abs(d.iTransL[1]), std::abs(d.iTransL[2]),
                                   std::abs(d.iTransS[1]), std::abs(d.iTransS[2])}) /
                         std::min(d.lineSumming, d.sampleSumming);
  out.achievedPrecisionPx = line_scan::distortionSolveOptions().precision * pxPerMm;
  out.iterations = evaluations;
  out.status = PointStatus::ok;
  return out;
}

}  // namespace swath::push_frame
