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

void computeDistortedFocalPlaneCoordinates(const double& line, const double& sample,
                                           const double& sampleOrigin, const double& lineOrigin,
                                           const double& sampleSumming, const double& lineSumming,
                                           const double& startingSample,
                                           const double& startingLine, const double iTransS[],
                                           const double iTransL[], double& distortedX,
                                           double& distortedY);

void computePixel(const double& distortedX, const double& distortedY, const double& sampleOrigin,
                  const double& lineOrigin, const double& sampleSumming,
                  const double& lineSumming, const double& startingSample,
                  const double& startingLine, const double iTransS[], const double iTransL[],
                  double& line, double& sample);

// Jitter.

void removeJitter(const double& line, const double& sample,
                  const std::vector<double>& lineJitterCoeffs,
                  const std::vector<double>& sampleJitterCoeffs,
                  const std::vector<double>& lineTimes, double& dejitteredLine,
                  double& dejitteredSample);

void addJitter(const double& line, const double& sample, const double& tolerance,
               const int& maxIts, const std::vector<double>& lineJitterCoeffs,
               const std::vector<double>& sampleJitterCoeffs,
               const std::vector<double>& lineTimes, double& jitteredLine,
               double& jitteredSample);

// Rotations and the camera ray.

void calculateRotationMatrixFromQuaternions(double quaternions[4], double cameraToBody[9]);

void calculateRotationMatrixFromEuler(double euler[], double rotationMatrix[]);

void createCameraLookVector(const double& undistortedFocalPlaneX,
                            const double& undistortedFocalPlaneY, const double& zDirection,
                            const double& focalLength, double cameraLook[]);

// Interpolation and root finding.

void lagrangeInterp(const int& numTime, const double* valueArray, const double& startTime,
                    const double& delTime, const double& time, const int& vectorLength,
                    const int& i_order, double* valueVector);

double brentRoot(double lowerBound, double upperBound, std::function<double(double)> func,
                 double epsilon = 1e-10);

void newtonRaphson(
    double dx, double dy, double& ux, double& uy, std::vector<double> const& opticalDistCoeffs,
    DistortionType distortionType, const double tolerance,
    std::function<void(double, double, double&, double&, std::vector<double> const&)>
        distortionFunction,
    std::function<void(double, double, double*, std::vector<double> const&)> distortionJacobian);

double evaluatePolynomial(const std::vector<double>& coeffs, double x);

double evaluatePolynomialDerivative(const std::vector<double>& coeffs, double x);

double polynomialRoot(const std::vector<double>& coeffs, double guess, double threshold = 1e-10,
                      int maxIterations = 30);

// The ellipsoid.

double computeEllipsoidElevation(double x, double y, double z, double semiMajor, double semiMinor,
                                 double desired_precision = 0.001,
                                 double* achieved_precision = nullptr);

// EcefVector arithmetic.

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

double metric_conversion(double val, std::string from, std::string to = "m");

std::string ephemTimeToCalendarTime(double ephemTime);

std::vector<double> pixelToMeter(double line, double sample,
                                 const std::vector<double>& geoTransform);

std::vector<double> meterToPixel(double meter_x, double meter_y,
                                 const std::vector<double>& geoTransform);

}  // namespace swath
