// swath.remove_distortion and swath.apply_distortion: the kernels' batch faces over NumPy
// arrays, the model chosen and parametrised once a call, slices run under the Executor.
#include "bindings.h"
#include "numpy_arrays.h"

#include <swath/distortion_batch.h>
#include <swath/distortion_catalog.h>

#include <string>

namespace swath::python {
namespace {

DistortionType distortionTypeArgument(int value) {
  if (value < 0 || static_cast<std::size_t>(value) >= distortionCatalog().size()) {
    throw py::value_error("distortion_type: no distortion model " + std::to_string(value) +
                          " (swath.DistortionType lists them)");
  }
  return static_cast<DistortionType>(value);
}

enum class Direction { remove, apply };

py::tuple distortionBatch(Direction direction, const py::handle& xArgument,
                          const py::handle& yArgument, const py::handle& coefficients,
                          double focalLengthMm, int type, const SolveOptions& options,
                          int threads) {
  const char* xName = direction == Direction::remove ? "x" : "ux";
  const char* yName = direction == Direction::remove ? "y" : "uy";
  const InputArray x = inputArray(xArgument, xName);
  const InputArray y = inputArray(yArgument, yName);
  requireSameLengths({{xName, x.values.size()}, {yName, y.values.size()}});
  const InputArray coeffs = inputArray(coefficients, "coeffs");
  const char* function = direction == Direction::remove ? "remove_distortion" : "apply_distortion";
  const DistortionModel model(distortionTypeArgument(type), coeffs.values, focalLengthMm, function);
  const std::size_t n = x.values.size();
  py::array_t<double> outX = outputArray(n);
  py::array_t<double> outY = outputArray(n);
  OutputStatus status = outputStatus(n);
  Executor executor = executorFor(threads);
  const XyIn in{x.values, y.values};
  const XyOut out{mutableValues(outX), mutableValues(outY)};
  {
    py::gil_scoped_release released;
    executor.summarise(n, [&](std::size_t begin, std::size_t end) {
      const std::size_t count = end - begin;
      const auto st = status.view.subspan(begin, count);
      const BatchSummary s =
          direction == Direction::remove
              ? removeDistortionBatch(model, in.subview(begin, count), out.subview(begin, count), st, options)
              : applyDistortionBatch(model, in.subview(begin, count), out.subview(begin, count), st, options);
      return s.offsetBy(begin);
    });
  }
  return py::make_tuple(std::move(outX), std::move(outY), std::move(status.array));
}

}  // namespace

void bindDistortion(py::module_& m) {
  m.def(
      "remove_distortion",
      [](const py::handle& x, const py::handle& y, const py::handle& coeffs, double focalLength,
         int type, double tolerance, int maxIterations, int threads) {
        SolveOptions options;
        options.precision = tolerance;
        options.tolerance = tolerance;
        options.maxIterations = maxIterations;
        return distortionBatch(Direction::remove, x, y, coeffs, focalLength, type, options, threads);
      },
      py::arg("x"), py::arg("y"), py::arg("coeffs"), py::arg("focal_length"),
      py::arg("distortion_type"), py::arg("tolerance") = 1.0e-6, py::arg("max_iterations") = 50,
      py::arg("threads") = 0, R"doc(
Distorted focal-plane points (mm) to undistorted ones, as the seed's removeDistortion.

x, y: 1-D arrays of distorted focal-plane coordinates, mm, of one length.
coeffs: the model's coefficients, in the order of the ISD (swath.utilities.getDistortionCoeffs).
focal_length: mm (RADTAN only uses it).
distortion_type: a swath.DistortionType.
tolerance: mm, the convergence criterion and the largest residual accepted where the direction
is iterative; max_iterations: the solver's limit. threads: 0 for every core, or a count.

Returns (ux, uy, status): float64 arrays (NaN where a point has no solution) and a uint8 array
of swath.Status values. swath.Error for a coefficient count the model does not take.
)doc");
  m.def(
      "apply_distortion",
      [](const py::handle& ux, const py::handle& uy, const py::handle& coeffs, double focalLength,
         int type, double desiredPrecision, double tolerance, int maxIterations, int threads) {
        SolveOptions options;
        options.precision = desiredPrecision;
        options.tolerance = tolerance;
        options.maxIterations = maxIterations;
        return distortionBatch(Direction::apply, ux, uy, coeffs, focalLength, type, options, threads);
      },
      py::arg("ux"), py::arg("uy"), py::arg("coeffs"), py::arg("focal_length"),
      py::arg("distortion_type"), py::arg("desired_precision") = 1.0e-6,
      py::arg("tolerance") = 1.0e-6, py::arg("max_iterations") = 50, py::arg("threads") = 0, R"doc(
Undistorted focal-plane points (mm) to distorted ones, as the seed's applyDistortion.

ux, uy: 1-D arrays of undistorted focal-plane coordinates, mm, of one length.
coeffs, focal_length, distortion_type: as remove_distortion.
desired_precision: mm, the convergence criterion of the iterative directions; tolerance: mm,
the largest residual accepted; max_iterations: the solver's limit. threads: 0 for every core.

Returns (dx, dy, status), as remove_distortion.
)doc");
}

}  // namespace swath::python
