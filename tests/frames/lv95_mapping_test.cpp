#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "iso/frames/exterior_orientation.hpp"
#include "iso/frames/projected_mapping.hpp"
#include "iso/geodesy/lv95.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_lv95_mapping_test {

namespace fr = iso::frames;
namespace geo = iso::geodesy;
using fr::Camera;
using fr::Mapping;

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;
// nadir mounting with the image x axis across track (camera y = heading), zero lever-arm
fr::SensorCalibration image_x_right() {
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::nominal_mounting(fr::Mounting::kNadirImageXRight);
  return cal;
}
double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * 3.141592653589793)); }

// ECEF (WGS 84 datum) of a CH1903+ geodetic point, by the published 3-parameter shift.
Eigen::Vector3d ecef_of_ch1903plus(double lat, double lon, double h) {
  const double llh[3] = {lat, lon, h};
  Eigen::Vector3d xb;
  (void)geo::ecef_from_geodetic(geo::kBessel1841, llh, xb.data());
  return xb + Eigen::Vector3d(674.374, 15.056, 405.346);
}
}  // namespace

TEST_CASE("lv95 mapping: the projection origin (Bern) maps to E = 2600000, N = 1200000") {
  const auto mapping = fr::lv95_mapping();
  const double lat0 = (46.0 + 57.0 / 60.0 + 8.66 / 3600.0) * kDeg, lon0 = (7.0 + 26.0 / 60.0 + 22.50 / 3600.0) * kDeg;
  const auto p = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(ecef_of_ch1903plus(lat0, lon0, 550.0)));
  REQUIRE(p.ok());
  CHECK(std::abs(p->xyz.x() - 2600000.0) < 1e-6);
  CHECK(std::abs(p->xyz.y() - 1200000.0) < 1e-6);
  CHECK(std::abs(p->xyz.z() - 550.0) < 1e-6);  // CH1903+ ellipsoidal height
  // agrees with geodesy::Lv95 on WGS 84 input
  const auto wgs = mapping.ecef_from_mapping(*p);
  REQUIRE(wgs.ok());
  double llh[3];
  REQUIRE(geo::geodetic_from_ecef(geo::kWgs84, wgs->xyz.data(), llh).ok());
  const auto lv = geo::Lv95().forward(geo::Geodetic<double>{llh[0], llh[1], llh[2]});
  REQUIRE(lv.ok());
  CHECK(std::abs(lv->easting - 2600000.0) < 1e-6);
  CHECK(std::abs(lv->h_bessel - 550.0) < 1e-6);
}

TEST_CASE("lv95 mapping: kappa follows the grid azimuth of the heading, round trip exact") {
  const auto mapping = fr::lv95_mapping();
  fr::SensorCalibration cal = image_x_right();  // nadir, image x right (camera y = heading), zero lever-arm
  const double yaw = -70.0 * kDeg;
  // Near Lausanne, at CH1903+ height ~0 (WGS 84 h ~ 50 m) so that grid directions are conformal.
  const fr::NavEpoch nav{geo::geodetic_from_deg(46.52, 6.57, 50.0), {0.0, 0.0, yaw}};
  const auto eo = fr::eo_from_nav(nav, cal, mapping);
  REQUIRE(eo.ok());
  CHECK(std::abs(eo->translation().x() - 2530000.0) < 20000.0);  // roughly west of Bern
  const double llh[3] = {nav.position.lat, nav.position.lon, nav.position.h};
  double x[3];
  REQUIRE(geo::ecef_from_geodetic(geo::kWgs84, llh, x).ok());
  const Eigen::Vector3d ahead = Eigen::Vector3d(x[0], x[1], x[2]) +
                                geo::ned_from_ecef(llh[0], llh[1]).transpose() * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  const auto p0 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(x[0], x[1], x[2]));
  const auto p1 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(ahead));
  REQUIRE(p0.ok());
  REQUIRE(p1.ok());
  const double grid_azimuth = std::atan2(p1->xyz.x() - p0->xyz.x(), p1->xyz.y() - p0->xyz.y());
  const Eigen::Vector3d cam_y = eo->rotation().matrix().col(1);
  // 2e-9 rad: the WGS 84 and Bessel normals differ by ~1e-4 rad, so a horizontal WGS 84 direction
  // is slightly inclined in CH1903+; its projected azimuth changes only at second order.
  CHECK(angle_diff(std::atan2(cam_y.x(), cam_y.y()), grid_azimuth) < 2e-9);
  // the camera still looks along the WGS 84 normal (nadir): -z_c in m is (nearly) down
  CHECK(eo->rotation().matrix()(2, 2) > std::cos(2e-4));
  fr::SensorCalibration cal2;
  cal2.camera_from_body = fr::camera_from_body(fr::nadir_mounting(), -0.021 * kDeg, 0.635 * kDeg, 0.942 * kDeg);
  cal2.camera_to_reference_in_camera = fr::Vector<Camera>(-0.433, -0.031, 0.147);
  const fr::NavEpoch nav2{geo::geodetic_from_deg(46.53, 6.56, 700.0), {0.05, -0.03, 2.9}};
  const auto eo2 = fr::eo_from_nav(nav2, cal2, mapping);
  REQUIRE(eo2.ok());
  const auto back = fr::nav_from_eo(*eo2, cal2, mapping);
  REQUIRE(back.ok());
  CHECK(std::abs(back->position.lat - nav2.position.lat) * 6.4e6 < 3e-9);
  CHECK(std::abs(back->position.lon - nav2.position.lon) * 6.4e6 < 3e-9);
  CHECK(std::abs(back->position.h - nav2.position.h) < 3e-9);
  CHECK(angle_diff(back->attitude.roll, 0.05) < 1e-12);
  CHECK(angle_diff(back->attitude.pitch, -0.03) < 1e-12);
  CHECK(angle_diff(back->attitude.yaw, 2.9) < 1e-12);
}

TEST_CASE("lv95 mapping: points far from Switzerland are rejected") {
  const auto mapping = fr::lv95_mapping();
  const fr::NavEpoch paris{geo::geodetic_from_deg(48.85, 2.35, 100.0), {0, 0, 0}};
  const auto eo = fr::eo_from_nav(paris, image_x_right(), mapping);
  CHECK(eo.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(eo.status().message().find("LV95") != std::string::npos);
}
}  // namespace iso_tests_frames_lv95_mapping_test
