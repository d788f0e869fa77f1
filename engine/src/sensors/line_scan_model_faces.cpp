// The line scanner's scalar and batch faces. Each resolves the distortion model once (per call
// or per batch) and runs the per-point templates of line_scan_model_point.h, so a batch equals
// the scalar calls bit for bit.
#include "line_scan_model_point.h"

#include <swath/error.h>
#include <swath/execution/executor.h>
#include <swath/sensors/line_scan_model.h>

#include <string>
#include <type_traits>

namespace swath {
namespace {

template <class F>
decltype(auto) withModel(const LineScanModel& m, F&& f) {
  return m.distortion().visit([&](const auto& bound) -> decltype(auto) {
    using M = typename std::decay_t<decltype(bound)>::ModelType;
    return f(std::type_identity<M>{}, bound.params);
  });
}

void count(BatchSummary& s, std::size_t i, PointStatus st) {
  ++s.counts[static_cast<std::size_t>(st)];
  if (st != PointStatus::ok && s.firstFailureIndex == BatchSummary::kNoFailure) {
    s.firstFailureIndex = i;
    s.firstFailureStatus = st;
  }
}

void checkOptional(const char* function, std::size_t n, std::size_t size, const char* what) {
  if (size != 0 && size != n) {
    throw Error(Error::INVALID_USE,
                std::string(function) + ": " + what + " must be empty or hold " +
                    std::to_string(n) + " values, got " + std::to_string(size),
                function);
  }
}

// [[gnu::flatten]]: the whole per-point chain (Lagrange, matrix, distortion, intersection)
// inlined into the loop.
template <class M>
[[gnu::flatten]] BatchSummary imageToGroundLoop(const LineScanModel& m,
                                                const typename M::Params& params,
                                                LineSampleIn pixels,
                                                std::span<const double> heights, XyzOut ground,
                                                std::span<double> precision,
                                                std::span<PointStatus> status,
                                                const ImageToGroundOptions& o) {
  BatchSummary summary;
  const bool oneHeight = heights.size() == 1;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const GroundResult g = line_scan::imageToGroundPoint<M>(
        m, params, pixels.line[i], pixels.sample[i], heights[oneHeight ? 0 : i], o);
    ground.x[i] = g.xyzM[0];
    ground.y[i] = g.xyzM[1];
    ground.z[i] = g.xyzM[2];
    if (!precision.empty()) precision[i] = g.achievedPrecisionM;
    status[i] = g.status;
    count(summary, i, g.status);
  }
  return summary;
}

template <class M>
[[gnu::flatten]] BatchSummary groundToImageLoop(const LineScanModel& m,
                                                const typename M::Params& params, XyzIn ground,
                                                LineSampleOut pixels,
                                                std::span<double> precision,
                                                std::span<PointStatus> status,
                                                std::span<int> iterations,
                                                const GroundToImageOptions& o) {
  BatchSummary summary;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const ImageResult r =
        line_scan::groundToImagePoint<M>(m, params, ground.x[i], ground.y[i], ground.z[i], o);
    pixels.line[i] = r.line;
    pixels.sample[i] = r.sample;
    if (!precision.empty()) precision[i] = r.achievedPrecisionPx;
    if (!iterations.empty()) iterations[i] = r.iterations;
    status[i] = r.status;
    count(summary, i, r.status);
  }
  return summary;
}

template <class M>
[[gnu::flatten]] GroundResult imageToGroundOne(const LineScanModel& m,
                                               const typename M::Params& params, double line,
                                               double sample, double h,
                                               const ImageToGroundOptions& o) {
  return line_scan::imageToGroundPoint<M>(m, params, line, sample, h, o);
}

template <class M>
[[gnu::flatten]] ImageResult groundToImageOne(const LineScanModel& m,
                                              const typename M::Params& params, double x,
                                              double y, double z,
                                              const GroundToImageOptions& o) {
  return line_scan::groundToImagePoint<M>(m, params, x, y, z, o);
}

void checkImageToGround(std::size_t n, LineSampleIn pixels, std::span<const double> heights,
                        XyzOut ground, std::span<double> precision) {
  constexpr const char* kFunction = "LineScanModel::imageToGroundBatch";
  checkBatchSizes(kFunction, n, pixels, ground);
  if (heights.size() != 1 && heights.size() != n) {
    throw Error(Error::INVALID_USE,
                std::string(kFunction) + ": heights must hold one value or " +
                    std::to_string(n) + ", got " + std::to_string(heights.size()),
                kFunction);
  }
  checkOptional(kFunction, n, precision.size(), "precision");
}

