#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/core/units.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "tests/geodesy/reference_data.hpp"
#include "tests/support/numeric_diff.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_geodetic_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

TEST_CASE("ellipsoid: constants and derived quantities") {
  CHECK(geo::kWgs84.a() == 6378137.0);
  CHECK(geo::kWgs84.b() == doctest::Approx(6356752.314245).epsilon(1e-13));  // EPSG:7030
  CHECK(geo::kGrs80.b() == doctest::Approx(6356752.314140347).epsilon(1e-14));
  CHECK(geo::kWgs84.e2() == doctest::Approx(0.00669437999014).epsilon(1e-11));
  CHECK(geo::kBessel1841.e2() == doctest::Approx(0.006674372230614).epsilon(1e-11));  // swisstopo
  CHECK(geo::kWgs84.ep2() == doctest::Approx(geo::kWgs84.e2() / (1 - geo::kWgs84.e2())).epsilon(1e-15));
  CHECK(geo::kWgs84.n() == doctest::Approx((geo::kWgs84.a() - geo::kWgs84.b()) / (geo::kWgs84.a() + geo::kWgs84.b())).epsilon(1e-12));
  // Radii of curvature at the pole are equal: a^2 / b.
  const double half_pi = core::kPi<double> / 2;
  CHECK(geo::kWgs84.prime_vertical_radius(half_pi) == doctest::Approx(geo::kWgs84.a() * geo::kWgs84.a() / geo::kWgs84.b()).epsilon(1e-15));
  CHECK(geo::kWgs84.meridian_radius(half_pi) == doctest::Approx(geo::kWgs84.a() * geo::kWgs84.a() / geo::kWgs84.b()).epsilon(1e-14));
  CHECK(geo::kWgs84.meridian_radius(0.0) == doctest::Approx(geo::kWgs84.b() * geo::kWgs84.b() / geo::kWgs84.a()).epsilon(1e-14));
}

TEST_CASE("ellipsoid: user-defined ellipsoids are validated") {
  auto ok = geo::Ellipsoid::from_inverse_flattening(6378388.0, 297.0);  // International 1924
  REQUIRE(ok.ok());
  CHECK(ok->f() == doctest::Approx(1 / 297.0));
  auto bad_a = geo::Ellipsoid::create(-1.0, 0.003);
  CHECK(bad_a.status().code() == core::StatusCode::kInvalidArgument);
  CHECK(bad_a.status().message().find("-1") != std::string::npos);
  auto bad_f = geo::Ellipsoid::create(6378137.0, std::numeric_limits<double>::quiet_NaN());
  CHECK_FALSE(bad_f.ok());
  CHECK(bad_f.status().message().find("nan") != std::string::npos);
  CHECK_FALSE(geo::Ellipsoid::from_inverse_flattening(6378137.0, 0.5).ok());
  auto sphere = geo::Ellipsoid::from_inverse_flattening(6371000.0, 0.0);
  REQUIRE(sphere.ok());
  CHECK(sphere->e2() == 0.0);
}

TEST_CASE("geodetic: ECEF from geodetic matches PROJ and GeographicLib (reference section E)") {
  const auto lines = ref::reference_section('E');
  REQUIRE(lines.size() == 8);
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 3);
    REQUIRE(l.out.size() == 3);
    REQUIRE(l.alt.size() == 3);
    auto x = geo::ecef_from_geodetic(geo::kWgs84, geo::geodetic_from_deg(l.in[0], l.in[1], l.in[2]));
    REQUIRE(x.ok());
    for (int i = 0; i < 3; ++i) {
      CHECK((*x)[i] == doctest::Approx(l.out[i]).epsilon(0).scale(0).epsilon(6e-5 / std::abs(l.out[i])));
      CHECK(std::abs((*x)[i] - l.alt[i]) < 6e-5);  // printed to 0.1 mm
    }
  }
}

