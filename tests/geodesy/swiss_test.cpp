#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "iso/core/units.hpp"
#include "iso/geodesy/helmert.hpp"
#include "iso/geodesy/lv95.hpp"
#include "iso/geodesy/swiss_oblique_mercator.hpp"
#include "tests/geodesy/reference_data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_swiss_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

TEST_CASE("swiss oblique mercator: PROJ gie somerc cases (GRS80 and sphere), forward and inverse") {
  const auto grs = ref::gie_cases("builtins.gie", [](const std::string& op) { return op == "+proj=somerc   +ellps=GRS80"; });
  const auto sph = ref::gie_cases("builtins.gie", [](const std::string& op) { return op == "+proj=somerc   +R=6400000"; });
  REQUIRE(grs.size() == 8);
  REQUIRE(sph.size() == 8);
  auto sphere = geo::Ellipsoid::create(6400000.0, 0.0);
  REQUIRE(sphere.ok());
  for (const auto* cases : {&grs, &sph}) {
    const geo::Ellipsoid ell = cases == &grs ? geo::kGrs80 : *sphere;
    auto pr = geo::SwissObliqueMercator::create(ell, geo::SwissObliqueMercatorParams{});
    REQUIRE(pr.ok());
    for (const auto& c : *cases) {
      CAPTURE(c.operation);
      if (!c.inverse) {
        auto p = pr->forward(core::deg_to_rad(c.accept[1]), core::deg_to_rad(c.accept[0]));
        REQUIRE(p.ok());
        CHECK(std::abs(p->easting - c.expect[0]) < c.tolerance_m);
        CHECK(std::abs(p->northing - c.expect[1]) < c.tolerance_m);
      } else {
        auto g = pr->inverse(c.accept[0], c.accept[1]);
        REQUIRE(g.ok());
        CHECK(std::abs(core::rad_to_deg(g->lon) - c.expect[0]) < 1e-9);  // printed to 1e-9 deg
        CHECK(std::abs(core::rad_to_deg(g->lat) - c.expect[1]) < 1e-9);
      }
    }
  }
}

TEST_CASE("lv95: WGS84 -> LV95 matches PROJ 9.1.1 to 1 mm (reference section A)") {
  const auto lines = ref::reference_section('A');
  REQUIRE(lines.size() == 8);
  const geo::Lv95 lv95;
  double worst = 0;
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 3);
    REQUIRE(l.out.size() == 3);
    auto p = lv95.forward(geo::geodetic_from_deg(l.in[0], l.in[1], l.in[2]));
    REQUIRE(p.ok());
    worst = std::max({worst, std::abs(p->easting - l.out[0]), std::abs(p->northing - l.out[1])});
    CHECK(std::abs(p->easting - l.out[0]) < 1e-3);
    CHECK(std::abs(p->northing - l.out[1]) < 1e-3);
    // The Bessel ellipsoidal height is about 49 m below the WGS 84 one in Switzerland.
    CHECK(l.in[2] - p->h_bessel == doctest::Approx(49.5).epsilon(0.1));
  }
  MESSAGE("LV95 forward vs PROJ: worst " << worst << " m");
}

TEST_CASE("lv95: LV95 -> WGS84 matches PROJ 9.1.1 to 1e-9 deg (reference section B)") {
  const auto lines = ref::reference_section('B');
  REQUIRE(lines.size() == 5);
  const geo::Lv95 lv95;
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 2);
    REQUIRE(l.out.size() == 3);
    // PROJ treats the given height (0) as the CH1903+ height in its 3D datum shift.
    auto g = lv95.inverse(l.in[0], l.in[1], 0.0);
    REQUIRE(g.ok());
    CHECK(std::abs(core::rad_to_deg(g->lat) - l.out[0]) < 1e-9);
    CHECK(std::abs(core::rad_to_deg(g->lon) - l.out[1]) < 1e-9);
  }
}

TEST_CASE("lv95: PROJ 4D-API somerc+towgs84 case and the swisstopo example") {
  const auto cases = ref::gie_cases("4D-API_cs2cs-style.gie", [](const std::string& op) {
    return op.find("somerc") != std::string::npos && op.find("674.374") != std::string::npos;
  });
  REQUIRE(cases.size() >= 1);
  const geo::Lv95 lv95;
  for (const auto& c : cases) {
    auto p = lv95.forward(geo::geodetic_from_deg(c.accept[1], c.accept[0], 0.0));
    REQUIRE(p.ok());
    CHECK(std::abs(p->easting - c.expect[0]) < c.tolerance_m);
    CHECK(std::abs(p->northing - c.expect[1]) < c.tolerance_m);
  }
  // swisstopo: 46 02' 38.87" N, 8 43' 49.79" E, 650.60 m -> 2'700'000 / 1'100'000 (their approximate
  // formulas: 0.24 / 0.03 m off). The 3-parameter datum shift is good to about 1 m.
  auto p = lv95.forward(geo::geodetic_from_deg(46 + 2 / 60.0 + 38.87 / 3600, 8 + 43 / 60.0 + 49.79 / 3600, 650.60));
  REQUIRE(p.ok());
  CHECK(std::abs(p->easting - 2700000.0) < 1.0);
  CHECK(std::abs(p->northing - 1100000.0) < 1.0);
}