void checkGroundToImage(std::size_t n, XyzIn ground, LineSampleOut pixels,
                        std::span<double> precision, std::span<int> iterations) {
  constexpr const char* kFunction = "LineScanModel::groundToImageBatch";
  checkBatchSizes(kFunction, n, ground, pixels);
  checkOptional(kFunction, n, precision.size(), "precision");
  checkOptional(kFunction, n, iterations.size(), "iterations");
}

template <class T>
std::span<T> sliceOf(std::span<T> s, std::size_t begin, std::size_t count) {
  return s.empty() ? s : s.subspan(begin, count);
}

}  // namespace

GroundResult LineScanModel::imageToGround(double line, double sample, double heightM,
                                          const ImageToGroundOptions& options) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return imageToGroundOne<M>(*this, params, line, sample, heightM, options);
  });
}

ImageResult LineScanModel::groundToImage(double x, double y, double z,
                                         const GroundToImageOptions& options) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return groundToImageOne<M>(*this, params, x, y, z, options);
  });
}

ImageRay LineScanModel::imageRay(double line, double sample) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    ImageRay ray;
    if (!(std::isfinite(line) && std::isfinite(sample))) return ray;
    line_scan::Pose pose;
    double dir[3];
    if (!line_scan::rayOf<M>(*this, params, line, sample, pose, dir)) {
      ray.status = PointStatus::outOfDomain;
      return ray;
    }
    ray.originM = {pose.c[0], pose.c[1], pose.c[2]};
    ray.direction = {dir[0], dir[1], dir[2]};
    ray.status = PointStatus::ok;
    return ray;
  });
}

LineResidual LineScanModel::lineResidual(double x, double y, double z, double line) const {
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    const double p[3] = {x, y, z};
    const line_scan::Residual r = line_scan::residualAt<M>(*this, params, p, line);
    return LineResidual{r.offset, r.sample, r.imagedSide};
  });
}

BatchSummary LineScanModel::imageToGroundBatch(LineSampleIn pixels,
                                               std::span<const double> heightsM, XyzOut ground,
                                               std::span<double> precisionM,
                                               std::span<PointStatus> status,
                                               const ImageToGroundOptions& options) const {
  checkImageToGround(status.size(), pixels, heightsM, ground, precisionM);
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return imageToGroundLoop<M>(*this, params, pixels, heightsM, ground, precisionM, status,
                                options);
  });
}

BatchSummary LineScanModel::groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                               std::span<double> precisionPx,
                                               std::span<PointStatus> status,
                                               std::span<int> iterations,
                                               const GroundToImageOptions& options) const {
  checkGroundToImage(status.size(), ground, pixels, precisionPx, iterations);
  return withModel(*this, [&](auto model, const auto& params) {
    using M = typename decltype(model)::type;
    return groundToImageLoop<M>(*this, params, ground, pixels, precisionPx, status, iterations,
                                options);
  });
}

BatchSummary LineScanModel::imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                               std::span<const double> heightsM, XyzOut ground,
                                               std::span<double> precisionM,
                                               std::span<PointStatus> status,
                                               const ImageToGroundOptions& options) const {
  const std::size_t n = status.size();
  checkImageToGround(n, pixels, heightsM, ground, precisionM);
  return executor.summarise(n, [&](std::size_t begin, std::size_t end) {
    const std::size_t c = end - begin;
    return imageToGroundBatch(pixels.subview(begin, c),
                              heightsM.size() == 1 ? heightsM : heightsM.subspan(begin, c),
                              ground.subview(begin, c), sliceOf(precisionM, begin, c),
                              status.subspan(begin, c), options)
        .offsetBy(begin);
  });
}

BatchSummary LineScanModel::groundToImageBatch(Executor& executor, XyzIn ground,
                                               LineSampleOut pixels,
                                               std::span<double> precisionPx,
                                               std::span<PointStatus> status,
                                               std::span<int> iterations,
                                               const GroundToImageOptions& options) const {
  const std::size_t n = status.size();
  checkGroundToImage(n, ground, pixels, precisionPx, iterations);
  return executor.summarise(n, [&](std::size_t begin, std::size_t end) {
    const std::size_t c = end - begin;
    return groundToImageBatch(ground.subview(begin, c), pixels.subview(begin, c),
                              sliceOf(precisionPx, begin, c), status.subspan(begin, c),
                              sliceOf(iterations, begin, c), options)
        .offsetBy(begin);
  });
}

}  // namespace swath
