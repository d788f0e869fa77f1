#pragma once
/// The seed's mathematics (USGSCSM Utilities), with the seed's names, parameter order and
/// default arguments, so that code written against usgscsm ports by changing the namespace.
/// Where the seed's text and the reference implementation disagree, the comment of the function
/// says which one swath follows (see ../shared/reference/QUIRKS.md).

#include <swath/distortion.h>
#include <swath/types.h>

#include <functional>
#include <string>
#include <vector>

namespace swath {

// Focal plane <-> pixel.

/// Image pixel to distorted focal plane (mm); formula in <swath/focal_plane.h>. A singular
/// focal-plane-to-detector matrix gives NaN (as the reference, which divides 0 by 0).
void computeDistortedFocalPlaneCoordinates(const double& line, const double& sample,
                                           const double& sampleOrigin, const double& lineOrigin,
                                           const double& sampleSumming, const double& lineSumming,
                                           const double& startingSample,
                                           const double& startingLine, const double iTransS[],
                                           const double iTransL[], double& distortedX,
                                           double& distortedY);

/// Distorted focal plane (mm) to image pixel; formula in <swath/focal_plane.h>. A zero summing
/// factor gives NaN (the reference divides by it and returns +-infinity).
void computePixel(const double& distortedX, const double& distortedY, const double& sampleOrigin,
                  const double& lineOrigin, const double& sampleSumming,
                  const double& lineSumming, const double& startingSample,
                  const double& startingLine, const double iTransS[], const double iTransL[],
                  double& line, double& sample);

// Jitter.

/// Jittered to dejittered image point; formula in <swath/jitter.h>. Throws Error
/// (INDEX_OUT_OF_RANGE) "Jitter coefficient vectors must be the same size." or, for an empty
/// lineTimes, "Line exposure times must be non-empty." (QUIRKS U4). A NaN line gives NaN.
void removeJitter(const double& line, const double& sample,
                  const std::vector<double>& lineJitterCoeffs,
                  const std::vector<double>& sampleJitterCoeffs,
                  const std::vector<double>& lineTimes, double& dejitteredLine,
                  double& dejitteredSample);

/// Image point to jittered point, the inverse of removeJitter by fixed-point iteration; formula
/// and stopping rule in <swath/jitter.h> (QUIRKS U5: no sign of non-convergence here). The
/// same input checks as removeJitter, made once before iterating (also when maxIts <= 0).
void addJitter(const double& line, const double& sample, const double& tolerance,
               const int& maxIts, const std::vector<double>& lineJitterCoeffs,
               const std::vector<double>& sampleJitterCoeffs,
               const std::vector<double>& lineTimes, double& jitteredLine,
               double& jitteredSample);

// Rotations and the camera ray.

/// QUIRKS U1: the quaternion is (x, y, z, w), scalar LAST (the seed's text says q[0] is w; the
/// reference and ISDs store it last), and is normalised IN PLACE. A zero or non-finite
/// quaternion becomes NaN and so does the matrix. Row-major; <swath/rotation_matrix.h>.
void calculateRotationMatrixFromQuaternions(double quaternions[4], double cameraToBody[9]);

/// QUIRKS U2: R = Rz(euler[2]) * Ry(euler[1]) * Rx(euler[0]), row-major, radians: euler[0] is
/// about X (the seed's text says Z). <swath/rotation_matrix.h>.
void calculateRotationMatrixFromEuler(double euler[], double rotationMatrix[]);

/// QUIRKS U3: the unit vector along (-x * zDirection, -y * zDirection, -focalLength); NaN when
/// that vector is zero. <swath/look_vector.h>.
void createCameraLookVector(const double& undistortedFocalPlaneX,
                            const double& undistortedFocalPlaneY, const double& zDirection,
                            const double& focalLength, double cameraLook[]);

// Interpolation and root finding.

/// Lagrange interpolation of equally spaced, time-major samples at `time`; formula and
/// order rule in <swath/lagrange.h>. QUIRKS U6: the effective order is the reference's for
/// even i_order; an odd i_order is lowered to the even order below it (the reference reads
/// uninitialised weights there); outside the data the end polynomial is extrapolated and no
/// index is ever out of range. Throws Error: INDEX_OUT_OF_RANGE "At least 2 points are
/// required to perform Lagrange interpolation." for numTime < 2, INVALID_USE for i_order < 2
/// (the reference returns zeros for i_order <= 0), for a zero or non-finite delTime and for
/// vectorLength < 1. A NaN time gives NaN values.
void lagrangeInterp(const int& numTime, const double* valueArray, const double& startTime,
                    const double& delTime, const double& time, const int& vectorLength,
                    const int& i_order, double* valueVector);

/// A root of func between the bounds by Brent's method (<swath/brent_root.h>). QUIRKS U7: a
/// correct Brent: stops when |f| < epsilon or the bracket is narrower than epsilon (at least the
/// resolution of doubles), after at most 100 iterations, and returns the best point. Throws
/// std::invalid_argument "Function values at the boundaries have the same sign [brentRoot]."
/// when f has the same sign at both bounds (an exact zero at a bound is returned as the root),
/// and std::invalid_argument for a non-finite bound or a NaN value at a bound. NaN when func
/// returns NaN inside the bracket.
double brentRoot(double lowerBound, double upperBound, std::function<double(double)> func,
                 double epsilon = 1e-10);

/// Undistorts (dx, dy) by Newton's method on distortionFunction(u) = d with the analytic
/// distortionJacobian (row-major: dfx/dx, dfx/dy, dfy/dx, dfy/dy), started at (dx, dy).
/// QUIRKS U8: stops when the residual |dx - fx| + |dy - fy| is at most `tolerance`, after at
/// most 20 steps; QUIRKS D8: when the Jacobian is singular (|det J| <= 1e-13 ||J||_F^2, a test
/// on its condition, not on the scale of its entries) or anything is NaN, it returns the
/// latest iterate, as after the 20 steps. distortionType is not used (as in the reference).
void newtonRaphson(
    double dx, double dy, double& ux, double& uy, std::vector<double> const& opticalDistCoeffs,
    DistortionType distortionType, const double tolerance,
    std::function<void(double, double, double&, double&, std::vector<double> const&)>
        distortionFunction,
    std::function<void(double, double, double*, std::vector<double> const&)> distortionJacobian);

/// Coefficients lowest power first. Empty coeffs: std::invalid_argument
/// "Polynomial coeffs must be non-empty." (both functions). <swath/polynomial.h>.
double evaluatePolynomial(const std::vector<double>& coeffs, double x);

double evaluatePolynomialDerivative(const std::vector<double>& coeffs, double x);

/// Newton's method, at most maxIterations steps (QUIRKS U9: the reference takes one more).
/// Throws std::invalid_argument "Derivative at guess (G) is too close to 0." (G: the original
/// guess, std::to_string) when |p'| < 1e-15, "Root finder did not converge after N iterations"
/// otherwise, and the empty-coefficients error of evaluatePolynomial. <swath/polynomial.h>.
double polynomialRoot(const std::vector<double>& coeffs, double guess, double threshold = 1e-10,
                      int maxIterations = 30);

// The ellipsoid.

/// Height of (x, y, z) above the ellipsoid: the signed distance to its nearest point, by
/// safeguarded Newton (<swath/ellipsoid.h>). QUIRKS U10: exact at both poles, on the
/// equatorial plane and at the origin (height -semiMinor); converges for any flattening; the
/// result is within desired_precision of the true height, and *achieved_precision (when not
/// null) is the last change of the estimate, 0 for the closed-form cases. NaN (both) for a
/// non-finite coordinate or a semi-axis that is not positive and finite.
double computeEllipsoidElevation(double x, double y, double z, double semiMajor, double semiMinor,
                                 double desired_precision = 0.001,
                                 double* achieved_precision = nullptr);

// EcefVector arithmetic.

/// Vector arithmetic, formulas in <swath/ecef_math.h>. QUIRKS U11: vec / scalar divides each
/// component (a zero scalar gives IEEE's +-infinity, or NaN for a zero component). norm,
/// normalized and projection neither overflow nor underflow where the result is representable
/// (the reference's sqrt of a sum of squares does, e.g. normalized(1e300, 1e300, 1e300) = 0).
/// normalized of the zero vector, and projection onto it (so rejection too): NaN.
EcefVector operator*(double scalar, const EcefVector& vec);
EcefVector operator*(const EcefVector& vec, double scalar);
EcefVector operator/(const EcefVector& vec, double scalar);
EcefVector operator+(const EcefVector& vec1, const EcefVector& vec2);
EcefVector operator-(const EcefVector& vec1, const EcefVector& vec2);
double dot(const EcefVector& vec1, const EcefVector& vec2);
EcefVector cross(const EcefVector& vec1, const EcefVector& vec2);
double norm(const EcefVector& vec);
EcefVector normalized(const EcefVector& vec);
EcefVector projection(const EcefVector& vec1, const EcefVector& vec2);
EcefVector rejection(const EcefVector& vec1, const EcefVector& vec2);

// Units, time and the GDAL geotransform.

/// val in unit `from` expressed in unit `to`. QUIRKS U12: m, km, cm, mm, in any letter case;
/// any other unit (including with spaces) throws Error (INVALID_USE) naming it.
double metric_conversion(double val, std::string from, std::string to = "m");

/// UTC "YYYY-MM-DDTHH:MM:SS.mmmZ" of ET ephemTime, TDB seconds past J2000 (noon; the seed's
/// text says midnight); <swath/calendar_time.h>. QUIRKS U13: TAI = ET - 32.184 s, the leap
/// seconds of IERS Bulletin C with 23:59:60 during an inserted second, TAI - UTC = 10 s before
/// 1972, milliseconds rounded half up. Thread-safe. Throws Error: ILLEGAL_MATH_OPERATION for
/// NaN or an infinity, BOUNDS for a time outside the years 1 to 9999.
std::string ephemTimeToCalendarTime(double ephemTime);

/// QUIRKS U14: returns {y, x}, from all six geotransform terms (the reference ignores gt[2] and
/// gt[4]). A geoTransform without exactly 6 terms throws Error (INVALID_USE).
/// <swath/geo_transform.h>.
std::vector<double> pixelToMeter(double line, double sample,
                                 const std::vector<double>& geoTransform);

/// QUIRKS U14: returns {line, sample}, from all six terms. Throws Error when geoTransform has
/// not exactly 6 terms (INVALID_USE) or is singular or non-finite (ILLEGAL_MATH_OPERATION;
/// the reference returns infinities or NaN). <swath/geo_transform.h>.
std::vector<double> meterToPixel(double meter_x, double meter_y,
                                 const std::vector<double>& geoTransform);

}  // namespace swath
