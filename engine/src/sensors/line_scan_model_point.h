#pragma once
// The line scanner's per-point geometry, shared by its scalar and batch faces so that they
// cannot drift apart: templates on the distortion model, chosen once per call or batch.
// Internal to the engine (line_scan_model*.cpp); the API is line_scan_model.h.

#include <swath/distortion/direction.h>
#include <swath/distortion/newton_solver.h>
#include <swath/ellipsoid.h>
#include <swath/focal_plane.h>
#include <swath/line_table.h>
#include <swath/pose_batch.h>
#include <swath/ray_intersection.h>
#include <swath/sensors/line_scan_model.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swath::line_scan {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Distortion solves as tight as the arithmetic allows: the line scanner's round trip must hold
/// to 1e-8 px (about 1e-10 mm on the focal plane).
inline distortion::SolveOptions distortionSolveOptions() {
  distortion::SolveOptions o;
  o.precision = 1.0e-13;
  o.tolerance = 1.0e-9;
  o.maxIterations = 50;
  return o;
}

/// Time of image line `line`, relative to the centre time (notes §2.2: +0.5).
inline double lineTime(const LineScanState& st, double line) {
  const auto& rate = st.lineScanRate;
  std::size_t i = 0;
  // upper_bound - 1, clamped to row 0; tables have one row or a few, so a scan is cheapest.
  while (i + 1 < rate.size() && !(line < rate[i + 1].startLine)) ++i;
  const LineScanRate& row = rate[i];
  return row.startTimeS + row.integrationTimeS * (line - row.startLine + 0.5);
}

/// lineTime of n lines; a one-row table (most images) as one loop that g++ vectorises, the
/// same expression.
inline void lineTimes(const LineScanState& st, const double* lines, double* times,
                      std::size_t n) {
  if (st.lineScanRate.size() != 1) {
    for (std::size_t k = 0; k < n; ++k) times[k] = lineTime(st, lines[k]);
    return;
  }
  const LineScanRate row = st.lineScanRate.front();
  for (std::size_t k = 0; k < n; ++k) {
    times[k] = row.startTimeS + row.integrationTimeS * (lines[k] - row.startLine + 0.5);
  }
}

struct Pose {
  double c[3];
  double q[4];
  double r[9];
};

inline void poseAt(const LineScanModel& m, double time, Pose& p) {
  interpolatePose(m.poseEphemeris(), time, p.c, p.q, p.r);
}

template <class M>
inline bool removeOne(const typename M::Params& params, double dx, double dy, double& ux,
                      double& uy) {
  const distortion::Solution<double> s =
      distortion::removeLanes<M>(params, dx, dy, distortionSolveOptions());
  ux = s.x;
  uy = s.y;
  return s.status == static_cast<double>(PointStatus::ok);
}

template <class M>
inline bool applyOne(const typename M::Params& params, double ux, double uy, double& dx,
                     double& dy) {
  const distortion::Solution<double> s =
      distortion::applyLanes<M>(params, ux, uy, distortionSolveOptions());
  dx = s.x;
  dy = s.y;
  return s.status == static_cast<double>(PointStatus::ok);
}

// ---- imageToGround ----------------------------------------------------------------------

/// Where the line c + s d (d the look vector) meets the surface at geodetic height h: the
/// crossing nearest the camera, by the intersection the frame camera uses too
/// (ray_intersection.h's intersectLineAtHeight; the line convention is explained there).
inline GroundResult intersectAtHeight(const double c[3], const double lineDir[3], double a,
                                      double b, double h, const ImageToGroundOptions& o) {
  RaySurface surface;
  surface.semiMajorM = a;
  surface.semiMinorM = b;
  surface.desiredPrecisionM = o.precisionM;
  surface.maxIterations = o.maxIterations;
  const InflatedSurface inflated = inflatedSurface(surface, h);
  placeSensor(surface, c, !inflated.exact);
  const RayHit hit = intersectLineAtHeight(surface, inflated, c, lineDir);
  GroundResult out;
  if (hit.status == PointStatus::ok) out.xyzM = {hit.x, hit.y, hit.z};
  out.achievedPrecisionM = hit.achievedPrecisionM;
  out.iterations = hit.iterations;
  out.status = hit.status;
  return out;
}

