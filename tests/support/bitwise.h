#pragma once
// Bit-for-bit comparison of doubles (NaN equals NaN of the same bits, -0 differs from +0), and
// reproducible random inputs for batch-versus-scalar tests.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <span>
#include <vector>

namespace swath::test {

inline std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

inline ::testing::AssertionResult sameBits(double expected, double actual) {
  if (bitsOf(expected) == bitsOf(actual)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << ", got " << actual;
}

/// sameBits, or both NaN: for outputs of NaN inputs, whose NaN's sign bit follows the operand
/// order, which the compiler may swap in one-point code (and does differently at -O0).
inline ::testing::AssertionResult sameBitsOrNaN(double expected, double actual) {
  if (expected != expected && actual != actual) return ::testing::AssertionSuccess();
  return sameBits(expected, actual);
}

/// n values uniform in [lo, hi), the same for every run.
inline std::vector<double> uniform(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dist(lo, hi);
  std::vector<double> v(n);
  for (double& x : v) x = dist(rng);
  return v;
}

}  // namespace swath::test
