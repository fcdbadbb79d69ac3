#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/planning/rinex_nav.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_rinex_nav_test {

namespace pl = iso::planning;
namespace core = iso::core;

namespace {
// First record of IGS brdc1820.10n (PRN 1, 2010-07-01 00:00 GPS time), RINEX 2 layout.
const char* const kHeader2 =
    "     2              NAVIGATION DATA                         RINEX VERSION / TYPE\n"
    "                                                            END OF HEADER\n";
const char* const kRecord2 =
    " 1 10  7  1  0  0  0.0-0.136290676892D-03-0.397903932026D-11 0.000000000000D+00\n"
    "    0.630000000000D+02-0.897500000000D+02 0.468055210664D-08-0.307674634178D+01\n"
    "   -0.476092100143D-05 0.483528291807D-02 0.545941293240D-05 0.515480139732D+04\n"
    "    0.345600000000D+06 0.558793544769D-08 0.292603518708D+01-0.931322574615D-07\n"
    "    0.965451250348D+00 0.278437500000D+03 0.884778937154D+00-0.813998192006D-08\n"
    "   -0.171792870148D-09 0.100000000000D+01 0.159000000000D+04 0.000000000000D+00\n"
    "    0.200000000000D+01 0.630000000000D+02-0.190921127796D-07 0.630000000000D+02\n"
    "    0.341670000000D+06 0.000000000000D+00 0.000000000000D+00 0.000000000000D+00\n";
// The same record in RINEX 3.04 layout (mixed file), after a GLONASS record that must be skipped.
const char* const kText3 =
    "     3.04           N: GNSS NAV DATA    M: MIXED            RINEX VERSION / TYPE\n"
    "                                                            END OF HEADER\n"
    "R01 2010 07 01 00 15 00 1.234567890123E-05 0.000000000000E+00 0.000000000000E+00\n"
    "     1.000000000000E+04 1.000000000000E+00 0.000000000000E+00 0.000000000000E+00\n"
    "     1.000000000000E+04 1.000000000000E+00 0.000000000000E+00 1.000000000000E+00\n"
    "     1.000000000000E+04 1.000000000000E+00 0.000000000000E+00 0.000000000000E+00\n"
    "G01 2010 07 01 00 00 00-0.136290676892D-03-0.397903932026D-11 0.000000000000D+00\n"
    "     0.630000000000D+02-0.897500000000D+02 0.468055210664D-08-0.307674634178D+01\n"
    "    -0.476092100143D-05 0.483528291807D-02 0.545941293240D-05 0.515480139732D+04\n"
    "     0.345600000000D+06 0.558793544769D-08 0.292603518708D+01-0.931322574615D-07\n"
    "     0.965451250348D+00 0.278437500000D+03 0.884778937154D+00-0.813998192006D-08\n"
    "    -0.171792870148D-09 0.100000000000D+01 0.159000000000D+04 0.000000000000D+00\n"
    "     0.200000000000D+01 0.630000000000D+02-0.190921127796D-07 0.630000000000D+02\n"
    "     0.341670000000D+06\n";

void check_first_record(const pl::GpsEphemeris& e) {
  CHECK(e.prn == 1);
  // 2010-07-01 00:00 GPS time = week 1590, Thursday 00:00 = 4 * 86400 s of week.
  CHECK(e.toc.s == 1590 * 604800.0 + 345600.0);
  CHECK(e.af0 == -0.136290676892e-03);
  CHECK(e.af1 == -0.397903932026e-11);
  CHECK(e.iode == 63);
  CHECK(e.crs == -0.8975e+02);
  CHECK(e.delta_n == 0.468055210664e-08);
  CHECK(e.m0 == -0.307674634178e+01);
  CHECK(e.e == 0.483528291807e-02);
  CHECK(e.sqrt_a == 0.515480139732e+04);
  CHECK(e.toe_sow == 345600.0);
  CHECK(e.omega0 == 0.292603518708e+01);
  CHECK(e.i0 == 0.965451250348);
  CHECK(e.omega == 0.884778937154);
  CHECK(e.omega_dot == -0.813998192006e-08);
  CHECK(e.idot == -0.171792870148e-09);
  CHECK(e.week == 1590);
  CHECK(e.health == 63);
  CHECK(e.tgd_s == -0.190921127796e-07);
  CHECK(e.transmission_time_sow == 341670.0);
  CHECK(e.toe.s == e.toc.s);
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}
}  // namespace

TEST_CASE("rinex nav: version 2 record fields are read exactly") {
  auto nav = pl::parse_rinex_nav(std::string(kHeader2) + kRecord2, "one.10n");
  REQUIRE_MESSAGE(nav.ok(), nav.status().to_string());
  CHECK(nav->version == 2.0);
  REQUIRE(nav->ephemerides.size() == 1);
  check_first_record(nav->ephemerides[0]);
  CHECK(nav->ephemerides[0].line == 3);
  // unhealthy (63): not selected
  CHECK(nav->select(1, nav->ephemerides[0].toe) == nullptr);
}

