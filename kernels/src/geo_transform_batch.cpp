#include <swath/batch_status.h>
#include <swath/geo_transform_batch.h>

#include "simd/lanes.h"

namespace swath {

// Both directions run as SIMD lanes (simd/affine_lanes.cpp), the scalar formula term for term.

BatchSummary mapFromPixelBatch(const GeoTransform& gt, LineSampleIn pixels, XyOut map,
                               std::span<PointStatus> status) {
  checkBatchSizes("mapFromPixelBatch", status.size(), pixels, map);
  simd::mapFromPixel(gt, pixels.line.data(), pixels.sample.data(), map.x.data(), map.y.data(),
                     status.data(), status.size());
  return BatchSummary::of(status);
}

BatchSummary pixelFromMapBatch(const GeoTransformInverse& inverse, XyIn map, LineSampleOut pixels,
                               std::span<PointStatus> status) {
  checkBatchSizes("pixelFromMapBatch", status.size(), map, pixels);
  simd::pixelFromMap(inverse, map.x.data(), map.y.data(), pixels.line.data(),
                     pixels.sample.data(), status.data(), status.size());
  return BatchSummary::of(status);
}

}  // namespace swath
