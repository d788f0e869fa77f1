#include "simd/lanes.h"

#include <swath/rotate_batch.h>
#include <swath/rotation_matrix.h>

namespace swath {

BatchSummary rotateVectorsBatch(const std::array<double, 9>& r, XyzIn in, XyzOut out,
                                std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("rotateVectorsBatch", n, in, out);
  // SIMD lanes of r0 x + r1 y + r2 z per row, left to right (simd/rotate_lanes.cpp).
  simd::rotateVectors(r.data(), in.x.data(), in.y.data(), in.z.data(), out.x.data(),
                      out.y.data(), out.z.data(), status.data(), n);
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
