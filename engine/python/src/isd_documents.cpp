#include "isd_documents.h"

#include <cerrno>
#include <filesystem>

namespace swath::python {

std::string pathArgument(const py::handle& object, const char* argument) {
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(object) && !py::hasattr(object, "__fspath__")) {
    throw py::type_error(std::string(argument) + ": expected a path (str or os.PathLike), got " +
                         std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  return os.attr("fsdecode")(object).cast<std::string>();
}

std::string existingPathArgument(const py::handle& object, const char* argument) {
  std::string path = pathArgument(object, argument);
  std::error_code ec;
  if (path.rfind("/vsi", 0) != 0 && !std::filesystem::exists(path, ec)) {
    // As open() raises it: errno, text, file name.
    PyErr_SetObject(PyExc_FileNotFoundError,
                    py::make_tuple(ENOENT, std::string(argument) + ": no such file", path).ptr());
    throw py::error_already_set();
  }
  return path;
}

nlohmann::json jsonFromPython(const py::handle& document) {
  // Through Python's own JSON writer (NaN refused: JSON has none), NumPy arrays and scalars as
  // their lists and numbers.
  const py::module_ json = py::module_::import("json");
  const py::cpp_function plain([](const py::handle& value) -> py::object {
    if (py::hasattr(value, "tolist")) return value.attr("tolist")();
    throw py::type_error("an ISD holds numbers, strings, lists and dicts, not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  });
  const std::string text =
      json.attr("dumps")(document, py::arg("default") = plain, py::arg("allow_nan") = false)
          .cast<std::string>();
  return nlohmann::json::parse(text);
}

IsdDocument isdDocument(const py::handle& pathOrDict, const char* argument) {
  const py::module_ abc = py::module_::import("collections.abc");
  if (py::isinstance(pathOrDict, abc.attr("Mapping"))) return {jsonFromPython(pathOrDict), kIsdDictSource};
  const std::string path = existingPathArgument(pathOrDict, argument);
  const std::vector<std::uint8_t> bytes = readIsdFileBytes(path);
  return {parseIsdBytes(bytes, path), path};
}

}  // namespace swath::python