/// The body-fixed unit direction of the undistorted focal-plane point (ux, uy) (mm): the camera
/// look vector (createCameraLookVector, QUIRKS U3, one division for the three components)
/// rotated by the pose's matrix. Shared with the push frame.
inline void bodyLookOf(const LineScanState& st, const Pose& pose, double ux, double uy,
                       double dir[3]) {
  bodyLook(st.zDirection, st.interior.focalLengthMm, ux, uy, pose.r, dir);
}

/// The ray of pixel (line, sample): origin in pose.c, unit direction in dir. False where the
/// distortion cannot be removed.
template <class M>
inline bool rayOf(const LineScanModel& m, const typename M::Params& params, double line,
                  double sample, Pose& pose, double dir[3]) {
  const LineScanState& st = m.state();
  poseAt(m, lineTime(st, line), pose);
  double fx = 0.0, fy = 0.0;
  focalFromPixel(m.focalPlane(), 0.0, sample, fx, fy);
  double ux = 0.0, uy = 0.0;
  if (!removeOne<M>(params, fx, fy, ux, uy)) return false;
  bodyLookOf(st, pose, ux, uy, dir);
  return true;
}

template <class M>
inline GroundResult imageToGroundPoint(const LineScanModel& m, const typename M::Params& params,
                                       double line, double sample, double h,
                                       const ImageToGroundOptions& o) {
  GroundResult out;
  if (!(std::isfinite(line) && std::isfinite(sample) && std::isfinite(h))) return out;
  Pose pose;
  double dir[3];
  if (!rayOf<M>(m, params, line, sample, pose, dir)) {
    out.status = PointStatus::outOfDomain;
    return out;
  }
  const LineScanState& st = m.state();
  return intersectAtHeight(pose.c, dir, st.ellipsoid.semiMajorM, st.ellipsoid.semiMinorM, h, o);
}

// ---- groundToImage ----------------------------------------------------------------------

/// The detector-line residual of ground point x at image line `line` (notes §2.2): the image
/// line offset from the detector line of x's distorted focal-plane point, seen at the time of
/// `line`; zero on the line that sees x. `sample` is x's sample there.
struct Residual {
  double offset = kNaN;
  double sample = kNaN;
  bool valid = false;       ///< finite, and on the imaged side
  bool imagedSide = false;
};

template <class M>
inline Residual residualAt(const LineScanModel& m, const typename M::Params& params,
                           const double x[3], double line) {
  Residual out;
  const LineScanState& st = m.state();
  Pose pose;
  poseAt(m, lineTime(st, line), pose);
  const double w[3] = {x[0] - pose.c[0], x[1] - pose.c[1], x[2] - pose.c[2]};
  const double* r = pose.r;
  // v = R^T w: the point in sensor coordinates.
  const double vx = r[0] * w[0] + r[3] * w[1] + r[6] * w[2];
  const double vy = r[1] * w[0] + r[4] * w[1] + r[7] * w[2];
  const double vz = r[2] * w[0] + r[5] * w[1] + r[8] * w[2];
  // The imaging locus is a line (see intersectAtHeight) of which only the side the camera
  // sees the body on counts (Tables::viewSide): the other is a spurious root.
  out.imagedSide = vz * m.tables().viewSide > 0.0;
  // computeDetectorView: (x, y) = f (v_x, v_y) / v_z; zDirection (always 1 from ISDs) as
  // imageToGround's look vector has it, so that the two stay inverse for any value.
  const double scale = st.interior.focalLengthMm * st.zDirection / vz;
  double dx = 0.0, dy = 0.0;
  if (!applyOne<M>(params, vx * scale, vy * scale, dx, dy)) return out;
  pixelFromFocal(m.focalPlane(), dx, dy, out.offset, out.sample);
  out.valid = out.imagedSide && std::isfinite(out.offset) && std::isfinite(out.sample);
  return out;
}

