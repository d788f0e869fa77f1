#include <swath/error.h>
#include <swath/simd_target.h>

#include <hwy/targets.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>

namespace swath {
namespace {

struct NamedTarget {
  const char* name;
  std::int64_t bits;  ///< the Highway targets that count as this one
};

// Widest first. Highway's AVX3 is AVX-512 F/VL/DQ/BW; EMU128 is portable C++ compiled for the
// baseline x86-64 (SSE2) that the build targets without -march.
constexpr NamedTarget kTargets[] = {
    {"avx512", HWY_AVX3 | HWY_AVX3_DL},
    {"avx2", HWY_AVX2},
    {"sse4", HWY_SSE4},
    {"baseline", HWY_EMU128 | HWY_SCALAR},
};

/// What the CPU supports, before any forcing (SupportedTargets() returns the forced set after).
std::int64_t cpuTargets() {
  static const std::int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  return targets;
}

/// The best (lowest) bit of `targets` within `bits`.
std::int64_t bestOf(std::int64_t targets, std::int64_t bits) {
  const std::int64_t t = targets & bits;
  return t & -t;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<std::string> availableSimdTargets() {
  std::vector<std::string> names;
  for (const auto& t : kTargets) {
    if (bestOf(cpuTargets(), t.bits) != 0) names.emplace_back(t.name);
  }
  return names;
}

std::string simdTargetName() {
  applySimdEnvironment();
  const std::int64_t chosen = bestOf(hwy::SupportedTargets(), HWY_TARGETS);
  for (const auto& t : kTargets) {
    if (chosen & t.bits) return t.name;
  }
  return hwy::TargetName(chosen);
}

namespace {

/// Forces `name` (see setSimdTarget).
void forceTarget(std::string_view name) {
  const std::int64_t cpu = cpuTargets();
  if (name.empty() || name == "auto") {
    hwy::SetSupportedTargetsForTest(0);  // back to what the CPU has
    return;
  }
  for (const auto& t : kTargets) {
    if (name != t.name) continue;
    const std::int64_t bit = bestOf(cpu, t.bits);
    if (bit == 0) {
      throw Error(Error::INVALID_USE,
                  "SIMD target " + std::string(name) + " is not available on this CPU (it has: " +
                      joined(availableSimdTargets()) + ")",
                  "setSimdTarget");
    }
    hwy::SetSupportedTargetsForTest(bit);
    return;
  }
  throw Error(Error::INVALID_USE,
              "unknown SIMD target '" + std::string(name) +
                  "' (expected baseline, sse4, avx2, avx512 or auto)",
              "setSimdTarget");
}

/// Applies SWATH_SIMD the first time it is called; what went wrong, or empty.
const std::string& environmentFailure() {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    const char* value = std::getenv("SWATH_SIMD");
    if (value == nullptr) return;
    try {
      forceTarget(value);
    } catch (const Error& e) {
      failure = "SWATH_SIMD=" + std::string(value) + ": " + e.getMessage();
    }
  });
  return failure;
}

}  // namespace

void setSimdTarget(std::string_view name) {
  environmentFailure();  // so that SWATH_SIMD cannot override this later
  forceTarget(name);
}

void applySimdEnvironment() {
  // Every batch call comes here: after the first, one guard test (std::call_once's path cost
  // about 45 instructions a call, a point's worth in the line scanner's chunks of 128).
  static const bool applied = environmentFailure().empty();
  if (!applied) throw Error(Error::INVALID_USE, environmentFailure(), "SWATH_SIMD");
}

}  // namespace swath
