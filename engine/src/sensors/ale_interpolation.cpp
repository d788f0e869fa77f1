#include <swath/error.h>
#include <swath/sensors/ale_interpolation.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace swath::ale {
namespace {

std::vector<Eigen::Vector3d> vectors(const std::vector<double>& flat) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(flat.size() / 3);
  for (std::size_t i = 0; i + 2 < flat.size(); i += 3) {
    out.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  }
  return out;
}

/// ALE's Rotation(axis, angle): Eigen's AngleAxis with the axis normalised, which leaves a zero
/// vector as it is (then the rotation is the identity, not NaN).
Eigen::Quaterniond axisAngle(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

}  // namespace

std::size_t interpolationIndex(std::span<const double> times, double t) {
  if (times.size() < 2) {
    throw Error(Error::INVALID_USE, "interpolation needs at least two nodes",
                "swath::ale::interpolationIndex");
  }
  auto next = std::upper_bound(times.begin(), times.end(), t);
  if (next == times.end()) --next;
  if (next != times.begin()) --next;
  return static_cast<std::size_t>(next - times.begin());
}

States::States(std::vector<double> times, std::vector<Eigen::Vector3d> positions,
               std::vector<Eigen::Vector3d> velocities)
    : times_(std::move(times)),
      positions_(std::move(positions)),
      velocities_(std::move(velocities)) {
  if (times_.empty() || positions_.size() != times_.size() ||
      (!velocities_.empty() && velocities_.size() != times_.size())) {
    throw Error(Error::INVALID_USE,
                "an ephemeris needs one position (and velocity, if any) per time",
                "swath::ale::States");
  }
  // ALE: an ephemeris has velocities unless every one of them is zero.
  hasVelocity_ = std::any_of(velocities_.begin(), velocities_.end(),
                             [](const Eigen::Vector3d& v) { return !(v.array() == 0.0).all(); });
  if (!hasVelocity_) velocities_.assign(times_.size(), Eigen::Vector3d::Zero());
}

States States::fromTable(const StateTable& table) {
  return States(table.timesS, vectors(table.positionsM), vectors(table.velocitiesMPerS));
}

StateVector States::node(std::size_t i) const {
  return {positions_[i], velocities_[i], hasVelocity_};
}

StateVector States::at(double t) const {
  const std::size_t n = times_.size();
  // A node time returns the node itself, not an interpolation through it.
  const auto hit = std::lower_bound(times_.begin(), times_.end(), t);
  if (hit != times_.end() && *hit == t) {
    return node(static_cast<std::size_t>(hit - times_.begin()));
  }
  if (n == 1) {
    if (!hasVelocity_) return node(0);
    return {positions_[0] + velocities_[0] * (t - times_[0]), velocities_[0], true};
  }
  if (!hasVelocity_) {
    // ALE's spline without velocities (the GSL or Lagrange path) is not exercised by any ISD;
    // swath refuses rather than guesses which one.
    throw Error(Error::ISD_NOT_SUPPORTED,
                "interpolating an ephemeris without velocities is not supported",
                "swath::ale::States::at");
  }
  const std::size_t i = interpolationIndex(times_, t);
  // ALE forms the abscissae relative to the middle of the 8-node window around the interval;
  // the same here, so that the rounding agrees too.
  const std::size_t first = i >= 3 ? i - 3 : 0;
  const std::size_t last = std::min(i + 4, n - 1);
  const double base = (times_[first] + times_[last]) / 2.0;
  const double x0 = times_[i] - base;
  const double x1 = times_[i + 1] - base;
  const double h = x1 - x0;
  const double u = ((t - base) - x0) / h;
  const double u2 = u * u;
  const double u3 = u2 * u;
  // Cubic Hermite basis (position) and its derivative (velocity).
  const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
  const double h10 = u3 - 2.0 * u2 + u;
  const double h01 = -2.0 * u3 + 3.0 * u2;
  const double h11 = u3 - u2;
  const double d00 = 6.0 * u2 - 6.0 * u;
  const double d10 = 3.0 * u2 - 4.0 * u + 1.0;
  const double d01 = -6.0 * u2 + 6.0 * u;
  const double d11 = 3.0 * u2 - 2.0 * u;
  const Eigen::Vector3d& p0 = positions_[i];
  const Eigen::Vector3d& p1 = positions_[i + 1];
  const Eigen::Vector3d& v0 = velocities_[i];
  const Eigen::Vector3d& v1 = velocities_[i + 1];
  StateVector s;
  s.position = h00 * p0 + h10 * h * v0 + h01 * p1 + h11 * h * v1;
  s.velocity = (d00 * p0 + d10 * h * v0 + d01 * p1 + d11 * h * v1) / h;
  s.hasVelocity = true;
  return s;
}

