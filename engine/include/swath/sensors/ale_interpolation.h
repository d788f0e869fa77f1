#pragma once
/// ALE's interpolation of ephemerides and rotations, as the reference uses it while it builds a
/// sensor model from an ISD (ALE 1.x `States`, `Orientations`, `Rotation`; conventions recorded
/// in notes/sensor_conventions.md §1.1, each one pinned by the reference's model_state):
///
/// - States::getState(t, SPLINE): a node time returns that node verbatim; otherwise a cubic
///   Hermite on the bracketing interval with the ISD's velocities as the derivatives (the end
///   interval's cubic outside the node span); one node: linear extrapolation along its velocity.
/// - Orientations::interpolate(t, SLERP): Eigen's slerp between the bracketing nodes (no
///   normalisation), one node: rotation about the angular velocity by |w| (t - t0); the constant
///   rotation is applied after the time-dependent one: R(t) = C Q(t).
/// - rotateStateAt: p' = R p, v' = R v + R S(w) p with S(w) p = p x w, i.e. R (v - w x p).
/// - inverse() folds the constant part into the nodes; A * B resamples both at the sorted union
///   of their node times, keeping A's constant part on the left.
///
/// Quaternions are Eigen's (Hamilton, w x y z internally); times in seconds; positions in
/// whatever unit the caller uses (rotation is linear).

#include <swath/isd_reader.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <span>
#include <vector>

namespace swath::ale {

/// A position with its velocity. hasVelocity is false when the ephemeris has none (then the
/// velocity is zero and a rotation does not add the angular-velocity term).
struct StateVector {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool hasVelocity = false;
};

/// ALE's interpolationIndex: upper_bound(t) - 1, clamped to [0, n - 2] (n >= 2), so that a time
/// outside the nodes uses the end interval.
std::size_t interpolationIndex(std::span<const double> times, double t);

/// An ephemeris: positions (and velocities) at increasing times.
class States {
 public:
  /// `velocities` empty, or all zero, means the ephemeris has none (ALE's hasVelocity).
  States(std::vector<double> times, std::vector<Eigen::Vector3d> positions,
         std::vector<Eigen::Vector3d> velocities);
  /// From the reader's table (units unchanged).
  static States fromTable(const StateTable& table);

  const std::vector<double>& times() const { return times_; }
  bool hasVelocity() const { return hasVelocity_; }
  /// Node i as stored.
  StateVector node(std::size_t i) const;
  /// getState(t, SPLINE), see the file comment.
  StateVector at(double t) const;

 private:
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector3d> velocities_;
  bool hasVelocity_ = false;
};

/// A rotation sampled at increasing times, with its angular velocities and constant part.
class Orientations {
 public:
  /// `angularVelocities` empty or one per node (rad/s).
  Orientations(std::vector<double> times, std::vector<Eigen::Quaterniond> rotations,
               std::vector<Eigen::Vector3d> angularVelocities,
               Eigen::Quaterniond constant = Eigen::Quaterniond::Identity());
  /// From the reader's table: its x, y, z, w quaternions and row-major constant matrix.
  static Orientations fromTable(const OrientationTable& table);

  const std::vector<double>& times() const { return times_; }
  /// The time-dependent part at t (not normalised).
  Eigen::Quaterniond timeDependentAt(double t) const;
  /// C Q(t) (not normalised).
  Eigen::Quaterniond at(double t) const;
  /// Angular velocity at t, linear between the nodes; zero when there is none.
  Eigen::Vector3d angularVelocityAt(double t) const;
  /// The state rotated at t, with the angular-velocity term in the velocity.
  StateVector rotateState(double t, const StateVector& state) const;
  /// The inverse rotation, constant part folded into the nodes.
  Orientations inverse() const;
  /// This rotation after `rhs`, at the union of both node-time sets.
  Orientations operator*(const Orientations& rhs) const;

 private:
  std::vector<double> times_;
  std::vector<Eigen::Quaterniond> rotations_;
  std::vector<Eigen::Vector3d> angularVelocities_;
  Eigen::Quaterniond constant_;
};

}  // namespace swath::ale