TEST_CASE("lv95: round trips to 1e-8 m and the projection origin") {
  const geo::Lv95 lv95;
  for (double lat = 45.9; lat <= 47.8; lat += 0.3) {
    for (double lon = 6.0; lon <= 10.5; lon += 0.5) {
      for (double h : {0.0, 450.0, 4000.0}) {
        const auto w = geo::geodetic_from_deg(lat, lon, h);
        auto p = lv95.forward(w);
        REQUIRE(p.ok());
        auto back = lv95.inverse(p->easting, p->northing, p->h_bessel);
        REQUIRE(back.ok());
        CHECK(std::abs(back->lat - w.lat) * 6.4e6 < 1e-8);
        CHECK(std::abs(back->lon - w.lon) * 6.4e6 < 1e-8);
        CHECK(std::abs(back->h - h) < 1e-8);
        auto bp = lv95.projection().inverse(p->easting, p->northing);
        REQUIRE(bp.ok());
        auto again = lv95.projection().forward(bp->lat, bp->lon);
        REQUIRE(again.ok());
        // Projection alone: a few angular ulps times R (1 ulp of an angle ~ 1e-9 m on the ground).
        CHECK(std::abs(again->easting - p->easting) < 5e-9);
        CHECK(std::abs(again->northing - p->northing) < 5e-9);
      }
    }
  }
  // On Bessel, the origin maps to (2'600'000, 1'200'000) with k = 1 and gamma = 0.
  const auto o = geo::Lv95::params();
  auto p0 = lv95.projection().forward(o.lat0, o.lon0);
  REQUIRE(p0.ok());
  CHECK(std::abs(p0->easting - 2600000.0) < 1e-9);
  CHECK(std::abs(p0->northing - 1200000.0) < 1e-9);
  CHECK(std::abs(p0->scale - 1.0) < 1e-15);
  CHECK(std::abs(p0->convergence) < 1e-15);
}

TEST_CASE("swiss oblique mercator: convergence and scale against finite differences of the projection") {
  // Independent of the closed forms: grid north from the image of a short meridian step, the scale
  // from its length over the meridian arc M dlat.
  const geo::Lv95 lv95;
  const auto& pr = lv95.projection();
  for (double lat_deg : {45.9, 46.95, 47.7}) {
    for (double lon_deg : {6.0, 7.44, 10.4}) {
      const double lat = core::deg_to_rad(lat_deg), lon = core::deg_to_rad(lon_deg), d = 1e-7;
      auto p = pr.forward(lat, lon);
      auto pn = pr.forward(lat + d, lon), ps = pr.forward(lat - d, lon);
      auto pe = pr.forward(lat, lon + d), pw = pr.forward(lat, lon - d);
      REQUIRE((p.ok() && pn.ok() && ps.ok() && pe.ok() && pw.ok()));
      const double de = pn->easting - ps->easting, dn = pn->northing - ps->northing;
      const double gamma = std::atan2(-de, dn);  // grid azimuth of true north = -gamma
      CHECK(gamma == doctest::Approx(p->convergence).epsilon(0).scale(0).epsilon(1e-8 / std::max(1e-6, std::abs(p->convergence))));
      CHECK(std::abs(gamma - p->convergence) < 1e-8);
      const double k_meridian = std::hypot(de, dn) / (2 * d * geo::kBessel1841.meridian_radius(lat));
      const double k_parallel = std::hypot(pe->easting - pw->easting, pe->northing - pw->northing) /
                                (2 * d * geo::kBessel1841.prime_vertical_radius(lat) * std::cos(lat));
      CHECK(std::abs(k_meridian - p->scale) < 5e-9);  // finite-difference noise ~1e-9
      CHECK(std::abs(k_parallel - p->scale) < 5e-9);  // conformal
      auto g = pr.inverse(p->easting, p->northing);
      REQUIRE(g.ok());
      CHECK(std::abs(g->convergence - p->convergence) < 1e-14);
      CHECK(std::abs(g->scale - p->scale) < 1e-14);
    }
  }
  // Relative to WGS 84 north the convergence differs by the datum rotation (a few 1e-6 rad).
  auto w = lv95.forward(geo::geodetic_from_deg(47.4, 9.5, 500.0));
  REQUIRE(w.ok());
  CHECK(w->convergence > 0);  // east of Bern: grid north is east of true north
}

