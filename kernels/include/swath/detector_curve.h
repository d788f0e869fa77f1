#pragma once
/// The line scanner's detector curve: the undistorted focal-plane image u(s) of detector pixel
/// (0, s) and its derivative du/ds, for a distortion model whose removal is closed form (the
/// engine's cold groundToImage solves its sample on it: line_scan_projector.h). A template on
/// the lane type (double for one point, a SIMD vector for many: distortion/lanes.h), so that
/// detectorCurvesBatch's lanes are the one-point function's operations, in its order.

#include <swath/distortion/direction.h>
#include <swath/distortion_models.h>
#include <swath/focal_plane.h>

#include <cstddef>

namespace swath::line_scan {

template <class T>
struct DetectorCurveOf {
  T u[2];
  T du[2];
};

/// u(s) = U(focalFromPixel(0, s)) and du/ds = J_U d(focal)/ds, with U = M::undistort.
template <class M, class T>
DetectorCurveOf<T> detectorCurveOf(const typename M::Params& params, const FocalPlaneAffine& a,
                                   const T& s) {
  static_assert(M::kClosedForm == distortion::ClosedForm::remove);
  // focalFromPixel(a, 0, s), term for term.
  const DetectorParams& d = a.detector;
  const double detLine = 0.0 * d.lineSumming + d.startingLine;
  const double t1 = detLine - d.lineOrigin - d.iTransL[0];
  const T detSample = s * d.sampleSumming + d.startingSample;
  const T t2 = detSample - d.sampleOrigin - d.iTransS[0];
  const T fx = a.p11 * t1 + a.p12 * t2;
  const T fy = a.p21 * t1 + a.p22 * t2;
  // d(focal x, y)/d sample along the detector line.
  const double dxds = a.p12 * d.sampleSumming, dyds = a.p22 * d.sampleSumming;
  const distortion::Point2<T> u = M::undistort(params, fx, fy);
  const distortion::Jacobian2<T> j = M::undistortJacobian(params, fx, fy);
  return {{u.x, u.y}, {j.xx * dxds + j.xy * dyds, j.yx * dxds + j.yy * dyds}};
}

/// detectorCurveOf for samples s[k], k < n, under `model`, whose removal must be closed form
/// (swath::Error INVALID_USE otherwise).
void detectorCurvesBatch(const DistortionModel& model, const FocalPlaneAffine& a,
                         const double* s, double* ux, double* uy, double* dux, double* duy,
                         std::size_t n);

}  // namespace swath::line_scan
