#include <swath/error.h>
#include <swath/rotation.h>

#include <string>

namespace swath {

Rotation::Rotation(const std::vector<double>& rowMajorMatrix) {
  if (rowMajorMatrix.size() != 9) {
    throw Error(Error::INVALID_USE,
                "A rotation matrix needs 9 values (row-major 3x3), got " +
                    std::to_string(rowMajorMatrix.size()) + ".",
                "Rotation::Rotation");
  }
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> m(rowMajorMatrix.data());
  q_ = Eigen::Quaterniond(Eigen::Matrix3d(m));
  q_.normalize();
}

std::vector<double> Rotation::toRotationMatrix() const {
  const Eigen::Matrix3d m = q_.toRotationMatrix();
  std::vector<double> out(9);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
  return out;
}

}  // namespace swath
