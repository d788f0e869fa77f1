// swath.utilities' ISD getters: the seed's getters over an ISD given as a dict (or any JSON-able
// document), with the seed's names. Like the seed they never raise for the document's content:
// a field that cannot be read gives the documented default and, when a list is passed as
// `warnings`, one 'function: message' string appended to it.
#include "bindings.h"
#include "isd_documents.h"

#include <swath/isd.h>
#include <swath/text.h>

#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace swath::python {
namespace {

// Appends the getters' warnings to the caller's list, if one was given.
class WarningSink {
 public:
  explicit WarningSink(const py::handle& target) : target_(target) {
    if (!target_.is_none() && !py::isinstance<py::list>(target_)) {
      throw py::type_error("warnings: expected None or a list to append to");
    }
  }
  WarningList* list() { return &list_; }
  void flush() {
    if (target_.is_none()) return;
    auto out = py::reinterpret_borrow<py::list>(target_);
    for (const Warning& w : list_) out.append(w.getFunction() + ": " + w.getMessage());
  }

 private:
  py::handle target_;
  WarningList list_;
};

template <class Result>
void defGetter(py::module_& u, const char* name, Result (*getter)(const nlohmann::json&, WarningList*),
               const char* doc) {
  u.def(
      name,
      [getter](const py::handle& isd, const py::handle& warnings) {
        WarningSink sink(warnings);
        const nlohmann::json document = jsonFromPython(isd);
        Result r = getter(document, sink.list());
        sink.flush();
        return r;
      },
      py::arg("isd"), py::arg("warnings") = py::none(), doc);
}

using RateTable = std::vector<std::vector<double>>;

void defRateGetter(py::module_& u, const char* name,
                   std::vector<double> (*getter)(const RateTable&, WarningList*), const char* doc) {
  u.def(
      name,
      [getter](const RateTable& table, const py::handle& warnings) {
        WarningSink sink(warnings);
        std::vector<double> r = getter(table, sink.list());
        sink.flush();
        return r;
      },
      py::arg("lineScanRate"), py::arg("warnings") = py::none(), doc);
}

}  // namespace

