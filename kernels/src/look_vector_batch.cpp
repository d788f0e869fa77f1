#include <swath/batch_status.h>
#include <swath/look_vector.h>
#include <swath/look_vector_batch.h>

namespace swath {

BatchSummary lookFromFocalPlaneBatch(XyIn undistorted, double zDirection, double focalLengthMm,
                                     XyzOut look, std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("lookFromFocalPlaneBatch", n, undistorted, look);
  const double* ux = undistorted.x.data();
  const double* uy = undistorted.y.data();
  double* lx = look.x.data();
  double* ly = look.y.data();
  double* lz = look.z.data();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ux[i], y = uy[i];
    double v[3];
    lookFromFocalPlane(x, y, zDirection, focalLengthMm, v);
    lx[i] = v[0];
    ly[i] = v[1];
    lz[i] = v[2];
    st[i] = closedFormStatus(finite2(x, y), finite3(v[0], v[1], v[2]));
  }
  return BatchSummary::of(status);
}

}  // namespace swath
