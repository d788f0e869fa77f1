// swath.SensorModel: the engine's SensorModel facade built from an ISD, its batch
// imageToGround and groundToImage over NumPy arrays, with the GIL released while they run.
#include "bindings.h"
#include "isd_documents.h"
#include "numpy_arrays.h"
#include "python_sensor_model.h"

#include <swath/isd_warnings.h>

#include <pybind11/stl.h>

#include <string>

namespace swath::python {

PythonSensorModel PythonSensorModel::fromDocument(const py::handle& pathOrDict) {
  const IsdDocument document = isdDocument(pathOrDict, "isd");
  const Isd isd = readIsd(document.json, document.source);
  std::vector<std::string> warnings;
  for (const Warning& w : isdGetterWarnings(document.json)) {
    warnings.push_back(w.getFunction() + ": " + w.getMessage());
  }
  return {SensorModel::fromIsd(isd), isd.modelName, document.source, std::move(warnings)};
}

const PythonSensorModel& PythonSensorModel::of(const py::handle& modelOrIsd,
                                               std::optional<PythonSensorModel>& storage) {
  if (py::isinstance<PythonSensorModel>(modelOrIsd)) return modelOrIsd.cast<const PythonSensorModel&>();
  storage.emplace(fromDocument(modelOrIsd));  // a SensorModel is moved, never assigned
  return *storage;
}

namespace {

py::tuple imageToGround(const PythonSensorModel& self, const py::handle& lines,
                        const py::handle& samples, const py::handle& heights, int threads) {
  const InputArray line = inputArray(lines, "lines");
  const InputArray sample = inputArray(samples, "samples");
  requireSameLengths({{"lines", line.values.size()}, {"samples", sample.values.size()}});
  const std::size_t n = line.values.size();
  const InputArray height = inputHeights(heights, n, "heights");
  OutputXyz xyz = outputXyz(n);
  OutputStatus status = outputStatus(n);
  Executor executor = executorFor(threads);
  {
    py::gil_scoped_release released;
    self.model.imageToGround(executor, LineSampleIn{line.values, sample.values}, height.values,
                             xyz.view, {}, status.view);
  }
  return py::make_tuple(std::move(xyz.array), std::move(status.array));
}

py::tuple groundToImage(const PythonSensorModel& self, const py::handle& xyzArgument, int threads) {
  const InputXyz xyz = inputXyz(xyzArgument, "xyz");
  const std::size_t n = xyz.view.size();
  py::array_t<double> line = outputArray(n);
  py::array_t<double> sample = outputArray(n);
  py::array_t<double> precision = outputArray(n);
  OutputStatus status = outputStatus(n);
  Executor executor = executorFor(threads);
  const LineSampleOut pixels{mutableValues(line), mutableValues(sample)};
  const std::span<double> precisionPx = mutableValues(precision);
  {
    py::gil_scoped_release released;
    self.model.groundToImage(executor, xyz.view, pixels, precisionPx, status.view);
  }
  return py::make_tuple(std::move(line), std::move(sample), std::move(precision),
                        std::move(status.array));
}

}  // namespace

void bindSensorModel(py::module_& m) {
  py::class_<PythonSensorModel>(m, "SensorModel", R"doc(
A sensor model built from an ISD (as ALE writes them): a frame camera or a line scanner.

    SensorModel(isd)

isd: a path (str or os.PathLike) to a JSON or MessagePack ISD file, or the ISD itself as a
dict. Raises FileNotFoundError for a missing file and swath.Error, with the engine's message
naming the file and key, for an ISD swath cannot build a model from.

Image coordinates are CSM's (GDAL's pixel/line): (0, 0) is the top-left corner of the first
pixel, (0.5, 0.5) its centre. Ground points are body-fixed x, y, z in metres.
)doc")
      .def(py::init([](const py::handle& isd) { return PythonSensorModel::fromDocument(isd); }),
           py::arg("isd"))
      .def_property_readonly(
          "model_name", [](const PythonSensorModel& s) { return s.modelName; },
          "The ISD's name_model, e.g. 'USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL'.")
      .def_property_readonly(
          "kind", [](const PythonSensorModel& s) { return s.model.kindName(); },
          "'frame camera' or 'line scanner'.")
      .def_property_readonly(
          "image_size",
          [](const PythonSensorModel& s) { return py::make_tuple(s.model.lines(), s.model.samples()); },
          "(lines, samples) of the image.")
      .def_property_readonly(
          "radii",
          [](const PythonSensorModel& s) {
            const EllipsoidRadii r = s.model.ellipsoid();
            return py::make_tuple(r.semiMajorM, r.semiMinorM);
          },
          "(semi-major, semi-minor) radius of the ISD's ellipsoid, metres.")
      .def_property_readonly(
          "source", [](const PythonSensorModel& s) { return s.source; },
          "The ISD's path, or 'ISD dict'.")
      .def_property_readonly(
          "warnings", [](const PythonSensorModel& s) { return s.warnings; },
          "Every warning the seed's getters raise reading this ISD, as 'function: message' "
          "(the list of `swath info`).")
      .def("__repr__",
           [](const PythonSensorModel& s) {
             return "<swath.SensorModel " + s.modelName + " " + std::to_string(s.model.lines()) +
                    " x " + std::to_string(s.model.samples()) + " from " + s.source + ">";
           })
      .def("image_to_ground", &imageToGround, py::arg("lines"), py::arg("samples"),
           py::arg("heights") = 0.0, py::arg("threads") = 0, R"doc(
Body-fixed points where the pixels' rays meet the ellipsoid raised by `heights`.

lines, samples: 1-D arrays of image coordinates (pixels), of one length N.
heights: metres above the ISD's ellipsoid (geodetic), a scalar or one a point.
threads: 0 for every core, or a count (as --threads).

Returns (xyz, status): xyz an (N, 3) float64 array (x, y, z in metres; NaN where the point
failed), status a uint8 array of swath.Status values. The GIL is released while it runs.
)doc")
      .def("ground_to_image", &groundToImage, py::arg("xyz"), py::arg("threads") = 0, R"doc(
The image pixels that see body-fixed points.

xyz: an (N, 3) array of x, y, z in metres (read in place when it is float64 in Fortran
order, as image_to_ground returns it).
threads: 0 for every core, or a count (as --threads).

Returns (line, sample, precision, status): float64 arrays of N (precision in pixels, the
solution's achieved precision; NaN where the point failed) and a uint8 array of swath.Status
values. The GIL is released while it runs.
)doc");
}

}  // namespace swath::python
