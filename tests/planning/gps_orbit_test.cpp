#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>

#include "iso/planning/almanac.hpp"
#include "iso/planning/gps_orbit.hpp"
#include "iso/planning/rinex_nav.hpp"
#include "iso/planning/sp3.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_gps_orbit_test {

namespace pl = iso::planning;
namespace core = iso::core;

// Broadcast orbits (brdc1820.10n, 2010-07-01) against the IGS final orbit of the same day
// (igs15904.sp3, 96 epochs every 15 min). Both are ECEF positions at the SP3 epoch t (no light-time
// or Earth-rotation correction on either side). Tolerance: RMS 3 m, maximum 8 m per position. Why:
// the 2010 broadcast orbit error (signal-in-space range error ~1 m, 3D ~2 m RMS), plus the SP3
// referring to the satellite's centre of mass while the broadcast ephemeris refers to the antenna
// phase centre (up to ~2.6 m along the nadir direction for Block IIA), plus WGS 84 (G1150) vs
// IGS05 (cm). PRN 1 (SVN 49) was unhealthy all day; IGS gives it no clock, and the satellites
// without an SP3 clock are excluded.
TEST_CASE("gps orbit: broadcast ephemeris matches the IGS precise orbit to a few metres") {
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  auto sp3 = pl::read_sp3(ISO_REQUIRE_DATA("gnss_rtklib_testdata/igs15904.sp3"));
  REQUIRE_MESSAGE(nav.ok(), nav.status().to_string());
  REQUIRE_MESSAGE(sp3.ok(), sp3.status().to_string());
  CHECK(sp3->epochs.size() == 96);
  CHECK(sp3->epochs.front().s == 1590 * 604800.0 + 345600.0);
  double sum2 = 0, worst = 0;
  int n = 0;
  for (const auto& r : sp3->records) {
    if (std::isnan(r.clock_s) || r.satellite[0] != 'G') continue;
    const int prn = std::stoi(r.satellite.substr(1));
    const pl::GpsEphemeris* e = nav->select(prn, r.t);
    if (e == nullptr) continue;
    auto x = pl::ecef_from_ephemeris(*e, r.t);
    REQUIRE(x.ok());
    const double d = (*x - r.x_in_ecef).norm();
    sum2 += d * d;
    worst = std::max(worst, d);
    ++n;
  }
  const double rms = std::sqrt(sum2 / n);
  MESSAGE("broadcast vs SP3: " << n << " positions, 3D RMS " << rms << " m, max " << worst << " m");
  CHECK(n > 2700);
  CHECK(rms < 3.0);
  CHECK(worst < 8.0);
}

TEST_CASE("gps orbit: broadcast clock matches the IGS clock to a few nanoseconds") {
  // SP3 clocks (ionosphere-free, without the periodic relativistic term) vs the broadcast polynomial
  // af0 + af1 dt + af2 dt^2 = clock_offset + TGD - relativistic term; broadcast clock errors were
  // ~1-2 m (3-7 ns) in 2010: tolerance RMS 10 ns.
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  auto sp3 = pl::read_sp3(ISO_REQUIRE_DATA("gnss_rtklib_testdata/igs15904.sp3"));
  REQUIRE(nav.ok());
  REQUIRE(sp3.ok());
  double sum2 = 0;
  int n = 0;
  for (const auto& r : sp3->records) {
    if (std::isnan(r.clock_s)) continue;
    const pl::GpsEphemeris* e = nav->select(std::stoi(r.satellite.substr(1)), r.t);
    if (e == nullptr) continue;
    auto dt = pl::clock_offset(*e, r.t);
    REQUIRE(dt.ok());
    auto st = pl::kepler_position(pl::kepler_elements(*e), r.t - e->toe);
    REQUIRE(st.ok());
    const double rel = pl::kRelativisticF * e->e * e->sqrt_a * std::sin(st->eccentric_anomaly);
    const double poly = *dt + e->tgd_s - rel;
    sum2 += (poly - r.clock_s) * (poly - r.clock_s);
    ++n;
  }
  const double rms_ns = 1e9 * std::sqrt(sum2 / n);
  MESSAGE("broadcast vs SP3 clock: " << n << " values, RMS " << rms_ns << " ns");
  CHECK(n > 2700);
  CHECK(rms_ns < 10.0);
}

