// swath::Error becomes swath.Error (a RuntimeError) with the engine's message; the bindings'
// own argument checks raise ValueError and TypeError, as NumPy does.
#include "bindings.h"

#include <swath/error.h>

namespace swath::python {

void bindErrors(py::module_& m) {
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError).doc() =
      "An error of the swath engine (swath::Error): an unreadable or invalid ISD, DEM or "
      "image, an output that cannot be written, a parameter the model refuses.";
}

Executor executorFor(int threads) {
  try {
    return Executor(ParallelOptions{threads});
  } catch (const Error& e) {
    throw py::value_error(e.getMessage());
  }
}

}  // namespace swath::python
