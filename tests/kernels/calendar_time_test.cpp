#include <gtest/gtest.h>
#include <swath/calendar_time.h>
#include <swath/utilities.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using test::num;

// "YYYY-MM-DDTHH:MM:SS.mmmZ" back into its fields; false unless the whole text matches.
bool parseUtc(const std::string& text, UtcTime& t) {
  long long year = 0;
  char z = 0;
  int consumed = 0;
  const int n = std::sscanf(text.c_str(), "%4lld-%2d-%2dT%2d:%2d:%2d.%3d%c%n", &year,
                            &t.date.month, &t.date.day, &t.hour, &t.minute, &t.second,
                            &t.millisecond, &z, &consumed);
  t.date.year = year;
  return n == 8 && z == 'Z' && consumed == static_cast<int>(text.size()) && text.size() == 24;
}

// The ET of a label, to the millisecond.
double etOfLabel(const std::string& text) {
  UtcTime t;
  EXPECT_TRUE(parseUtc(text, t)) << text;
  return ephemerisTimeFromUtc(t);
}

// The input rounded to the millisecond, half up, as the label must show it.
double roundedToMs(double et) { return std::floor(et * 1000.0 + 0.5) / 1000.0; }

TEST(EphemTimeToCalendarTime, ReferenceCases) {
  SWATH_REQUIRE_SHARED();
  const auto& cases =
      test::reference("utilities.json")["functions"]["ephemTimeToCalendarTime"]["cases"];
  int same = 0;
  int departures = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE("case " + std::to_string(c["id"].get<int>()));
    const double et = num(c["inputs"]["ephemTime"]);
    const std::string expected = c["outputs"]["value"].get<std::string>();
    const std::string got = ephemTimeToCalendarTime(et);
    // swath's label always maps back to the input, to the millisecond.
    EXPECT_NEAR(etOfLabel(got), roundedToMs(et), 1e-6 + 1e-15 * std::abs(et)) << got;
    if (got == expected) {
      ++same;
      continue;
    }
    // QUIRKS U13: the reference is one second off in the seconds around a leap second
    // (early before those since 2006, late at 1999's, never 23:59:60). Its label then maps to
    // exactly one second away from the input, within a few seconds of a leap second.
    ++departures;
    EXPECT_NEAR(std::abs(etOfLabel(expected) - etOfLabel(got)), 1.0, 1e-6) << expected;
    double nearestLeap = std::numeric_limits<double>::infinity();
    for (const LeapSecondEntry& e : leapSecondTable()) {
      UtcTime start;
      start.date = civilFromDays(e.utcDay);
      nearestLeap = std::min(nearestLeap, std::abs(ephemerisTimeFromUtc(start) - et));
    }
    EXPECT_LE(nearestLeap, 6.0) << got << " vs the reference's " << expected;
  }
  EXPECT_EQ(same + departures, static_cast<int>(cases.size()));
  EXPECT_GE(same, 70);
}

TEST(EphemTimeToCalendarTime, J2000) {
  // ET 0 is 2000-01-01T12:00:00 TDB; TAI is 32.184 s earlier and UTC 32 s before that.
  EXPECT_EQ(ephemTimeToCalendarTime(0.0), "2000-01-01T11:58:55.816Z");
  EXPECT_EQ(ephemTimeToCalendarTime(64.184), "2000-01-01T12:00:00.000Z");
  // Milliseconds rounded half up: 62.5 ms is exact in binary, 0.0005 s is not.
  EXPECT_EQ(ephemTimeToCalendarTime(0.0624999), "2000-01-01T11:58:55.878Z");
  EXPECT_EQ(ephemTimeToCalendarTime(0.0625), "2000-01-01T11:58:55.879Z");
  EXPECT_EQ(ephemTimeToCalendarTime(-0.0625), "2000-01-01T11:58:55.754Z");
  EXPECT_EQ(ephemTimeToCalendarTime(-0.0625001), "2000-01-01T11:58:55.753Z");
  EXPECT_EQ(ephemTimeToCalendarTime(1e6 + 0.0625), "2000-01-13T01:45:35.879Z");
}

