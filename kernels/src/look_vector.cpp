#include <swath/look_vector.h>
#include <swath/utilities.h>

namespace swath {

void createCameraLookVector(const double& undistortedFocalPlaneX,
                            const double& undistortedFocalPlaneY, const double& zDirection,
                            const double& focalLength, double cameraLook[]) {
  lookFromFocalPlane(undistortedFocalPlaneX, undistortedFocalPlaneY, zDirection, focalLength,
                     cameraLook);
}

}  // namespace swath
