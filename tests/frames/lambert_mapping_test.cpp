#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "iso/frames/exterior_orientation.hpp"
#include "iso/frames/projected_mapping.hpp"
#include "iso/geodesy/lambert_conformal_conic.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_lambert_mapping_test {

namespace fr = iso::frames;
namespace geo = iso::geodesy;

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;
// nadir mounting with the image x axis across track (camera y = heading), zero lever-arm
fr::SensorCalibration image_x_right() {
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::nominal_mounting(fr::Mounting::kNadirImageXRight);
  return cal;
}
double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * 3.141592653589793)); }
}  // namespace

TEST_CASE("Lambert-93 mapping: kappa follows the grid azimuth and nav-EO-nav is exact") {
  // RGF93 is treated as coincident with WGS 84 here (sub-metre), GRS 80 ellipsoid.
  const fr::ProjectedMapping<geo::LambertConformalConic> mapping(geo::LambertConformalConic::lambert93(), geo::kGrs80);
  const double yaw = 150.0 * kDeg;
  const fr::NavEpoch nav{geo::geodetic_from_deg(48.85, 7.2, 0.0), {0.0, 0.0, yaw}};  // Alsace, far from lon0 = 3 deg
  const auto eo = fr::eo_from_nav(nav, image_x_right(), mapping);
  REQUIRE(eo.ok());
  const double llh[3] = {nav.position.lat, nav.position.lon, nav.position.h};
  double x[3];
  REQUIRE(geo::ecef_from_geodetic(geo::kGrs80, llh, x).ok());
  const Eigen::Vector3d ahead = Eigen::Vector3d(x[0], x[1], x[2]) +
                                geo::ned_from_ecef(llh[0], llh[1]).transpose() * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  const auto p0 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(x[0], x[1], x[2]));
  const auto p1 = mapping.mapping_from_ecef(fr::Point<fr::Ecef>(ahead));
  REQUIRE(p0.ok());
  REQUIRE(p1.ok());
  const double grid_azimuth = std::atan2(p1->xyz.x() - p0->xyz.x(), p1->xyz.y() - p0->xyz.y());
  const Eigen::Vector3d cam_y = eo->rotation().matrix().col(1);
  CHECK(angle_diff(std::atan2(cam_y.x(), cam_y.y()), grid_azimuth) < 1e-8);
  const auto pp = mapping.projected_point(fr::Point<fr::Ecef>(x[0], x[1], x[2]));
  REQUIRE(pp.ok());
  CHECK(pp->convergence > 2.0 * kDeg);  // (7.2 - 3) deg * sin(46.5 deg)
  const fr::NavEpoch nav2{geo::geodetic_from_deg(48.86, 7.19, 900.0), {-0.1, 0.04, -1.0}};
  fr::SensorCalibration cal;
  cal.camera_to_reference_in_camera = fr::Vector<fr::Camera>(0.2, -0.1, 0.3);
  const auto eo2 = fr::eo_from_nav(nav2, cal, mapping);
  REQUIRE(eo2.ok());
  const auto back = fr::nav_from_eo(*eo2, cal, mapping);
  REQUIRE(back.ok());
  CHECK(std::abs(back->position.lat - nav2.position.lat) * 6.4e6 < 3e-9);
  CHECK(std::abs(back->position.lon - nav2.position.lon) * 6.4e6 < 3e-9);
  CHECK(std::abs(back->position.h - nav2.position.h) < 3e-9);
  CHECK(angle_diff(back->attitude.roll, -0.1) < 1e-12);
  CHECK(angle_diff(back->attitude.yaw, -1.0) < 1e-12);
}
}  // namespace iso_tests_frames_lambert_mapping_test
