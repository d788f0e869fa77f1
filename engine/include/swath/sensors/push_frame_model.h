#pragma once
/// The push-frame camera (USGS_ASTRO_PUSH_FRAME_SENSOR_MODEL: THEMIS VIS, LRO WAC) built from a
/// PushFrameState: a frame camera whose detector is read in framelets, each exposed at its own
/// time; the framelets, one under the other, make the image. The reference implementation's
/// geometry (USGSCSM 2.1.0 UsgsAstroPushFrameSensorModel; docs/sensor_conventions.md §4), with
/// the trajectory and attitude of its line scanner.
///
/// Conventions, as the reference (integer arithmetic included, PushFrameLayout):
///  - image line L lies in framelet trunc(L / h), h the summed framelet height; its exposure
///    number k is that framelet's, or (framelets - 1 - framelet) when the order is reversed;
///    its time, relative to the centre time, is (start + exposure / 2 + k * interframeDelay)
///    - centre, the sum formed in absolute ephemeris time as the reference forms it;
///  - its line within the framelet is fmod(L, h), h minus that when framelets are flipped,
///    plus half the overlap; with the sample it gives the focal plane
///    (computeDistortedFocalPlaneCoordinates), then the ray as the line scanner's;
///  - the last image line (L = lines) lies in a framelet after the last, as the reference
///    computes it (QUIRKS S8).
///
/// Departures (QUIRKS S1, S2, S8): imageToGround meets the surface at true geodetic height h;
/// precisions are written and non-negative; groundToImage projects the point into the
/// exposures as frames and returns the framelet whose centre line is closest to the point's
/// line in it (the reference's rule), with flipping undone (the reference ignores it, and
/// misses by up to a framelet on THEMIS VIS). A point on the edge between two framelets is
/// seen by both and may come back in either.

#include <swath/batch_summary.h>
#include <swath/point_status.h>
#include <swath/sensors/line_scan_model.h>
#include <swath/sensors/sensor_state.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

class Executor;

class PushFrameModel {
 public:
  /// Throws Error (INVALID_SENSOR_MODEL_STATE) as LineScanModel does, and for framelets that
  /// make no image (a framelet height not above the overlap, or below the line summing).
  explicit PushFrameModel(PushFrameState state);

  const PushFrameState& state() const { return state_; }
  const PushFrameLayout& layout() const { return layout_; }
  /// The trajectory, attitude, interior and look-up tables, as a line scanner keeps them.
  const LineScanModel& camera() const { return camera_; }

  /// Time (s, relative to the centre time) of exposure k (0: the first exposed).
  double exposureTime(int exposure) const;
  /// The exposure number of image line `line`, as the reference (see above).
  int exposureOfLine(double line) const;

  GroundResult imageToGround(double line, double sample, double heightM,
                             const ImageToGroundOptions& options = {}) const;
  /// iterations: the exposures the point was projected into.
  ImageResult groundToImage(double x, double y, double z) const;

  /// The batch faces: the scalar ones per point (bit for bit), the distortion model chosen
  /// once per batch; sizes as LineScanModel's.
  BatchSummary imageToGroundBatch(LineSampleIn pixels, std::span<const double> heightsM,
                                  XyzOut ground, std::span<double> precisionM,
                                  std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  BatchSummary groundToImageBatch(XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;
  /// The same sliced by `executor`; identical results for any thread count.
  BatchSummary imageToGroundBatch(Executor& executor, LineSampleIn pixels,
                                  std::span<const double> heightsM, XyzOut ground,
                                  std::span<double> precisionM, std::span<PointStatus> status,
                                  const ImageToGroundOptions& options = {}) const;
  BatchSummary groundToImageBatch(Executor& executor, XyzIn ground, LineSampleOut pixels,
                                  std::span<double> precisionPx,
                                  std::span<PointStatus> status) const;

 private:
  PushFrameState state_;
  PushFrameLayout layout_;
  LineScanModel camera_;
};

}  // namespace swath
