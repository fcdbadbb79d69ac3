#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "iso/frames/exterior_orientation.hpp"
#include "iso/frames/local_cartesian_mapping.hpp"
#include "iso/frames/projected_mapping.hpp"
#include "iso/geodesy/utm.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_exterior_orientation_test {

namespace fr = iso::frames;
namespace geo = iso::geodesy;
using fr::Camera;
using fr::Mapping;

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;

fr::SensorCalibration fw_calibration() {
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::camera_from_body(fr::nadir_mounting(), -0.021 * kDeg, 0.635 * kDeg, 0.942 * kDeg);
  cal.camera_to_reference_in_camera = fr::Vector<Camera>(-0.433, -0.031, 0.147);  // a_CAM-ARP^c, §7.3.2
  return cal;
}

double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * 3.141592653589793)); }

void check_nav_equal(const fr::NavEpoch& a, const fr::NavEpoch& b, const geo::Ellipsoid& ell, double tol_m = 1e-9) {
  const double la[3] = {a.position.lat, a.position.lon, a.position.h};
  const double lb[3] = {b.position.lat, b.position.lon, b.position.h};
  double xa[3], xb[3];
  REQUIRE(geo::ecef_from_geodetic(ell, la, xa).ok());
  REQUIRE(geo::ecef_from_geodetic(ell, lb, xb).ok());
  const double dist = std::sqrt((xa[0] - xb[0]) * (xa[0] - xb[0]) + (xa[1] - xb[1]) * (xa[1] - xb[1]) +
                                (xa[2] - xb[2]) * (xa[2] - xb[2]));
  CHECK(dist < tol_m);
  CHECK(angle_diff(a.attitude.roll, b.attitude.roll) < 1e-12);
  CHECK(angle_diff(a.attitude.pitch, b.attitude.pitch) < 1e-12);
  CHECK(angle_diff(a.attitude.yaw, b.attitude.yaw) < 1e-12);
}
}  // namespace

TEST_CASE("nav to EO: level nadir camera (image x forward) at the local origin has omega = phi = 0, kappa = 90 deg - yaw") {
  const auto origin = geo::geodetic_from_deg(46.52, 6.57, 400.0);
  const auto mapping = fr::LocalCartesianMapping::create(geo::kWgs84, origin);
  REQUIRE(mapping.ok());
  fr::SensorCalibration cal;  // nominal nadir mount, zero lever-arm
  for (double yaw_deg : {0.0, 45.0, 120.0, -100.0}) {
    fr::NavEpoch nav{geo::geodetic_from_deg(46.52, 6.57, 550.0), {0.0, 0.0, yaw_deg * kDeg}};
    const auto eo = fr::eo_from_nav(nav, cal, *mapping);
    REQUIRE(eo.ok());
    CHECK(eo->translation().head<2>().norm() < 1e-9);
    CHECK(eo->translation().z() == doctest::Approx(150.0).epsilon(1e-12));
    const auto opk = fr::omega_phi_kappa(*eo);
    REQUIRE(opk.ok());
    CHECK(std::abs(opk->omega) < 1e-12);
    CHECK(std::abs(opk->phi) < 1e-12);
    // the default mounting: image x = body forward = (sin yaw, cos yaw, 0) in ENU = (cos kappa, sin kappa, 0)
    CHECK(angle_diff(opk->kappa, 0.5 * 3.141592653589793 - yaw_deg * kDeg) < 1e-12);
    // the camera turned 90 deg (image x right): kappa = -yaw
    fr::SensorCalibration right;
    right.camera_from_body = fr::nominal_mounting(fr::Mounting::kNadirImageXRight);
    const auto eo_r = fr::eo_from_nav(nav, right, *mapping);
    REQUIRE(eo_r.ok());
    const auto opk_r = fr::omega_phi_kappa(*eo_r);
    REQUIRE(opk_r.ok());
    CHECK(angle_diff(opk_r->kappa, -yaw_deg * kDeg) < 1e-12);
  }
}

