#include "number_checks.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace swath::cli {
namespace {

CLI::Validator finiteNumberAbove(double bound, bool boundAllowed, const std::string& what) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(value.c_str(), &end);
        const bool inside = boundAllowed ? x >= bound : x > bound;
        if (end == value.c_str() || *end != '\0' || !std::isfinite(x) || !inside) {
          return "'" + value + "' is not " + what;
        }
        return {};
      },
      boundAllowed ? "NUMBER>=0" : "NUMBER>0");
}

}  // namespace

CLI::Validator positiveNumber() { return finiteNumberAbove(0.0, false, "a positive number"); }

CLI::Validator nonNegativeNumber() { return finiteNumberAbove(0.0, true, "a number >= 0"); }

}  // namespace swath::cli
