#include <swath/distortion/direction.h>
#include <swath/distortion_batch.h>
#include <swath/error.h>

#include <algorithm>
#include <string>
#include <type_traits>

namespace swath {
namespace {

using distortion::Lanes;
using distortion::LaneSolution;

/// Points per lane group of the batch loop: enough to fill the SIMD registers several times
/// over, few enough that a model's temporaries stay in L1.
constexpr int kBatchLanes = 8;

enum class Way { remove, apply };

template <class Model, Way way, int W>
void solveLanes(const typename Model::Params& p, const Lanes<W>& x, const Lanes<W>& y,
                const SolveOptions& options, LaneSolution<W>& out) {
  if constexpr (way == Way::remove) {
    distortion::removeLanes<Model, W>(p, x, y, options, out);
  } else {
    distortion::applyLanes<Model, W>(p, x, y, options, out);
  }
}

// [[gnu::flatten]]: inline the whole lane computation (model, solver, Eigen's expression
// evaluators) into the kernel; left to its heuristics, g++ keeps Eigen's evaluators as calls.
template <Way way>
[[gnu::flatten]] DistortionPoint onePoint(const DistortionModel& model, double x, double y,
                         const SolveOptions& options) {
  return model.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    LaneSolution<1> s;
    solveLanes<Model, way, 1>(bound.params, Lanes<1>::Constant(x), Lanes<1>::Constant(y),
                              options, s);
    return DistortionPoint{s.x(0), s.y(0), s.status[0], s.iterations[0], s.residual(0)};
  });
}

/// The serial kernel: lane groups of kBatchLanes points; the last group is padded with copies
/// of its last point (every lane is independent, so padding changes nothing else).
template <class Model, Way way>
[[gnu::flatten]] BatchSummary batchLoop(const typename Model::Params& p, XyIn in, XyOut out,
                                 std::span<PointStatus> status, const SolveOptions& options) {
  constexpr int W = kBatchLanes;
  BatchSummary summary;
  const std::size_t n = in.size();
  Lanes<W> x;
  Lanes<W> y;
  LaneSolution<W> s;
  for (std::size_t first = 0; first < n; first += W) {
    const std::size_t count = std::min<std::size_t>(W, n - first);
    for (int k = 0; k < W; ++k) {
      const std::size_t i = first + std::min<std::size_t>(static_cast<std::size_t>(k), count - 1);
      x(k) = in.x[i];
      y(k) = in.y[i];
    }
    solveLanes<Model, way, W>(p, x, y, options, s);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = first + k;
      out.x[i] = s.x(static_cast<int>(k));
      out.y[i] = s.y(static_cast<int>(k));
      const PointStatus st = s.status[k];
      status[i] = st;
      ++summary.counts[static_cast<std::size_t>(st)];
      if (st != PointStatus::ok && summary.firstFailureIndex == BatchSummary::kNoFailure) {
        summary.firstFailureIndex = i;
        summary.firstFailureStatus = st;
      }
    }
  }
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
