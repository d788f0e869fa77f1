// Applying one rotation (and translation) to every quaternion or point of a flat ISD array.

#include <swath/isd.h>

namespace swath {

void applyRotationToQuatVec(const Rotation& r, std::vector<double>& quaternions) {
  const std::size_t count = quaternions.size() / 4;
  for (std::size_t i = 0; i < count; ++i) {
    double* q = &quaternions[4 * i];
    // Stored x, y, z, w; Rotation takes the scalar first.
    const Rotation rotated = r * Rotation(q[3], q[0], q[1], q[2]);
    const Eigen::Quaterniond& out = rotated.quaternion();
    q[0] = out.x();
    q[1] = out.y();
    q[2] = out.z();
    q[3] = out.w();
  }
}

void applyRotationTranslationToXyzVec(const Rotation& r, const Vec3d& t, std::vector<double>& xyz) {
  const std::size_t count = xyz.size() / 3;
  for (std::size_t i = 0; i < count; ++i) {
    double* p = &xyz[3 * i];
    const Vec3d moved = r(Vec3d(p[0], p[1], p[2])) + t;
    p[0] = moved.x;
    p[1] = moved.y;
    p[2] = moved.z;
  }
}

}  // namespace swath