TEST_CASE("lv95: points far from Switzerland, NaN and bad heights give statuses naming the value") {
  const geo::Lv95 lv95;
  auto paris = lv95.forward(geo::geodetic_from_deg(47.0, 2.35, 35.0));  // Bourges latitude, Paris longitude
  CHECK(paris.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(paris.status().message().find("longitude 2.35 deg") != std::string::npos);
  CHECK(paris.status().message().find("LV95 domain [4.9, 11.5]") != std::string::npos);
  auto north = lv95.forward(geo::geodetic_from_deg(52.0, 8.0, 0.0));
  CHECK(north.status().message().find("latitude 52 deg") != std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(lv95.forward(geo::Geodetic<double>{nan, 0.13, 0.0}).status().code() == core::StatusCode::kOutOfDomain);
  auto far = lv95.inverse(3600000.0, 1200000.0, 0.0);  // 1000 km east of Bern
  CHECK(far.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(far.status().message().find("3600000") != std::string::npos);
  CHECK_FALSE(lv95.inverse(2600000.0, nan, 0.0).ok());
  CHECK(lv95.inverse(2600000.0, 1200000.0, nan).status().message().find("height") != std::string::npos);
}

TEST_CASE("helmert: PROJ gie 7-parameter cases, both conventions, and exact inverse") {
  // Lotti Jivall ITRF2008 -> ETRS89, coordinate frame, 1 um: parameters and point read from the file.
  const auto jivall = ref::gie_cases("more_builtins.gie", [](const std::string& op) {
    return op.find("proj=helmert convention=coordinate_frame") == 0 && op.find("x=0.67678") != std::string::npos;
  });
  REQUIRE(jivall.size() == 1);
  auto param = [&](const std::string& key) {
    const std::string& op = jivall[0].operation;
    const auto pos = op.find(" " + key + "=");
    REQUIRE(pos != std::string::npos);
    return std::strtod(op.c_str() + pos + key.size() + 2, nullptr);
  };
  const auto cf = geo::Helmert::from_arcsec_ppm(param("x"), param("y"), param("z"), param("rx"), param("ry"), param("rz"),
                                                param("s"), geo::RotationConvention::kCoordinateFrame);
  const Eigen::Vector3d in1(jivall[0].accept[0], jivall[0].accept[1], jivall[0].accept[2]);
  const Eigen::Vector3d x1 = cf.apply(in1);
  CHECK((x1 - Eigen::Vector3d(jivall[0].expect[0], jivall[0].expect[1], jivall[0].expect[2])).norm() < jivall[0].tolerance_m);
  CHECK(jivall[0].tolerance_m == doctest::Approx(1e-6));
  // ITRF2000 -> ITRF93 at epoch 2017.0, position vector: parameters p + dp (2017 - 1988), 0.03 mm.
  const double dt = 2017.0 - 1988.0;
  const auto pv = geo::Helmert::from_arcsec_ppm(0.0127 - 0.0029 * dt, 0.0065 - 0.0002 * dt, -0.0209 - 0.0006 * dt,
                                                -0.00039 - 0.00011 * dt, 0.00080 - 0.00019 * dt, -0.00114 + 0.00007 * dt,
                                                0.00195 + 0.00001 * dt, geo::RotationConvention::kPositionVector);
  const Eigen::Vector3d x2 = pv.apply(Eigen::Vector3d(3370658.378, 711877.314, 5349787.086));
  CHECK((x2 - Eigen::Vector3d(3370658.18890, 711877.42370, 5349787.12430)).norm() < 3e-5);
  // The same numbers in the other convention rotate the other way.
  auto swapped = pv;
  swapped.convention = geo::RotationConvention::kCoordinateFrame;
  CHECK((swapped.matrix() - pv.matrix().transpose()).norm() < 1e-18);
  // Exact inverse.
  CHECK((cf.apply_inverse(x1) - in1).norm() < 1e-8);
  CHECK((geo::kWgs84FromCh1903Plus.apply(Eigen::Vector3d(Eigen::Vector3d::Zero())) - Eigen::Vector3d(674.374, 15.056, 405.346)).norm() == 0.0);
}
}  // namespace iso_tests_geodesy_swiss_test