Orientations::Orientations(std::vector<double> times, std::vector<Eigen::Quaterniond> rotations,
                           std::vector<Eigen::Vector3d> angularVelocities,
                           Eigen::Quaterniond constant)
    : times_(std::move(times)),
      rotations_(std::move(rotations)),
      angularVelocities_(std::move(angularVelocities)),
      constant_(constant) {
  if (times_.empty() || rotations_.size() != times_.size() ||
      (!angularVelocities_.empty() && angularVelocities_.size() != times_.size())) {
    throw Error(Error::INVALID_USE,
                "orientations need one rotation (and angular velocity, if any) per time",
                "swath::ale::Orientations");
  }
}

Orientations Orientations::fromTable(const OrientationTable& table) {
  std::vector<Eigen::Quaterniond> rotations;
  rotations.reserve(table.timesS.size());
  const std::vector<double>& q = table.quatsXyzw;
  for (std::size_t i = 0; i + 3 < q.size(); i += 4) {
    rotations.emplace_back(q[i + 3], q[i], q[i + 1], q[i + 2]);  // Eigen: w, x, y, z
  }
  const Eigen::Matrix3d c =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
          table.constantRotationRowMajor.data());
  return Orientations(table.timesS, std::move(rotations),
                      vectors(table.angularVelocitiesRadPerS), Eigen::Quaterniond(c));
}

Eigen::Quaterniond Orientations::timeDependentAt(double t) const {
  if (times_.size() > 1) {
    const std::size_t i = interpolationIndex(times_, t);
    const double u = (t - times_[i]) / (times_[i + 1] - times_[i]);
    return rotations_[i].slerp(u, rotations_[i + 1]);
  }
  if (angularVelocities_.empty()) return rotations_[0];
  const Eigen::Vector3d& w = angularVelocities_[0];
  return axisAngle(w, (t - times_[0]) * w.norm()) * rotations_[0];
}

Eigen::Quaterniond Orientations::at(double t) const { return constant_ * timeDependentAt(t); }

Eigen::Vector3d Orientations::angularVelocityAt(double t) const {
  if (angularVelocities_.empty()) return Eigen::Vector3d::Zero();
  if (times_.size() == 1) return angularVelocities_[0];
  const std::size_t i = interpolationIndex(times_, t);
  const double u = (t - times_[i]) / (times_[i + 1] - times_[i]);
  const Eigen::Vector3d& a = angularVelocities_[i];
  return a + u * (angularVelocities_[i + 1] - a);
}

StateVector Orientations::rotateState(double t, const StateVector& state) const {
  const Eigen::Quaterniond q = at(t);
  StateVector out;
  out.position = q * state.position;
  out.velocity = q * state.velocity;
  out.hasVelocity = state.hasVelocity;
  if (state.hasVelocity) {
    const Eigen::Vector3d w = angularVelocityAt(t);
    // ALE's skew matrix: S p = p x w, so v' = R (v - w x p), the velocity seen in the rotating
    // frame.
    Eigen::Matrix3d s;
    s << 0.0, w.z(), -w.y(), -w.z(), 0.0, w.x(), w.y(), -w.x(), 0.0;
    out.velocity += (q.toRotationMatrix() * s) * state.position;
  }
  return out;
}

Orientations Orientations::inverse() const {
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> velocities;
  rotations.reserve(rotations_.size());
  for (std::size_t i = 0; i < rotations_.size(); ++i) {
    const Eigen::Quaterniond full = constant_ * rotations_[i];
    rotations.push_back(full.inverse());
    if (!angularVelocities_.empty()) velocities.push_back(-(full * angularVelocities_[i]));
  }
  return Orientations(times_, std::move(rotations), std::move(velocities));
}

Orientations Orientations::operator*(const Orientations& rhs) const {
  std::vector<double> times = times_;
  times.insert(times.end(), rhs.times_.begin(), rhs.times_.end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const bool withVelocities = !angularVelocities_.empty() && !rhs.angularVelocities_.empty();
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<Eigen::Vector3d> velocities;
  rotations.reserve(times.size());
  for (const double t : times) {
    const Eigen::Quaterniond right = rhs.at(t);
    rotations.push_back(timeDependentAt(t) * right);
    if (withVelocities) {
      velocities.push_back(right.inverse() * angularVelocityAt(t) + rhs.angularVelocityAt(t));
    }
  }
  return Orientations(std::move(times), std::move(rotations), std::move(velocities), constant_);
}

}  // namespace swath::ale
