#include <doctest/doctest.h>

#include <cmath>

#include "iso/core/units.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/geodesy/local_level.hpp"
#include "tests/geodesy/reference_data.hpp"
#include "tests/support/numeric_diff.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_local_cartesian_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

TEST_CASE("local level: ENU and NED axes at hand-computed points") {
  // At lat 0, lon 0: east = +Y, north = +Z, up = +X.
  const Eigen::Matrix3d r = geo::enu_from_ecef(0.0, 0.0);
  CHECK((r * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  CHECK((r * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  CHECK((r * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  // At the north pole, lon 90 deg: up = +Z, north = -Y, east = -X.
  const double half_pi = core::kPi<double> / 2;
  const Eigen::Matrix3d p = geo::enu_from_ecef(half_pi, half_pi);
  CHECK((p.transpose() * Eigen::Vector3d(0, 0, 1) - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  CHECK((p.transpose() * Eigen::Vector3d(0, 1, 0) + Eigen::Vector3d::UnitY()).norm() < 1e-15);
  CHECK((p.transpose() * Eigen::Vector3d(1, 0, 0) + Eigen::Vector3d::UnitX()).norm() < 1e-15);
  // NED = axis swap of ENU, both orthonormal with det +1.
  const double lat = 0.81, lon = 0.13;
  const Eigen::Matrix3d ned = geo::ned_from_ecef(lat, lon), enu = geo::enu_from_ecef(lat, lon);
  CHECK((ned - geo::ned_from_enu() * enu).norm() < 1e-15);
  CHECK((ned * ned.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(ned.determinant() == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(enu.determinant() == doctest::Approx(1.0).epsilon(1e-15));
  // "Up" is the ellipsoid normal: the derivative of ECEF w.r.t. h.
  double x[3], jac[9];
  const double llh[3] = {lat, lon, 100.0};
  REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x, jac).ok());
  CHECK((enu.row(2).transpose() - Eigen::Vector3d(jac[2], jac[5], jac[8])).norm() < 1e-15);
}

TEST_CASE("local cartesian: ENU about Zurich matches GeographicLib CartConvert (reference section G)") {
  const auto lines = ref::reference_section('G');
  REQUIRE(lines.size() == 8);
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(47.376887, 8.547670, 450.0));
  REQUIRE(frame.ok());
  for (const auto& l : lines) {
    REQUIRE(l.in.size() == 3);
    REQUIRE(l.out.size() == 3);
    auto x = frame->local_from_geodetic(geo::geodetic_from_deg(l.in[0], l.in[1], l.in[2]));
    REQUIRE(x.ok());
    for (int i = 0; i < 3; ++i) CHECK(std::abs((*x)[i] - l.out[i]) < 6e-5);  // printed to 0.1 mm
    auto back = frame->geodetic_from_local(*x);
    REQUIRE(back.ok());
    CHECK(std::abs(core::rad_to_deg(back->lat) - l.in[0]) < 1e-12);
    CHECK(std::abs(core::rad_to_deg(back->lon) - l.in[1]) < 1e-12);
    CHECK(std::abs(back->h - l.in[2]) < 2e-9);
  }
}

TEST_CASE("local cartesian: round trips, origin, distances preserved and local_from_enu") {
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(-33.9, 151.2, 30.0));
  REQUIRE(frame.ok());
  const double o[3] = {frame->origin().lat, frame->origin().lon, frame->origin().h};
  double x0[3];
  REQUIRE(frame->local_from_geodetic(o, x0).ok());
  CHECK(Eigen::Vector3d(x0[0], x0[1], x0[2]).norm() < 1e-9);
  for (double e = -5000; e <= 5000; e += 2500) {
    for (double n = -5000; n <= 5000; n += 2500) {
      const Eigen::Vector3d p(e, n, 120.0);
      auto g = frame->geodetic_from_local(p);
      REQUIRE(g.ok());
      auto q = frame->local_from_geodetic(*g);
      REQUIRE(q.ok());
      CHECK((*q - p).norm() < 3e-9);  // two passes through ECEF (1 ulp ~ 1e-9 m each)
      const Eigen::Vector3d pe = frame->ecef_from_local(p);
      CHECK(std::abs((pe - frame->origin_in_ecef()).norm() - p.norm()) < 3e-9);
      // local_from_enu maps the local up at the point to the ECEF normal expressed in the frame.
      const Eigen::Matrix3d r = frame->local_from_enu(g->lat, g->lon);
      const Eigen::Vector3d up_ecef = geo::enu_from_ecef(g->lat, g->lon).row(2).transpose();
      CHECK((r.col(2) - frame->rotation_local_from_ecef() * up_ecef).norm() < 1e-15);
      CHECK((frame->local_from_ned(g->lat, g->lon) - r * geo::ned_from_enu()).norm() < 1e-15);
    }
  }
  auto bad = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(95.0, 0.0, 0.0));
  CHECK(bad.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(bad.status().message().find("origin") != std::string::npos);
  CHECK(bad.status().message().find("95 deg") != std::string::npos);
}

TEST_CASE("local cartesian: Jacobian of local_from_geodetic against central differences") {
  auto frame = geo::LocalCartesian::create(geo::kGrs80, geo::geodetic_from_deg(48.85, 2.35, 35.0));
  REQUIRE(frame.ok());
  const std::vector<double> llh = {core::deg_to_rad(48.9), core::deg_to_rad(2.2), 80.0};
  double x[3], jac[9];
  REQUIRE(frame->local_from_geodetic(llh.data(), x, jac).ok());
  auto f = [&](const double* in, double* out) { frame->local_from_geodetic(in, out).ignore(); };
  const auto num = iso::test::central_diff(f, llh, 3, 1e-5);
  for (int i = 0; i < 9; ++i) CHECK(jac[i] == doctest::Approx(num[i]).epsilon(1e-6).scale(1.0));
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("local cartesian: Jet instantiation of both directions against central differences") {
  using Jet = ceres::Jet<double, 3>;
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(46.95, 7.44, 550.0));
  REQUIRE(frame.ok());
  const std::vector<double> p = {1200.0, -830.0, 95.0};
  Jet pj[3] = {Jet(p[0], 0), Jet(p[1], 1), Jet(p[2], 2)};
  Jet llh[3];
  REQUIRE(frame->geodetic_from_local(pj, llh).ok());
  auto inv = [&](const double* in, double* out) { frame->geodetic_from_local(in, out).ignore(); };
  const auto num = iso::test::central_diff(inv, p, 3, 1e-4);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double scale = i < 2 ? 6.4e6 : 1.0;
      CHECK(llh[i].v[j] * scale == doctest::Approx(num[i * 3 + j] * scale).epsilon(1e-6).scale(1.0));
    }
  // Forward with Jet seeds on (lat, lon, h) reproduces the analytic Jacobian.
  const double llh0[3] = {llh[0].a, llh[1].a, llh[2].a};
  Jet lj[3] = {Jet(llh0[0], 0), Jet(llh0[1], 1), Jet(llh0[2], 2)};
  Jet xj[3];
  double xd[3], jac[9];
  REQUIRE(frame->local_from_geodetic(lj, xj).ok());
  REQUIRE(frame->local_from_geodetic(llh0, xd, jac).ok());
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(xj[i].a - p[i]) < 2e-9);
    for (int j = 0; j < 3; ++j) CHECK(xj[i].v[j] == doctest::Approx(jac[i * 3 + j]).epsilon(1e-10).scale(1.0));
  }
}
#endif

TEST_CASE("local cartesian: float instantiation of points") {
  auto frame = geo::LocalCartesian::create(geo::kWgs84, geo::geodetic_from_deg(46.95, 7.44, 550.0));
  REQUIRE(frame.ok());
  const Eigen::Vector3f p(100.5f, -20.25f, 3.0f);
  auto g = frame->geodetic_from_local(p);
  REQUIRE(g.ok());
  auto q = frame->local_from_geodetic(*g);
  REQUIRE(q.ok());
  // float ECEF coordinates carry ~0.5 m: the frame keeps the difference to the origin in double
  // only when the points are double; with float points expect metre-level agreement.
  CHECK((*q - p).norm() < 2.0f);
}
}  // namespace iso_tests_geodesy_local_cartesian_test
