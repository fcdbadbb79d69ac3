#include <doctest/doctest.h>

#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/TransverseMercatorExact.hpp>
#include <cmath>
#include <limits>

#include "iso/core/units.hpp"
#include "iso/geodesy/transverse_mercator.hpp"
#include "iso/geodesy/utm.hpp"
#include "tests/geodesy/reference_data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_transverse_mercator_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

namespace {
geo::TransverseMercator tm_grs80() {
  return *geo::TransverseMercator::create(geo::kGrs80, geo::TransverseMercatorParams{});
}
}  // namespace

TEST_CASE("transverse mercator: PROJ gie tmerc cases on GRS80, forward and inverse") {
  const auto cases = ref::gie_cases("builtins.gie", [](const std::string& op) {
    return op == "+proj=tmerc   +ellps=GRS80" || op == "+proj=tmerc +ellps=GRS80 +algo=poder_engsager";
  });
  REQUIRE(cases.size() >= 18);
  const auto tm = tm_grs80();
  for (const auto& c : cases) {
    CAPTURE(c.operation);
    CAPTURE(c.accept[0]);
    CAPTURE(c.accept[1]);
    const double tol = c.tolerance_m > 0 ? c.tolerance_m : 1e-4;
    if (!c.inverse) {
      auto p = tm.forward(core::deg_to_rad(c.accept[1]), core::deg_to_rad(c.accept[0]));
      REQUIRE(p.ok());
      CHECK(std::abs(p->easting - c.expect[0]) < tol);
      CHECK(std::abs(p->northing - c.expect[1]) < tol);
    } else {
      auto g = tm.inverse(c.accept[0], c.accept[1]);
      REQUIRE(g.ok());
      // gie compares geographic results as distances on the ground: tolerance [m] / 111 km per deg.
      const double tol_deg = std::max(tol, 1e-4) / 111e3;
      CHECK(std::abs(core::rad_to_deg(g->lon) - c.expect[0]) < tol_deg);
      CHECK(std::abs(core::rad_to_deg(g->lat) - c.expect[1]) < tol_deg);
    }
  }
}

TEST_CASE("transverse mercator: UTM 32N matches PROJ and GeographicLib (reference section D)") {
  const auto lines = ref::reference_section('D');
  REQUIRE(lines.size() == 8);
  auto utm = geo::Utm::create(32, true);
  REQUIRE(utm.ok());
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 2);
    REQUIRE(l.out.size() == 2);
    REQUIRE(l.alt.size() == 2);
    auto p = utm->forward(core::deg_to_rad(l.in[0]), core::deg_to_rad(l.in[1]));
    REQUIRE(p.ok());
    CHECK(std::abs(p->easting - l.out[0]) < 6e-5);  // printed to 0.1 mm
    CHECK(std::abs(p->northing - l.out[1]) < 6e-5);
    CHECK(std::abs(p->easting - l.alt[0]) < 6e-5);
    auto g = utm->inverse(l.out[0], l.out[1]);
    REQUIRE(g.ok());
    CHECK(std::abs(core::rad_to_deg(g->lat) - l.in[0]) < 1e-9);
    CHECK(std::abs(core::rad_to_deg(g->lon) - l.in[1]) < 1e-9);
  }
}

TEST_CASE("transverse mercator: PROJ gie utm cases (zones 30 and 32 on GRS80)") {
  const auto z30 = ref::gie_cases("builtins.gie", [](const std::string& op) { return op == "+proj=utm   +ellps=GRS80 +zone=30"; });
  REQUIRE(z30.size() == 8);
  // utm with explicit zone 30 and points 5 deg west of its central meridian (lon 2 and -2 at
  // lat +-1): inside iso's 6-deg domain.
  auto utm30 = geo::Utm::create(30, true, geo::kGrs80);
  REQUIRE(utm30.ok());
  for (const auto& c : z30) {
    if (!c.inverse) {
      const double lat = core::deg_to_rad(c.accept[1]), lon = core::deg_to_rad(c.accept[0]);
      // gie's accept 2 1 is 5 deg east... lon 2 is 5 deg from -3; both sides are inside 6 deg.
      auto p = utm30->projection().forward(lat, lon);  // raw TM: the gie points include lat -1 (north zone, ok)
      REQUIRE(p.ok());
      CHECK(std::abs(p->easting - c.expect[0]) < c.tolerance_m);
      CHECK(std::abs(p->northing - c.expect[1]) < c.tolerance_m);
    } else {
      auto g = utm30->projection().inverse(c.accept[0], c.accept[1]);
      REQUIRE(g.ok());
      CHECK(std::abs(core::rad_to_deg(g->lon) - c.expect[0]) < 1e-9);
      CHECK(std::abs(core::rad_to_deg(g->lat) - c.expect[1]) < 1e-9);
    }
  }
  const auto z32 = ref::gie_cases("builtins.gie", [](const std::string& op) { return op == "+proj=utm +zone=32"; });
  REQUIRE(z32.size() == 1);
  auto utm32 = geo::Utm::create(32, true, geo::kGrs80);  // PROJ's default ellipsoid is GRS80
  auto p = utm32->forward(core::deg_to_rad(z32[0].accept[1]), core::deg_to_rad(z32[0].accept[0]));
  REQUIRE(p.ok());
  CHECK(std::abs(p->easting - z32[0].expect[0]) < 1e-6);
  CHECK(std::abs(p->northing - z32[0].expect[1]) < 1e-6);
}

