#pragma once
/// The outcome of one point of a batch. A batch never stops at a bad point and never throws
/// from inside: the point gets NaN and one of these, and the batch summary counts them.

#include <cstdint>
#include <string_view>

namespace swath {

enum class PointStatus : std::uint8_t {
  ok = 0,
  notConverged,   ///< an iteration did not reach its tolerance within its iteration limit
  singular,       ///< a Jacobian or system was singular; the result is the latest iterate
  outOfDomain,    ///< the input lies where the model has no (real) solution
  invalidInput,   ///< NaN or infinite input
  noIntersection, ///< a ray misses the surface
};

inline constexpr int kPointStatusCount = 6;

/// The word used in CSV output and summaries ("ok", "not_converged", ...).
constexpr std::string_view pointStatusName(PointStatus s) {
  switch (s) {
    case PointStatus::ok: return "ok";
    case PointStatus::notConverged: return "not_converged";
    case PointStatus::singular: return "singular";
    case PointStatus::outOfDomain: return "out_of_domain";
    case PointStatus::invalidInput: return "invalid_input";
    case PointStatus::noIntersection: return "no_intersection";
  }
  return "unknown";
}

}  // namespace swath
