#include <swath/batch_status.h>
#include <swath/focal_plane_batch.h>

namespace swath {

BatchSummary focalFromPixelBatch(const FocalPlaneAffine& affine, LineSampleIn pixels, XyOut focal,
                                 std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("focalFromPixelBatch", n, pixels, focal);
  const double* line = pixels.line.data();
  const double* sample = pixels.sample.data();
  double* x = focal.x.data();
  double* y = focal.y.data();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double l = line[i], s = sample[i];
    double fx, fy;
    focalFromPixel(affine, l, s, fx, fy);
    x[i] = fx;
    y[i] = fy;
    st[i] = closedFormStatus(finite2(l, s), finite2(fx, fy));
  }
  return BatchSummary::of(status);
}

BatchSummary pixelFromFocalBatch(const FocalPlaneAffine& affine, XyIn focal, LineSampleOut pixels,
                                 std::span<PointStatus> status) {
  const std::size_t n = status.size();
  checkBatchSizes("pixelFromFocalBatch", n, focal, pixels);
  const double* x = focal.x.data();
  const double* y = focal.y.data();
  double* line = pixels.line.data();
  double* sample = pixels.sample.data();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double fx = x[i], fy = y[i];
    double l, s;
    pixelFromFocal(affine, fx, fy, l, s);
    line[i] = l;
    sample[i] = s;
    st[i] = closedFormStatus(finite2(fx, fy), finite2(l, s));
  }
  return BatchSummary::of(status);
}

}  // namespace swath
