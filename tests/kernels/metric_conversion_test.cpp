#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/utilities.h>

#include <cmath>
#include <random>

#include "reference.h"

namespace swath {
namespace {

using test::closeRel;
using test::num;

TEST(MetricConversion, Reference) {
  SWATH_REQUIRE_SHARED();
  int checked = 0, departures = 0;
  for (const auto& c :
       test::reference("utilities.json")["functions"]["metric_conversion"]["cases"]) {
    const auto& in = c["inputs"];
    const double val = num(in["val"]);
    const std::string from = in["from"].get<std::string>(), to = in["to"].get<std::string>();
    const bool defaultTo = to.rfind("default", 0) == 0;
    auto call = [&] {
      return defaultTo ? metric_conversion(val, from) : metric_conversion(val, from, to);
    };
    if (!c.contains("error")) {
      EXPECT_TRUE(closeRel(num(c["outputs"]["value"]), call(), 1e-12)) << c["id"];
    } else if (from == "cm") {
      // QUIRKS U12: swath knows cm (the reference threw a json type error).
      EXPECT_EQ(call(), 0.01);
      ++departures;
    } else {
      // QUIRKS U12: an unknown unit is a swath::Error naming it (the reference: a json error).
      try {
        call();
        ADD_FAILURE() << "no exception for unit \"" << from << "\"";
      } catch (const Error& e) {
        EXPECT_EQ(e.getError(), Error::INVALID_USE);
        EXPECT_NE(e.getMessage().find("\"" + from + "\""), std::string::npos) << e.what();
      }
      ++departures;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 22);
  EXPECT_EQ(departures, 3);
}

TEST(MetricConversion, EveryUnitBothWays) {
  EXPECT_EQ(metric_conversion(1.5, "km"), 1500.0);
  EXPECT_EQ(metric_conversion(1500.0, "m", "km"), 1.5);
  EXPECT_EQ(metric_conversion(25.0, "cm", "m"), 0.25);
  EXPECT_EQ(metric_conversion(0.25, "m", "cm"), 25.0);
  EXPECT_EQ(metric_conversion(7.0, "mm", "cm"), 0.7);
  EXPECT_EQ(metric_conversion(2.0, "km", "mm"), 2e6);
  EXPECT_EQ(metric_conversion(2e6, "mm", "km"), 2.0);
  EXPECT_EQ(metric_conversion(3.0, "KM", "M"), 3000.0);
  EXPECT_EQ(metric_conversion(3.0, "Cm", "MM"), 30.0);
  EXPECT_TRUE(std::isnan(metric_conversion(std::nan(""), "km")));

  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> unit(-1e4, 1e4);
  const char* units[] = {"m", "km", "cm", "mm"};
  for (int trial = 0; trial < 400; ++trial) {
    const double v = unit(rng);
    const char* a = units[trial % 4];
    const char* b = units[(trial / 4) % 4];
    EXPECT_TRUE(closeRel(v, metric_conversion(metric_conversion(v, a, b), b, a), 4e-16))
        << a << " " << b;
  }
}

TEST(MetricConversion, UnknownUnitIsAnErrorNamingIt) {
  try {
    metric_conversion(1.0, "m", "furlong");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.getFunction(), "metric_conversion");
    EXPECT_NE(e.getMessage().find("\"furlong\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(metric_conversion(1.0, "", "m"), Error);
  EXPECT_THROW(metric_conversion(1.0, "km ", "m"), Error);
}

}  // namespace
}  // namespace swath
