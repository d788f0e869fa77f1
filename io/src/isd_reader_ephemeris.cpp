// Ephemerides of the strict reader: state and orientation tables, with their sizes, times and
// units checked.

#include <swath/error.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <string>

#include "isd_json.h"
#include "isd_reader_parts.h"

namespace swath::isd_reader {
namespace {

// ALE writes positions in km (velocities in km/s) and no `unit` key in its own ISDs.
constexpr double kAleMetresPerUnit = 1000.0;

// A rotation matrix read from text is orthonormal to about 1e-15; 1e-9 leaves room for rounded
// values while rejecting anything that is not a rotation.
constexpr double kRotationTolerance = 1e-9;

std::vector<double> readTimes(const Node& node, std::size_t minPoints) {
  const std::vector<double> times =
      node.numbers(minPoints, std::numeric_limits<std::size_t>::max(), "ephemeris times (s)");
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      // To 17 digits, as the value itself is said: equal times must not look different.
      std::ostringstream before;
      before.precision(17);
      before << times[i - 1];
      node.element(i).fail("a time later than the one before it (" + before.str() + " s)");
    }
  }
  return times;
}

// `rows` of `width` values, one per time.
std::vector<double> readRowsPerTime(const Node& node, std::size_t width, std::size_t times,
                                    std::string_view what, double scale = 1.0) {
  const std::vector<double> values = node.rows(width, scale);
  if (values.size() != width * times) {
    node.fail("an array of " + std::to_string(times) + " " + std::string(what) +
              " (one per ephemeris time)");
  }
  return values;
}

}  // namespace

StateTable readStateTable(const Node& node, std::size_t minPoints, bool requireVelocities) {
  StateTable table;
  double scale = kAleMetresPerUnit;
  if (const auto unit = node.find("unit")) {
    const auto metres = isd_json::metresPerUnit(unit->string());
    if (!metres) unit->fail("a length unit (\"m\", \"km\", \"cm\" or \"mm\")");
    scale = *metres;
  }
  table.timesS = readTimes(node.at("ephemeris_times"), minPoints);
  const std::size_t count = table.timesS.size();
  table.positionsM = readRowsPerTime(node.at("positions"), 3, count, "positions", scale);
  const auto velocities = node.find("velocities");
  if (velocities || requireVelocities) {
    table.velocitiesMPerS =
        readRowsPerTime(node.at("velocities"), 3, count, "velocities", scale);
  }
  if (const auto frame = node.find("reference_frame")) table.referenceFrame = frame->integer();
  return table;
}

OrientationTable readOrientationTable(const Node& node, std::size_t minPoints,
                                      WarningList& warnings) {
  OrientationTable table;
  table.timesS = readTimes(node.at("ephemeris_times"), minPoints);
  const std::size_t count = table.timesS.size();
  const Node quaternions = node.at("quaternions");
  // ALE writes quaternions scalar first (w, x, y, z); they are stored scalar last here, the
  // order of the sensor models' state and of Eigen's coefficients.
  const std::vector<double> wxyz =
      readRowsPerTime(quaternions, 4, count, "quaternions (w, x, y, z)");
  table.quatsXyzw.resize(wxyz.size());
  for (std::size_t i = 0; i < count; ++i) {
    const double* q = &wxyz[4 * i];
    if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] == 0.0) {
      quaternions.element(i).fail("a non-zero quaternion");
    }
    table.quatsXyzw[4 * i + 0] = q[1];
    table.quatsXyzw[4 * i + 1] = q[2];
    table.quatsXyzw[4 * i + 2] = q[3];
    table.quatsXyzw[4 * i + 3] = q[0];
  }
  if (const auto rates = node.find("angular_velocities")) {
    // ALE writes null where SPICE had no rates (CK segments without them). The pointing's
    // rates are never used; the body's only add its rotation to the body-fixed velocities
    // (the Hermite tangents of the trajectory), so an image without them still has geometry.
    try {
      table.angularVelocitiesRadPerS = readRowsPerTime(*rates, 3, count, "angular velocities");
    } catch (const Error&) {
      const bool body = node.pointer() == "/body_rotation";
      warnings.emplace_back(
          Warning::DATA_NOT_AVAILABLE,
          rates->pointer() + ": ignored (" + describe(rates->json()) + " where " +
              std::to_string(count) + " rows of 3 rates were expected); " +
              (body ? "the body-fixed sensor velocities then leave out the body's rotation"
                    : "no sensor model uses the pointing's rates"),
          "swath::readIsd");
    }
  }
  if (const auto frames = node.find("time_dependent_frames")) {
    table.timeDependentFrames = frames->integers();
  }
  if (const auto frames = node.find("constant_frames")) table.constantFrames = frames->integers();
  if (const auto rotation = node.find("constant_rotation")) {
    table.constantRotationRowMajor = rotation->numbers(9, 9);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> m(
        table.constantRotationRowMajor.data());
    const double offOrthonormal = (m * m.transpose() - Eigen::Matrix3d::Identity()).norm();
    if (!(offOrthonormal <= kRotationTolerance) || !(m.determinant() > 0.0)) {
      rotation->fail("a row-major rotation matrix (orthonormal, determinant +1)");
    }
  }
  if (const auto frame = node.find("reference_frame")) table.referenceFrame = frame->integer();
  return table;
}

}  // namespace swath::isd_reader