TEST_CASE("geodetic: geodetic from ECEF matches GeographicLib including the pole (reference section F)") {
  const auto lines = ref::reference_section('F');
  REQUIRE(lines.size() == 4);
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 3);
    REQUIRE(l.out.size() == 3);
    auto g = geo::geodetic_from_ecef(geo::kWgs84, Eigen::Vector3d(l.in[0], l.in[1], l.in[2]));
    REQUIRE(g.ok());
    CHECK(std::abs(core::rad_to_deg(g->lat) - l.out[0]) < 1e-12);
    CHECK(std::abs(core::rad_to_deg(g->lon) - l.out[1]) < 1e-12);
    CHECK(std::abs(g->h - l.out[2]) < 1e-9);
  }
}

TEST_CASE("geodetic: PROJ gie cart cases on GRS80, forward and inverse") {
  const auto cases = ref::gie_cases("more_builtins.gie", [](const std::string& op) {
    return op.find("proj=cart") != std::string::npos && op.find("GRS80") != std::string::npos &&
           op.find("pipeline") == std::string::npos;
  });
  REQUIRE(cases.size() >= 16);
  int forward = 0, inverse = 0, centre = 0;
  for (const auto& c : cases) {
    REQUIRE(c.accept.size() == 3);
    REQUIRE(c.expect.size() == 3);
    const double tol = c.tolerance_m > 0 ? c.tolerance_m : 1e-6;
    if (!c.inverse) {  // lon lat h (deg) -> X Y Z
      const double llh[3] = {core::deg_to_rad(c.accept[1]), core::deg_to_rad(c.accept[0]), c.accept[2]};
      double x[3];
      if (c.accept[2] <= geo::kMinHeight) {  // "centre of Earth" cases: outside iso's height domain
        CHECK(geo::ecef_from_geodetic(geo::kGrs80, llh, x).code() == core::StatusCode::kOutOfDomain);
        ++centre;
        continue;
      }
      REQUIRE(geo::ecef_from_geodetic(geo::kGrs80, llh, x).ok());
      for (int i = 0; i < 3; ++i) CHECK(std::abs(x[i] - c.expect[i]) < tol);
      ++forward;
    } else {
      double llh[3];
      const auto s = geo::geodetic_from_ecef(geo::kGrs80, c.accept.data(), llh);
      if (std::hypot(c.accept[0], c.accept[1], c.accept[2]) < geo::kMinGeocentricRadius) {
        // PROJ returns a conventional value at the centre; iso reports the point as outside the domain.
        CHECK(s.code() == core::StatusCode::kOutOfDomain);
        CHECK(s.message().find("centre") != std::string::npos);
        ++centre;
        continue;
      }
      REQUIRE(s.ok());
      CHECK(std::abs(core::rad_to_deg(llh[1]) - c.expect[0]) < 1e-12);
      CHECK(std::abs(core::rad_to_deg(llh[0]) - c.expect[1]) < 1e-12);
      CHECK(std::abs(llh[2] - c.expect[2]) < tol);
      ++inverse;
    }
  }
  CHECK(forward >= 7);
  CHECK(inverse >= 6);
  CHECK(centre == 5);
}

TEST_CASE("geodetic: the inverse is exact to 1e-9 m, checked with an extended-precision forward") {
  // Truth: the closed-form forward in long double evaluated at the inverse's output must give back
  // the ECEF input (the residual measures the inverse alone).
  const long double a = geo::kWgs84.a(), e2 = geo::kWgs84.e2();
  double worst = 0;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 0.75) {
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 22.5) {
      for (double h : {-5000.0, 0.0, 0.3, 1234.5, 1.0e5}) {
        const double llh[3] = {core::deg_to_rad(lat_deg), core::deg_to_rad(lon_deg), h};
        double x[3], b[3];
        REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
        REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, x, b).ok());
        const long double sp = std::sin(static_cast<long double>(b[0])), cp = std::cos(static_cast<long double>(b[0]));
        const long double n = a / std::sqrt(1.0L - e2 * sp * sp);
        const long double f[3] = {(n + b[2]) * cp * std::cos(static_cast<long double>(b[1])),
                                  (n + b[2]) * cp * std::sin(static_cast<long double>(b[1])), (n * (1 - e2) + b[2]) * sp};
        long double d2 = 0;
        for (int i = 0; i < 3; ++i) d2 += (f[i] - x[i]) * (f[i] - x[i]);
        worst = std::max(worst, static_cast<double>(std::sqrt(d2)));
      }
    }
  }
  MESSAGE("worst inverse residual: " << worst << " m");
  if (sizeof(long double) > sizeof(double)) CHECK(worst < 1e-9);
  else CHECK(worst < 3e-9);
}

