#pragma once
/// What every distortion model file shares: which direction a model has in closed form, and
/// reading its coefficients.

#include <cstddef>
#include <span>

namespace swath::distortion {

/// The direction a model computes directly; the other goes through a solver.
/// `remove`: distorted -> undistorted focal plane; `apply`: undistorted -> distorted.
enum class ClosedForm { remove, apply };

/// Coefficient i, or 0 when fewer are given (models with optional trailing coefficients).
inline double coefficientOr(std::span<const double> c, std::size_t i) {
  return i < c.size() ? c[i] : 0.0;
}

}  // namespace swath::distortion