// The data folder holds no YUMA almanac of the week of a broadcast file (YUMA weeks 15, 38, 46, 47,
// 159 mod 1024 and 703, 1930; broadcast weeks 1316, 1590, 1712, 1823, 2190). The almanac path is
// therefore checked the way almanacs are made: the broadcast elements of 2010-07-01 12:00 are written
// as a YUMA record (mean motion including delta_n folded into sqrt(A), no harmonic terms), read back
// with parse_yuma and propagated with ecef_from_almanac over +-12 h against the IGS orbit. Tolerance:
// 3 km (a fresh almanac is good to ~1-2 km) (the neglected harmonic terms give
// ~0.1-1 km, the secular J2 drift of the perigee and mean anomaly a few km per day).
TEST_CASE("gps orbit: almanac positions agree with the precise orbit to a few km") {
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  auto sp3 = pl::read_sp3(ISO_REQUIRE_DATA("gnss_rtklib_testdata/igs15904.sp3"));
  REQUIRE(nav.ok());
  REQUIRE(sp3.ok());
  const core::GpsSeconds t_ref{1590 * 604800.0 + 345600.0 + 43200.0};
  std::string yuma;
  for (int prn = 2; prn <= 32; ++prn) {
    const pl::GpsEphemeris* e = nav->select(prn, t_ref);
    if (e == nullptr) continue;
    const double a0 = e->sqrt_a * e->sqrt_a;
    const double n = std::sqrt(pl::kGpsMu / (a0 * a0 * a0)) + e->delta_n;
    const double sqrt_a = std::sqrt(std::cbrt(pl::kGpsMu / (n * n)));
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "******** Week 566 almanac for PRN-%02d ********\n"
                  "ID:                         %02d\nHealth:                     000\n"
                  "Eccentricity:               %.10E\nTime of Applicability(s):  %.4f\n"
                  "Orbital Inclination(rad):   %.10f\nRate of Right Ascen(r/s):  %.10E\n"
                  "SQRT(A)  (m 1/2):           %.6f\nRight Ascen at Week(rad):  %.10E\n"
                  "Argument of Perigee(rad):   %.9f\nMean Anom(rad):             %.10E\n"
                  "Af0(s):                    %.10E\nAf1(s/s):                  %.10E\nweek:                       566\n\n",
                  prn, prn, e->e, e->toe_sow, e->i0, e->omega_dot, sqrt_a, e->omega0, e->omega, e->m0, e->af0, e->af1);
    yuma += buf;
  }
  auto alm = pl::parse_yuma(yuma, "from_brdc.alm");
  REQUIRE_MESSAGE(alm.ok(), alm.status().to_string());
  CHECK(alm->satellites.size() >= 28);
  double worst = 0, sum2 = 0;
  int n = 0;
  for (const auto& r : sp3->records) {
    if (std::isnan(r.clock_s)) continue;
    const pl::AlmanacEntry* a = alm->find(std::stoi(r.satellite.substr(1)));
    if (a == nullptr) continue;
    auto x = pl::ecef_from_almanac(*a, pl::resolve_gps_week(a->week, r.t), r.t);
    REQUIRE(x.ok());
    const double d = (*x - r.x_in_ecef).norm();
    worst = std::max(worst, d);
    sum2 += d * d;
    ++n;
  }
  MESSAGE("almanac vs SP3 over +-12 h: " << n << " positions, RMS " << std::sqrt(sum2 / n) / 1e3 << " km, max "
                                         << worst / 1e3 << " km");
  CHECK(n > 2500);
  CHECK(worst < 3000.0);
}

