#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/core/units.hpp"
#include "iso/planning/almanac.hpp"
#include "iso/planning/gps_orbit.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_almanac_test {

namespace pl = iso::planning;
namespace core = iso::core;

namespace {
const char* const kRecord =
    "******** Week 38 almanac for PRN-01 ********\n"
    "ID:                         01\n"
    "Health:                     000\n"
    "Eccentricity:               0.9250164032E-002\n"
    "Time of Applicability(s):  503808.0000\n"
    "Orbital Inclination(rad):   0.9785563052\n"
    "Rate of Right Ascen(r/s):  -0.7771752296E-008\n"
    "SQRT(A)  (m 1/2):           5153.594238\n"
    "Right Ascen at Week(rad):  -0.5806106047E+000\n"
    "Argument of Perigee(rad):   0.758720904\n"
    "Mean Anom(rad):             0.2779790776E+001\n"
    "Af0(s):                    -0.2508163452E-003\n"
    "Af1(s/s):                  -0.1091393642E-010\n"
    "week:                        38\n"
    "\n";

std::string replace_line(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}
}  // namespace

TEST_CASE("almanac: YUMA record fields are read exactly") {
  auto a = pl::parse_yuma(kRecord, "rec.alm");
  REQUIRE(a.ok());
  REQUIRE(a->satellites.size() == 1);
  const auto& s = a->satellites[0];
  CHECK(s.prn == 1);
  CHECK(s.health == 0);
  CHECK(s.e == 0.9250164032E-002);
  CHECK(s.toa_s == 503808.0);
  CHECK(s.i0_rad == 0.9785563052);
  CHECK(s.omega_dot_radps == -0.7771752296E-008);
  CHECK(s.sqrt_a == 5153.594238);
  CHECK(s.omega0_rad == -0.5806106047);
  CHECK(s.argp_rad == 0.758720904);
  CHECK(s.m0_rad == 0.2779790776E+001);
  CHECK(s.af0_s == -0.2508163452E-003);
  CHECK(s.af1 == -0.1091393642E-010);
  CHECK(s.week == 38);
  CHECK(s.line == 2);
  CHECK(a->find(1) == &a->satellites[0]);
  CHECK(a->find(2) == nullptr);
}

TEST_CASE("almanac: week numbers modulo 1024 resolve to the nearest full week") {
  // 2020-01-01 00:00 UTC is in GPS week 2086 (38 + 2 * 1024).
  auto t = core::from_utc({2020, 1, 1, 0, 0, 0.0});
  REQUIRE(t.ok());
  CHECK(pl::resolve_gps_week(38, *t) == 2086);
  CHECK(pl::resolve_gps_week(1023, *t) == 2047);  // 2047 is closer to 2086 than 3071
  CHECK(pl::resolve_gps_week(1930, *t) == 1930);  // already a full week
  auto t1999 = core::from_utc({1999, 6, 1, 0, 0, 0.0});
  REQUIRE(t1999.ok());
  CHECK(pl::resolve_gps_week(38, *t1999) == 1062);
}

TEST_CASE("almanac: every GPS YUMA file of MAAST parses with plausible orbits") {
  struct F {
    const char* name;
    std::size_t count;
    int week;
  };
  const F files[] = {{"almyuma_01jan2020.txt", 31, 38}, {"current.alm", 31, 15}, {"almyuma159.dat", 28, 159},
                     {"almyuma46.dat", 28, 46},          {"almyuma47.dat", 28, 47}, {"alm_gps_ed259.txt", 24, 1930},
                     {"almmops.txt", 24, 703}};
  for (const auto& f : files) {
    const std::string path = ISO_REQUIRE_DATA(std::string("gnss_almanacs_nav/maast/") + f.name);
    auto a = pl::read_yuma(path);
    INFO(f.name);
    REQUIRE_MESSAGE(a.ok(), a.status().to_string());
    CHECK(a->satellites.size() == f.count);
    for (const auto& s : a->satellites) {
      CHECK(s.week == f.week);
      // GPS: semi-major axis 26560 km +- 1 %, inclination 55 +- 2 deg (a few old satellites at 53)
      CHECK(std::abs(s.sqrt_a * s.sqrt_a - 26.56e6) < 0.01 * 26.56e6);
      CHECK(std::abs(s.i0_rad * 180 / core::kPi<double> - 55.0) < 3.5);
      // radius of the orbit at t_oa: a (1 - e cos E) within [a (1 - e), a (1 + e)]
      auto x = pl::ecef_from_almanac(s, s.week, core::GpsSeconds{s.week * core::kSecondsPerWeek + s.toa_s});
      REQUIRE(x.ok());
      const double a_m = s.sqrt_a * s.sqrt_a;
      CHECK(x->norm() >= a_m * (1 - s.e) - 1e-3);
      CHECK(x->norm() <= a_m * (1 + s.e) + 1e-3);
    }
  }
}

TEST_CASE("almanac: a line that does not parse is an error naming file, line, field and text") {
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "0.9785563052", "0.97x5563052"), "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().code() == core::StatusCode::kParseError);
    CHECK(a.status().message() == "bad.alm:6: field 'Orbital Inclination': not a number (value '0.97x5563052')");
  }
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "Health:                     000", "Health 000"), "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() == "bad.alm:3: not a YUMA 'label: value' line (value 'Health 000')");
  }
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "Mean Anom(rad)", "Mean Motion(rad)"), "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() ==
          "bad.alm:11: field 'Mean Motion(rad)': unknown YUMA field (value '0.2779790776E+001')");
  }
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "Eccentricity:               0.9250164032E-002",
                                         "Eccentricity:               1.5"),
                            "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() == "bad.alm:4: field 'Eccentricity': eccentricity must be in [0, 1) (value '1.5')");
  }
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "Af1(s/s):                  -0.1091393642E-010\n", ""), "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() == "bad.alm:2: field 'Af1': missing in the almanac record starting here (value '')");
  }
  {
    auto a = pl::parse_yuma(replace_line(kRecord, "week:", "Af0(s): 1\nweek:"), "bad.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() ==
          "bad.alm:14: field 'Af0': given twice in one record (first on line 12; records are separated by '*' "
          "header lines) (value '1')");
  }
  {
    auto a = pl::parse_yuma("\n\n", "empty.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().message() == "empty.alm: no almanac record found");
  }
  {
    auto a = pl::read_yuma("/nonexistent/x.alm");
    REQUIRE(!a.ok());
    CHECK(a.status().code() == core::StatusCode::kIoError);
    CHECK(a.status().message() == "/nonexistent/x.alm: cannot open YUMA almanac for reading (no such file)");
  }
}
}  // namespace iso_tests_planning_almanac_test
