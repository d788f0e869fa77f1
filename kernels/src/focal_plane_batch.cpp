#include <swath/batch_loop.h>
#include <swath/focal_plane_batch.h>

namespace swath {

BatchSummary focalFromPixelBatch(const FocalPlaneAffine& affine, LineSampleIn pixels, XyOut focal,
                                 std::span<PointStatus> status) {
  return closedFormBatch("focalFromPixelBatch", pixels, focal, status,
                         [&affine](double line, double sample, double& x, double& y) {
                           focalFromPixel(affine, line, sample, x, y);
                         });
}

BatchSummary pixelFromFocalBatch(const FocalPlaneAffine& affine, XyIn focal, LineSampleOut pixels,
                                 std::span<PointStatus> status) {
  return closedFormBatch("pixelFromFocalBatch", focal, pixels, status,
                         [&affine](double x, double y, double& line, double& sample) {
                           pixelFromFocal(affine, x, y, line, sample);
                         });
}

}  // namespace swath
