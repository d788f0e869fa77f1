#pragma once
/// The seed's ISD getters (USGSCSM Utilities), with the seed's names, order and defaults.
///
/// Each getter reads one field of an ISD (the JSON document ALE writes for one image). When the
/// field is missing, null, of the wrong type or not finite, whatever the JSON is (an array or a
/// string at the root included), the getter appends one Warning (DATA_NOT_AVAILABLE) to `list`
/// when a list is given and returns the seed's documented default. No getter throws.
///
/// Where swath departs from the reference implementation (../shared/reference/QUIRKS.md G1-G9,
/// D1, D9) the getter's comment says so. Lengths, times and angles are returned as the ISD gives
/// them; lengths with a unit are returned in metres.

#include <swath/distortion.h>
#include <swath/rotation.h>
#include <swath/text.h>
#include <swath/warning.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swath {

/// `name_model`; "" when absent.
std::string getSensorModelName(const nlohmann::json& isd, WarningList* list = nullptr);
/// `image_identifier`; "" when absent. ALE ISDs have none: readIsd() then uses the file stem
/// (QUIRKS G5), this getter does not.
std::string getImageId(const nlohmann::json& isd, WarningList* list = nullptr);
/// `name_sensor`; "" when absent.
std::string getSensorName(const nlohmann::json& isd, WarningList* list = nullptr);
/// `name_platform`; "" when absent.
std::string getPlatformName(const nlohmann::json& isd, WarningList* list = nullptr);
/// `log_file`; "" when absent.
std::string getLogFile(const nlohmann::json& isd, WarningList* list = nullptr);
/// `image_lines`; 0 when absent. An integral floating-point value is accepted; a fractional one
/// is a warning (the reference truncated it silently).
int getTotalLines(const nlohmann::json& isd, WarningList* list = nullptr);
/// `image_samples`; 0 when absent. Integral values only, as getTotalLines.
int getTotalSamples(const nlohmann::json& isd, WarningList* list = nullptr);
/// `starting_ephemeris_time` (s); 0.0 when absent.
double getStartingTime(const nlohmann::json& isd, WarningList* list = nullptr);
/// `center_ephemeris_time` (s); 0.0 when absent.
double getCenterTime(const nlohmann::json& isd, WarningList* list = nullptr);
/// `ending_ephemeris_time` (s); 0.0 when absent.
double getEndingTime(const nlohmann::json& isd, WarningList* list = nullptr);

/// Column 0 (start line) of the line-scan rate table, rows of (start line, start time relative to
/// the centre time, integration time). A row that is not 3 finite values: a warning and {} (the
/// reference returned the rows before it).
std::vector<double> getIntegrationStartLines(const std::vector<std::vector<double>>& lineScanRate,
                                             WarningList* list = nullptr);
/// Column 1 (start time, s) of the line-scan rate table; as getIntegrationStartLines.
std::vector<double> getIntegrationStartTimes(const std::vector<std::vector<double>>& lineScanRate,
                                             WarningList* list = nullptr);
/// Column 2 (integration time, s) of the line-scan rate table; as getIntegrationStartLines.
std::vector<double> getIntegrationTimes(const std::vector<std::vector<double>>& lineScanRate,
                                        WarningList* list = nullptr);

/// `line_exposure_duration` (s); 0.0 when absent (the reference returned an uninitialised value,
/// QUIRKS G2).
double getExposureDuration(const nlohmann::json& isd, WarningList* list = nullptr);
/// `scaled_pixel_width` (m); 0.0 when absent (QUIRKS G2).
double getScaledPixelWidth(const nlohmann::json& isd, WarningList* list = nullptr);
/// `look_direction`; "" when absent. Its warning is its own (the reference reused the pixel-width
/// text, QUIRKS G3).
std::string getLookDirection(const nlohmann::json& isd, WarningList* list = nullptr);
/// `range_conversion_coefficients`: rows of 4, flattened; {} when absent or when a row is not 4
/// finite numbers.
std::vector<double> getScaleConversionCoefficients(const nlohmann::json& isd,
                                                   WarningList* list = nullptr);
/// `range_conversion_times` (s); {} when absent.
std::vector<double> getScaleConversionTimes(const nlohmann::json& isd,
                                            WarningList* list = nullptr);
/// `detector_sample_summing`; 0 when absent. Integral values only.
int getSampleSumming(const nlohmann::json& isd, WarningList* list = nullptr);
/// `detector_line_summing`; 0 when absent. Integral values only.
int getLineSumming(const nlohmann::json& isd, WarningList* list = nullptr);
/// `focal_length_model.focal_length` (mm); 0.0 when absent.
double getFocalLength(const nlohmann::json& isd, WarningList* list = nullptr);
/// `focal_length_model.focal_epsilon` (mm); 0.0 when absent.
double getFocalLengthEpsilon(const nlohmann::json& isd, WarningList* list = nullptr);
/// `focal2pixel_lines` (detector lines per mm, as ALE writes it); {} when absent.
std::vector<double> getFocal2PixelLines(const nlohmann::json& isd, WarningList* list = nullptr);
/// `focal2pixel_samples`; {} when absent.
std::vector<double> getFocal2PixelSamples(const nlohmann::json& isd, WarningList* list = nullptr);
/// `detector_center.line`; 0.0 when absent (QUIRKS G2).
double getDetectorCenterLine(const nlohmann::json& isd, WarningList* list = nullptr);
/// `detector_center.sample`; 0.0 when absent (QUIRKS G2).
double getDetectorCenterSample(const nlohmann::json& isd, WarningList* list = nullptr);
/// `starting_detector_line`; 0.0 when absent (QUIRKS G2).
double getDetectorStartingLine(const nlohmann::json& isd, WarningList* list = nullptr);
/// `starting_detector_sample`; 0.0 when absent (QUIRKS G2).
double getDetectorStartingSample(const nlohmann::json& isd, WarningList* list = nullptr);
/// `reference_height.minheight` in metres, converted from `reference_height.unit`; 0.0 when
/// either is absent or the unit is unknown.
double getMinHeight(const nlohmann::json& isd, WarningList* list = nullptr);
/// `reference_height.maxheight` in metres; as getMinHeight.
double getMaxHeight(const nlohmann::json& isd, WarningList* list = nullptr);
/// `radii.semimajor` in metres, converted from `radii.unit`; 0.0 when absent.
double getSemiMajorRadius(const nlohmann::json& isd, WarningList* list = nullptr);
/// `radii.semiminor` in metres; as getSemiMajorRadius.
double getSemiMinorRadius(const nlohmann::json& isd, WarningList* list = nullptr);