TEST_CASE("nav to EO: the lever-arm is applied in the camera frame and the camera looks along the normal") {
  // Nav point 3 km from the origin: the level camera's viewing direction is the ellipsoid normal at
  // the nav point, which a ground point straight below (same lat/lon, lower h) must reveal.
  const auto mapping = fr::LocalCartesianMapping::create(geo::kWgs84, geo::geodetic_from_deg(46.52, 6.57, 400.0));
  REQUIRE(mapping.ok());
  fr::SensorCalibration cal;
  cal.camera_to_reference_in_camera = fr::Vector<Camera>(0.0, 0.0, 0.5);  // antenna 0.5 m above the camera
  fr::NavEpoch nav{geo::geodetic_from_deg(46.54, 6.60, 700.0), {0.0, 0.0, 0.3}};
  const auto eo = fr::eo_from_nav(nav, cal, *mapping);
  REQUIRE(eo.ok());
  const auto below = mapping->local_cartesian().local_from_geodetic(geo::geodetic_from_deg(46.54, 6.60, 199.5));
  REQUIRE(below.ok());
  const fr::Point<Camera> in_cam = eo->inverse() * fr::Point<Mapping>(*below);
  CHECK(std::abs(in_cam.xyz.x()) < 1e-8);
  CHECK(std::abs(in_cam.xyz.y()) < 1e-8);
  CHECK(in_cam.xyz.z() == doctest::Approx(-500.0).epsilon(1e-12));  // 700 - 0.5 - 199.5
}

TEST_CASE("nav to EO to nav round trip in a local Cartesian frame") {
  const auto mapping = fr::LocalCartesianMapping::create(geo::kGrs80, geo::geodetic_from_deg(46.52, 6.57, 400.0));
  REQUIRE(mapping.ok());
  const auto cal = fw_calibration();
  for (double roll : {-0.3, 0.0, 0.05})
    for (double pitch : {-0.2, 0.02, 0.4})
      for (double yaw : {-3.0, 0.7, 2.5}) {
        const fr::NavEpoch nav{geo::geodetic_from_deg(46.53, 6.56, 620.0), {roll, pitch, yaw}};
        const auto eo = fr::eo_from_nav(nav, cal, *mapping);
        REQUIRE(eo.ok());
        const auto back = fr::nav_from_eo(*eo, cal, *mapping);
        REQUIRE(back.ok());
        check_nav_equal(nav, *back, geo::kGrs80);
        // and EO -> nav -> EO
        const auto eo2 = fr::eo_from_nav(*back, cal, *mapping);
        REQUIRE(eo2.ok());
        CHECK((eo2->translation() - eo->translation()).norm() < 1e-9);
        CHECK((eo2->rotation().matrix() - eo->rotation().matrix()).norm() < 1e-12);
      }
}

TEST_CASE("nav to EO in UTM: kappa contains the meridian convergence and the round trip is exact") {
  const auto utm = geo::Utm::create(32, true);
  REQUIRE(utm.ok());
  const fr::ProjectedMapping<geo::Utm> mapping(*utm, geo::kWgs84);
  fr::SensorCalibration cal;  // nadir with image x right, zero lever-arm: camera y axis = heading
  cal.camera_from_body = fr::nominal_mounting(fr::Mounting::kNadirImageXRight);
  const double yaw = 30.0 * kDeg;
  // 2.5 deg east of lon0 = 9 deg, on the ellipsoid (h = 0): there grid directions are exactly the
  // conformal image of ENU directions (at height h they deviate by O(h/R), see projected_mapping.hpp)
  const fr::NavEpoch nav{geo::geodetic_from_deg(47.0, 11.5, 0.0), {0.0, 0.0, yaw}};
  const auto eo = fr::eo_from_nav(nav, cal, mapping);
  REQUIRE(eo.ok());
  // Independent truth: grid azimuth of the heading from two projected points 1 m apart along it.
  const double llh[3] = {nav.position.lat, nav.position.lon, nav.position.h};
  double x[3];
  REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
  const Eigen::Vector3d ned_dir(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d ahead = Eigen::Vector3d(x[0], x[1], x[2]) +
                                geo::ned_from_ecef(llh[0], llh[1]).transpose() * ned_dir;
  const auto p0 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(x[0], x[1], x[2]));
  const auto p1 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(ahead));
  REQUIRE(p0.ok());
  REQUIRE(p1.ok());
  const double grid_azimuth = std::atan2(p1->xyz.x() - p0->xyz.x(), p1->xyz.y() - p0->xyz.y());
  const Eigen::Vector3d cam_y_in_m = eo->rotation().matrix().col(1);
  CHECK(angle_diff(std::atan2(cam_y_in_m.x(), cam_y_in_m.y()), grid_azimuth) < 1e-8);
  const auto opk = fr::omega_phi_kappa(*eo);
  REQUIRE(opk.ok());
  const auto pp = utm->forward(nav.position.lat, nav.position.lon);
  REQUIRE(pp.ok());
  CHECK(pp->convergence > 1.0 * kDeg);  // east of the central meridian: grid north east of true north
  CHECK(angle_diff(opk->kappa, -yaw + pp->convergence) < 1e-12);
  CHECK(std::abs(opk->omega) < 1e-12);
  CHECK(std::abs(opk->phi) < 1e-12);
  CHECK(std::abs(eo->translation().z()) < 1e-9);
  // round trip with a full calibration
  const auto cal2 = fw_calibration();
  const fr::NavEpoch nav2{geo::geodetic_from_deg(47.01, 11.49, 1600.0), {0.1, -0.05, -2.0}};
  const auto eo2 = fr::eo_from_nav(nav2, cal2, mapping);
  REQUIRE(eo2.ok());
  const auto back = fr::nav_from_eo(*eo2, cal2, mapping);
  REQUIRE(back.ok());
  // 3e-9 m: the forward/inverse transverse Mercator round trip itself is good to about 1e-9 m
  check_nav_equal(nav2, *back, geo::kWgs84, 3e-9);
}