TEST_CASE("rinex nav: version 3 mixed file gives the same GPS record and skips other systems") {
  auto nav = pl::parse_rinex_nav(kText3, "mixed.rnx");
  REQUIRE_MESSAGE(nav.ok(), nav.status().to_string());
  CHECK(nav->version == 3.04);
  REQUIRE(nav->ephemerides.size() == 1);
  check_first_record(nav->ephemerides[0]);
  CHECK(nav->ephemerides[0].line == 7);
}

TEST_CASE("rinex nav: all GPS navigation files of the data folder parse") {
  struct F {
    const char* path;
    std::size_t records;
    int week;
  };
  // record counts: lines matching the RINEX 2 epoch pattern, counted independently with grep
  const F files[] = {{"gnss_rtklib_testdata/rinex/brdc1820.10n", 421, 1590},
                     {"gnss_rtklib_testdata/rinex/brdc1830.10n", 422, 1590},
                     {"gnss_rtklib_testdata/rinex/07590920.05n", 162, 1316},
                     {"gnss_rtklib_testdata/rinex/30400920.05n", 164, 1316},
                     {"gnss_rtklib_testdata/tle/brdc3050.12n", 423, 1712},
                     {"gnss_almanacs_nav/gps-sdr-sim/brdc0010.22n", 422, 2190},
                     {"gnss_almanacs_nav/gps-sdr-sim/brdc3540.14n", 422, 1823},
                     {"gnss_almanacs_nav/gps-sdr-sim/rtk_base_simulated_signal.nav", 13, 1823}};
  for (const auto& f : files) {
    INFO(f.path);
    auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA(f.path));
    REQUIRE_MESSAGE(nav.ok(), nav.status().to_string());
    CHECK(nav->ephemerides.size() == f.records);
    CHECK(static_cast<int>(nav->ephemerides.front().week) == f.week);
    for (const auto& e : nav->ephemerides) {
      CHECK(std::abs(e.sqrt_a * e.sqrt_a - 26.56e6) < 0.01 * 26.56e6);
      CHECK(std::abs(e.toe - e.toc) <= 7200.0);  // toe and toc agree within the 2 h upload cycle
    }
  }
}

TEST_CASE("rinex nav: a field that does not parse is an error naming file, line, field and text") {
  const std::string good = std::string(kHeader2) + kRecord2;
  {
    auto nav = pl::parse_rinex_nav(with(good, "0.515480139732D+04", "0.5154X0139732D+04"), "bad.10n");
    REQUIRE(!nav.ok());
    CHECK(nav.status().code() == core::StatusCode::kParseError);
    CHECK(nav.status().message() == "bad.10n:5: field 'sqrt_a': not a number (value '0.5154X0139732D+04')");
  }
  {
    auto nav = pl::parse_rinex_nav(with(good, " 1 10  7  1  0  0  0.0", " 1 10 13  1  0  0  0.0"), "bad.10n");
    REQUIRE(!nav.ok());
    CHECK(nav.status().message() == "bad.10n:3: field 'epoch (Toc)': date/time out of range (value '1 10 13  1  0  0  0.0')");
  }
  {
    auto nav = pl::parse_rinex_nav(with(good, "0.483528291807D-02", "0.148352829180D+01"), "bad.10n");
    REQUIRE(!nav.ok());
    CHECK(nav.status().message() == "bad.10n:5: field 'e': eccentricity must be in [0, 1) (value '1.4835282918')");
  }
  {
    const std::string truncated = good.substr(0, good.find("    0.341670000000D+06"));
    auto nav = pl::parse_rinex_nav(truncated, "short.10n");
    REQUIRE(!nav.ok());
    CHECK(nav.status().message() == "short.10n:3: truncated navigation record (6 of 7 broadcast orbit lines)");
  }
  {
    auto nav = pl::parse_rinex_nav(with(good, "     2              NAVIGATION DATA ", "     2              OBSERVATION DATA"),
                                   "obs.10o");
    REQUIRE(!nav.ok());
    CHECK(nav.status().message() ==
          "obs.10o:1: field 'file type': not a navigation file (type 'N' expected in column 21) (value 'OBSERVATION DATA')");
  }
  {
    auto nav = pl::parse_rinex_nav(std::string(kRecord2), "nohdr.10n");
    REQUIRE(!nav.ok());
    CHECK(nav.status().message() == "nohdr.10n: no 'RINEX VERSION / TYPE' header line");
  }
}
}  // namespace iso_tests_planning_rinex_nav_test