TEST(EphemTimeToCalendarTime, LeapSecondAtTheEndOf2016) {
  // 2017-01-01T00:00:00 UTC is 6209.5 days after J2000 (17 years, 5 of them leap, minus the
  // half day to noon) = 536500800 s, plus TAI - UTC = 37 s and TT - TAI = 32.184 s.
  const double newYear = 536500800.0 + 37.0 + 32.184;
  EXPECT_EQ(ephemTimeToCalendarTime(newYear - 2.0), "2016-12-31T23:59:59.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear - 1.5), "2016-12-31T23:59:59.500Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear - 1.0), "2016-12-31T23:59:60.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear - 0.5), "2016-12-31T23:59:60.500Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear - 0.001), "2016-12-31T23:59:60.999Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear), "2017-01-01T00:00:00.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(newYear + 5.0), "2017-01-01T00:00:05.000Z");
}

TEST(EphemTimeToCalendarTime, LeapSecondsOf2015And1998) {
  // 2015-07-01T00:00:00 UTC: 5659.5 days after J2000, TAI - UTC = 36 s.
  const double july2015 = 5659.5 * 86400.0 + 36.0 + 32.184;
  EXPECT_EQ(ephemTimeToCalendarTime(july2015 - 1.0), "2015-06-30T23:59:60.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(july2015), "2015-07-01T00:00:00.000Z");
  // 1999-01-01T00:00:00 UTC: 365.5 days before J2000, TAI - UTC = 32 s.
  const double january1999 = -365.5 * 86400.0 + 32.0 + 32.184;
  EXPECT_EQ(ephemTimeToCalendarTime(january1999 - 2.0), "1998-12-31T23:59:59.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(january1999 - 1.0), "1998-12-31T23:59:60.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(january1999), "1999-01-01T00:00:00.000Z");
}

TEST(EphemTimeToCalendarTime, Before1972TaiMinusUtcIsTenSeconds) {
  // 1972-01-01T00:00:00 UTC: 10227.5 days before J2000 (28 years, 7 of them leap, and the
  // half day to noon).
  const double start1972 = -10227.5 * 86400.0 + 10.0 + 32.184;
  EXPECT_EQ(ephemTimeToCalendarTime(start1972), "1972-01-01T00:00:00.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(start1972 - 1.0), "1971-12-31T23:59:59.000Z");
  EXPECT_EQ(ephemTimeToCalendarTime(start1972 - 86400.0 * 365), "1971-01-01T00:00:00.000Z");
  EXPECT_EQ(taiMinusUtcSeconds(daysFromCivil(1960, 1, 1)), 10);
}

TEST(EphemTimeToCalendarTime, EveryLeapSecondIsLabelledOnceAndInOrder) {
  for (const LeapSecondEntry& e : leapSecondTable()) {
    if (taiMinusUtcSeconds(e.utcDay - 1) == e.taiMinusUtcS) continue;  // no second inserted
    UtcTime start;
    start.date = civilFromDays(e.utcDay);
    const double et = ephemerisTimeFromUtc(start);
    std::string previous;
    int leapLabels = 0;
    for (double s = -3.0; s <= 2.0; s += 0.25) {
      const std::string label = ephemTimeToCalendarTime(et + s);
      EXPECT_LT(previous, label);  // ISO labels sort in time order, 23:59:60 included
      EXPECT_NEAR(etOfLabel(label), et + s, 1e-6) << label;
      if (label.substr(17, 2) == "60") ++leapLabels;
      previous = label;
    }
    EXPECT_EQ(leapLabels, 4) << previous;  // 23:59:60.000, .250, .500, .750
  }
}

TEST(EphemTimeToCalendarTime, LeapSecondTableFacts) {
  // IERS Bulletin C: 28 entries, 10 s in 1972 to 37 s since 2017, one second per step.
  const auto table = leapSecondTable();
  ASSERT_EQ(table.size(), 28u);
  EXPECT_EQ(table.front().taiMinusUtcS, 10);
  EXPECT_EQ(table.back().taiMinusUtcS, 37);
  EXPECT_EQ(table.back().utcDay, daysFromCivil(2017, 1, 1));
  for (std::size_t k = 1; k < table.size(); ++k) {
    EXPECT_EQ(table[k].taiMinusUtcS, table[k - 1].taiMinusUtcS + 1);
    const CivilDate d = civilFromDays(table[k].utcDay);
    EXPECT_EQ(d.day, 1);
    EXPECT_TRUE(d.month == 1 || d.month == 7);
  }
  EXPECT_EQ(taiMinusUtcSeconds(daysFromCivil(2000, 1, 1)), 32);
  EXPECT_EQ(taiMinusUtcSeconds(daysFromCivil(2016, 12, 31)), 36);
  EXPECT_EQ(taiMinusUtcSeconds(daysFromCivil(2026, 6, 1)), 37);
}

TEST(CivilCalendar, KnownDays) {
  EXPECT_EQ(daysFromCivil(1970, 1, 1), 0);
  EXPECT_EQ(daysFromCivil(2000, 1, 1), 10957);
  EXPECT_EQ(daysFromCivil(2000, 3, 1), 10957 + 31 + 29);
  EXPECT_EQ(daysFromCivil(1969, 12, 31), -1);
  EXPECT_EQ(daysFromCivil(1, 1, 1), -719162);
  EXPECT_EQ(daysFromCivil(2100, 3, 1) - daysFromCivil(2100, 2, 28), 1);  // 2100: no 29 Feb
  EXPECT_EQ(daysFromCivil(2400, 3, 1) - daysFromCivil(2400, 2, 28), 2);  // 2400: one
}

TEST(CivilCalendar, DayByDayFromYear1To9999) {
  // Walk every day with the month-length rule alone and compare both conversions with it.
  std::int64_t day = daysFromCivil(1, 1, 1);
  for (std::int64_t year = 1; year <= 9999; ++year) {
    for (int month = 1; month <= 12; ++month) {
      for (int d = 1; d <= daysInMonth(year, month); ++d, ++day) {
        const CivilDate c = civilFromDays(day);
        if (c.year != year || c.month != month || c.day != d ||
            daysFromCivil(year, month, d) != day) {
          FAIL() << "day " << day << ": " << year << "-" << month << "-" << d << " gave "
                 << c.year << "-" << c.month << "-" << c.day;
        }
      }
    }
  }
  EXPECT_EQ(day, daysFromCivil(10000, 1, 1));
}

TEST(EphemTimeToCalendarTime, NanInfinityAndOutOfRangeThrow) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    try {
      ephemTimeToCalendarTime(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.getError(), Error::ILLEGAL_MATH_OPERATION);
      EXPECT_EQ(e.getFunction(), "ephemTimeToCalendarTime");
    }
  }
  for (const double bad : {1e12, -1e12, 1e300}) {
    try {
      ephemTimeToCalendarTime(bad);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.getError(), Error::BOUNDS);
    }
  }
  // The edges of the years YYYY can write.
  UtcTime last;
  last.date = {9999, 12, 31};
  last.hour = 23;
  last.minute = 59;
  last.second = 59;
  last.millisecond = 999;
  const double lastEt = ephemerisTimeFromUtc(last);
  EXPECT_EQ(ephemTimeToCalendarTime(lastEt), "9999-12-31T23:59:59.999Z");
  EXPECT_THROW(ephemTimeToCalendarTime(lastEt + 0.001), Error);
  UtcTime first;
  first.date = {1, 1, 1};
  const double firstEt = ephemerisTimeFromUtc(first);
  EXPECT_EQ(ephemTimeToCalendarTime(firstEt), "0001-01-01T00:00:00.000Z");
  EXPECT_THROW(ephemTimeToCalendarTime(firstEt - 0.001), Error);
}

TEST(EphemTimeToCalendarTime, ThreadsGetTheSameAnswers) {
  std::vector<double> times;
  for (int k = 0; k < 2000; ++k) times.push_back(-9.0e8 + k * 9.7e5 + 0.123 * k);
  std::vector<std::string> serial;
  for (const double t : times) serial.push_back(ephemTimeToCalendarTime(t));
  std::vector<std::vector<std::string>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) {
    threads.emplace_back([&times, &r] {
      for (const double t : times) r.push_back(ephemTimeToCalendarTime(t));
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

}  // namespace
}  // namespace swath
