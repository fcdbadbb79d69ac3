#include <doctest/doctest.h>

#include "iso/lie/so3.hpp"
#include "iso/method/image_block.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "iso/frames/lever_arm.hpp"
#include "iso/lie/opk.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_lever_arm_test {

namespace fr = iso::frames;
using fr::Body;
using fr::Camera;
using fr::Mapping;

namespace {
constexpr double kDeg = 3.141592653589793 / 180.0;
// FW1 boresight (THESIS-NOTES §9) on a nadir mount.
fr::Rotation<Camera, Body> fw1_boresight() {
  return fr::camera_from_body(fr::nadir_mounting(), -0.021 * kDeg, 0.635 * kDeg, 0.942 * kDeg);
}
}  // namespace

TEST_CASE("lever-arm: eq 6.2.1 and eq 6.2.4 are inverse to each other") {
  const auto r_cb = fw1_boresight();
  const fr::Vector<Body> imu_to_arp(0.12, -0.03, -0.25);
  const fr::Vector<Camera> cam_to_imu(0.021, -0.004, 0.035);
  const fr::Vector<Camera> cam_to_arp = fr::camera_to_antenna_in_camera(r_cb, imu_to_arp, cam_to_imu);
  const fr::Vector<Body> back = fr::imu_to_antenna_in_body(r_cb, cam_to_arp, cam_to_imu);
  CHECK((back - imu_to_arp).norm() < 1e-15);
  // and the other way round
  const fr::Vector<Camera> fw_cam_to_arp(-0.433, -0.031, 0.147);  // §7.3.2
  const fr::Vector<Body> ib = fr::imu_to_antenna_in_body(r_cb, fw_cam_to_arp, cam_to_imu);
  CHECK((fr::camera_to_antenna_in_camera(r_cb, ib, cam_to_imu) - fw_cam_to_arp).norm() < 1e-15);
}

TEST_CASE("lever-arm: eqs 6.2.1 and 6.2.2-6.2.3 agree on a simulated sensor assembly") {
  // Truth: IMU centre, its attitude, and the positions of the camera and antenna built from points.
  const fr::Point<Mapping> imu(1000.0, 2000.0, 500.0);
  const fr::Rotation<Mapping, Body> r_mb(iso::lie::from_opk(0.02, -0.03, 1.3));
  const auto r_cb = fw1_boresight();
  const fr::Vector<Body> imu_to_cam_b(0.05, 0.02, 0.10);   // a^b of eq 2.6.3
  const fr::Vector<Body> imu_to_arp_b(-0.30, 0.01, -0.40);  // a_IMU-ARP^b
  const fr::Point<Mapping> cam = imu + r_mb * imu_to_cam_b;
  const fr::Point<Mapping> arp = imu + r_mb * imu_to_arp_b;
  const fr::Rotation<Mapping, Camera> r_mc = r_mb * r_cb.inverse();
  const fr::Transform<Mapping, Camera> eo(r_mc, cam);
  // a_CAM-IMU^c from the truth: R_m^c (X_IMU - X_CAM)
  const fr::Vector<Camera> cam_to_imu_c = r_mc.inverse() * (imu - cam);
  CHECK((fr::imu_to_camera_in_body(r_cb, cam_to_imu_c) - imu_to_cam_b).norm() < 1e-12);
  const fr::Vector<Camera> from_positions = fr::camera_to_antenna_from_positions(eo, arp);   // eqs 6.2.2-6.2.3
  const fr::Vector<Camera> from_parts = fr::camera_to_antenna_in_camera(r_cb, imu_to_arp_b, cam_to_imu_c);  // 6.2.1
  CHECK((from_positions - from_parts).norm() < 1e-12);
}

TEST_CASE("lever-arm: boresight and lever-arm composed both ways give the identity") {
  const auto r_cb = fw1_boresight();
  const fr::Transform<Camera, Body> c_from_b = fr::camera_from_body_transform(r_cb, fr::Vector<Camera>(0.021, -0.004, 0.035));
  const fr::Transform<Camera, Camera> id_c = c_from_b * c_from_b.inverse();
  const fr::Transform<Body, Body> id_b = c_from_b.inverse() * c_from_b;
  CHECK((id_c.rotation().matrix() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(id_c.translation().norm() < 1e-16);
  CHECK((id_b.rotation().matrix() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(id_b.translation().norm() < 1e-16);
  // the IMU centre (body origin) sits at a_CAM-IMU^c in the camera frame; the camera origin at a^b
  CHECK(((c_from_b * fr::Point<Body>()).xyz - Eigen::Vector3d(0.021, -0.004, 0.035)).norm() < 1e-16);
  const fr::Vector<Body> ab = fr::imu_to_camera_in_body(r_cb, fr::Vector<Camera>(0.021, -0.004, 0.035));
  CHECK(((c_from_b.inverse() * fr::Point<Camera>()).xyz - ab.xyz).norm() < 1e-16);
}

TEST_CASE("lever-arm: the one nominal mounting convention looks down, image x forward by default") {
  const auto m = fr::nadir_mounting();
  const fr::Vector<Body> down(0, 0, 1), forward(1, 0, 0), right(0, 1, 0);
  CHECK(((m * down).xyz - Eigen::Vector3d(0, 0, -1)).norm() == 0.0);     // viewing direction -z_c = down
  CHECK(((m * forward).xyz - Eigen::Vector3d(1, 0, 0)).norm() == 0.0);   // image x = forward
  CHECK(((m * right).xyz - Eigen::Vector3d(0, -1, 0)).norm() == 0.0);    // image y = left
  CHECK(std::abs(m.matrix().determinant() - 1.0) < 1e-15);
  // the block's default mounting is this one (one definition for frames, method, simulation)
  CHECK(m.matrix() == iso::method::SystemCalibration{}.nominal_c_from_b);
  // turned 90 deg about the optical axis: image x right, image top forward
  const auto r = fr::nominal_mounting(fr::Mounting::kNadirImageXRight);
  CHECK(((r * forward).xyz - Eigen::Vector3d(0, 1, 0)).norm() == 0.0);
  CHECK(((r * right).xyz - Eigen::Vector3d(1, 0, 0)).norm() == 0.0);
  CHECK(((r * down).xyz - Eigen::Vector3d(0, 0, -1)).norm() == 0.0);
  // the boresight R_b^c = exp([delta]x) M, as method's: a small delta_z turns image x towards y
  const auto b = fr::camera_from_body(m, 0.0, 0.0, 0.01);
  const Eigen::Matrix3d r_c_c0 = b.matrix() * m.matrix().transpose();  // exp([delta]x)
  CHECK(std::abs(r_c_c0(1, 0) - std::sin(0.01)) < 1e-16);
  CHECK(std::abs(r_c_c0(2, 2) - 1.0) < 1e-16);
  const Eigen::Vector3d delta(-0.021 * kDeg, 0.635 * kDeg, 0.942 * kDeg);
  iso::method::SystemCalibration sys;
  sys.boresight_delta = delta;
  const Eigen::Matrix3d method_c_from_b = iso::lie::rotation_from_angle_axis<double>(sys.boresight_delta) * sys.nominal_c_from_b;
  CHECK((fr::camera_from_body(m, Eigen::Vector3d(delta)).matrix() - method_c_from_b).norm() < 1e-16);
}
}  // namespace iso_tests_frames_lever_arm_test
