#include <swath/distortion.h>
#include <swath/distortion_batch.h>
#include <swath/distortion_models.h>
#include <swath/error.h>

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace swath {
namespace {

std::span<const double> asSpan(const std::vector<double>& v) { return {v.data(), v.size()}; }

/// The seed functions take their coefficients on every call. A model fits its start table
/// once, when built (radial_inverse.h), which costs microseconds: far too much per point. So
/// each thread keeps the last model it built and reuses it while the type, coefficients and
/// focal length are the same (the usual loop over the points of one camera).
const DistortionModel& modelFor(DistortionType type, const std::vector<double>& coefficients,
                                double focalLength, std::string_view function) {
  struct Last {
    DistortionType type = RADIAL;
    double focalLength = 0.0;
    std::vector<double> coefficients;
    std::optional<DistortionModel> model;
  };
  thread_local Last last;
  if (!(last.model && last.type == type && last.focalLength == focalLength &&
        last.coefficients == coefficients)) {
    last.model.reset();
    last.model.emplace(type, asSpan(coefficients), focalLength, function);
    last.type = type;
    last.focalLength = focalLength;
    last.coefficients = coefficients;
  }
  return *last.model;
}

/// The reference raises an error where a model's remove is undefined at a finite point
/// (LROLROCNAC with 1 + k dy^2 = 0); models that say so in kRemoveDomainMessage keep that.
void throwIfRemoveUndefined(const DistortionModel& model, double dx, double dy,
                            const DistortionPoint& p) {
  if (p.status != PointStatus::outOfDomain || !std::isfinite(dx) || !std::isfinite(dy)) return;
  model.visit([&](const auto& bound) {
    using Model = typename std::decay_t<decltype(bound)>::ModelType;
    if constexpr (requires { Model::kRemoveDomainMessage; }) {
      throw Error(Error::ALGORITHM, std::string(Model::kRemoveDomainMessage) + std::to_string(dy),
                  "removeDistortion");
    }
  });
}

}  // namespace

void removeDistortion(double dx, double dy, double& ux, double& uy,
                      const std::vector<double>& opticalDistCoeffs, double focalLength,
                      DistortionType distortionType, double tolerance) {
  const DistortionModel& model =
      modelFor(distortionType, opticalDistCoeffs, focalLength, "removeDistortion");
  SolveOptions options;
  options.precision = tolerance;
  options.tolerance = tolerance;
  const DistortionPoint p = removeDistortionPoint(model, dx, dy, options);
  throwIfRemoveUndefined(model, dx, dy, p);
  ux = p.x;
  uy = p.y;
}

void applyDistortion(double ux, double uy, double& dx, double& dy,
                     const std::vector<double>& opticalDistCoeffs, double focalLength,
                     DistortionType distortionType, double desiredPrecision, double tolerance) {
  const DistortionModel& model =
      modelFor(distortionType, opticalDistCoeffs, focalLength, "applyDistortion");
  SolveOptions options;
  options.precision = desiredPrecision;
  options.tolerance = tolerance;
  const DistortionPoint p = applyDistortionPoint(model, ux, uy, options);
  dx = p.x;
  dy = p.y;
}

void computeTransverseDistortion(double ux, double uy, double& dx, double& dy,
                                 std::vector<double> const& opticalDistCoeffs) {
  const DistortionModel model(TRANSVERSE, asSpan(opticalDistCoeffs), 0.0,
                              "computeTransverseDistortion");
  const auto& p = std::get<BoundDistortion<distortion::Transverse>>(model.bound()).params;
  const auto d = distortion::Transverse::distort(p, ux, uy);
  dx = d.x;
  dy = d.y;
}

void transverseDistortionJacobian(double x, double y, double* jacobian,
                                  std::vector<double> const& opticalDistCoeffs) {
  const DistortionModel model(TRANSVERSE, asSpan(opticalDistCoeffs), 0.0,
                              "transverseDistortionJacobian");
  const auto& p = std::get<BoundDistortion<distortion::Transverse>>(model.bound()).params;
  const auto j = distortion::Transverse::distortJacobian(p, x, y);
  jacobian[0] = j.xx;
  jacobian[1] = j.xy;
  jacobian[2] = j.yx;
  jacobian[3] = j.yy;
}

void computeRadTanDistortion(double ux, double uy, double& dx, double& dy,
                             std::vector<double> const& opticalDistCoeffs) {
  const DistortionModel model(RADTAN, asSpan(opticalDistCoeffs), 1.0, "computeRadTanDistortion");
  const auto& p = std::get<BoundDistortion<distortion::RadTan>>(model.bound()).params;
  const auto d = distortion::RadTan::normalizedDistort(p, ux, uy);
  dx = d.x;
  dy = d.y;
}

void radTanDistortionJacobian(double x, double y, double* jacobian,
                              std::vector<double> const& opticalDistCoeffs) {
  const DistortionModel model(RADTAN, asSpan(opticalDistCoeffs), 1.0, "radTanDistortionJacobian");
  const auto& p = std::get<BoundDistortion<distortion::RadTan>>(model.bound()).params;
  const auto j = distortion::RadTan::normalizedJacobian(p, x, y);
  jacobian[0] = j.xx;
  jacobian[1] = j.xy;
  jacobian[2] = j.yx;
  jacobian[3] = j.yy;
}

}  // namespace swath
