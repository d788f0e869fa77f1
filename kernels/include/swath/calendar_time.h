#pragma once
/// UTC calendar time from ephemeris time: the arithmetic behind the seed's
/// ephemTimeToCalendarTime, and its inverse.
///
/// Time scales (QUIRKS U13, as the reference's code, not the seed's text): the input is ET,
/// TDB seconds past J2000 = 2000-01-01T12:00:00 TDB (noon, not midnight). TDB is taken as TT
/// (the periodic TDB - TT term, under 2 ms, is ignored, as the reference does), TAI = TT -
/// 32.184 s, and UTC = TAI - (TAI - UTC), the leap-second count of IERS Bulletin C: 10 s from
/// 1972-01-01 to 37 s from 2017-01-01. Before 1972 UTC ran at a different rate; swath takes
/// TAI - UTC = 10 s there, as the reference does. After the last entry the offset stays 37 s
/// (no leap second is announced after 2017-01-01).
///
/// During an inserted leap second the UTC label is 23:59:60.xxx of the day it ends, so that
/// every instant has its own label (the reference never gives :60, and is 1 s off near the
/// leap seconds since 1999). The result is rounded to the nearest millisecond, halves up.
///
/// The calendar is the proleptic Gregorian one; days are counted from 1970-01-01. Everything
/// here is a pure function of its arguments (thread-safe; no std::gmtime, no time zone).

#include <cstdint>
#include <span>
#include <string>

namespace swath {

/// A date of the proleptic Gregorian calendar.
struct CivilDate {
  std::int64_t year = 1970;
  int month = 1;  ///< 1 to 12
  int day = 1;    ///< 1 to 31
};

/// A UTC time to the millisecond. second is 60 during a leap second.
struct UtcTime {
  CivilDate date;
  int hour = 0;
  int minute = 0;
  int second = 0;
  int millisecond = 0;
};

/// One entry of the leap-second table: from UTC day utcDay (days since 1970-01-01) on,
/// TAI - UTC is taiMinusUtcS seconds.
struct LeapSecondEntry {
  std::int64_t utcDay;
  int taiMinusUtcS;
};

/// Whether `year` has a 29 February.
constexpr bool isLeapYear(std::int64_t year) noexcept {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

/// Days in `month` (1 to 12) of `year`.
constexpr int daysInMonth(std::int64_t year, int month) noexcept {
  constexpr int kLength[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && isLeapYear(year) ? 29 : kLength[month - 1];
}

namespace detail {

constexpr std::int64_t floorDiv(std::int64_t a, std::int64_t b) noexcept {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

/// Days from 0001-01-01 to 1 January of `year`: 365 a year plus one for each earlier year
/// divisible by 4, except centuries, except those divisible by 400.
constexpr std::int64_t daysBeforeYear(std::int64_t year) noexcept {
  const std::int64_t y = year - 1;
  return 365 * y + floorDiv(y, 4) - floorDiv(y, 100) + floorDiv(y, 400);
}

}  // namespace detail

/// Days since 1970-01-01 of a date (valid month and day).
constexpr std::int64_t daysFromCivil(std::int64_t year, int month, int day) noexcept {
  std::int64_t dayOfYear = day - 1;
  for (int m = 1; m < month; ++m) dayOfYear += daysInMonth(year, m);
  return detail::daysBeforeYear(year) - detail::daysBeforeYear(1970) + dayOfYear;
}

/// The date `days` days after 1970-01-01 (negative: before). The Gregorian calendar repeats
/// every 400 years (146097 days); inside a cycle that starts on 1 January of a year divisible
/// by 400 come centuries (the first with a leap year at its start: 36525 days, the others
/// 36524), four-year groups (1461 days, except a 1460-day first group of a century that
/// starts with a common year) and years.
constexpr CivilDate civilFromDays(std::int64_t days) noexcept {
  constexpr std::int64_t kCycle = 146097;
  const std::int64_t sinceY2k = days - 10957;  // 2000-01-01 starts a cycle
  const std::int64_t cycles = detail::floorDiv(sinceY2k, kCycle);
  std::int64_t rest = sinceY2k - cycles * kCycle;  // [0, 146096]
  std::int64_t year = 2000 + 400 * cycles;

  bool centuryStartsLeap = true;
  if (rest >= 36525) {
    rest -= 36525;
    const std::int64_t centuries = rest / 36524;  // at most 2 more full ones
    year += 100 * (1 + centuries);
    rest -= centuries * 36524;
    centuryStartsLeap = false;
  }
  bool groupStartsLeap = true;
  if (!centuryStartsLeap) {
    if (rest < 1460) {
      groupStartsLeap = false;
    } else {
      rest -= 1460;
      year += 4;
    }
  }
  if (groupStartsLeap) {
    const std::int64_t groups = rest / 1461;
    year += 4 * groups;
    rest -= groups * 1461;
  }
  const int firstYearLength = groupStartsLeap ? 366 : 365;
  if (rest >= firstYearLength) {
    rest -= firstYearLength;
    const std::int64_t years = rest / 365;  // at most 2 more full ones
    year += 1 + years;
    rest -= years * 365;
  }

  CivilDate date;
  date.year = year;
  int month = 1;
  while (rest >= daysInMonth(year, month)) {
    rest -= daysInMonth(year, month);
    ++month;
  }
  date.month = month;
  date.day = static_cast<int>(rest) + 1;
  return date;
}

/// The leap-second table (IERS Bulletin C), in increasing utcDay.
std::span<const LeapSecondEntry> leapSecondTable() noexcept;

/// TAI - UTC in seconds during UTC day `utcDay` (days since 1970-01-01): 10 before 1972.
int taiMinusUtcSeconds(std::int64_t utcDay) noexcept;

/// The UTC time of ephemeris time ephemTimeS (TDB seconds past J2000), rounded to the
/// millisecond. False, and `out` untouched, for NaN, infinities and times whose year falls
/// outside 1 to 9999.
bool utcFromEphemerisTime(double ephemTimeS, UtcTime& out) noexcept;

/// The ephemeris time (TDB seconds past J2000) of a UTC time; second 60 is the leap second at
/// the end of its day. The inverse of utcFromEphemerisTime to the millisecond.
double ephemerisTimeFromUtc(const UtcTime& utc) noexcept;

/// "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string formatUtc(const UtcTime& utc);

}  // namespace swath
