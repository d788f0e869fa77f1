#include <swath/distortion_models.h>
#include <swath/ellipsoid.h>
#include <swath/error.h>
#include <swath/focal_plane_batch.h>
#include <swath/frame_projection_batch.h>
#include <swath/jitter.h>
#include <swath/pinhole_projection_batch.h>
#include <swath/ray_intersection_batch.h>
#include <swath/rotate_batch.h>
#include <swath/rotation_matrix.h>
#include <swath/sensors/frame_model.h>
#include <swath/sensors/sensor_state_builder.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

namespace swath {
namespace {

constexpr const char* kFunction = "swath::FrameModel";

/// Points a serial kernel stages at a time: the focal-plane scratch of a chunk (about 20 kB)
/// stays in L1, the distortion batch still gets whole lane groups, and each batch kernel's
/// fixed cost a call (its checks and summary) is spread over twice as many points as at 128
/// (Cassini ISS batch faces: 5 to 6 % fewer instructions).
constexpr std::size_t kChunk = 256;

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

const FrameState& validated(const FrameState& s) {
  const auto refuse = [&](const std::string& why) {
    throw Error(Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE, s.imageId + ": " + why, kFunction);
  };
  if (!positiveFinite(s.ellipsoid.semiMajorM) || !positiveFinite(s.ellipsoid.semiMinorM)) {
    refuse("the body radii must be positive");
  }
  if (!positiveFinite(s.interior.focalLengthMm)) refuse("the focal length must be positive");
  if (!positiveFinite(s.interior.detector.lineSumming) ||
      !positiveFinite(s.interior.detector.sampleSumming)) {
    refuse("the detector summing must be positive");
  }
  for (double v : s.positionM) {
    if (!std::isfinite(v)) refuse("the sensor position is not finite");
  }
  if (!s.jitter.lineTimesS.empty() &&
      s.jitter.lineCoefficients.size() != s.jitter.sampleCoefficients.size()) {
    refuse("the line and sample jitter coefficients differ in number");
  }
  return s;
}

JitterParams jitterOf(const FrameState& s) {
  return {s.jitter.lineCoefficients, s.jitter.sampleCoefficients, s.jitter.lineTimesS};
}

void checkSizes(const char* function, std::size_t n, std::size_t heights,
                std::size_t precision) {
  if ((heights != n && heights != 1) || (precision != 0 && precision != n)) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": heights must hold 1 or " + std::to_string(n) +
                    " values and precision 0 or " + std::to_string(n) + " (got " +
                    std::to_string(heights) + ", " + std::to_string(precision) + ")",
                function);
  }
}

}  // namespace

FrameModel::FrameModel(FrameState state)
    : state_(std::move(state)),
      distortion_(validated(state_).interior.distortion, state_.interior.distortionCoefficients,
                  state_.interior.focalLengthMm, kFunction),
      affine_(makeFocalPlaneAffine(state_.interior.detector)) {
  if (!affine_.focalFromPixelDefined) {
    throw Error(Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE,
                state_.imageId + ": the focal2pixel matrix is singular", kFunction);
  }
  double q[4] = {state_.sensorToBodyXyzw[0], state_.sensorToBodyXyzw[1],
                 state_.sensorToBodyXyzw[2], state_.sensorToBodyXyzw[3]};
  if (!normalizeQuatXyzw(q)) {
    throw Error(Error::SENSOR_MODEL_NOT_CONSTRUCTIBLE,
                state_.imageId + ": the sensor quaternion has no direction", kFunction);
  }
  rotationMatrixFromQuatXyzw(q, cameraToBody_.data());
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) bodyToCamera_[3 * row + col] = cameraToBody_[3 * col + row];
  }

  solve_.precision = kDistortionPrecisionMm;
  surface_ = makeRaySurface(state_.ellipsoid.semiMajorM, state_.ellipsoid.semiMinorM,
                            state_.positionM.data());

  const DetectorParams& d = state_.interior.detector;
  pixelsPerMm_ = std::max((std::abs(d.iTransL[1]) + std::abs(d.iTransL[2])) / d.lineSumming,
                          (std::abs(d.iTransS[1]) + std::abs(d.iTransS[2])) / d.sampleSumming);
  hasJitter_ = !state_.jitter.lineTimesS.empty();
}

