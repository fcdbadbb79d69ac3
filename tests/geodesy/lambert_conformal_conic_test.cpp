#include <doctest/doctest.h>

#include <GeographicLib/LambertConformalConic.hpp>
#include <cmath>
#include <limits>

#include "iso/core/units.hpp"
#include "iso/geodesy/lambert_conformal_conic.hpp"
#include "tests/geodesy/reference_data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_lambert_conformal_conic_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

namespace {
geo::LambertConformalConic make(const geo::Ellipsoid& ell, double lat1_deg, double lat2_deg, double k0 = 1.0) {
  geo::LambertConformalConicParams p;
  p.lat1 = core::deg_to_rad(lat1_deg);
  p.lat2 = core::deg_to_rad(lat2_deg);
  p.k0 = k0;
  auto r = geo::LambertConformalConic::create(ell, p);
  REQUIRE(r.ok());
  return *r;
}
}  // namespace

TEST_CASE("lambert conformal conic: PROJ gie lcc cases (GRS80 and sphere), forward and inverse") {
  struct Op {
    const char* text;
    double lat1, lat2, k0;
    bool sphere;
  };
  const Op ops[] = {{"+proj=lcc   +ellps=GRS80  +lat_1=0.5 +lat_2=2", 0.5, 2, 1, false},
                    {"+proj=lcc +ellps=GRS80 +lat_1=0.5 +lat_2=2 +k_0=1.0000382", 0.5, 2, 1.0000382, false},
                    {"+proj=lcc +ellps=GRS80 +lat_1=30 +lat_2=45", 30, 45, 1, false},
                    {"+proj=lcc +ellps=sphere +lat_1=30 +lat_2=40", 30, 40, 1, true},
                    {"+proj=lcc +ellps=sphere +lat_1=30 +lat_2=45", 30, 45, 1, true}};
  auto sphere = geo::Ellipsoid::create(6370997.0, 0.0);  // PROJ's "sphere"
  REQUIRE(sphere.ok());
  int checked = 0;
  for (const auto& op : ops) {
    const auto cases = ref::gie_cases("builtins.gie", [&](const std::string& s) { return s == op.text; });
    REQUIRE(cases.size() >= 2);
    const auto lcc = make(op.sphere ? *sphere : geo::kGrs80, op.lat1, op.lat2, op.k0);
    for (const auto& c : cases) {
      CAPTURE(op.text);
      CAPTURE(c.accept[0]);
      CAPTURE(c.accept[1]);
      if (std::abs(c.accept[1]) >= 89.0 && !c.inverse) continue;  // the pole: outside iso's default domain
      if (!c.inverse) {
        auto p = lcc.forward(core::deg_to_rad(c.accept[1]), core::deg_to_rad(c.accept[0]));
        REQUIRE(p.ok());
        CHECK(std::abs(p->easting - c.expect[0]) < c.tolerance_m);
        CHECK(std::abs(p->northing - c.expect[1]) < c.tolerance_m);
      } else {
        auto g = lcc.inverse(c.accept[0], c.accept[1]);
        REQUIRE(g.ok());
        CHECK(std::abs(core::rad_to_deg(g->lon) - c.expect[0]) < 1.5e-9);  // printed to 1e-9 deg
        CHECK(std::abs(core::rad_to_deg(g->lat) - c.expect[1]) < 1.5e-9);
      }
      ++checked;
    }
  }
  CHECK(checked >= 28);
}

TEST_CASE("lambert conformal conic: EPSG guidance note 7-2 Michigan 2SP example") {
  // Clarke 1866, lat1 44d11'N, lat2 45d42'N, origin 43d19'N 84d20'W, k0 1.0000382,
  // FE 2'000'000 US ft; 43d45'N 83d10'W -> E 2'308'335.75, N 160'210.48 US ft.
  const double us_ft = 1200.0 / 3937.0;
  auto clarke = geo::Ellipsoid::create(6378206.4, (6378206.4 - 6356583.8) / 6378206.4);
  REQUIRE(clarke.ok());
  geo::LambertConformalConicParams p;
  p.lat0 = core::deg_to_rad(43 + 19 / 60.0);
  p.lon0 = core::deg_to_rad(-(84 + 20 / 60.0));
  p.lat1 = core::deg_to_rad(44 + 11 / 60.0);
  p.lat2 = core::deg_to_rad(45 + 42 / 60.0);
  p.k0 = 1.0000382;
  p.false_easting = 609601.2192;
  auto lcc = geo::LambertConformalConic::create(*clarke, p);
  REQUIRE(lcc.ok());
  auto e = lcc->forward(core::deg_to_rad(43 + 45 / 60.0), core::deg_to_rad(-(83 + 10 / 60.0)));
  REQUIRE(e.ok());
  CHECK(std::abs(e->easting - 2308335.75 * us_ft) < 5e-3);
  CHECK(std::abs(e->northing - 160210.48 * us_ft) < 5e-3);
}

