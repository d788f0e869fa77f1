#include <swath/batch_status.h>
#include <swath/geo_transform_batch.h>

namespace swath {

BatchSummary mapFromPixelBatch(const GeoTransform& gt, LineSampleIn pixels, XyOut map,
                               std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("mapFromPixelBatch", n, pixels, map);
  const double* line = pixels.line.data();
  const double* sample = pixels.sample.data();
  double* x = map.x.data();
  double* y = map.y.data();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double l = line[i], s = sample[i];
    double mx, my;
    mapFromPixel(gt, l, s, mx, my);
    x[i] = mx;
    y[i] = my;
    st[i] = closedFormStatus(finite2(l, s), finite2(mx, my));
  }
  return BatchSummary::of(status);
}

BatchSummary pixelFromMapBatch(const GeoTransformInverse& inverse, XyIn map, LineSampleOut pixels,
                               std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("pixelFromMapBatch", n, map, pixels);
  const double* x = map.x.data();
  const double* y = map.y.data();
  double* line = pixels.line.data();
  double* sample = pixels.sample.data();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double mx = x[i], my = y[i];
    double l, s;
    pixelFromMap(inverse, mx, my, l, s);
    line[i] = l;
    sample[i] = s;
    st[i] = closedFormStatus(finite2(mx, my), finite2(l, s));
  }
  return BatchSummary::of(status);
}

}  // namespace swath
