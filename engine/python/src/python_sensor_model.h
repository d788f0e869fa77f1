#pragma once
// What swath.SensorModel holds: the engine's model and what Python shows of its ISD.

#include <swath/sensors/sensor_model.h>

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

namespace swath::python {

namespace py = pybind11;

struct PythonSensorModel {
  SensorModel model;
  std::string modelName;  ///< name_model
  std::string source;     ///< the ISD's path, or "ISD dict"
  std::vector<std::string> warnings;  ///< the seed getters', "function: message"

  /// From a path or a dict (isd_documents.h).
  static PythonSensorModel fromDocument(const py::handle& pathOrDict);
  /// `modelOrIsd` itself when it is a swath.SensorModel; otherwise one built into `storage`.
  static const PythonSensorModel& of(const py::handle& modelOrIsd,
                                     std::optional<PythonSensorModel>& storage);
};

}  // namespace swath::python
