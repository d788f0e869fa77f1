#include "simd/lanes.h"

#include <swath/pinhole_projection_batch.h>

namespace swath {

void pinholeProjectBatch(const double c[3], const std::array<double, 9>& bodyToCamera,
                         double focalLengthMm, XyzIn ground, XyOut focal,
                         std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("pinholeProjectBatch", n, ground, focal);
  simd::pinholeProject(c, bodyToCamera.data(), focalLengthMm, ground.x.data(), ground.y.data(),
                       ground.z.data(), focal.x.data(), focal.y.data(), status.data(), n);
}

}  // namespace swath
