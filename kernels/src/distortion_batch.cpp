#include <swath/distortion/direction.h>
#include <swath/distortion_batch.h>
#include <swath/error.h>

#include <algorithm>
#include <string>
#include <type_traits>

namespace swath {
namespace {

using distortion::LaneSolution;

/// Points per lane group of the batch loop, chosen by measurement (README, distortion figures).
/// A closed form is bound by memory traffic: one point at a time is as fast as any group. The
/// solvers' lane loops vectorise only with AVX-512 masks (SWATH_NATIVE on such a machine); with
/// SSE2 g++ 12 keeps them scalar, and a group then only adds work for its slowest lane.
constexpr int kClosedFormLanes = 1;
#if defined(__AVX512F__)
constexpr int kSolverLanes = 8;
#else
constexpr int kSolverLanes = 1;
#endif

enum class Way { remove, apply };

template <class Model, Way way>
constexpr int batchLanes() {
  constexpr bool removeIsClosed = Model::kClosedForm == distortion::ClosedForm::remove;
  return (way == Way::remove) == removeIsClosed ? kClosedFormLanes : kSolverLanes;
}

template <class Model, Way way, int W>
void solveLanes(const typename Model::Params& p, const double* x, const double* y,
                const SolveOptions& options, LaneSolution<W>& out) {
  if constexpr (way == Way::remove) {
    distortion::removeLanes<Model, W>(p, x, y, options, out);
  } else {
    distortion::applyLanes<Model, W>(p, x, y, options, out);
  }
}

// [[gnu::flatten]]: inline the whole lane computation (model, solver) into the kernel.
template <Way way>
[[gnu::flatten]] DistortionPoint onePoint(const DistortionModel& model, double x, double y,
                                          const SolveOptions& options) {
  return model.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    LaneSolution<1> s;
    solveLanes<Model, way, 1>(bound.params, &x, &y, options, s);
    return DistortionPoint{s.x[0], s.y[0], distortion::statusOf(s.status[0]),
                           static_cast<int>(s.iterations[0]), s.residual[0]};
  });
}

/// Writes lanes [0, count) of `s` to points [first, first + count) and, when any of them
/// failed, counts the failures (the caller counts the `ok` ones as the rest).
template <int W>
void store(const LaneSolution<W>& s, std::size_t first, std::size_t count, XyOut out,
           std::span<PointStatus> status, BatchSummary& summary) {
  double* ox = out.x.data() + first;
  double* oy = out.y.data() + first;
  PointStatus* st = status.data() + first;
  double failed = 0.0;  // status codes are >= 0, ok is 0
  for (std::size_t k = 0; k < count; ++k) {
    ox[k] = s.x[k];
    oy[k] = s.y[k];
    st[k] = distortion::statusOf(s.status[k]);
    failed += s.status[k];
  }
  if (failed == 0.0) return;
  for (std::size_t k = 0; k < count; ++k) {
    const PointStatus code = distortion::statusOf(s.status[k]);
    if (code == PointStatus::ok) continue;
    ++summary.counts[static_cast<std::size_t>(code)];
    if (summary.firstFailureIndex == BatchSummary::kNoFailure) {
      summary.firstFailureIndex = first + k;
      summary.firstFailureStatus = code;
    }
  }
}

/// The serial kernel: lane groups of W points read in place; the last, partial group is
/// copied and padded with copies of its last point (every lane is independent, so padding
/// changes nothing else).
template <class Model, Way way>
[[gnu::flatten]] BatchSummary batchLoop(const typename Model::Params& p, XyIn in, XyOut out,
                                        std::span<PointStatus> status,
                                        const SolveOptions& options) {
  constexpr int W = batchLanes<Model, way>();
  BatchSummary summary;
  const std::size_t n = in.size();
  LaneSolution<W> s;
  std::size_t first = 0;
  for (; first + W <= n; first += W) {
    solveLanes<Model, way, W>(p, in.x.data() + first, in.y.data() + first, options, s);
    store<W>(s, first, W, out, status, summary);
  }
  if (first < n) {
    const std::size_t count = n - first;
    double x[W];
    double y[W];
    for (std::size_t k = 0; k < static_cast<std::size_t>(W); ++k) {
      const std::size_t i = first + std::min(k, count - 1);
      x[k] = in.x[i];
      y[k] = in.y[i];
    }
    solveLanes<Model, way, W>(p, x, y, options, s);
    store<W>(s, first, count, out, status, summary);
  }
  summary.counts[static_cast<std::size_t>(PointStatus::ok)] = n - summary.total();
  return summary;
}

template <Way way>
BatchSummary runBatch(const DistortionModel& model, XyIn in, XyOut out,
                                std::span<PointStatus> status, const SolveOptions& options,
                                const char* function) {
  if (!in.sizesAgree() || !out.sizesAgree() || out.size() != in.size() ||
      status.size() != in.size()) {
    throw Error(Error::INVALID_USE,
                "Batch views must have one length: input x " + std::to_string(in.x.size()) +
                    ", y " + std::to_string(in.y.size()) + "; output x " +
                    std::to_string(out.x.size()) + ", y " + std::to_string(out.y.size()) +
                    "; status " + std::to_string(status.size()),
                function);
  }
  return model.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    return batchLoop<Model, way>(bound.params, in, out, status, options);
  });
}

}  // namespace

DistortionPoint removeDistortionPoint(const DistortionModel& model, double dx, double dy,
                                      const SolveOptions& options) {
  return onePoint<Way::remove>(model, dx, dy, options);
}

DistortionPoint applyDistortionPoint(const DistortionModel& model, double ux, double uy,
                                     const SolveOptions& options) {
  return onePoint<Way::apply>(model, ux, uy, options);
}

BatchSummary removeDistortionBatch(const DistortionModel& model,
                                             XyIn distorted, XyOut undistorted,
                                             std::span<PointStatus> status,
                                             const SolveOptions& options) {
  return runBatch<Way::remove>(model, distorted, undistorted, status, options,
                               "removeDistortionBatch");
}

BatchSummary applyDistortionBatch(const DistortionModel& model,
                                            XyIn undistorted, XyOut distorted,
                                            std::span<PointStatus> status,
                                            const SolveOptions& options) {
  return runBatch<Way::apply>(model, undistorted, distorted, status, options,
                              "applyDistortionBatch");
}

}  // namespace swath
