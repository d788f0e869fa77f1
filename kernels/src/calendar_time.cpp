#include <swath/calendar_time.h>
#include <swath/error.h>
#include <swath/utilities.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace swath {

namespace {

constexpr std::int64_t kMsPerDay = 86'400'000;

// The UTC label 2000-01-01T12:00:00 in milliseconds since 1970-01-01T00:00:00 (a uniform count
// of labels, leap seconds not counted).
constexpr std::int64_t kJ2000LabelMs = 10957 * kMsPerDay + 43'200'000;

// TT - TAI, exactly.
constexpr std::int64_t kTtMinusTaiMs = 32'184;

// TAI - UTC from each date on (IERS Bulletin C; the last change was 2017-01-01).
constexpr std::array<LeapSecondEntry, 28> kLeapSeconds = {{
    {daysFromCivil(1972, 1, 1), 10},  {daysFromCivil(1972, 7, 1), 11},
    {daysFromCivil(1973, 1, 1), 12},  {daysFromCivil(1974, 1, 1), 13},
    {daysFromCivil(1975, 1, 1), 14},  {daysFromCivil(1976, 1, 1), 15},
    {daysFromCivil(1977, 1, 1), 16},  {daysFromCivil(1978, 1, 1), 17},
    {daysFromCivil(1979, 1, 1), 18},  {daysFromCivil(1980, 1, 1), 19},
    {daysFromCivil(1981, 7, 1), 20},  {daysFromCivil(1982, 7, 1), 21},
    {daysFromCivil(1983, 7, 1), 22},  {daysFromCivil(1985, 7, 1), 23},
    {daysFromCivil(1988, 1, 1), 24},  {daysFromCivil(1990, 1, 1), 25},
    {daysFromCivil(1991, 1, 1), 26},  {daysFromCivil(1992, 7, 1), 27},
    {daysFromCivil(1993, 7, 1), 28},  {daysFromCivil(1994, 7, 1), 29},
    {daysFromCivil(1996, 1, 1), 30},  {daysFromCivil(1997, 7, 1), 31},
    {daysFromCivil(1999, 1, 1), 32},  {daysFromCivil(2006, 1, 1), 33},
    {daysFromCivil(2009, 1, 1), 34},  {daysFromCivil(2012, 7, 1), 35},
    {daysFromCivil(2015, 7, 1), 36},  {daysFromCivil(2017, 1, 1), 37},
}};

// Before the table: the reference's (and swath's) choice for the years before 1972.
constexpr int kTaiMinusUtcBefore1972 = 10;

// Years 1 to 9999 are the years YYYY can write: ET from about -6.3e10 s to 2.5e11 s. Anything
// beyond this bound is rejected before it is converted to an integer; the rest by its year.
constexpr double kMaxAbsEphemTimeS = 4.0e11;

// The TAI label, in ms since 1970, at which entry k takes effect.
constexpr std::int64_t entryStartTaiMs(const LeapSecondEntry& e) {
  return e.utcDay * kMsPerDay + 1000 * static_cast<std::int64_t>(e.taiMinusUtcS);
}

UtcTime breakDown(std::int64_t utcLabelMs) {
  const std::int64_t day = detail::floorDiv(utcLabelMs, kMsPerDay);
  const std::int64_t msOfDay = utcLabelMs - day * kMsPerDay;
  UtcTime t;
  t.date = civilFromDays(day);
  t.hour = static_cast<int>(msOfDay / 3'600'000);
  t.minute = static_cast<int>(msOfDay / 60'000 % 60);
  t.second = static_cast<int>(msOfDay / 1000 % 60);
  t.millisecond = static_cast<int>(msOfDay % 1000);
  return t;
}

}  // namespace

std::span<const LeapSecondEntry> leapSecondTable() noexcept { return kLeapSeconds; }

int taiMinusUtcSeconds(std::int64_t utcDay) noexcept {
  int offset = kTaiMinusUtcBefore1972;
  for (const LeapSecondEntry& e : kLeapSeconds) {
    if (e.utcDay > utcDay) break;
    offset = e.taiMinusUtcS;
  }
  return offset;
}

bool utcFromEphemerisTime(double ephemTimeS, UtcTime& out) noexcept {
  if (!(std::abs(ephemTimeS) <= kMaxAbsEphemTimeS)) return false;  // NaN fails too
  // Whole seconds and the fraction (exact: x - trunc(x) loses no bits, with the sign of x),
  // so that rounding to the millisecond sees all the bits of the input; TT - TAI is a whole
  // number of milliseconds.
  const double whole = std::trunc(ephemTimeS);
  const double fraction = ephemTimeS - whole;
  const auto fractionMs = static_cast<std::int64_t>(std::floor(fraction * 1000.0 + 0.5));
  const std::int64_t taiMs =
      static_cast<std::int64_t>(whole) * 1000 + fractionMs - kTtMinusTaiMs + kJ2000LabelMs;

  // The last entry in effect at this TAI, and whether the instant is the leap second inserted
  // just before the next entry (TAI - UTC grows by one second there).
  int offset = kTaiMinusUtcBefore1972;
  bool inLeapSecond = false;
  std::int64_t nextEntryStartMs = 0;
  for (const LeapSecondEntry& e : kLeapSeconds) {
    const std::int64_t start = entryStartTaiMs(e);
    if (start <= taiMs) {
      offset = e.taiMinusUtcS;
      continue;
    }
    const std::int64_t inserted = 1000 * static_cast<std::int64_t>(e.taiMinusUtcS - offset);
    if (inserted > 0 && taiMs >= start - inserted) {
      inLeapSecond = true;
      nextEntryStartMs = start;
    }
    break;
  }

  UtcTime t;
  if (inLeapSecond) {
    // 23:59:60.mmm of the day before the entry's day.
    const std::int64_t intoLeapMs = taiMs - (nextEntryStartMs - 1000);
    const std::int64_t lastSecondOfDayMs =
        detail::floorDiv(nextEntryStartMs, kMsPerDay) * kMsPerDay - 1000;
    t = breakDown(lastSecondOfDayMs);
    t.second = 60;
    t.millisecond = static_cast<int>(intoLeapMs);
  } else {
    t = breakDown(taiMs - 1000 * static_cast<std::int64_t>(offset));
  }
  if (t.date.year < 1 || t.date.year > 9999) return false;
  out = t;
  return true;
}

double ephemerisTimeFromUtc(const UtcTime& utc) noexcept {
  const std::int64_t day = daysFromCivil(utc.date.year, utc.date.month, utc.date.day);
  // A label's TAI is its uniform label count plus the day's offset; 23:59:60 of a day that
  // ends with a leap second is then the second just before the next day's (larger) offset.
  const std::int64_t labelMs = day * kMsPerDay + utc.hour * 3'600'000LL + utc.minute * 60'000LL +
                               utc.second * 1000LL + utc.millisecond;
  const std::int64_t taiMs = labelMs + 1000LL * taiMinusUtcSeconds(day);
  return static_cast<double>(taiMs - kJ2000LabelMs + kTtMinusTaiMs) / 1000.0;
}

std::string formatUtc(const UtcTime& utc) {
  char text[40];
  std::snprintf(text, sizeof text, "%04lld-%02d-%02dT%02d:%02d:%02d.%03dZ",
                static_cast<long long>(utc.date.year), utc.date.month, utc.date.day, utc.hour,
                utc.minute, utc.second, utc.millisecond);
  return text;
}

std::string ephemTimeToCalendarTime(double ephemTime) {
  UtcTime t;
  if (std::isnan(ephemTime) || std::isinf(ephemTime)) {
    throw Error(Error::ILLEGAL_MATH_OPERATION,
                "The ephemeris time is not a finite number.", "ephemTimeToCalendarTime");
  }
  if (!utcFromEphemerisTime(ephemTime, t)) {
    throw Error(Error::BOUNDS,
                "The ephemeris time " + std::to_string(ephemTime) +
                    " s is outside the years 1 to 9999.",
                "ephemTimeToCalendarTime");
  }
  return formatUtc(t);
}

}  // namespace swath