FrameModel FrameModel::fromIsd(const Isd& isd) { return FrameModel(buildFrameState(isd)); }

void FrameModel::groundChunk(std::size_t offset, std::size_t count, LineSampleIn pixels,
                             std::span<const double> heightsM, XyzOut ground,
                             std::span<double> precisionM, std::span<PointStatus> status) const {
  double fx[kChunk];
  double fy[kChunk];
  double ux[kChunk];
  double uy[kChunk];
  PointStatus distortionStatus[kChunk];
  if (hasJitter_) {
    const JitterParams jitter = jitterOf(state_);
    for (std::size_t k = 0; k < count; ++k) {
      double line = pixels.line[offset + k];
      double sample = pixels.sample[offset + k];
      removeJitterPoint(jitter, line, sample, line, sample);
      focalFromPixel(affine_, line, sample, fx[k], fy[k]);
    }
  } else {
    // The SIMD lanes of the same formula (focal_plane_batch.h, the scalar's bits); their
    // statuses say nothing the distortion's do not.
    focalFromPixelBatch(affine_, pixels.subview(offset, count), XyOut{{fx, count}, {fy, count}},
                        {distortionStatus, count});
  }
  if (count == 1) {
    // One point (the scalar face): the one-point solver, which equals the batch bit for bit
    // without filling a lane group.
    const DistortionPoint u = removeDistortionPoint(distortion_, fx[0], fy[0], solve_);
    ux[0] = u.x;
    uy[0] = u.y;
    distortionStatus[0] = u.status;
  } else {
    removeDistortionBatch(distortion_, XyIn{{fx, count}, {fy, count}},
                          XyOut{{ux, count}, {uy, count}}, {distortionStatus, count}, solve_);
  }

  // The frame camera looks along +z: the ray of (x, y) is M (x, y, f). Rotation and
  // intersection by their SIMD batch kernels (the one-point formulas' bits), for every point;
  // a point whose distortion removal failed keeps that status and no ray.
  double fz[kChunk];
  std::fill(fz, fz + count, state_.interior.focalLengthMm);
  double rayX[kChunk];
  double rayY[kChunk];
  double rayZ[kChunk];
  PointStatus rayStatus[kChunk];
  rotateVectorsBatch(cameraToBody_, XyzIn{{ux, count}, {uy, count}, {fz, count}},
                     XyzOut{{rayX, count}, {rayY, count}, {rayZ, count}}, {rayStatus, count});
  const std::span<double> precision =
      precisionM.empty() ? precisionM : precisionM.subspan(offset, count);
  intersectAtHeightBatch(surface_, state_.positionM.data(),
                         XyzIn{{rayX, count}, {rayY, count}, {rayZ, count}},
                         heightsM.size() == 1 ? heightsM : heightsM.subspan(offset, count),
                         ground.subview(offset, count), precision, status.subspan(offset, count));
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = offset + k;
    const PointStatus ds = distortionStatus[k];
    if (ds == PointStatus::ok) continue;
    if (ds == PointStatus::singular) {
      if (status[i] == PointStatus::ok) status[i] = PointStatus::singular;
      continue;
    }
    ground.x[i] = kNaN;
    ground.y[i] = kNaN;
    ground.z[i] = kNaN;
    if (!precision.empty()) precision[k] = kInf;
    status[i] = ds;
  }
}

