// A swath::Progress that reports to Python: an optional callable progress(fraction, message)
// (returning False cancels, as GDAL's callbacks do) and Ctrl-C, which cancels the run and is
// raised as KeyboardInterrupt once the pipeline has stopped and cleaned up.
#pragma once

#include <swath/progress.h>

#include <pybind11/pybind11.h>

namespace swath::python {

namespace py = pybind11;

class PythonProgress {
 public:
  /// `callback`: None or a callable (TypeError otherwise). Built with the GIL held.
  explicit PythonProgress(py::object callback);

  /// Valid while this object lives; called from any thread, it takes the GIL to report.
  Progress progress();

  /// Re-raises what stopped the run (a KeyboardInterrupt, an exception of the callback), if
  /// anything did. Call with the GIL held, after the pipeline returned or threw.
  void raiseIfInterrupted();

 private:
  static int report(double fraction, const char* message, void* data);

  py::object callback_;
  py::object exception_;  // what stopped the run, or None
};

}  // namespace swath::python
