// One mounting and boresight convention for frames, method, simulation and planning: R_b^c =
// exp([delta]x) M with M = frames::nominal_mounting (default: image x forward). The same
// navigation sample gives the same EO through frames::eo_from_nav and through the block's model;
// a small boresight angle has the same sign in every module; a planned exposure is the EO of a
// block with the planning camera's mounting, without conversion.
#include <doctest/doctest.h>

#include <cmath>

#include "iso/frames/exterior_orientation.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/frames/local_cartesian_mapping.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/simulation/block_simulator.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_mounting_convention_test {

namespace fr = iso::frames;
namespace m = iso::method;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST_CASE("mounting: the simulator's (method's) boresight and frames' camera_from_body are one rotation") {
  auto o = *iso::simulation::preset("cr1");
  o.boresight_delta_rad = Eigen::Vector3d(0.3 * kDeg, -0.2 * kDeg, 1.5 * kDeg);  // a clear kappa
  o.imu_attitude_sigma_rad = 0.0;
  auto s = iso::simulation::simulate(o);
  REQUIRE(s.ok());
  const auto c_from_b = fr::camera_from_body(fr::nadir_mounting(), Eigen::Vector3d(o.boresight_delta_rad));
  CHECK((s->truth.system.nominal_c_from_b - fr::nadir_mounting().matrix()).norm() == 0.0);
  for (const auto& a : s->truth.aerial) {
    // the IMU attitude of the truth block, R_b^m, and the true EO R_c^m = R_b^m (R_b^c)^T
    const Eigen::Matrix3d r_cm = iso::lie::rotation_from_angle_axis<double>(s->truth.images[static_cast<std::size_t>(a.image)].w_m_from_c);
    CHECK((a.m_from_b * c_from_b.matrix().transpose() - r_cm).norm() < 1e-12);
  }
  // the sign: a positive delta_z turns the camera's x axis towards its y axis (about the optical axis)
  const Eigen::Matrix3d r_c0_c = fr::camera_from_body(fr::nadir_mounting(), 0.0, 0.0, 0.01).matrix() *
                                 fr::nadir_mounting().matrix().transpose();
  CHECK(r_c0_c(1, 0) > 0);
}

TEST_CASE("mounting: eo_from_nav and the block's model give the same EO for one navigation sample") {
  const auto lc = iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(46.5, 6.6, 400));
  REQUIRE(lc.ok());
  const fr::LocalCartesianMapping mapping(*lc);
  fr::NavEpoch nav;
  nav.position = iso::geodesy::geodetic_from_deg(46.5004, 6.6007, 520);
  nav.attitude = {2.0 * kDeg, -1.5 * kDeg, 37.0 * kDeg};
  const Eigen::Vector3d delta(-0.021 * kDeg, 0.635 * kDeg, 0.942 * kDeg);
  const Eigen::Vector3d lever(-0.433, -0.031, 0.147);  // A^c: projection centre -> antenna
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::camera_from_body(fr::nadir_mounting(), delta);
  cal.camera_to_reference_in_camera = fr::Vector<fr::Camera>(lever);
  auto eo = fr::eo_from_nav(nav, cal, mapping);
  REQUIRE(eo.ok());
  // the block's model: R_b^m from the same attitude (R_NED^m at the antenna), R_c^m = R_b^m
  // (exp([delta]x) M)^T with the SystemCalibration of method, X0 = antenna - R_c^m A^c (eq 4.5.1)
  m::SystemCalibration sys;
  sys.boresight_delta = delta;
  sys.lever_arm_in_c = lever;
  const double llh[3] = {nav.position.lat, nav.position.lon, nav.position.h};
  fr::Point<fr::Ecef> antenna;
  REQUIRE(iso::geodesy::ecef_from_geodetic(mapping.ellipsoid(), llh, antenna.xyz.data()).ok());
  auto m_from_e = mapping.rotation_at(antenna);
  REQUIRE(m_from_e.ok());
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> ned_from_b;
  iso::lie::from_rpy_ned(nav.attitude.roll, nav.attitude.pitch, nav.attitude.yaw, ned_from_b.data());
  const Eigen::Matrix3d m_from_b = m_from_e->matrix() * iso::geodesy::ned_from_ecef(llh[0], llh[1]).transpose() * ned_from_b;
  const Eigen::Matrix3d c_from_b = iso::lie::rotation_from_angle_axis<double>(sys.boresight_delta) * sys.nominal_c_from_b;
  const Eigen::Matrix3d r_cm = m_from_b * c_from_b.transpose();
  auto antenna_m = mapping.mapping_from_ecef(antenna);
  REQUIRE(antenna_m.ok());
  const Eigen::Vector3d x0 = antenna_m->xyz - r_cm * sys.lever_arm_in_c;
  // the local-level rotation changes between antenna and projection centre by < 1e-7 rad here
  CHECK((eo->rotation().matrix() - r_cm).norm() < 1e-7);
  CHECK((eo->translation() - x0).norm() < 1e-6);
}

TEST_CASE("mounting: a planned exposure is the EO of a block with the planning camera's mounting") {
  for (const auto mount : {fr::Mounting::kNadirImageXRight, fr::Mounting::kNadirImageXForward}) {
    const double heading = 30.0 * kDeg;  // azimuth from north, clockwise
    const Eigen::Vector2d u(std::sin(heading), std::cos(heading));
    const Eigen::Matrix3d r_cm = iso::planning::detail::nadir_attitude(u, mount);
    // level body flying along u in ENU: x forward, y right, z down
    Eigen::Matrix3d m_from_b;
    m_from_b.col(0) = Eigen::Vector3d(u.x(), u.y(), 0);
    m_from_b.col(1) = Eigen::Vector3d(u.y(), -u.x(), 0);
    m_from_b.col(2) = Eigen::Vector3d(0, 0, -1);
    m::SystemCalibration sys;
    sys.nominal_c_from_b = fr::nominal_mounting(mount).matrix();
    CHECK((r_cm - m_from_b * sys.nominal_c_from_b.transpose()).norm() < 1e-15);
    CHECK(std::abs(r_cm.determinant() - 1.0) < 1e-15);
    CHECK(r_cm(2, 2) == doctest::Approx(1.0));  // camera z up: looks down
  }
  // the default block mounting is the planning mount "sideways" (image x forward)
  CHECK(m::SystemCalibration{}.nominal_c_from_b == fr::nominal_mounting(fr::Mounting::kNadirImageXForward).matrix());
}

}  // namespace iso_tests_method_mounting_convention_test
