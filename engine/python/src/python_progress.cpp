#include "python_progress.h"

#include <string>

namespace swath::python {

PythonProgress::PythonProgress(py::object callback)
    : callback_(std::move(callback)), exception_(py::none()) {
  if (!callback_.is_none() && !PyCallable_Check(callback_.ptr())) {
    throw py::type_error("progress: expected None or a callable progress(fraction, message)");
  }
}

Progress PythonProgress::progress() { return Progress::fromGdal(&PythonProgress::report, this); }

int PythonProgress::report(double fraction, const char* message, void* data) {
  auto* self = static_cast<PythonProgress*>(data);
  py::gil_scoped_acquire held;
  if (!self->exception_.is_none()) return FALSE;
  try {
    // Signal handlers run on the main thread only; elsewhere this returns 0.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!self->callback_.is_none()) {
      const py::object answer = self->callback_(fraction, message ? message : "");
      if (!answer.is_none() && !answer.cast<bool>()) return FALSE;
    }
  } catch (py::error_already_set& e) {
    self->exception_ = e.value();
    return FALSE;
  }
  return TRUE;
}

void PythonProgress::raiseIfInterrupted() {
  if (exception_.is_none()) return;
  py::object exception = exception_;
  exception_ = py::none();
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exception.ptr())), exception.ptr());
  throw py::error_already_set();
}

}  // namespace swath::python
