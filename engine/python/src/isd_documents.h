#pragma once
// ISDs as Python gives them: a path (str or os.PathLike) to a JSON or MessagePack file, or the
// document itself as a dict (what ALE's to_isd and json.load return).

#include <swath/isd_reader.h>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include <string>

namespace swath::python {

namespace py = pybind11;

/// What names an ISD given as a dict in messages (a file is named by its path).
inline constexpr const char* kIsdDictSource = "ISD dict";

struct IsdDocument {
  nlohmann::json json;
  std::string source;  ///< the path, or kIsdDictSource, for messages
};

/// A JSON-able Python object (dicts, lists, numbers, strings, NumPy arrays) as JSON;
/// ValueError for NaN or infinity, TypeError for anything else.
nlohmann::json jsonFromPython(const py::handle& document);

/// FileNotFoundError for a path that does not exist, TypeError for what is neither a path nor
/// a mapping, swath.Error for a file that is not an ISD document.
IsdDocument isdDocument(const py::handle& pathOrDict, const char* argument);

/// A filesystem path from a str or os.PathLike; TypeError otherwise.
std::string pathArgument(const py::handle& object, const char* argument);

/// pathArgument, and FileNotFoundError when nothing is there (GDAL's /vsi paths are let
/// through for GDAL to judge).
std::string existingPathArgument(const py::handle& object, const char* argument);

}  // namespace swath::python
