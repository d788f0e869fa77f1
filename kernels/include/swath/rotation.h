#pragma once
/// Vec3d and Rotation replace ALE's types of the same names, backed by Eigen. The ISD helpers
/// (applyRotationToQuatVec, applyRotationTranslationToXyzVec) and the sensor models use them.

#include <Eigen/Geometry>
#include <vector>

namespace swath {

struct Vec3d {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  Vec3d() = default;
  Vec3d(double xIn, double yIn, double zIn) : x(xIn), y(yIn), z(zIn) {}
  explicit Vec3d(const Eigen::Vector3d& v) : x(v.x()), y(v.y()), z(v.z()) {}

  Eigen::Vector3d toEigen() const { return {x, y, z}; }
};

inline Vec3d operator+(const Vec3d& a, const Vec3d& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3d operator-(const Vec3d& a, const Vec3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3d operator*(double s, const Vec3d& v) { return {s * v.x, s * v.y, s * v.z}; }

/// A proper rotation, stored as a unit quaternion. Applying it to a vector rotates the vector
/// (active convention, as ALE's Rotation).
class Rotation {
 public:
  /// The identity.
  Rotation() : q_(Eigen::Quaterniond::Identity()) {}
  /// From a quaternion given scalar first, as ALE's constructor; normalised here.
  Rotation(double w, double x, double y, double z) : q_(w, x, y, z) { q_.normalize(); }
  /// From a row-major 3x3 rotation matrix (9 values). Throws swath::Error on any other size.
  explicit Rotation(const std::vector<double>& rowMajorMatrix);
  explicit Rotation(const Eigen::Quaterniond& q) : q_(q.normalized()) {}

  /// The quaternion as {w, x, y, z}, scalar first (ALE's toQuaternion order).
  std::vector<double> toQuaternionWxyz() const { return {q_.w(), q_.x(), q_.y(), q_.z()}; }
  /// The row-major 3x3 matrix.
  std::vector<double> toRotationMatrix() const;
  const Eigen::Quaterniond& quaternion() const { return q_; }

  Vec3d operator()(const Vec3d& v) const { return Vec3d(q_ * v.toEigen()); }
  /// Composition: (a * b)(v) == a(b(v)).
  Rotation operator*(const Rotation& rhs) const { return Rotation(q_ * rhs.q_); }
  Rotation inverse() const { return Rotation(q_.conjugate()); }

 private:
  Eigen::Quaterniond q_;
};

}  // namespace swath
