#pragma once
/// Optical distortion: the seed-compatible face of the nine models (USGSCSM Distortion.h), so
/// that code written against usgscsm ports by changing the namespace. Coordinates are
/// focal-plane millimetres; "remove" goes from distorted to undistorted, "apply" the other way.
///
/// Where the reference implementation fails silently, this face does not (QUIRKS D1-D8): a
/// point without a solution or that does not converge gives NaN, never the input passed
/// through; a singular Jacobian gives the latest iterate, as the seed's newtonRaphson
/// documents. swath's own face (distortion_batch.h) also reports a status for every point.

#include <vector>

namespace swath {

/// The reference implementation's distortion models, in its order (RADIAL = 0). ALE's ISDs
/// number them differently; getDistortionModel(int) maps between the two.
enum DistortionType {
  RADIAL,
  TRANSVERSE,
  KAGUYALISM,
  DAWNFC,
  LROLROCNAC,
  CAHVOR,
  LUNARORBITER,
  RADTAN,
  KPLOSHADOWCAM
};

/// Distorted (dx, dy) -> undistorted (ux, uy), mm. `focalLength` (mm) is used by RADTAN only.
/// `tolerance` (mm) is both the convergence criterion and the largest residual accepted where
/// the direction is iterative (TRANSVERSE, DAWNFC, RADTAN). Throws Error (INDEX_OUT_OF_RANGE)
/// naming the model and the count expected when `opticalDistCoeffs` has the wrong size, and
/// Error (ALGORITHM) for LROLROCNAC where 1 + k dy^2 = 0, as the reference does.
void removeDistortion(double dx, double dy, double& ux, double& uy,
                      const std::vector<double>& opticalDistCoeffs, double focalLength,
                      DistortionType distortionType, double tolerance = 1.0e-6);

/// Undistorted (ux, uy) -> distorted (dx, dy), mm. `desiredPrecision` (mm) is the convergence
/// criterion of the iterative directions, `tolerance` (mm) the largest residual accepted
/// (QUIRKS D2; the reference never reads `tolerance`). CAHVOR is the true inverse of its
/// remove (QUIRKS D4); LUNARORBITER is the real model (QUIRKS D1). Throws as removeDistortion.
void applyDistortion(double ux, double uy, double& dx, double& dy,
                     const std::vector<double>& opticalDistCoeffs, double focalLength,
                     DistortionType distortionType, double desiredPrecision = 1.0e-6,
                     double tolerance = 1.0e-6);

/// The TRANSVERSE forward map (undistorted -> distorted), in the form the seed's newtonRaphson
/// takes. Coefficients: 20, [x0..x9, y0..y9]; another count throws Error.
void computeTransverseDistortion(double ux, double uy, double& dx, double& dy,
                                 std::vector<double> const& opticalDistCoeffs);

/// d(dx, dy)/d(ux, uy) of computeTransverseDistortion, row-major [xx, xy, yx, yy].
void transverseDistortionJacobian(double x, double y, double* jacobian,
                                  std::vector<double> const& opticalDistCoeffs);

/// The RADTAN forward map on normalised coordinates (unitless in and out), as OpenCV's
/// cv::projectPoints with an identity camera. Coefficients: 5, [k1, k2, p1, p2, k3]; another
/// count throws Error with the reference's message.
void computeRadTanDistortion(double ux, double uy, double& dx, double& dy,
                             std::vector<double> const& opticalDistCoeffs);

/// d(dx, dy)/d(ux, uy) of computeRadTanDistortion, row-major [xx, xy, yx, yy].
void radTanDistortionJacobian(double x, double y, double* jacobian,
                              std::vector<double> const& opticalDistCoeffs);

}  // namespace swath
