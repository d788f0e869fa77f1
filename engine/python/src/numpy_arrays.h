#pragma once
// NumPy arrays in and out of the engine's structure-of-arrays batch faces. Inputs are read in
// place when they already are what a kernel reads (contiguous float64); anything else that
// NumPy can turn into real numbers is converted once. Outputs are new arrays that the kernels
// write directly: xyz is an (N, 3) array in Fortran order, so that each of its columns is one
// contiguous coordinate array.

#include <swath/point_status.h>
#include <swath/soa_views.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace swath::python {

namespace py = pybind11;

/// A 1-D float64 input: the array that holds the values (the caller's own when it was one
/// already) and a span over them. `name` is the argument's, for messages.
struct InputArray {
  py::array_t<double> array;
  std::span<const double> values;
};

/// `object` as a 1-D float64 array. TypeError for what is not real numbers (complex, strings,
/// bool, objects); ValueError for another number of dimensions.
InputArray inputArray(const py::handle& object, const char* name);

/// Heights: a scalar (one for every point) or a 1-D array of `n`.
InputArray inputHeights(const py::handle& object, std::size_t n, const char* name);

/// An (N, 3) input, its three columns as contiguous spans (read in place when the array is
/// float64 in Fortran order, as image_to_ground returns it; gathered once otherwise).
struct InputXyz {
  py::array_t<double, py::array::f_style> array;
  XyzIn view;
};
InputXyz inputXyz(const py::handle& object, const char* name);

/// ValueError unless every size agrees with the first: "lines and samples must have the same
/// length, got 3 and 4".
void requireSameLengths(const std::vector<std::pair<const char*, std::size_t>>& sizes);

/// New outputs of n points.
py::array_t<double> outputArray(std::size_t n);
struct OutputXyz {
  py::array_t<double, py::array::f_style> array;
  XyzOut view;
};
OutputXyz outputXyz(std::size_t n);
struct OutputStatus {
  py::array_t<std::uint8_t> array;
  std::span<PointStatus> view;
};
OutputStatus outputStatus(std::size_t n);

/// A writable span over a new output array.
std::span<double> mutableValues(py::array_t<double>& array);

}  // namespace swath::python