void FrameModel::imageChunk(std::size_t offset, std::size_t count, XyzIn ground,
                            LineSampleOut pixels, std::span<double> precisionPx,
                            std::span<PointStatus> status) const {
  double ux[kChunk];
  double uy[kChunk];
  double dx[kChunk];
  double dy[kChunk];
  PointStatus distortionStatus[kChunk];
  PointStatus viewStatus[kChunk];
  // v = M^T (X - C), the point in camera coordinates, and f (v_x, v_y) / v_z, by the pinhole
  // projection's SIMD lanes (pinhole_projection_batch.h); only a point in front of the camera
  // (v_z > 0) is seen by a pixel.
  pinholeProjectBatch(state_.positionM.data(), bodyToCamera_, state_.interior.focalLengthMm,
                      ground.subview(offset, count), XyOut{{ux, count}, {uy, count}},
                      {viewStatus, count});
  if (count == 1) {
    const DistortionPoint p = applyDistortionPoint(distortion_, ux[0], uy[0], solve_);
    dx[0] = p.x;
    dy[0] = p.y;
    distortionStatus[0] = p.status;
  } else {
    applyDistortionBatch(distortion_, XyIn{{ux, count}, {uy, count}},
                         XyOut{{dx, count}, {dy, count}}, {distortionStatus, count}, solve_);
  }

  // The pixels of every point by the SIMD lanes of pixelFromFocal (the scalar's bits), kept
  // where the point is seen and distorted.
  double lines[kChunk];
  double samples[kChunk];
  PointStatus laneStatus[kChunk];
  pixelFromFocalBatch(affine_, XyIn{{dx, count}, {dy, count}},
                      LineSampleOut{{lines, count}, {samples, count}}, {laneStatus, count});
  const JitterParams jitter = jitterOf(state_);
  distortion_.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    // Where the distortion was applied iteratively, its closed-form inverse measures how far
    // the distorted point is from mapping back; otherwise it is exact but for rounding. The
    // inverse by the SIMD lanes (removeDistortionBatch: the closed form's bits where it says
    // ok, the one-point closed form elsewhere).
    // Only the precision needs it.
    constexpr bool kResidual = requires { Model::undistort(bound.params, 0.0, 0.0); };
    const bool wantPrecision = !precisionPx.empty();
    double backX[kResidual ? kChunk : 1];
    double backY[kResidual ? kChunk : 1];
    if constexpr (kResidual) {
      if (wantPrecision) {
        removeDistortionBatch(distortion_, XyIn{{dx, count}, {dy, count}},
                              XyOut{{backX, count}, {backY, count}}, {laneStatus, count},
                              solve_);
        for (std::size_t k = 0; k < count; ++k) {
          if (laneStatus[k] == PointStatus::ok) continue;
          const auto back = Model::undistort(bound.params, dx[k], dy[k]);
          backX[k] = back.x;
          backY[k] = back.y;
        }
      }
    }
    const auto precisionOf = [&](std::size_t k, double line, double sample) {
      double residualMm = 0.0;
      if constexpr (kResidual) {
        residualMm = std::max(std::abs(backX[k] - ux[k]), std::abs(backY[k] - uy[k]));
      }
      return residualMm * pixelsPerMm_ + 4.0 * kEps * (std::abs(line) + std::abs(sample) + 1.0);
    };
    // Every point seen and distorted, no jitter (the common chunk): the pixels as they are,
    // by loops without a branch a point.
    bool allOk = !hasJitter_;
    for (std::size_t k = 0; k < count; ++k) {
      allOk &= viewStatus[k] == PointStatus::ok && distortionStatus[k] == PointStatus::ok;
    }
    if (allOk) {
      std::copy(lines, lines + count, pixels.line.begin() + offset);
      std::copy(samples, samples + count, pixels.sample.begin() + offset);
      std::fill_n(status.begin() + offset, count, PointStatus::ok);
      if (wantPrecision) {
        for (std::size_t k = 0; k < count; ++k) {
          precisionPx[offset + k] = precisionOf(k, lines[k], samples[k]);
        }
      }
      return;
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = offset + k;
      PointStatus st = viewStatus[k] != PointStatus::ok ? viewStatus[k] : distortionStatus[k];
      double line = kNaN;
      double sample = kNaN;
      double precision = kInf;
      if (st == PointStatus::ok) {
        line = lines[k];
        sample = samples[k];
        if (wantPrecision) precision = precisionOf(k, line, sample);
        if (hasJitter_) {
          if (!addJitterPoint(jitter, line, sample, kJitterTolerancePx, kJitterMaxIterations,
                              line, sample)) {
            st = PointStatus::notConverged;
          }
          precision += kJitterTolerancePx;
        }
      }
      pixels.line[i] = line;
      pixels.sample[i] = sample;
      if (wantPrecision) precisionPx[i] = precision;
      status[i] = st;
    }
  });
}