TEST_CASE("geodetic: round trips below 2e-9 m over the globe, poles and equator included") {
  double worst_m = 0;
  for (double lat_deg = -90.0; lat_deg <= 90.0; lat_deg += 2.5) {
    for (double lon_deg = -180.0; lon_deg <= 180.0; lon_deg += 15.0) {
      for (double h : {-5000.0, -100.0, 0.0, 0.3, 450.0, 8848.0, 1.0e5}) {
        const double llh[3] = {core::deg_to_rad(lat_deg), core::deg_to_rad(lon_deg), h};
        double x[3], back[3], x2[3];
        REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
        REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, x, back).ok());
        // Distances in metres along the meridian, the parallel and the normal.
        const double n = geo::kWgs84.prime_vertical_radius(llh[0]);
        const double m = geo::kWgs84.meridian_radius(llh[0]);
        const double dlat = (back[0] - llh[0]) * (m + h);
        const double dlon = std::remainder(back[1] - llh[1], 2 * core::kPi<double>) * (n + h) * std::cos(llh[0]);
        const double dh = back[2] - h;
        worst_m = std::max({worst_m, std::abs(dlat), std::abs(dlon), std::abs(dh)});
        REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, back, x2).ok());
        // ECEF coordinates themselves carry ~1 ulp (9.3e-10 m at 6.4e6 m): allow 3 ulp of the norm.
        const double ulp = std::numeric_limits<double>::epsilon() * std::hypot(x[0], x[1], x[2]);
        for (int i = 0; i < 3; ++i) CHECK(std::abs(x2[i] - x[i]) <= 3 * ulp);
      }
    }
  }
  MESSAGE("worst geodetic round-trip error: " << worst_m << " m");
  CHECK(worst_m < 2e-9);  // 2 ulp at 6.4e6 m: the double forward's own rounding
}

TEST_CASE("geodetic: high orbits and deep points round-trip to 1e-15 relative") {
  for (double h : {-9.0e5, 2.0e7, 3.6e7}) {
    for (double lat_deg : {-89.9, -30.0, 0.0, 45.0, 90.0}) {
      const double llh[3] = {core::deg_to_rad(lat_deg), 0.3, h};
      double x[3], back[3];
      REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
      REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, x, back).ok());
      CHECK(std::abs(back[0] - llh[0]) < 1e-15);
      CHECK(std::abs(back[2] - h) < 1e-15 * (std::abs(h) + 6.4e6) * 4);
    }
  }
}

TEST_CASE("geodetic: analytic Jacobian of ECEF from geodetic against central differences") {
  for (double lat_deg : {-89.0, -33.3, 0.0, 46.9, 89.5}) {
    const std::vector<double> llh = {core::deg_to_rad(lat_deg), core::deg_to_rad(7.44), 620.0};
    double x[3], jac[9];
    REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh.data(), x, jac).ok());
    auto f = [](const double* in, double* out) { geo::ecef_from_geodetic(geo::kWgs84, in, out).ignore(); };
    // Scale the angle columns by radius so both columns are in metres.
    const auto num = iso::test::central_diff(f, llh, 3, 1e-5);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) CHECK(jac[i * 3 + j] == doctest::Approx(num[i * 3 + j]).epsilon(1e-6).scale(1.0));
  }
}

