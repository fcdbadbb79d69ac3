#pragma once
/// \file
/// Time types. Internally a time is `GpsSeconds`: seconds since the GPS epoch (1980-01-06 00:00:00
/// UTC) in the GPS time scale (continuous, no leap seconds), as a double: 1e-7 s resolution near
/// 2030, enough for camera events (the thesis' synchronisation is at the 0.1 ms level).
/// Durations are plain seconds (double). Conversions: GPS week + seconds of week, UTC calendar
/// (with the leap-second table below, valid since 1980; GPS - UTC = 18 s since 2017-01-01).

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::core {

inline constexpr double kSecondsPerWeek = 604800.0;
inline constexpr double kSecondsPerDay = 86400.0;

/// A time stamp in the GPS time scale, seconds since 1980-01-06T00:00:00.
struct GpsSeconds {
  double s = 0.0;
  friend constexpr bool operator<(GpsSeconds a, GpsSeconds b) noexcept { return a.s < b.s; }
  friend constexpr bool operator==(GpsSeconds a, GpsSeconds b) noexcept { return a.s == b.s; }
  friend constexpr double operator-(GpsSeconds a, GpsSeconds b) noexcept { return a.s - b.s; }
  friend constexpr GpsSeconds operator+(GpsSeconds a, double d) noexcept { return {a.s + d}; }
};

/// GPS week number (continuous, not modulo 1024) and seconds of week in [0, 604800).
struct GpsWeekTime {
  int week = 0;
  double sow = 0.0;
};

inline Result<GpsSeconds> from_week_time(const GpsWeekTime& wt) {
  if (wt.week < 0) return Status::invalid_argument("GPS week must be >= 0 (value " + to_text(wt.week) + ")");
  if (!(wt.sow >= 0.0 && wt.sow < kSecondsPerWeek))
    return Status::out_of_domain("seconds of week must be in [0, 604800) (value " + to_text(wt.sow) + ")");
  return GpsSeconds{wt.week * kSecondsPerWeek + wt.sow};
}

inline GpsWeekTime to_week_time(GpsSeconds t) noexcept {
  const double w = std::floor(t.s / kSecondsPerWeek);
  return GpsWeekTime{static_cast<int>(w), t.s - w * kSecondsPerWeek};
}

/// A UTC calendar instant (proleptic Gregorian), seconds may carry fractions.
struct UtcCalendar {
  int year = 1980, month = 1, day = 6, hour = 0, minute = 0;
  double second = 0.0;
};

/// Days from 1970-01-01 to y-m-d (civil calendar), valid for all proleptic Gregorian dates
/// (m in 1..12, d in 1..31; no validation).
constexpr std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) noexcept {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

namespace detail {
struct LeapEntry {
  std::int64_t utc_day_since_1970;  ///< first UTC day the offset applies
  int gps_minus_utc;
};
/// GPS - UTC in seconds from the given UTC day on (IERS Bulletin C; last change 2017-01-01).
inline constexpr std::array<LeapEntry, 19> kLeapTable{{
    {days_from_civil(1980, 1, 6), 0},  {days_from_civil(1981, 7, 1), 1},  {days_from_civil(1982, 7, 1), 2},
    {days_from_civil(1983, 7, 1), 3},  {days_from_civil(1985, 7, 1), 4},  {days_from_civil(1988, 1, 1), 5},
    {days_from_civil(1990, 1, 1), 6},  {days_from_civil(1991, 1, 1), 7},  {days_from_civil(1992, 7, 1), 8},
    {days_from_civil(1993, 7, 1), 9},  {days_from_civil(1994, 7, 1), 10}, {days_from_civil(1996, 1, 1), 11},
    {days_from_civil(1997, 7, 1), 12}, {days_from_civil(1999, 1, 1), 13}, {days_from_civil(2006, 1, 1), 14},
    {days_from_civil(2009, 1, 1), 15}, {days_from_civil(2012, 7, 1), 16}, {days_from_civil(2015, 7, 1), 17},
    {days_from_civil(2017, 1, 1), 18},
}};
}  // namespace detail

/// GPS - UTC leap seconds in force on a UTC day (days since 1970-01-01).
inline int gps_minus_utc_seconds(std::int64_t utc_day_since_1970) noexcept {
  int off = 0;
  for (const auto& e : detail::kLeapTable)
    if (utc_day_since_1970 >= e.utc_day_since_1970) off = e.gps_minus_utc;
  return off;
}

/// UTC calendar -> GPS seconds. Validates the fields; dates before the GPS epoch are rejected.
inline Result<GpsSeconds> from_utc(const UtcCalendar& c) {
  static constexpr int kDaysIn[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (c.month < 1 || c.month > 12) return Status::invalid_argument("month must be 1..12 (value " + to_text(c.month) + ")");
  if (c.day < 1 || c.day > kDaysIn[c.month - 1]) return Status::invalid_argument("day out of range (value " + to_text(c.day) + ")");
  if (c.hour < 0 || c.hour > 23 || c.minute < 0 || c.minute > 59 || !(c.second >= 0.0 && c.second < 61.0))
    return Status::invalid_argument("time of day out of range");
  const bool leap_year = (c.year % 4 == 0 && c.year % 100 != 0) || c.year % 400 == 0;
  if (c.month == 2 && c.day == 29 && !leap_year) return Status::invalid_argument("February 29 in a non-leap year " + to_text(c.year));
  const std::int64_t day = days_from_civil(c.year, static_cast<unsigned>(c.month), static_cast<unsigned>(c.day));
  const std::int64_t gps_epoch_day = days_from_civil(1980, 1, 6);
  if (day < gps_epoch_day) return Status::out_of_domain("UTC date before the GPS epoch 1980-01-06");
  const double s = static_cast<double>(day - gps_epoch_day) * kSecondsPerDay + c.hour * 3600.0 + c.minute * 60.0 +
                   c.second + gps_minus_utc_seconds(day);
  return GpsSeconds{s};
}

}  // namespace iso::core
