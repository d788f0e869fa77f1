#pragma once
// Access to ../shared (reference outputs and real ISDs). Tests that need it skip with a message
// when it is absent; everything that must always run uses data the test makes itself.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swath::test {

inline std::filesystem::path sharedDir() { return SWATH_SHARED_DIR; }

inline bool haveShared() {
  return std::filesystem::exists(sharedDir() / "reference" / "README.md");
}

inline nlohmann::json loadJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return nlohmann::json::parse(in);
}

/// A file of ../shared/reference, parsed (cached: several are a megabyte).
inline const nlohmann::json& reference(const std::string& name) {
  static std::map<std::string, nlohmann::json> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache.emplace(name, loadJsonFile(sharedDir() / "reference" / name)).first;
  }
  return it->second;
}

/// A number from the reference encoding: NaN and the infinities are strings there.
inline double num(const nlohmann::json& j) {
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("not a number: " + s);
  }
  return j.get<double>();
}

inline std::vector<double> nums(const nlohmann::json& j) {
  std::vector<double> out;
  out.reserve(j.size());
  for (const auto& v : j) out.push_back(num(v));
  return out;
}

/// Relative closeness, absolute near zero; NaN matches only NaN, infinities only themselves.
inline ::testing::AssertionResult closeRel(double expected, double actual, double tol) {
  if (std::isnan(expected) && std::isnan(actual)) return ::testing::AssertionSuccess();
  if (std::isinf(expected) && expected == actual) return ::testing::AssertionSuccess();
  const double scale = std::max(1.0, std::abs(expected));
  if (std::abs(expected - actual) <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "expected " << expected << ", got " << actual << " (diff " << (actual - expected)
         << ", tolerance " << tol * scale << ")";
}

}  // namespace swath::test

#define SWATH_REQUIRE_SHARED()                                                            \
  do {                                                                                    \
    if (!::swath::test::haveShared())                                                     \
      GTEST_SKIP() << "reference data not found at " << ::swath::test::sharedDir()        \
                   << " (set SWATH_SHARED_DIR); skipped";                                 \
  } while (0)
