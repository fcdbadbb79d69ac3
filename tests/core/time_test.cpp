#include <doctest/doctest.h>

#include "iso/core/time.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_core_time_test {

namespace core = iso::core;

TEST_CASE("time: GPS week/seconds-of-week round trip") {
  const core::GpsWeekTime wt{2345, 345678.125};
  auto t = core::from_week_time(wt);
  REQUIRE(t.ok());
  CHECK(t->s == doctest::Approx(2345 * 604800.0 + 345678.125).epsilon(1e-16));
  const auto back = core::to_week_time(*t);
  CHECK(back.week == 2345);
  CHECK(back.sow == doctest::Approx(345678.125).epsilon(1e-15));
  CHECK_FALSE(core::from_week_time({-1, 0.0}).ok());
  auto bad = core::from_week_time({10, 604800.0});
  CHECK(bad.status().code() == core::StatusCode::kOutOfDomain);
}

TEST_CASE("time: UTC to GPS with leap seconds (independent reference instants)") {
  // The GPS epoch itself.
  auto epoch = core::from_utc({1980, 1, 6, 0, 0, 0.0});
  REQUIRE(epoch.ok());
  CHECK(epoch->s == 0.0);
  // GPS week 1024 rollover: 1999-08-22 00:00:00 GPS = 1999-08-21 23:59:47 UTC (13 leap s).
  auto rollover = core::from_utc({1999, 8, 21, 23, 59, 47.0});
  REQUIRE(rollover.ok());
  CHECK(rollover->s == doctest::Approx(1024 * 604800.0).epsilon(1e-15));
  // GPS week 2048 rollover: 2019-04-07 00:00:00 GPS = 2019-04-06 23:59:42 UTC (18 leap s).
  auto r2 = core::from_utc({2019, 4, 6, 23, 59, 42.0});
  REQUIRE(r2.ok());
  CHECK(r2->s == doctest::Approx(2048 * 604800.0).epsilon(1e-15));
  CHECK(core::gps_minus_utc_seconds(core::days_from_civil(2016, 12, 31)) == 17);
  CHECK(core::gps_minus_utc_seconds(core::days_from_civil(2017, 1, 1)) == 18);
}

TEST_CASE("time: invalid calendar fields are rejected with the value") {
  auto m = core::from_utc({2020, 13, 1, 0, 0, 0.0});
  REQUIRE_FALSE(m.ok());
  CHECK(m.status().message().find("13") != std::string::npos);
  CHECK_FALSE(core::from_utc({2021, 2, 29, 0, 0, 0.0}).ok());
  CHECK(core::from_utc({2020, 2, 29, 0, 0, 0.0}).ok());
  CHECK_FALSE(core::from_utc({1979, 12, 31, 0, 0, 0.0}).ok());
  CHECK_FALSE(core::from_utc({2020, 1, 1, 24, 0, 0.0}).ok());
}

TEST_CASE("time: GpsSeconds arithmetic") {
  core::GpsSeconds a{100.0};
  core::GpsSeconds b = a + 0.0062;
  CHECK(b - a == doctest::Approx(0.0062));
  CHECK(a < b);
}
}  // namespace iso_tests_core_time_test