/// The model named by the first key of `optical_distortion` in sorted order (QUIRKS G6).
/// TRANSVERSE plus a warning when there is none, or when the name is not a model swath knows
/// (legendre, themisir: the reference gave TRANSVERSE silently, QUIRKS D9).
DistortionType getDistortionModel(const nlohmann::json& isd, WarningList* list = nullptr);
/// ALE's distortion enum (TRANSVERSE = 0, RADIAL = 1, KAGUYALISM, DAWNFC, LROLROCNAC, CAHVOR,
/// LUNARORBITER, RADTAN, KPLOSHADOWCAM = 8) to swath's, whose order differs (QUIRKS G7). Any
/// other value: TRANSVERSE plus a warning (the reference gave no warning).
DistortionType getDistortionModel(int aleDistortionModel, WarningList* list = nullptr);
/// The coefficients of the model getDistortionModel() finds, in the order the models expect:
/// - radial, dawnfc, lrolrocnac, cahvor, radtan, kplo_shadowcam: `coefficients` as given;
/// - transverse: `x` then `y`, each padded or cut to 10 (20 values);
/// - kaguyalism: `boresight_x`, `x` padded or cut to 4, `boresight_y`, `y` likewise (10 values);
/// - lunarorbiter: `perspective_x`, `perspective_y`, `center_point_x`, `center_point_y`, then the
///   first two values of `naif_keywords.INS<ikid>_OD_K` when the ISD has them (6 values), where
///   ikid is the first of `instrument_pointing.constant_frames`, or the only INS*_OD_K key
///   (QUIRKS D1; the reference had no lunarorbiter case and returned {}).
/// When they cannot be read: one warning (the reference added two, QUIRKS G8) and the model's
/// default: transverse the identity (x1 = 1, y2 = 1), radial 3 zeros, kaguyalism 10 zeros (the
/// reference's 8 were too few for its own model), dawnfc, lrolrocnac and kplo_shadowcam 1 zero,
/// cahvor 6 zeros, lunarorbiter 4 zeros, radtan 5 zeros.
std::vector<double> getDistortionCoeffs(const nlohmann::json& isd, WarningList* list = nullptr);
/// `optical_distortion.radial.coefficients`; {} plus a warning when absent. Declared but never
/// defined by the reference (QUIRKS G1).
std::vector<double> getRadialDistortion(const nlohmann::json& isd, WarningList* list = nullptr);

/// `sun_position.positions` in metres, flat x, y, z per time. The unit is `sun_position.unit`
/// when given, else km (ALE writes km without a unit key; the reference then failed, QUIRKS G4).
std::vector<double> getSunPositions(const nlohmann::json& isd, WarningList* list = nullptr);
/// `sun_position.velocities` in m/s, flat; the unit as getSunPositions, per second.
std::vector<double> getSunVelocities(const nlohmann::json& isd, WarningList* list = nullptr);
/// `instrument_position.positions` in metres, flat x, y, z per time; unit as getSunPositions.
/// Falls back to the reference's `sensor_position` (which needs its `unit`) when the ALE key
/// cannot be read (QUIRKS G4).
std::vector<double> getSensorPositions(const nlohmann::json& isd, WarningList* list = nullptr);
/// `instrument_position.velocities` in m/s, flat; as getSensorPositions.
std::vector<double> getSensorVelocities(const nlohmann::json& isd, WarningList* list = nullptr);
/// `instrument_pointing.quaternions`, flat x, y, z, w (scalar last, as ALE stores them) per time,
/// unchanged; falls back to `sensor_orientation.quaternions` (QUIRKS G4).
std::vector<double> getSensorOrientations(const nlohmann::json& isd, WarningList* list = nullptr);
/// `wavelength` (m); 0.0 when absent.
double getWavelength(const nlohmann::json& isd, WarningList* list = nullptr);

/// Replaces each quaternion q of `quaternions` (flat x, y, z, w) by r * q, in place, keeping the
/// x, y, z, w order. Trailing values that do not make a whole quaternion are left as they are.
void applyRotationToQuatVec(const Rotation& r, std::vector<double>& quaternions);
/// Replaces each point p of `xyz` (flat x, y, z) by r(p) + t, in place. Trailing values that do
/// not make a whole point are left as they are.
void applyRotationTranslationToXyzVec(const Rotation& r, const Vec3d& t, std::vector<double>& xyz);

}  // namespace swath
