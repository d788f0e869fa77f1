// A frame camera's groundToImage as SIMD lanes (frame_projection_batch.h): per lane value of
// four vectors, the pinhole projection, direction.h's applyLanes and pixelFromFocal, with the
// operations of pinholeProject, applyDistortionPoint and pixelFromFocal in their order (no
// FMA), so that every target gives projectFramePoint's bits; nothing between the ground point
// and its pixel goes through memory.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/frame_projection_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lane_vector-inl.h"
#include "simd/lanes.h"

#include <swath/distortion/direction.h>
#include <swath/distortion_models.h>
#include <swath/frame_projection_batch.h>
#include <swath/simd_target.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// Four vectors a lane value, as the distortion lanes run (distortion_lanes.cpp): the
/// solvers' long chains of four vectors overlap.
constexpr int kProjectionVectors = 4;

template <class M>
HWY_FLATTEN void ProjectWithModel(const FrameProjection& p, const typename M::Params& params,
                                  const double* HWY_RESTRICT x, const double* HWY_RESTRICT y,
                                  const double* HWY_RESTRICT z, double* HWY_RESTRICT line,
                                  double* HWY_RESTRICT sample, PointStatus* HWY_RESTRICT status,
                                  std::size_t n) {
  constexpr int N = kProjectionVectors;
  using T = LaneVectorOf<N>;
  using distortion::splat;
  using distortion::statusLane;
  const std::size_t lanes = laneCount<N>();
  const std::array<double, 9>& r = *p.bodyToCamera;
  const DetectorParams& det = p.affine->detector;
  // A summing factor that is a power of two with a finite reciprocal divides exactly as that
  // reciprocal multiplies (both give the correctly rounded quotient): a product instead of a
  // division, the same bits.
  const auto exactReciprocal = [](double v) {
    int exponent = 0;
    return std::isfinite(v) && std::frexp(v, &exponent) == 0.5 && std::isfinite(1.0 / v);
  };
  const bool multiply =
      exactReciprocal(p.affine->sampleDivisor) && exactReciprocal(p.affine->lineDivisor);
  const double sampleScale = 1.0 / p.affine->sampleDivisor;
  const double lineScale = 1.0 / p.affine->lineDivisor;
  const T nan = splat<T>(std::numeric_limits<double>::quiet_NaN());
  const T zero = splat<T>(0.0);
  HWY_ALIGN double codes[N * HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    // pinholeProject
    const T px = loadLanesCount<N>(x + i, count) - p.centerM[0];
    const T py = loadLanesCount<N>(y + i, count) - p.centerM[1];
    const T pz = loadLanesCount<N>(z + i, count) - p.centerM[2];
    const T vx = r[0] * px + r[1] * py + r[2] * pz;
    const T vy = r[3] * px + r[4] * py + r[5] * pz;
    const T vz = r[6] * px + r[7] * py + r[8] * pz;
    const auto finite = distortion::detail::finiteLanes(px) &&
                        distortion::detail::finiteLanes(py) &&
                        distortion::detail::finiteLanes(pz);
    const auto seen = finite && vz > 0.0;
    const T ux = select(seen, T((p.focalLengthMm * vx) / vz), zero);
    const T uy = select(seen, T((p.focalLengthMm * vy) / vz), zero);
    // applyDistortionPoint
    const distortion::Solution<T> d = distortion::applyLanes<M>(params, ux, uy, p.solve);
    // pixelFromFocal
    const T centredSample = (det.iTransS[0] + det.iTransS[1] * d.x) + det.iTransS[2] * d.y;
    const T centredLine = (det.iTransL[0] + det.iTransL[1] * d.x) + det.iTransL[2] * d.y;
    const T sampleOffset = (centredSample + det.sampleOrigin) - det.startingSample;
    const T lineOffset = (centredLine + det.lineOrigin) - det.startingLine;
    const T s =
        multiply ? T(sampleOffset * sampleScale) : T(sampleOffset / p.affine->sampleDivisor);
    const T l = multiply ? T(lineOffset * lineScale) : T(lineOffset / p.affine->lineDivisor);
    // The view's status first, then the distortion's; a pixel only where it is ok.
    const T code = select(finite,
                          select(seen, d.status, statusLane<T>(PointStatus::outOfDomain)),
                          statusLane<T>(PointStatus::invalidInput));
    const auto ok = code == statusLane<T>(PointStatus::ok);
    if (allOf(ok)) {
      storeLanesCount(l, line + i, count);
      storeLanesCount(s, sample + i, count);
      MarkOk(status + i, count, lanes);
      continue;
    }
    storeLanesCount(select(ok, l, nan), line + i, count);
    storeLanesCount(select(ok, s, nan), sample + i, count);
    storeLanes(code, codes);
    for (std::size_t k = 0; k < count; ++k) {
      status[i + k] = static_cast<PointStatus>(static_cast<int>(codes[k]));
    }
  }
}

template <class... Models>
void ProjectWithAnyModel(ModelList<Models...>, const FrameProjection& p, const double* x,
                         const double* y, const double* z, double* line, double* sample,
                         PointStatus* status, std::size_t n) {
  const auto& bound = p.distortion->bound();
  (void)((std::holds_alternative<BoundDistortion<Models>>(bound)
              ? (ProjectWithModel<Models>(p, std::get<BoundDistortion<Models>>(bound).params, x,
                                          y, z, line, sample, status, n),
                 true)
              : false) ||
         ...);
}

void ProjectFrame(const FrameProjection& p, const double* x, const double* y, const double* z,
                  double* line, double* sample, PointStatus* status, std::size_t n) {
  ProjectWithAnyModel(DistortionModels{}, p, x, y, z, line, sample, status, n);
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(ProjectFrame);

void projectFrame(const FrameProjection& p, const double* x, const double* y, const double* z,
                  double* line, double* sample, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(ProjectFrame)(p, x, y, z, line, sample, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