TEST_CASE("geodetic: float instantiation keeps the float accuracy") {
  const float llh[3] = {core::deg_to_rad(46.9f), core::deg_to_rad(7.4f), 500.0f};
  float x[3], back[3];
  REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
  REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, x, back).ok());
  CHECK(back[0] == doctest::Approx(llh[0]).epsilon(1e-6));
  CHECK(back[2] == doctest::Approx(500.0f).epsilon(0).scale(0).epsilon(2e-3));  // 1 m in float ECEF
  CHECK(std::abs(back[2] - 500.0f) < 1.0f);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("geodetic: Jet derivatives of both directions against the analytic Jacobian and central differences") {
  using Jet = ceres::Jet<double, 3>;
  for (double lat_deg : {-60.0, 0.0, 1e-9, 46.95, 88.0}) {
    const double llh0[3] = {core::deg_to_rad(lat_deg), core::deg_to_rad(-122.1), 350.0};
    Jet llh[3];
    for (int i = 0; i < 3; ++i) llh[i] = Jet(llh0[i], i);
    Jet x[3];
    double xd[3], jac[9];
    REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
    REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh0, xd, jac).ok());
    for (int i = 0; i < 3; ++i) {
      CHECK(x[i].a == doctest::Approx(xd[i]).epsilon(1e-15));
      for (int j = 0; j < 3; ++j) CHECK(x[i].v[j] == doctest::Approx(jac[i * 3 + j]).epsilon(1e-12).scale(1.0));
    }
    // Inverse with Jet seeds on X, Y, Z (the equator is a regular point: no NaN there).
    Jet xe[3];
    for (int i = 0; i < 3; ++i) xe[i] = Jet(xd[i], i);
    Jet back[3];
    REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, xe, back).ok());
    auto f = [](const double* in, double* out) { geo::geodetic_from_ecef(geo::kWgs84, in, out).ignore(); };
    const auto num = iso::test::central_diff(f, std::vector<double>(xd, xd + 3), 3, 1e-9);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::abs(back[i].a - llh0[i]) < (i < 2 ? 1e-15 : 1e-9));
      for (int j = 0; j < 3; ++j) {
        REQUIRE(std::isfinite(back[i].v[j]));
        const double scale = i < 2 ? 6.4e6 : 1.0;  // radians -> metres for the comparison
        CHECK(back[i].v[j] * scale == doctest::Approx(num[i * 3 + j] * scale).epsilon(1e-5).scale(1.0));
      }
    }
  }
}
#endif

TEST_CASE("geodetic: bad input gives a status naming the value and the domain") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double x[3];
  const double lat91[3] = {core::deg_to_rad(91.0), 0.0, 0.0};
  auto s = geo::ecef_from_geodetic(geo::kWgs84, lat91, x);
  CHECK(s.code() == core::StatusCode::kOutOfDomain);
  CHECK(s.message().find("latitude 91 deg") != std::string::npos);
  CHECK(s.message().find("[-90, 90]") != std::string::npos);
  const double lat_nan[3] = {nan, 0.0, 0.0};
  s = geo::ecef_from_geodetic(geo::kWgs84, lat_nan, x);
  CHECK(s.code() == core::StatusCode::kOutOfDomain);
  CHECK(s.message().find("nan") != std::string::npos);
  const double lon_deg_as_rad[3] = {0.8, 400.0, 0.0};
  s = geo::ecef_from_geodetic(geo::kWgs84, lon_deg_as_rad, x);
  CHECK(s.message().find("longitude") != std::string::npos);
  const double deep[3] = {0.8, 0.1, -2.0e6};
  CHECK(geo::ecef_from_geodetic(geo::kWgs84, deep, x).code() == core::StatusCode::kOutOfDomain);
  const double inf_ecef[3] = {std::numeric_limits<double>::infinity(), 0.0, 0.0};
  double llh[3];
  s = geo::geodetic_from_ecef(geo::kWgs84, inf_ecef, llh);
  CHECK(s.code() == core::StatusCode::kOutOfDomain);
  CHECK(s.message().find("inf") != std::string::npos);
}
}  // namespace iso_tests_geodesy_geodetic_test
