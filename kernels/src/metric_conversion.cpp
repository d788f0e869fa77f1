#include <swath/error.h>
#include <swath/utilities.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

namespace swath {

namespace {

// Each unit as a power of ten of the metre (QUIRKS U12: the reference knows only m and km).
constexpr std::array<std::pair<std::string_view, int>, 4> kMetricUnits{{
    {"m", 0},
    {"km", 3},
    {"cm", -2},
    {"mm", -3},
}};

// Exact powers of ten for the largest exponent difference between two units above.
constexpr std::array<double, 7> kPowersOfTen{1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};

// ASCII only, so that the result does not depend on the C locale.
std::string lowerAscii(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

int exponentOf(const std::string& unit) {
  const std::string key = lowerAscii(unit);
  for (const auto& [name, exponent] : kMetricUnits) {
    if (key == name) return exponent;
  }
  throw Error(Error::INVALID_USE,
              "Unknown unit \"" + unit + "\"; expected one of m, km, cm, mm (any case).",
              "metric_conversion");
}

}  // namespace

double metric_conversion(double val, std::string from, std::string to) {
  const int difference = exponentOf(from) - exponentOf(to);
  // Multiply or divide by an exact power of ten: each is one correctly rounded operation, so
  // converting there and back returns val whenever the intermediate is exact.
  if (difference >= 0) return val * kPowersOfTen[static_cast<std::size_t>(difference)];
  return val / kPowersOfTen[static_cast<std::size_t>(-difference)];
}

}  // namespace swath
