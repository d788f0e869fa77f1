#include "simd/lanes.h"

#include <swath/batch_status.h>
#include <swath/look_vector_batch.h>

namespace swath {

BatchSummary lookFromFocalPlaneBatch(XyIn undistorted, double zDirection, double focalLengthMm,
                                     XyzOut look, std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("lookFromFocalPlaneBatch", n, undistorted, look);
  simd::lookFromFocalPlane(undistorted.x.data(), undistorted.y.data(), zDirection, focalLengthMm,
                           look.x.data(), look.y.data(), look.z.data(), status.data(), n);
  return BatchSummary::of(status);
}

}  // namespace swath