TEST_CASE("nav to EO: bad input gives statuses naming the problem") {
  const auto mapping = fr::LocalCartesianMapping::create(geo::kWgs84, geo::geodetic_from_deg(46.52, 6.57, 400.0));
  REQUIRE(mapping.ok());
  fr::SensorCalibration cal;
  fr::NavEpoch bad_lat{{95.0 * kDeg, 0.1, 100.0}, {0, 0, 0}};
  const auto e1 = fr::eo_from_nav(bad_lat, cal, *mapping);
  CHECK(e1.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(e1.status().message().find("latitude") != std::string::npos);
  fr::NavEpoch bad_att{geo::geodetic_from_deg(46.5, 6.5, 500.0), {std::numeric_limits<double>::quiet_NaN(), 0, 0}};
  CHECK(fr::eo_from_nav(bad_att, cal, *mapping).status().code() == iso::core::StatusCode::kInvalidArgument);
  const auto utm = geo::Utm::create(32, true);
  REQUIRE(utm.ok());
  const fr::ProjectedMapping<geo::Utm> far(*utm, geo::kWgs84);
  fr::NavEpoch out_of_zone{geo::geodetic_from_deg(46.5, 40.0, 500.0), {0, 0, 0}};
  const auto e3 = fr::eo_from_nav(out_of_zone, cal, far);
  CHECK_FALSE(e3.ok());
  CHECK(e3.status().message().find("eo_from_nav") != std::string::npos);
  fr::ExteriorOrientation nan_eo(fr::Rotation<Mapping, Camera>(), fr::Point<Mapping>(std::nan(""), 0, 0));
  CHECK(fr::nav_from_eo(nan_eo, cal, *mapping).status().code() == iso::core::StatusCode::kInvalidArgument);
}

TEST_CASE("EO: omega-phi-kappa constructor and extraction agree") {
  const fr::ExteriorOrientation eo = fr::exterior_orientation_from_opk(fr::Point<Mapping>(1, 2, 3), 0.1, -0.2, 0.3);
  const auto opk = fr::omega_phi_kappa(eo);
  REQUIRE(opk.ok());
  CHECK(opk->omega == doctest::Approx(0.1).epsilon(1e-14));
  CHECK(opk->phi == doctest::Approx(-0.2).epsilon(1e-14));
  CHECK(opk->kappa == doctest::Approx(0.3).epsilon(1e-14));
  const fr::ExteriorOrientation locked = fr::exterior_orientation_from_opk(fr::Point<Mapping>(), 0.1, 1.5707963267948966, 0.3);
  CHECK(fr::omega_phi_kappa(locked, iso::lie::GimbalLock::kReportError).status().code() ==
        iso::core::StatusCode::kOutOfDomain);
}
}  // namespace iso_tests_frames_exterior_orientation_test
