#pragma once
/// The one list of distortion models. The ISD catalog (distortion_catalog.cpp), the
/// DistortionModel below (and through it the seed-compatible face and the batch face), the
/// tests and the benchmarks all fold over DistortionModels; nothing else names the models.
///
/// To add a model:
///  1. Add its enumerator at the end of DistortionType (distortion.h); ALE's number for it goes
///     to the ISD reader's int mapping.
///  2. Write kernels/include/swath/distortion/<model>.h after the existing ones: a struct with
///     kType, kIsdKey, kDisplayName, kMinCoefficients, kMaxCoefficients, acceptsCount(n),
///     kCountMessage, kClosedForm, Params, params(coeffs, focalLengthMm), the closed form
///     (`undistort` or `distort`, a template on the scalar type) and its Jacobian
///     (`undistortJacobian` / `distortJacobian`). Open the header with the equations,
///     coefficient order, units and which direction is closed form.
///  3. Only if the generic Newton solver is not the best inverse, give it `distortLanes` or
///     `undistortLanes` (see radial.h); or keep the solver but give it a closed-form
///     approximate inverse to start from, `distortStart` (see kaguya_lism.h; or one fitted
///     once per model, fitted_inverse_2d.h, as lunar_orbiter.h). direction.h picks either up
///     by itself.
///  4. Include it below and append it to DistortionModels, in enum order (a static_assert
///     checks the order).
///  5. Add its reference set to the tests' expectations if the reference has one; the typed
///     tests and the benchmarks cover it as soon as it is in the list.

#include <swath/distortion.h>
#include <swath/distortion/cahvor.h>
#include <swath/distortion/dawn_fc.h>
#include <swath/distortion/kaguya_lism.h>
#include <swath/distortion/kplo_shadowcam.h>
#include <swath/distortion/lro_lroc_nac.h>
#include <swath/distortion/lunar_orbiter.h>
#include <swath/distortion/radial.h>
#include <swath/distortion/radtan.h>
#include <swath/distortion/transverse.h>
#include <swath/error.h>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace swath {

template <class... Models>
struct ModelList {
  static constexpr std::size_t kSize = sizeof...(Models);
};

/// Every model, in DistortionType order.
using DistortionModels =
    ModelList<distortion::Radial, distortion::Transverse, distortion::KaguyaLism,
              distortion::DawnFc, distortion::LroLrocNac, distortion::Cahvor,
              distortion::LunarOrbiter, distortion::RadTan, distortion::KploShadowCam>;

namespace detail {

template <class... Models>
constexpr bool inEnumOrder(ModelList<Models...>) {
  int i = 0;
  return ((static_cast<int>(Models::kType) == i++) && ...);
}

template <class... Models, class F>
void forEachModel(ModelList<Models...>, F&& f) {
  (f(std::type_identity<Models>{}), ...);
}

}  // namespace detail

static_assert(detail::inEnumOrder(DistortionModels{}),
              "DistortionModels must list the models in DistortionType order");

/// f(std::type_identity<Model>{}) for every model, in order.
template <class F>
void forEachDistortionModel(F&& f) {
  detail::forEachModel(DistortionModels{}, std::forward<F>(f));
}

/// A model with its parameters, resolved from coefficients.
template <class Model>
struct BoundDistortion {
  using ModelType = Model;
  typename Model::Params params;
};

namespace detail {

template <class List>
struct BoundVariant;

template <class... Models>
struct BoundVariant<ModelList<Models...>> {
  using type = std::variant<BoundDistortion<Models>...>;
};

}  // namespace detail

/// A distortion model chosen and parametrised once (the coefficient count checked), to be used
/// for any number of points. Batch kernels visit it once per batch, never per point.
class DistortionModel {
 public:
  using Variant = detail::BoundVariant<DistortionModels>::type;

  /// Throws Error (INDEX_OUT_OF_RANGE) naming the model and the count it expects when
  /// `coefficients` has the wrong size; `function` is reported as the raising function.
  DistortionModel(DistortionType type, std::span<const double> coefficients,
                  double focalLengthMm, std::string_view function = "DistortionModel")
      : type_(type), bound_(bind(type, coefficients, focalLengthMm, function)) {}

  DistortionType type() const { return type_; }
  const Variant& bound() const { return bound_; }

  /// f(const BoundDistortion<Model>&) for this model.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), bound_);
  }

 private:
  template <class... Models>
  static Variant bindFrom(ModelList<Models...>, DistortionType type,
                          std::span<const double> coefficients, double focalLengthMm,
                          std::string_view function) {
    Variant bound;
    const bool found = ((type == Models::kType
                             ? (bound = bindOne<Models>(coefficients, focalLengthMm, function),
                                true)
                             : false) ||
                        ...);
    if (!found) {
      throw Error(Error::INVALID_USE,
                  "Unknown distortion type " + std::to_string(static_cast<int>(type)),
                  std::string(function));
    }
    return bound;
  }

  template <class Model>
  static BoundDistortion<Model> bindOne(std::span<const double> coefficients,
                                        double focalLengthMm, std::string_view function) {
    if (!Model::acceptsCount(coefficients.size())) {
      std::string raisedBy(function);
      if constexpr (requires { Model::kCountErrorFunction; }) {
        raisedBy = Model::kCountErrorFunction;
      }
      throw Error(Error::INDEX_OUT_OF_RANGE,
                  std::string(Model::kCountMessage) + std::to_string(coefficients.size()),
                  raisedBy);
    }
    return {Model::params(coefficients, focalLengthMm)};
  }

  static Variant bind(DistortionType type, std::span<const double> coefficients,
                      double focalLengthMm, std::string_view function) {
    return bindFrom(DistortionModels{}, type, coefficients, focalLengthMm, function);
  }

  DistortionType type_;
  Variant bound_;
};

}  // namespace swath
