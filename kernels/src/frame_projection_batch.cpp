#include "simd/lanes.h"

#include <swath/frame_projection_batch.h>

namespace swath {

BatchSummary projectFrameBatch(const FrameProjection& p, XyzIn ground, LineSampleOut pixels,
                       std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("projectFrameBatch", n, ground, pixels);
  simd::projectFrame(p, ground.x.data(), ground.y.data(), ground.z.data(), pixels.line.data(),
                     pixels.sample.data(), status.data(), n);
  return BatchSummary::of(status);
}

}  // namespace swath
