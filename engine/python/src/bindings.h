#pragma once
// The parts of the _swath extension module, one function a part, called by module.cpp in
// this order (later parts use the types and exceptions the earlier ones registered).

#include <swath/execution/executor.h>

#include <pybind11/pybind11.h>

namespace swath::python {

namespace py = pybind11;

void bindErrors(py::module_& m);
void bindSensorModel(py::module_& m);
void bindDistortion(py::module_& m);
void bindPipelines(py::module_& m);
void bindUtilities(py::module_& utilities);
void bindIsdGetters(py::module_& utilities);

/// The executor for a `threads` argument, as --threads gives it: 0 all cores, N that many;
/// ValueError with the engine's message for a negative count.
Executor executorFor(int threads);

}  // namespace swath::python
