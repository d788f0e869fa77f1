// The compiled half of `import swath`: thin bindings over the engine's batch faces, pipelines
// and the seed's scalar utilities. No mathematics here; swath/__init__.py adds the enums.
#include "bindings.h"

#include <swath/distortion_catalog.h>
#include <swath/point_status.h>
#include <swath/version.h>

#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace py = pybind11;

PYBIND11_MODULE(_swath, m) {
  m.doc() = "swath's engine: sensor models, distortion and raster pipelines over NumPy arrays.";
  m.attr("__version__") = swath::versionString();

  // The words of swath::PointStatus and the names of swath::DistortionType, in enum order,
  // from which swath/__init__.py builds its IntEnums: one source of truth, the engine's.
  std::vector<std::string> statusWords;
  for (int s = 0; s < swath::kPointStatusCount; ++s) {
    statusWords.emplace_back(swath::pointStatusName(static_cast<swath::PointStatus>(s)));
  }
  m.attr("_status_words") = statusWords;
  std::vector<std::string> distortionKeys;
  for (const swath::DistortionInfo& info : swath::distortionCatalog()) {
    distortionKeys.emplace_back(info.isdKey);
  }
  m.attr("_distortion_isd_keys") = distortionKeys;

  swath::python::bindErrors(m);
  swath::python::bindSensorModel(m);
  swath::python::bindDistortion(m);
  swath::python::bindPipelines(m);
  py::module_ utilities = m.def_submodule(
      "utilities",
      "The seed's utilities (USGSCSM Utilities) with the seed's names, for one point at a time; "
      "output arguments are returned (a tuple when there are several).");
  swath::python::bindUtilities(utilities);
  swath::python::bindIsdGetters(utilities);
}