TEST_CASE("gps orbit: the reception-frame position solves the light-time equation") {
  auto nav = pl::read_rinex_nav(ISO_REQUIRE_DATA("gnss_rtklib_testdata/rinex/brdc1820.10n"));
  REQUIRE(nav.ok());
  const core::GpsSeconds t_r{1590 * 604800.0 + 345600.0 + 3600.0};
  const pl::GpsEphemeris* e = nav->select(5, t_r);
  REQUIRE(e != nullptr);
  const Eigen::Vector3d rx(-3976219.5082, 3382372.5671, 3652512.9849);  // GEONET 0759
  auto pos = [&](core::GpsSeconds t) { return pl::ecef_from_ephemeris(*e, t); };
  auto x = pl::ecef_at_reception(pos, t_r, rx);
  REQUIRE(x.ok());
  // Independent check: tau = |x - rx| / c and x = Rz(-omega_e tau) x_sat(t_r - tau).
  const double tau = (*x - rx).norm() / pl::kSpeedOfLight;
  CHECK(tau > 0.06);
  CHECK(tau < 0.095);
  auto xt = pos(t_r + (-tau));
  REQUIRE(xt.ok());
  const Eigen::Vector3d expect = Eigen::AngleAxisd(-pl::kOmegaEarthDot * tau, Eigen::Vector3d::UnitZ()) * *xt;
  CHECK((*x - expect).norm() < 1e-6);
  // the Earth-rotation term alone is omega_e tau |x_xy| (tens of metres)
  const double sagnac = pl::kOmegaEarthDot * tau * xt->head<2>().norm();
  CHECK(sagnac > 5.0);
  CHECK(std::abs((expect - *xt).norm() - sagnac) < 1e-3 * sagnac);
}

TEST_CASE("gps orbit: ephemeris outside its validity is an error") {
  pl::GpsEphemeris e;
  e.prn = 7;
  e.sqrt_a = 5153.6;
  e.toe = core::GpsSeconds{1000.0};
  auto x = pl::ecef_from_ephemeris(e, core::GpsSeconds{1000.0 + 5 * 3600.0});
  REQUIRE(!x.ok());
  CHECK(x.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(x.status().message() == "ephemeris of G7: t - toe = 18000 s beyond the allowed +-14400 s");
}

TEST_CASE("gps orbit: SP3 lines that do not parse are errors naming file, line, field and text") {
  const std::string good =
      "#cP2010  7  1  0  0  0.00000000      96 ORBIT IGS05 HLM  IGS\n"
      "%c G  cc GPS ccc cccc cccc cccc cccc ccccc ccccc ccccc ccccc\n"
      "*  2010  7  1  0  0  0.00000000\n"
      "PG02 -14889.160729  -5131.952946 -21416.801336    269.108429  7  6  8 110\n"
      "EOF\n";
  auto ok = pl::parse_sp3(good, "a.sp3");
  REQUIRE_MESSAGE(ok.ok(), ok.status().to_string());
  REQUIRE(ok->records.size() == 1);
  CHECK(ok->records[0].satellite == "G02");
  CHECK((ok->records[0].x_in_ecef - Eigen::Vector3d(-14889160.729, -5131952.946, -21416801.336)).norm() < 1e-6);
  CHECK(std::abs(ok->records[0].clock_s - 269.108429e-6) < 1e-15);
  CHECK(ok->epochs[0].s == 1590 * 604800.0 + 345600.0);
  std::string bad = good;
  bad.replace(bad.find("-5131.952946"), 12, "-5131.95x946");
  auto b = pl::parse_sp3(bad, "a.sp3");
  REQUIRE(!b.ok());
  CHECK(b.status().message() == "a.sp3:4: field 'y': not a number (value '-5131.95x946')");
  std::string tsys = good;
  tsys.replace(tsys.find("GPS ccc"), 3, "UTC");
  auto c = pl::parse_sp3(tsys, "a.sp3");
  REQUIRE(!c.ok());
  CHECK(c.status().message() == "a.sp3:2: field 'time system': only GPS time is supported (value 'UTC')");
}
}  // namespace iso_tests_planning_gps_orbit_test