/// groundToImage of one point: the table's root, then a safeguarded secant on the exact
/// residual (see line_scan_model_image.cpp).
template <class M>
inline ImageResult groundToImagePoint(const LineScanModel& m, const typename M::Params& params,
                                      double gx, double gy, double gz,
                                      const GroundToImageOptions& o) {
  ImageResult out;
  const double x[3] = {gx, gy, gz};
  if (!(std::isfinite(gx) && std::isfinite(gy) && std::isfinite(gz))) return out;
  const LineScanState& st = m.state();

  double line = o.initialLine;
  double slope = kNaN;
  if (!std::isfinite(line)) {
    if (!tableRoot(m.tables(), x, line, slope)) {
      line = 0.5 * st.lines;
      slope = kNaN;
    }
  }

  int evaluations = 0;
  Residual r = residualAt<M>(m, params, x, line);
  ++evaluations;
  if (!r.valid) {
    out.status = PointStatus::outOfDomain;
    out.iterations = evaluations;
    return out;
  }
  if (!std::isfinite(slope) || slope == 0.0) {
    // No slope from the table: one probe a line away.
    const Residual probe = residualAt<M>(m, params, x, line + 1.0);
    ++evaluations;
    if (probe.valid && probe.offset != r.offset) {
      slope = probe.offset - r.offset;
    } else {
      slope = -1.0;  // the reference's implicit slope (line = L + offset)
    }
  }

  // Bracket: a line with a negative and one with a positive residual, once seen.
  double negLine = kNaN, posLine = kNaN;
  auto record = [&](double l, double value) {
    if (value < 0.0) negLine = l;
    if (value > 0.0) posLine = l;
  };
  record(line, r.offset);
  double prevLine = kNaN, prevSample = kNaN;
  double widthBefore = std::numeric_limits<double>::infinity();
  double stepCap = 0.05 * st.lines + 16.0;
  int slowSteps = 0;

  auto finish = [&](double correction, PointStatus status) {
    double sampleRate = 0.0;
    if (std::isfinite(prevLine) && prevLine != line) {
      sampleRate = (r.sample - prevSample) / (line - prevLine);
    }
    out.line = line + correction;
    out.sample = r.sample + sampleRate * correction;
    out.achievedPrecisionPx = std::abs(correction) * std::max(1.0, std::abs(sampleRate));
    out.iterations = evaluations;
    out.status = status;
    return out;
  };

  while (true) {
    if (r.offset == 0.0) return finish(0.0, PointStatus::ok);
    const double correction = -r.offset / slope;
    if (std::abs(correction) <= o.tolerancePx) return finish(correction, PointStatus::ok);
    if (evaluations >= o.maxIterations) {
      return finish(std::isfinite(correction) ? correction : 0.0, PointStatus::notConverged);
    }

    double next = line + correction;
    const bool bracketed = std::isfinite(negLine) && std::isfinite(posLine);
    if (!bracketed) {
      // No root enclosed yet: a trust region that doubles with every step, so a wild secant
      // far from the root (the residual is the tangent of a large angle there) cannot throw
      // the search off the trajectory.
      if (std::abs(correction) > stepCap) next = line + std::copysign(stepCap, correction);
      stepCap *= 2.0;
    } else {
      const double lo = std::min(negLine, posLine), hi = std::max(negLine, posLine);
      // Bisect when the secant leaves the bracket or has not halved it in two steps.
      if (!(next > lo && next < hi) || slowSteps >= 2) {
        next = 0.5 * (lo + hi);
        slowSteps = 0;
      }
    }
    Residual rn = residualAt<M>(m, params, x, next);
    ++evaluations;
    // x not on the imaged side of the camera there, or the distortion has no inverse: step
    // back halfway.
    while (!rn.valid && evaluations < o.maxIterations) {
      next = 0.5 * (line + next);
      rn = residualAt<M>(m, params, x, next);
      ++evaluations;
    }
    if (!rn.valid) return finish(0.0, PointStatus::notConverged);
    const double stepTaken = next - line;
    if (std::abs(stepTaken) <= 8.0 * kEps * std::max(1.0, std::abs(line))) {
      // The step is at the rounding level of the line: nothing better can be resolved.
      prevLine = line;
      prevSample = r.sample;
      line = next;
      r = rn;
      return finish(-r.offset / slope, PointStatus::ok);
    }
    const double secant = (rn.offset - r.offset) / stepTaken;
    // Keep the old slope where the new one is useless or says the residual turned back.
    if (std::isfinite(secant) && secant != 0.0 && (secant > 0.0) == (slope > 0.0)) {
      slope = secant;
    }
    record(next, rn.offset);
    if (std::isfinite(negLine) && std::isfinite(posLine)) {
      const double width = std::abs(posLine - negLine);
      slowSteps = width > 0.5 * widthBefore ? slowSteps + 1 : 0;
      widthBefore = width;
    }
    prevLine = line;
    prevSample = r.sample;
    line = next;
    r = rn;
  }
}

}  // namespace swath::line_scan
