#include <swath/batch_loop.h>
#include <swath/geo_transform_batch.h>

namespace swath {

BatchSummary mapFromPixelBatch(const GeoTransform& gt, LineSampleIn pixels, XyOut map,
                               std::span<PointStatus> status) {
  return closedFormBatch("mapFromPixelBatch", pixels, map, status,
                         [&gt](double line, double sample, double& x, double& y) {
                           mapFromPixel(gt, line, sample, x, y);
                         });
}

BatchSummary pixelFromMapBatch(const GeoTransformInverse& inverse, XyIn map, LineSampleOut pixels,
                               std::span<PointStatus> status) {
  return closedFormBatch("pixelFromMapBatch", map, pixels, status,
                         [&inverse](double x, double y, double& line, double& sample) {
                           pixelFromMap(inverse, x, y, line, sample);
                         });
}

}  // namespace swath