void bindIsdGetters(py::module_& u) {
  defGetter(u, "getSensorModelName", &getSensorModelName, "`name_model`; '' when absent.");
  defGetter(u, "getImageId", &getImageId, "`image_identifier`; '' when absent.");
  defGetter(u, "getSensorName", &getSensorName, "`name_sensor`; '' when absent.");
  defGetter(u, "getPlatformName", &getPlatformName, "`name_platform`; '' when absent.");
  defGetter(u, "getLogFile", &getLogFile, "`log_file`; '' when absent.");
  defGetter(u, "getTotalLines", &getTotalLines, "`image_lines`; 0 when absent.");
  defGetter(u, "getTotalSamples", &getTotalSamples, "`image_samples`; 0 when absent.");
  defGetter(u, "getStartingTime", &getStartingTime, "`starting_ephemeris_time` (s).");
  defGetter(u, "getCenterTime", &getCenterTime, "`center_ephemeris_time` (s).");
  defGetter(u, "getEndingTime", &getEndingTime, "`ending_ephemeris_time` (s).");
  defRateGetter(u, "getIntegrationStartLines", &getIntegrationStartLines,
                "Column 0 (start line) of the line-scan rate table (rows of 3 numbers).");
  defRateGetter(u, "getIntegrationStartTimes", &getIntegrationStartTimes,
                "Column 1 (start time, s) of the line-scan rate table.");
  defRateGetter(u, "getIntegrationTimes", &getIntegrationTimes,
                "Column 2 (integration time, s) of the line-scan rate table.");
  defGetter(u, "getExposureDuration", &getExposureDuration, "`line_exposure_duration` (s).");
  defGetter(u, "getScaledPixelWidth", &getScaledPixelWidth, "`scaled_pixel_width` (m).");
  defGetter(u, "getLookDirection", &getLookDirection, "`look_direction` ('left' or 'right').");
  defGetter(u, "getScaleConversionCoefficients", &getScaleConversionCoefficients,
            "The SAR range conversion coefficients, flat.");
  defGetter(u, "getScaleConversionTimes", &getScaleConversionTimes,
            "The SAR range conversion times (s).");
  defGetter(u, "getSampleSumming", &getSampleSumming, "`detector_sample_summing`.");
  defGetter(u, "getLineSumming", &getLineSumming, "`detector_line_summing`.");
  defGetter(u, "getFocalLength", &getFocalLength, "`focal_length_model.focal_length` (mm).");
  defGetter(u, "getFocalLengthEpsilon", &getFocalLengthEpsilon,
            "`focal_length_model.focal_epsilon` (mm); 0 when absent.");
  defGetter(u, "getFocal2PixelLines", &getFocal2PixelLines, "`focal2pixel_lines` (3 values).");
  defGetter(u, "getFocal2PixelSamples", &getFocal2PixelSamples, "`focal2pixel_samples` (3 values).");
  defGetter(u, "getDetectorCenterLine", &getDetectorCenterLine, "`detector_center.line`.");
  defGetter(u, "getDetectorCenterSample", &getDetectorCenterSample, "`detector_center.sample`.");
  defGetter(u, "getDetectorStartingLine", &getDetectorStartingLine, "`starting_detector_line`.");
  defGetter(u, "getDetectorStartingSample", &getDetectorStartingSample,
            "`starting_detector_sample`.");
  defGetter(u, "getMinHeight", &getMinHeight, "`reference_height.minheight` (m).");
  defGetter(u, "getMaxHeight", &getMaxHeight, "`reference_height.maxheight` (m).");
  defGetter(u, "getSemiMajorRadius", &getSemiMajorRadius, "`radii.semimajor` in metres.");
  defGetter(u, "getSemiMinorRadius", &getSemiMinorRadius, "`radii.semiminor` in metres.");
  u.def(
      "getDistortionModel",
      [](const py::handle& isdOrAleNumber, const py::handle& warnings) {
        WarningSink sink(warnings);
        const DistortionType type =
            py::isinstance<py::int_>(isdOrAleNumber)
                ? getDistortionModel(isdOrAleNumber.cast<int>(), sink.list())
                : getDistortionModel(jsonFromPython(isdOrAleNumber), sink.list());
        sink.flush();
        return static_cast<int>(type);
      },
      py::arg("isd"), py::arg("warnings") = py::none(),
      "The distortion model (a swath.DistortionType value) an ISD names, or that ALE's number "
      "stands for.");
  defGetter(u, "getDistortionCoeffs", &getDistortionCoeffs,
            "The coefficients of the ISD's distortion model, in the order the models expect.");
  defGetter(u, "getRadialDistortion", &getRadialDistortion,
            "`optical_distortion.radial.coefficients`.");
  defGetter(u, "getSunPositions", &getSunPositions, "`sun_position.positions` in metres, flat.");
  defGetter(u, "getSunVelocities", &getSunVelocities, "`sun_position.velocities` in m/s, flat.");
  defGetter(u, "getSensorPositions", &getSensorPositions,
            "`instrument_position.positions` in metres, flat.");
  defGetter(u, "getSensorVelocities", &getSensorVelocities,
            "`instrument_position.velocities` in m/s, flat.");
  defGetter(u, "getSensorOrientations", &getSensorOrientations,
            "`instrument_pointing.quaternions`, flat x, y, z, w.");
  defGetter(u, "getWavelength", &getWavelength, "`wavelength` (m).");

  u.def(
      "stateAsJson",
      [](const std::string& state) {
        return py::module_::import("json").attr("loads")(stateAsJson(state).dump());
      },
      py::arg("modelState"),
      "A model state string (a name line, then JSON) as a dict: from the first '{' to the last "
      "'}'.");
  u.def(
      "readFileInString",
      [](const std::string& filename) {
        std::string text;
        const bool ok = readFileInString(filename, text);
        return py::make_tuple(ok, text);
      },
      py::arg("filename"), "(True, the file's text), or (False, '') when it cannot be read.");
  u.def(
      "sanitize",
      [](std::string text) {
        sanitize(text);
        return text;
      },
      py::arg("input"), "The string with its control characters (but tab) made newlines.");
  u.def(
      "applyRotationToQuatVec",
      [](const std::vector<double>& rotationWxyz, std::vector<double> quaternions) {
        if (rotationWxyz.size() != 4) throw py::value_error("r: expected w, x, y, z");
        applyRotationToQuatVec(Rotation(rotationWxyz[0], rotationWxyz[1], rotationWxyz[2], rotationWxyz[3]),
                               quaternions);
        return quaternions;
      },
      py::arg("r"), py::arg("quaternions"),
      "r * q for every quaternion q of `quaternions` (flat x, y, z, w); r is given w, x, y, z "
      "(ALE's Rotation constructor). Returns the new list.");
  u.def(
      "applyRotationTranslationToXyzVec",
      [](const std::vector<double>& rotationWxyz, const std::vector<double>& t, std::vector<double> xyz) {
        if (rotationWxyz.size() != 4) throw py::value_error("r: expected w, x, y, z");
        if (t.size() != 3) throw py::value_error("t: expected x, y, z");
        applyRotationTranslationToXyzVec(
            Rotation(rotationWxyz[0], rotationWxyz[1], rotationWxyz[2], rotationWxyz[3]),
            Vec3d{t[0], t[1], t[2]}, xyz);
        return xyz;
      },
      py::arg("r"), py::arg("t"), py::arg("xyz"),
      "r(p) + t for every point p of `xyz` (flat x, y, z); r given w, x, y, z. Returns the new "
      "list.");
}

}  // namespace swath::python
