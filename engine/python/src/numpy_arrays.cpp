#include "numpy_arrays.h"

#include <string>

namespace swath::python {
namespace {

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s += std::to_string(a.shape(i));
    s += (a.ndim() == 1 ? "," : (i + 1 < a.ndim() ? ", " : ""));
  }
  return s + ")";
}

// Integers and floats of any width convert to float64 exactly or by rounding, as NumPy's
// astype does; complex, bool, strings and objects have no meaning as coordinates.
py::array realArray(const py::handle& object, const char* name) {
  py::array a = py::array::ensure(object);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + ": expected an array of real numbers, got " +
                         std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + ": expected real numbers, got dtype " +
                         std::string(py::str(a.dtype())));
  }
  return a;
}

// The same array when it is C-contiguous native float64 (NumPy returns it, not a copy).
py::array_t<double> asFloat64(const py::array& a) {
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

}  // namespace

InputArray inputArray(const py::handle& object, const char* name) {
  const py::array a = realArray(object, name);
  if (a.ndim() != 1) {
    throw py::value_error(std::string(name) + ": expected a 1-D array, got shape " + shapeText(a));
  }
  py::array_t<double> values = asFloat64(a);
  const std::span<const double> span(values.data(), static_cast<std::size_t>(values.size()));
  return {std::move(values), span};
}

InputArray inputHeights(const py::handle& object, std::size_t n, const char* name) {
  const py::array a = realArray(object, name);
  if (a.ndim() == 0) {
    py::array_t<double> values = asFloat64(py::array(a.attr("reshape")(1)));
    const std::span<const double> span(values.data(), 1);
    return {std::move(values), span};
  }
  InputArray heights = inputArray(object, name);
  if (heights.values.size() != n) {
    throw py::value_error(std::string(name) + ": expected a scalar or " + std::to_string(n) +
                          " values (one a point), got " + std::to_string(heights.values.size()));
  }
  return heights;
}

InputXyz inputXyz(const py::handle& object, const char* name) {
  const py::array a = realArray(object, name);
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(name) + ": expected shape (N, 3), got " + shapeText(a));
  }
  auto columns = py::array_t<double, py::array::f_style | py::array::forcecast>::ensure(a);
  const auto n = static_cast<std::size_t>(columns.shape(0));
  const double* base = columns.data();
  const XyzIn view{{base, n}, {base + n, n}, {base + 2 * n, n}};
  return {std::move(columns), view};
}

void requireSameLengths(const std::vector<std::pair<const char*, std::size_t>>& sizes) {
  for (const auto& [name, size] : sizes) {
    if (size == sizes.front().second) continue;
    throw py::value_error(std::string(sizes.front().first) + " and " + name +
                          " must have the same length, got " +
                          std::to_string(sizes.front().second) + " and " + std::to_string(size));
  }
}

py::array_t<double> outputArray(std::size_t n) {
  return py::array_t<double>(static_cast<py::ssize_t>(n));
}

std::span<double> mutableValues(py::array_t<double>& array) {
  return {array.mutable_data(), static_cast<std::size_t>(array.size())};
}

OutputXyz outputXyz(std::size_t n) {
  py::array_t<double, py::array::f_style> a({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  double* base = a.mutable_data();
  const XyzOut view{{base, n}, {base + n, n}, {base + 2 * n, n}};
  return {std::move(a), view};
}

OutputStatus outputStatus(std::size_t n) {
  py::array_t<std::uint8_t> a(static_cast<py::ssize_t>(n));
  // PointStatus is a std::uint8_t enumeration: the array's bytes are its values.
  static_assert(sizeof(PointStatus) == sizeof(std::uint8_t));
  const std::span<PointStatus> view(reinterpret_cast<PointStatus*>(a.mutable_data()), n);
  return {std::move(a), view};
}

}  // namespace swath::python
