// swath.utilities: the seed's mathematics one point at a time, with the seed's names, parameter
// order and defaults. C++ output arguments are returned (a tuple when there are several); the
// EcefVector operators are NumPy's own arithmetic and are not bound.
#include "bindings.h"

#include <swath/utilities.h>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

namespace swath::python {
namespace {

template <std::size_t N>
std::array<double, N> fixed(const std::vector<double>& values, const char* name) {
  if (values.size() != N) {
    throw py::value_error(std::string(name) + ": expected " + std::to_string(N) + " values, got " +
                          std::to_string(values.size()));
  }
  std::array<double, N> a{};
  std::copy(values.begin(), values.end(), a.begin());
  return a;
}

EcefVector ecef(const std::vector<double>& v, const char* name) {
  const auto a = fixed<3>(v, name);
  return {a[0], a[1], a[2]};
}

py::tuple tupleOf(const EcefVector& v) { return py::make_tuple(v.x, v.y, v.z); }

py::array_t<double> matrix3(const std::array<double, 9>& rowMajor) {
  py::array_t<double> m({3, 3});
  std::copy(rowMajor.begin(), rowMajor.end(), m.mutable_data());
  return m;
}

using FocalPlaneArgs = const std::vector<double>&;

}  // namespace

void bindUtilities(py::module_& u) {
  u.def(
      "computeDistortedFocalPlaneCoordinates",
      [](double line, double sample, double sampleOrigin, double lineOrigin, double sampleSumming,
         double lineSumming, double startingSample, double startingLine, FocalPlaneArgs iTransS,
         FocalPlaneArgs iTransL) {
        const auto s = fixed<3>(iTransS, "iTransS");
        const auto l = fixed<3>(iTransL, "iTransL");
        double x = 0.0, y = 0.0;
        computeDistortedFocalPlaneCoordinates(line, sample, sampleOrigin, lineOrigin, sampleSumming,
                                              lineSumming, startingSample, startingLine, s.data(),
                                              l.data(), x, y);
        return py::make_tuple(x, y);
      },
      py::arg("line"), py::arg("sample"), py::arg("sampleOrigin"), py::arg("lineOrigin"),
      py::arg("sampleSumming"), py::arg("lineSumming"), py::arg("startingSample"),
      py::arg("startingLine"), py::arg("iTransS"), py::arg("iTransL"),
      "Image pixel to distorted focal plane (mm): returns (distortedX, distortedY).");
  u.def(
      "computePixel",
      [](double distortedX, double distortedY, double sampleOrigin, double lineOrigin,
         double sampleSumming, double lineSumming, double startingSample, double startingLine,
         FocalPlaneArgs iTransS, FocalPlaneArgs iTransL) {
        const auto s = fixed<3>(iTransS, "iTransS");
        const auto l = fixed<3>(iTransL, "iTransL");
        double line = 0.0, sample = 0.0;
        computePixel(distortedX, distortedY, sampleOrigin, lineOrigin, sampleSumming, lineSumming,
                     startingSample, startingLine, s.data(), l.data(), line, sample);
        return py::make_tuple(line, sample);
      },
      py::arg("distortedX"), py::arg("distortedY"), py::arg("sampleOrigin"), py::arg("lineOrigin"),
      py::arg("sampleSumming"), py::arg("lineSumming"), py::arg("startingSample"),
      py::arg("startingLine"), py::arg("iTransS"), py::arg("iTransL"),
      "Distorted focal plane (mm) to image pixel: returns (line, sample).");
  u.def(
      "removeJitter",
      [](double line, double sample, const std::vector<double>& lineJitterCoeffs,
         const std::vector<double>& sampleJitterCoeffs, const std::vector<double>& lineTimes) {
        double l = 0.0, s = 0.0;
        removeJitter(line, sample, lineJitterCoeffs, sampleJitterCoeffs, lineTimes, l, s);
        return py::make_tuple(l, s);
      },
      py::arg("line"), py::arg("sample"), py::arg("lineJitterCoeffs"),
      py::arg("sampleJitterCoeffs"), py::arg("lineTimes"),
      "Jittered to dejittered image point: returns (dejitteredLine, dejitteredSample).");
  u.def(
      "addJitter",
      [](double line, double sample, double tolerance, int maxIts,
         const std::vector<double>& lineJitterCoeffs, const std::vector<double>& sampleJitterCoeffs,
         const std::vector<double>& lineTimes) {
        double l = 0.0, s = 0.0;
        addJitter(line, sample, tolerance, maxIts, lineJitterCoeffs, sampleJitterCoeffs, lineTimes,
                  l, s);
        return py::make_tuple(l, s);
      },
      py::arg("line"), py::arg("sample"), py::arg("tolerance"), py::arg("maxIts"),
      py::arg("lineJitterCoeffs"), py::arg("sampleJitterCoeffs"), py::arg("lineTimes"),
      "Image point to jittered point (the inverse of removeJitter): returns (jitteredLine, "
      "jitteredSample).");
  u.def(
      "calculateRotationMatrixFromQuaternions",
      [](const std::vector<double>& quaternions) {
        auto q = fixed<4>(quaternions, "quaternions");
        std::array<double, 9> m{};
        calculateRotationMatrixFromQuaternions(q.data(), m.data());
        return matrix3(m);
      },
      py::arg("quaternions"),
      "The (3, 3) camera-to-body matrix of a quaternion given x, y, z, w (scalar LAST, QUIRKS "
      "U1); normalised first.");
  u.def(
      "calculateRotationMatrixFromEuler",
      [](const std::vector<double>& euler) {
        auto e = fixed<3>(euler, "euler");
        std::array<double, 9> m{};
        calculateRotationMatrixFromEuler(e.data(), m.data());
        return matrix3(m);
      },
      py::arg("euler"),
      "The (3, 3) matrix Rz(euler[2]) Ry(euler[1]) Rx(euler[0]), radians (QUIRKS U2).");
  u.def(
      "createCameraLookVector",
      [](double ux, double uy, double zDirection, double focalLength) {
        std::array<double, 3> look{};
        createCameraLookVector(ux, uy, zDirection, focalLength, look.data());
        return py::make_tuple(look[0], look[1], look[2]);
      },
      py::arg("undistortedFocalPlaneX"), py::arg("undistortedFocalPlaneY"), py::arg("zDirection"),
      py::arg("focalLength"),
      "The unit camera look vector along (-x zDirection, -y zDirection, -focalLength).");
  u.def(
      "lagrangeInterp",
      [](int numTime, const std::vector<double>& valueArray, double startTime, double delTime,
         double time, int vectorLength, int order) {
        if (numTime < 0 || vectorLength < 1 ||
            valueArray.size() < static_cast<std::size_t>(numTime) * static_cast<std::size_t>(vectorLength)) {
          throw py::value_error("valueArray: expected numTime x vectorLength values, got " +
                                std::to_string(valueArray.size()));
        }
        std::vector<double> out(static_cast<std::size_t>(vectorLength));
        lagrangeInterp(numTime, valueArray.data(), startTime, delTime, time, vectorLength, order,
                       out.data());
        return out;
      },
      py::arg("numTime"), py::arg("valueArray"), py::arg("startTime"), py::arg("delTime"),
      py::arg("time"), py::arg("vectorLength"), py::arg("i_order"),
      "Lagrange interpolation of equally spaced, time-major samples at `time`: a list of "
      "vectorLength values.");
  u.def("brentRoot", &brentRoot, py::arg("lowerBound"), py::arg("upperBound"), py::arg("func"),
        py::arg("epsilon") = 1e-10,
        "A root of func(x) in [lowerBound, upperBound] by Brent's method; ValueError when the "
        "bounds do not bracket a sign change.");
  u.def(
      "newtonRaphson",
      [](double dx, double dy, const std::vector<double>& coeffs, int type, double tolerance,
         const std::function<py::object(double, double, const std::vector<double>&)>& function,
         const std::function<py::object(double, double, const std::vector<double>&)>& jacobian) {
        double ux = 0.0, uy = 0.0;
        newtonRaphson(
            dx, dy, ux, uy, coeffs, static_cast<DistortionType>(type), tolerance,
            [&](double x, double y, double& fx, double& fy, const std::vector<double>& c) {
              const auto f = fixed<2>(function(x, y, c).cast<std::vector<double>>(), "distortionFunction");
              fx = f[0];
              fy = f[1];
            },
            [&](double x, double y, double* j, const std::vector<double>& c) {
              const auto m = fixed<4>(jacobian(x, y, c).cast<std::vector<double>>(), "distortionJacobian");
              std::copy(m.begin(), m.end(), j);
            });
        return py::make_tuple(ux, uy);
      },
      py::arg("dx"), py::arg("dy"), py::arg("opticalDistCoeffs"), py::arg("distortionType"),
      py::arg("tolerance"), py::arg("distortionFunction"), py::arg("distortionJacobian"),
      "Solves distortionFunction(u) = (dx, dy) for u by Newton's method: returns (ux, uy). "
      "distortionFunction(x, y, coeffs) returns (fx, fy); distortionJacobian(x, y, coeffs) "
      "returns 4 values, row-major.");
  u.def("evaluatePolynomial", &evaluatePolynomial, py::arg("coeffs"), py::arg("x"),
        "The polynomial sum coeffs[i] x^i at x.");
  u.def("evaluatePolynomialDerivative", &evaluatePolynomialDerivative, py::arg("coeffs"),
        py::arg("x"), "The derivative of the polynomial sum coeffs[i] x^i at x.");
  u.def("polynomialRoot", &polynomialRoot, py::arg("coeffs"), py::arg("guess"),
        py::arg("threshold") = 1e-10, py::arg("maxIterations") = 30,
        "A root of the polynomial by Newton's method from `guess`.");
  u.def(
      "computeEllipsoidElevation",
      [](double x, double y, double z, double a, double b, double precision) {
        return computeEllipsoidElevation(x, y, z, a, b, precision);
      },
      py::arg("x"), py::arg("y"), py::arg("z"), py::arg("semiMajor"), py::arg("semiMinor"),
      py::arg("desired_precision") = 0.001,
      "Height of the body-fixed point (x, y, z) above the ellipsoid (a, b), in its units.");
  const auto vectorPair = [&](const char* name, auto op, const char* doc) {
    u.def(
        name,
        [op](const std::vector<double>& v1, const std::vector<double>& v2) {
          return op(ecef(v1, "vec1"), ecef(v2, "vec2"));
        },
        py::arg("vec1"), py::arg("vec2"), doc);
  };
  vectorPair("dot", [](const EcefVector& a, const EcefVector& b) { return dot(a, b); },
             "The dot product of two 3-vectors.");
  vectorPair("cross", [](const EcefVector& a, const EcefVector& b) { return tupleOf(cross(a, b)); },
             "The cross product of two 3-vectors.");
  vectorPair("projection",
             [](const EcefVector& a, const EcefVector& b) { return tupleOf(projection(a, b)); },
             "The projection of vec1 on vec2.");
  vectorPair("rejection",
             [](const EcefVector& a, const EcefVector& b) { return tupleOf(rejection(a, b)); },
             "vec1 less its projection on vec2.");
  u.def(
      "norm", [](const std::vector<double>& v) { return norm(ecef(v, "vec")); }, py::arg("vec"),
      "The Euclidean norm of a 3-vector.");
  u.def(
      "normalized", [](const std::vector<double>& v) { return tupleOf(normalized(ecef(v, "vec"))); },
      py::arg("vec"), "The unit vector along a 3-vector.");
  u.def("metric_conversion", &metric_conversion, py::arg("val"), py::arg("from_"),
        py::arg("to") = "m", "val converted between metric units ('m', 'km', ...).");
  u.def("ephemTimeToCalendarTime", &ephemTimeToCalendarTime, py::arg("ephemTime"),
        "Ephemeris time (s past J2000) as a calendar date and time string.");
  u.def(
      "pixelToMeter",
      [](double line, double sample, const std::vector<double>& gt) {
        fixed<6>(gt, "geoTransform");
        return pixelToMeter(line, sample, gt);
      },
      py::arg("line"), py::arg("sample"), py::arg("geoTransform"),
      "Map coordinates of a pixel through a GDAL geotransform: [y, x] (the seed's order).");
  u.def(
      "meterToPixel",
      [](double x, double y, const std::vector<double>& gt) {
        fixed<6>(gt, "geoTransform");
        return meterToPixel(x, y, gt);
      },
      py::arg("meter_x"), py::arg("meter_y"), py::arg("geoTransform"),
      "The pixel of map coordinates through a GDAL geotransform: [line, sample].");
}

}  // namespace swath::python
