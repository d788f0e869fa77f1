#include <swath/rotation_matrix.h>
#include <swath/utilities.h>

namespace swath {

void calculateRotationMatrixFromQuaternions(double quaternions[4], double cameraToBody[9]) {
  // A zero or non-finite quaternion becomes NaN, and so does every term of the matrix.
  normalizeQuatXyzw(quaternions);
  rotationMatrixFromQuatXyzw(quaternions, cameraToBody);
}

void calculateRotationMatrixFromEuler(double euler[], double rotationMatrix[]) {
  rotationMatrixFromEuler(euler, rotationMatrix);
}

}  // namespace swath
