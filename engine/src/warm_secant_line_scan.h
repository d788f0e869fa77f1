#pragma once
// The line scanner's groundToImage along a row of ground points, warm-started from point to
// point on the model's EXACT residual: the orthoimage pipeline's (orthoimage.cpp) until it
// moves to the fast projector that dem2image uses (dem_to_image_line_scan.h,
// line_scan_projector.h), which needs about a third of the time a point. Internal to the
// engine.
//
// Neighbouring DEM pixels are seen by neighbouring image lines, and the detector-line residual
// r(L) of a point (LineScanModel::lineResidual: zero at the line that sees it) changes slope
// slowly from one point to the next. So each point starts at the line extrapolated from the
// two previous points' lines, with the previous point's slope dr/dL and sample rate dS/dL, and
// takes secant steps on the exact residual. A correction c applied with a slope of relative
// error e leaves an error of about |c| e: a point is accepted once that product is at most the
// tolerance, with conservative bounds of e for the neighbour's slope and for a fresh secant
// over a short step (dem_to_image_line_scan.cpp). Typically: one evaluation at the
// extrapolated line, one after its correction, accepted. Whatever does not settle within a few evaluations, or meets an invalid residual, is
// handed to the model's own cold-started groundToImage, as is the first point of a row.
// A point whose extrapolated line is beyond the image is first evaluated at the image's
// nearest end line: when the residual there says the root is more than half a line further
// out, the point is outside the image after one evaluation, and its line is only an estimate
// (which is all the lookup table needs: it writes nodata there).

#include <swath/line_scan_model.h>

#include <cstddef>
#include <limits>

namespace swath::dem_to_image {

struct WarmCounters {
  /// Residual evaluations: exact ones here (cold starts' own not counted), the fast
  /// projector's in lineScanTile.
  std::size_t evaluations = 0;
  /// Points handed to the model's cold-started exact groundToImage.
  std::size_t coldStarts = 0;
};

class WarmLineScan {
 public:
  WarmLineScan(const LineScanModel& model, double tolerancePx)
      : model_(model), tolerancePx_(tolerancePx) {}

  /// Forget the previous points (the start of a row).
  void reset() { chain_ = Chain{}; }

  /// The pixel of body-fixed point (x, y, z); non-finite input is invalidInput and leaves the
  /// chain as it was.
  ImageResult solve(double x, double y, double z, WarmCounters& counters);

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  struct Chain {
    double line1 = kNaN;  // the last line solved
    double line2 = kNaN;  // the one before, in the same row
    double slope = kNaN;       // dr/dL where last measured
    double sampleRate = kNaN;  // dS/dL there
  };

  ImageResult cold(const double p[3], WarmCounters& counters);
  void accept(double line, double slope, double rate);

  const LineScanModel& model_;
  double tolerancePx_;
  Chain chain_;
};

}  // namespace swath::dem_to_image
