#pragma once
/// swath's own strict ISD reader: an ISD (JSON or MessagePack) in, validated typed parameters for
/// the frame, line-scan, push-frame and SAR sensor models out, or a swath::Error whose message names the source,
/// the JSON pointer of the offending value (/instrument_pointing/quaternions/17) and what was
/// expected there. Unlike the seed's getters (swath/isd.h) nothing is defaulted silently.
///
/// Units are normalised at this boundary: lengths in metres (body radii, heights, positions),
/// velocities in m/s, focal-plane quantities in millimetres (as ALE writes them), times in
/// seconds (ephemeris time, TDB seconds past J2000). Quaternions, which ALE writes scalar first
/// (w, x, y, z), are stored scalar last (x, y, z, w), as the field names say. Ephemerides are stored as the ISD gives them (J2000 for
/// instrument and sun positions, per their `reference_frame`); turning them into body-fixed
/// sensor states is the sensor models' work.

#include <swath/distortion.h>
#include <swath/warning.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swath {

/// The sensor models readIsd() serves.
enum class SensorModelKind { frame, lineScan, pushFrame, sar };

/// Positions (and velocities, when given) sampled at times: a spacecraft or the sun.
struct StateTable {
  std::vector<double> timesS;
  std::vector<double> positionsM;       ///< x, y, z per time
  std::vector<double> velocitiesMPerS;  ///< x, y, z per time; empty when the ISD has none
  int referenceFrame = 1;               ///< NAIF frame code (1: J2000)
};

/// Rotations sampled at times: the instrument's pointing or the body's rotation, from
/// `reference_frame` to the frame chain's end, with ALE's constant part.
struct OrientationTable {
  std::vector<double> timesS;
  std::vector<double> quatsXyzw;                 ///< x, y, z, w per time (the ISD's w first, moved)
  std::vector<double> angularVelocitiesRadPerS;  ///< x, y, z per time; empty when absent
  std::vector<int> timeDependentFrames;          ///< NAIF codes; empty when absent
  std::vector<int> constantFrames;               ///< NAIF codes; empty when absent
  std::vector<double> constantRotationRowMajor{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< identity if absent
  int referenceFrame = 1;
};

/// One row of a line scanner's rate table: from `startLine` on, lines start every
/// `integrationTimeS`, the first at `startTimeS` relative to the centre time. A negative
/// integration time is a scan whose time runs backwards over its lines; zero is refused.
struct LineScanRate {
  double startLine = 0.0;
  double startTimeS = 0.0;
  double integrationTimeS = 0.0;
};

/// A frame camera's rolling-shutter jitter (USGSCSM's `jitter` block): polynomial coefficients
/// (highest power first, no constant term) and the exposure time of every line.
struct FrameJitter {
  std::vector<double> lineCoefficients;
  std::vector<double> sampleCoefficients;
  std::vector<double> lineTimesS;
};

/// A push-frame camera's framelets (USGSCSM's push-frame ISD keys): each framelet of
/// `frameletHeight` detector lines is a frame exposure of `exposureDurationS`, one every
/// `interframeDelayS` from `starting_ephemeris_time`.
struct PushFrameTiming {
  double exposureDurationS = 0.0;  ///< `exposure_duration`
  double interframeDelayS = 0.0;   ///< `interframe_delay`
  int frameletHeight = 0;          ///< `framelet_height`, detector lines before summing
  bool frameletsFlipped = false;   ///< `framelets_flipped`: each framelet stored upside down
  bool frameletOrderReversed = false;  ///< `framelet_order_reversed`: last exposure first
  int numLinesOverlap = 0;  ///< `num_lines_overlap` (even; 0 when absent): lines shared by neighbours
};

/// A synthetic-aperture radar's range-Doppler geometry (USGSCSM's SAR ISD keys): lines are
/// azimuth times, one every `exposureDurationS` from `starting_ephemeris_time`; samples are
/// ground range in steps of `scaledPixelWidthM`, turned into slant range by a cubic whose
/// coefficients the ISD gives at a few times.
struct SarParams {
  double exposureDurationS = 0.0;   ///< `line_exposure_duration`, > 0
  double scaledPixelWidthM = 0.0;   ///< `scaled_pixel_width`, ground range per sample, > 0
  double wavelengthM = 0.0;         ///< `wavelength`, > 0
  bool lookLeft = false;            ///< `look_direction`: "left" or "right" of the ground track
  double endingTimeS = 0.0;         ///< `ending_ephemeris_time`, after the start
  /// `range_conversion_coefficients`: per time, slant = c0 + c1 g + c2 g^2 + c3 g^3 (m, g the
  /// ground range in m), flat, 4 per row.
  std::vector<double> rangeCoefficients;
  std::vector<double> rangeTimesS;  ///< `range_conversion_times` (ET), one per row, increasing
};

/// A projected image (USGS_ASTRO_PROJECTED_SENSOR_MODEL): a line-scan ISD that also carries
/// the map the image was projected onto, as the reference's plugin decides (QUIRKS S10).
struct ProjectedImage {
  bool present = false;                 ///< both `geotransform` and `projection` given
  std::array<double, 6> geoTransform{};  ///< `geotransform`, GDAL's six terms
  std::string projection;               ///< `projection`, a PROJ string (or anything OGR reads)
};

/// Everything a frame, line-scan, push-frame or SAR sensor model takes from one ISD, validated.
struct Isd {
  std::string source;  ///< the file (or name) it was read from, for messages
  SensorModelKind kind = SensorModelKind::frame;
  std::string modelName;  ///< `name_model` as given
  std::string imageId;    ///< `image_identifier`, else the source's file stem (QUIRKS G5)
  std::string sensorName;
  std::string platformName;