GroundPoint FrameModel::imageToGround(double line, double sample, double heightM) const {
  double x = 0.0, y = 0.0, z = 0.0, precision = 0.0;
  PointStatus st = PointStatus::invalidInput;
  groundChunk(0, 1, LineSampleIn{{&line, 1}, {&sample, 1}}, {&heightM, 1},
              XyzOut{{&x, 1}, {&y, 1}, {&z, 1}}, {&precision, 1}, {&st, 1});
  return {x, y, z, precision, st};
}

ImagePoint FrameModel::groundToImage(double x, double y, double z) const {
  double line = 0.0, sample = 0.0, precision = 0.0;
  PointStatus st = PointStatus::invalidInput;
  imageChunk(0, 1, XyzIn{{&x, 1}, {&y, 1}, {&z, 1}}, LineSampleOut{{&line, 1}, {&sample, 1}},
             {&precision, 1}, {&st, 1});
  return {line, sample, precision, st};
}

BatchSummary FrameModel::imageToGround(LineSampleIn pixels, std::span<const double> heightsM,
                                       XyzOut ground, std::span<double> precisionM,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes("FrameModel::imageToGround", n, pixels, ground);
  checkSizes("FrameModel::imageToGround", n, heightsM.size(), precisionM.size());
  for (std::size_t first = 0; first < n; first += kChunk) {
    groundChunk(first, std::min(kChunk, n - first), pixels, heightsM, ground, precisionM, status);
  }
  return BatchSummary::of(status);
}

BatchSummary FrameModel::groundToImage(XyzIn ground, LineSampleOut pixels,
                                       std::span<double> precisionPx,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes("FrameModel::groundToImage", n, ground, pixels);
  checkSizes("FrameModel::groundToImage", n, 1, precisionPx.size());
  if (!hasJitter_ && precisionPx.empty()) {
    // The common call: every step of a point in registers, one pass (imageChunk's bits).
    const FrameProjection projection{state_.positionM.data(), &bodyToCamera_,
                                     state_.interior.focalLengthMm, &distortion_, solve_,
                                     &affine_};
    return projectFrameBatch(projection, ground, pixels, status);
  }
  for (std::size_t first = 0; first < n; first += kChunk) {
    imageChunk(first, std::min(kChunk, n - first), ground, pixels, precisionPx, status);
  }
  return BatchSummary::of(status);
}

BatchSummary FrameModel::imageToGround(Executor& executor, LineSampleIn pixels,
                                       std::span<const double> heightsM, XyzOut ground,
                                       std::span<double> precisionM,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes("FrameModel::imageToGround", n, pixels, ground);
  checkSizes("FrameModel::imageToGround", n, heightsM.size(), precisionM.size());
  return executor.summarise(n, [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    return imageToGround(pixels.subview(begin, count),
                         heightsM.size() == 1 ? heightsM : heightsM.subspan(begin, count),
                         ground.subview(begin, count),
                         precisionM.empty() ? precisionM : precisionM.subspan(begin, count),
                         status.subspan(begin, count))
        .offsetBy(begin);
  });
}

BatchSummary FrameModel::groundToImage(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                       std::span<double> precisionPx,
                                       std::span<PointStatus> status) const {
  const std::size_t n = status.size();
  checkBatchSizes("FrameModel::groundToImage", n, ground, pixels);
  checkSizes("FrameModel::groundToImage", n, 1, precisionPx.size());
  return executor.summarise(n, [&](std::size_t begin, std::size_t end) {
    const std::size_t count = end - begin;
    return groundToImage(ground.subview(begin, count), pixels.subview(begin, count),
                         precisionPx.empty() ? precisionPx : precisionPx.subspan(begin, count),
                         status.subspan(begin, count))
        .offsetBy(begin);
  });
}

}  // namespace swath