TEST_CASE("transverse mercator: convergence, scale and coordinates against GeographicLib over the domain") {
  // GeographicLib's exact transverse Mercator (elliptic functions) is the truth for accuracy; its
  // series implementation for gamma and k.
  const GeographicLib::TransverseMercatorExact exact(geo::kWgs84.a(), geo::kWgs84.f(), 0.9996);
  const GeographicLib::TransverseMercator series(geo::kWgs84.a(), geo::kWgs84.f(), 0.9996);
  auto utm = geo::Utm::create(31, true);
  const double lon0 = -183.0 + 6 * 31;
  double worst_xy = 0, worst_gamma = 0, worst_k = 0, worst_rt = 0;
  for (double lat = -10.0; lat <= 84.0; lat += 2.0) {
    for (double dlon = -6.0; dlon <= 6.0; dlon += 0.75) {
      auto p = utm->forward(core::deg_to_rad(lat), core::deg_to_rad(lon0 + dlon));
      REQUIRE(p.ok());
      double x, y, gamma, k;
      exact.Forward(lon0, lat, lon0 + dlon, x, y, gamma, k);
      worst_xy = std::max({worst_xy, std::abs(p->easting - 500000.0 - x), std::abs(p->northing - y)});
      series.Forward(lon0, lat, lon0 + dlon, x, y, gamma, k);
      worst_gamma = std::max(worst_gamma, std::abs(core::rad_to_deg(p->convergence) - gamma));
      worst_k = std::max(worst_k, std::abs(p->scale - k));
      auto g = utm->inverse(p->easting, p->northing);
      INFO(g.status().to_string());
      REQUIRE(g.ok());
      worst_rt = std::max({worst_rt, std::abs(g->lat - core::deg_to_rad(lat)) * 6.4e6,
                           std::abs(g->lon - core::deg_to_rad(lon0 + dlon)) * 6.4e6 * std::cos(g->lat)});
      CHECK(g->convergence == doctest::Approx(p->convergence).epsilon(1e-12).scale(1.0));
      CHECK(g->scale == doctest::Approx(p->scale).epsilon(1e-14));
    }
  }
  MESSAGE("UTM vs exact TM: " << worst_xy << " m; gamma " << worst_gamma << " deg; k " << worst_k
                              << "; round trip " << worst_rt << " m");
  CHECK(worst_xy < 1e-8);
  CHECK(worst_gamma < 1e-12);
  CHECK(worst_k < 1e-14);
  CHECK(worst_rt < 1e-8);  // the alpha and beta series are separate 6th-order truncations (Karney: a few nm)
}

TEST_CASE("transverse mercator: the 50 deg generic domain keeps millimetre accuracy") {
  const GeographicLib::TransverseMercatorExact exact(geo::kWgs84.a(), geo::kWgs84.f(), 1.0);
  auto tm = geo::TransverseMercator::create(geo::kWgs84, geo::TransverseMercatorParams{});
  double worst = 0;
  for (double lat = -80.0; lat <= 80.0; lat += 5.0) {
    for (double dlon = -50.0; dlon <= 50.0; dlon += 5.0) {
      auto p = tm->forward(core::deg_to_rad(lat), core::deg_to_rad(dlon));
      REQUIRE(p.ok());
      double x, y, gamma, k;
      exact.Forward(0.0, lat, dlon, x, y, gamma, k);
      worst = std::max({worst, std::abs(p->easting - x), std::abs(p->northing - y)});
    }
  }
  MESSAGE("6th-order Krueger series vs exact TM within 50 deg: " << worst << " m");
  CHECK(worst < 1e-3);
  auto out = tm->forward(0.1, core::deg_to_rad(51.0));
  CHECK(out.status().code() == core::StatusCode::kOutOfDomain);
}

TEST_CASE("transverse mercator: UTM domain and bad input give statuses naming the value") {
  auto utm = geo::Utm::create(32, true);
  REQUIRE(utm.ok());
  auto far = utm->forward(core::deg_to_rad(47.0), core::deg_to_rad(20.0));
  CHECK(far.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(far.status().message().find("20 deg") != std::string::npos);
  CHECK(far.status().message().find("UTM zone 32N") != std::string::npos);
  auto polar = utm->forward(core::deg_to_rad(86.0), core::deg_to_rad(9.0));
  CHECK(polar.status().message().find("86 deg") != std::string::npos);
  auto south = utm->forward(core::deg_to_rad(-30.0), core::deg_to_rad(9.0));
  CHECK_FALSE(south.ok());
  auto nan = utm->forward(std::numeric_limits<double>::quiet_NaN(), 0.15);
  CHECK(nan.status().message().find("nan") != std::string::npos);
  auto inv = utm->inverse(5.0e6, 5.0e6);  // far east of the zone
  CHECK(inv.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(inv.status().message().find("5000000") != std::string::npos);
  CHECK_FALSE(geo::Utm::create(61, true).ok());
  CHECK(geo::Utm::create(0, false).status().message().find("zone 0") != std::string::npos);
  auto s33 = geo::Utm::create(33, false);
  REQUIRE(s33.ok());
  auto p = s33->forward(core::deg_to_rad(-33.9), core::deg_to_rad(18.4));  // Cape Town, zone 34S really
  CHECK(p.ok());
}
}  // namespace iso_tests_geodesy_transverse_mercator_test