  int lines = 0;
  int samples = 0;
  double startingTimeS = 0.0;  ///< `starting_ephemeris_time`; the centre time for a frame without it
  double centerTimeS = 0.0;
  std::vector<LineScanRate> lineScanRate;  ///< line scanner: at least one row; frame: empty

  double focalLengthMm = 0.0;
  double focalLengthEpsilonMm = 0.0;  ///< 0 when absent
  std::array<double, 3> focal2PixelLines{};    ///< detector line = [0] + [1] x + [2] y (x, y mm)
  std::array<double, 3> focal2PixelSamples{};  ///< detector sample = [0] + [1] x + [2] y
  double detectorCenterLine = 0.0;
  double detectorCenterSample = 0.0;
  double startingDetectorLine = 0.0;
  double startingDetectorSample = 0.0;
  double lineSumming = 1.0;
  double sampleSumming = 1.0;

  DistortionType distortion = TRANSVERSE;
  std::vector<double> distortionCoefficients;  ///< in the order getDistortionCoeffs() gives

  double semiMajorM = 0.0;
  double semiMinorM = 0.0;
  double minHeightM = 0.0;  ///< `reference_height`; 0 when absent
  double maxHeightM = 0.0;

  StateTable instrumentPosition;
  StateTable sunPosition;
  OrientationTable instrumentPointing;
  OrientationTable bodyRotation;
  FrameJitter jitter;  ///< frame only; empty when the ISD has none
  PushFrameTiming pushFrame;  ///< push frame only
  SarParams sar;              ///< SAR only (which has no detector, distortion or pointing)
  ProjectedImage projected;   ///< line scanner only: the image is map-projected

  /// What the reader read leniently because no model needs it (a null `angular_velocities`,
  /// say), or found unusual but usable (a scan whose time runs backwards): one warning each,
  /// naming the key. `swath info` prints them.
  WarningList warnings;
};

/// Reads and validates the ISD in `path` (JSON, or MessagePack when the first byte starts a
/// MessagePack map). Throws swath::Error: FILE_READ when the file cannot be read,
/// ISD_NOT_SUPPORTED for anything wrong inside it.
Isd readIsd(const std::filesystem::path& path);

/// The same from a parsed document; `sourceName` names it in messages and gives the image id
/// when the ISD has none.
Isd readIsd(const nlohmann::json& isd, std::string_view sourceName);

/// The bytes of an ISD file, for parseIsdBytes. Throws swath::Error (FILE_READ) naming the file
/// when it is a directory or cannot be opened or read.
std::vector<std::uint8_t> readIsdFileBytes(const std::filesystem::path& path);

/// The same from the bytes of a file (JSON or MessagePack).
Isd readIsdFromBytes(std::span<const std::uint8_t> bytes, std::string_view sourceName);

/// Parses the bytes of an ISD file, JSON or MessagePack (told apart by the first byte: a
/// MessagePack map starts with 0x80-0x8f, 0xde or 0xdf, which no JSON text can), refusing
/// nesting deeper than an ISD can have. Throws swath::Error naming `sourceName`.
nlohmann::json parseIsdBytes(std::span<const std::uint8_t> bytes, std::string_view sourceName);

}  // namespace swath
