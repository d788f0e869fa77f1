#include <swath/batch_status.h>
#include <swath/focal_plane_batch.h>

#include "simd/lanes.h"

namespace swath {

// Both directions run as SIMD lanes (simd/affine_lanes.cpp), the scalar formula term for term.

BatchSummary focalFromPixelBatch(const FocalPlaneAffine& affine, LineSampleIn pixels, XyOut focal,
                                 std::span<PointStatus> status) {
  checkBatchSizes("focalFromPixelBatch", status.size(), pixels, focal);
  simd::focalFromPixel(affine, pixels.line.data(), pixels.sample.data(), focal.x.data(),
                       focal.y.data(), status.data(), status.size());
  return BatchSummary::of(status);
}

BatchSummary pixelFromFocalBatch(const FocalPlaneAffine& affine, XyIn focal, LineSampleOut pixels,
                                 std::span<PointStatus> status) {
  checkBatchSizes("pixelFromFocalBatch", status.size(), focal, pixels);
  simd::pixelFromFocal(affine, focal.x.data(), focal.y.data(), pixels.line.data(),
                       pixels.sample.data(), status.data(), status.size());
  return BatchSummary::of(status);
}

}  // namespace swath