TEST_CASE("lambert conformal conic: Lambert-93 origin, GeographicLib agreement, convergence and scale") {
  const auto l93 = geo::LambertConformalConic::lambert93();
  auto o = l93.forward(core::deg_to_rad(46.5), core::deg_to_rad(3.0));
  REQUIRE(o.ok());
  CHECK(std::abs(o->easting - 700000.0) < 1e-9);
  CHECK(std::abs(o->northing - 6600000.0) < 1e-9);
  CHECK(o->convergence == 0.0);
  // Independent implementation: GeographicLib::LambertConformalConic (two standard parallels).
  const GeographicLib::LambertConformalConic glib(geo::kGrs80.a(), geo::kGrs80.f(), 44.0, 49.0, 1.0);
  double x0, y0, g0, k0;
  glib.Forward(3.0, 46.5, 3.0, x0, y0, g0, k0);
  double worst_xy = 0, worst_gamma = 0, worst_k = 0, worst_rt = 0;
  for (double lat = 41.0; lat <= 51.5; lat += 0.5) {
    for (double lon = -5.0; lon <= 10.0; lon += 0.75) {
      auto p = l93.forward(core::deg_to_rad(lat), core::deg_to_rad(lon));
      REQUIRE(p.ok());
      double x, y, gamma, k;
      glib.Forward(3.0, lat, lon, x, y, gamma, k);
      worst_xy = std::max({worst_xy, std::abs(p->easting - (700000.0 + x)), std::abs(p->northing - (6600000.0 + y - y0))});
      worst_gamma = std::max(worst_gamma, std::abs(core::rad_to_deg(p->convergence) - gamma));
      worst_k = std::max(worst_k, std::abs(p->scale - k));
      auto g = l93.inverse(p->easting, p->northing);
      REQUIRE(g.ok());
      worst_rt = std::max({worst_rt, std::abs(g->lat - core::deg_to_rad(lat)) * 6.4e6,
                           std::abs(g->lon - core::deg_to_rad(lon)) * 6.4e6 * std::cos(g->lat)});
      CHECK(std::abs(g->convergence - p->convergence) < 1e-14);
      CHECK(std::abs(g->scale - p->scale) < 1e-14);
    }
  }
  MESSAGE("Lambert-93 vs GeographicLib: " << worst_xy << " m; gamma " << worst_gamma << " deg; k " << worst_k
                                          << "; round trip " << worst_rt << " m");
  CHECK(worst_xy < 1e-6);
  CHECK(worst_gamma < 1e-12);
  CHECK(worst_k < 1e-13);
  CHECK(worst_rt < 5e-9);
  // The scale is exactly 1 on both standard parallels.
  CHECK(std::abs(l93.forward(core::deg_to_rad(44.0), 0.1)->scale - 1.0) < 1e-14);
  CHECK(std::abs(l93.forward(core::deg_to_rad(49.0), 0.1)->scale - 1.0) < 1e-14);
}

TEST_CASE("lambert conformal conic: domain, bad parameters and NaN give statuses naming the value") {
  const auto l93 = geo::LambertConformalConic::lambert93();
  auto bern = l93.forward(core::deg_to_rad(46.95), core::deg_to_rad(7.44));
  CHECK(bern.ok());  // inside the extended area of use
  auto madrid = l93.forward(core::deg_to_rad(36.0), core::deg_to_rad(-3.7));
  CHECK(madrid.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(madrid.status().message().find("latitude 36 deg") != std::string::npos);
  CHECK(madrid.status().message().find("Lambert-93") != std::string::npos);
  auto far = l93.inverse(7.0e6, 6.6e6);
  CHECK(far.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(far.status().message().find("7000000") != std::string::npos);
  CHECK_FALSE(l93.inverse(std::numeric_limits<double>::quiet_NaN(), 6.6e6).ok());
  geo::LambertConformalConicParams p;
  p.lat1 = core::deg_to_rad(30.0);
  p.lat2 = core::deg_to_rad(-30.0);
  CHECK(geo::LambertConformalConic::create(geo::kGrs80, p).status().code() == core::StatusCode::kInvalidArgument);
  p.lat2 = core::deg_to_rad(95.0);
  CHECK(geo::LambertConformalConic::create(geo::kGrs80, p).status().message().find("95 deg") != std::string::npos);
}
}  // namespace iso_tests_geodesy_lambert_conformal_conic_test
