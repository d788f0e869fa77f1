#include <swath/batch_status.h>
#include <swath/rotate_batch.h>
#include <swath/rotation_matrix.h>

namespace swath {

BatchSummary rotateVectorsBatch(const std::array<double, 9>& r, XyzIn in, XyzOut out,
                                std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("rotateVectorsBatch", n, in, out);
  const double* ix = in.x.data();
  const double* iy = in.y.data();
  const double* iz = in.z.data();
  double* ox = out.x.data();
  double* oy = out.y.data();
  double* oz = out.z.data();
  PointStatus* st = status.data();
  const double r0 = r[0], r1 = r[1], r2 = r[2], r3 = r[3], r4 = r[4], r5 = r[5], r6 = r[6],
               r7 = r[7], r8 = r[8];
  for (std::size_t i = 0; i < n; ++i) {
    const double x = ix[i], y = iy[i], z = iz[i];
    const double rx = r0 * x + r1 * y + r2 * z;
    const double ry = r3 * x + r4 * y + r5 * z;
    const double rz = r6 * x + r7 * y + r8 * z;
    ox[i] = rx;
    oy[i] = ry;
    oz[i] = rz;
    st[i] = closedFormStatus(finite3(x, y, z), finite3(rx, ry, rz));
  }
  return BatchSummary::of(status);
}

BatchSummary rotateVectorsByQuatBatch(const std::array<double, 4>& quatXyzw, XyzIn in, XyzOut out,
                                      std::span<PointStatus> status) {
  double q[4] = {quatXyzw[0], quatXyzw[1], quatXyzw[2], quatXyzw[3]};
  normalizeQuatXyzw(q);
  std::array<double, 9> r{};
  rotationMatrixFromQuatXyzw(q, r.data());
  return rotateVectorsBatch(r, in, out, status);
}

}  // namespace swath
