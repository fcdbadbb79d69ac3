#pragma once
/// \file
/// Lever-arm and boresight algebra (thesis §6.2). Lever-arms are free vectors between physical
/// points, named `<from>_to_<to>_in_<frame>`:
/// - a_CAM-IMU^c `camera_to_imu_in_camera`: projection centre -> IMU navigation centre, in c;
/// - a_IMU-ARP^b `imu_to_antenna_in_body`: IMU centre -> antenna reference point, in b;
/// - a_CAM-ARP^c `camera_to_antenna_in_camera`: projection centre -> ARP, in c (eq 4.5.1's A^c).
/// The boresight is R_b^c (`Rotation<Camera, Body>`) = exp([delta]x) M: the nominal mounting M
/// (`nominal_mounting`, default `nadir_mounting`: image x forward) and the small angle-axis
/// misalignment delta in c (`camera_from_body`), the same definition as module method's.
///
///   (6.2.1) a_CAM-ARP^c = R_b^c a_IMU-ARP^b + a_CAM-IMU^c
///   (6.2.4) a_IMU-ARP^b = R_c^b (a_CAM-ARP^c - a_CAM-IMU^c)
///   (6.2.2) a_CAM-ARP^c = R_m^c a_CAM-ARP^m,  (6.2.3) a_CAM-ARP^m = X_ARP^m - X_CAM^m
///   (2.6.3) a^b = IMU centre -> projection centre in b = -R_c^b a_CAM-IMU^c

#include <Eigen/Core>

#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/transform.hpp"
#include "iso/frames/vector.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"

namespace iso::frames {

/// Eq 6.2.1: camera -> antenna lever-arm in c from the two measured parts.
template <class T>
Vector<Camera, T> camera_to_antenna_in_camera(const Rotation<Camera, Body, T>& camera_from_body,
                                              const Vector<Body, T>& imu_to_antenna_in_body,
                                              const Vector<Camera, T>& camera_to_imu_in_camera) {
  return camera_from_body * imu_to_antenna_in_body + camera_to_imu_in_camera;
}

/// Eq 6.2.4: IMU -> antenna lever-arm in b from the camera -> antenna and camera -> IMU lever-arms.
template <class T>
Vector<Body, T> imu_to_antenna_in_body(const Rotation<Camera, Body, T>& camera_from_body,
                                       const Vector<Camera, T>& camera_to_antenna_in_camera,
                                       const Vector<Camera, T>& camera_to_imu_in_camera) {
  return camera_from_body.inverse() * (camera_to_antenna_in_camera - camera_to_imu_in_camera);
}

/// Eqs 6.2.2-6.2.3: camera -> antenna lever-arm in c from the antenna position and the exterior
/// orientation (R_c^m, X_CAM) in a Cartesian mapping frame: R_m^c (X_ARP^m - X_CAM^m).
template <class T>
Vector<Camera, T> camera_to_antenna_from_positions(const Transform<Mapping, Camera, T>& mapping_from_camera,
                                                   const Point<Mapping, T>& antenna_in_mapping) {
  return mapping_from_camera.rotation().inverse() * (antenna_in_mapping - mapping_from_camera.origin_of_from());
}

/// The lever-arm a^b of eq 2.6.3 (IMU centre -> projection centre, in b) = -R_c^b a_CAM-IMU^c.
template <class T>
Vector<Body, T> imu_to_camera_in_body(const Rotation<Camera, Body, T>& camera_from_body,
                                      const Vector<Camera, T>& camera_to_imu_in_camera) {
  return -(camera_from_body.inverse() * camera_to_imu_in_camera);
}

/// The rigid transform camera_from_body of the sensor assembly: R_b^c and the IMU centre in c
/// (= a_CAM-IMU^c). Its inverse body_from_camera holds R_c^b and the projection centre in b (a^b).
template <class T>
Transform<Camera, Body, T> camera_from_body_transform(const Rotation<Camera, Body, T>& camera_from_body,
                                                      const Vector<Camera, T>& camera_to_imu_in_camera) {
  return Transform<Camera, Body, T>(camera_from_body, Point<Camera, T>(camera_to_imu_in_camera.xyz));
}

/// The nominal mounting of a camera on the body b (x forward, y right, z down): R_b^c of the ideal
/// installation, to which the small boresight misalignment is added (`camera_from_body`). One
/// convention for the whole library (frames, method, planning, simulation, project files):
/// - kNadirImageXForward, the default (`nadir_mounting()`, `method::SystemCalibration`, the
///   simulator): camera x = body forward, camera y = body left, camera z = up (the camera looks
///   down): M = diag(1, -1, -1). The image x axis (sensor width) points along the flight.
/// - kNadirImageXRight: the camera turned 90 deg about its axis: camera x = body right, camera y =
///   body forward, z = up: M = [0 1 0; 1 0 0; 0 0 -1]. Image x across track, the image top forward
///   (planning's default, `planning::FrameCamera::mount`, for the widest strips).
enum class Mounting { kNadirImageXForward, kNadirImageXRight };

/// R_b^c of a nominal mounting (both are their own inverse).
template <class T = double>
Rotation<Camera, Body, T> nominal_mounting(Mounting mounting) {
  Eigen::Matrix<T, 3, 3> m;
  if (mounting == Mounting::kNadirImageXRight)
    m << T(0), T(1), T(0), T(1), T(0), T(0), T(0), T(0), T(-1);
  else
    m << T(1), T(0), T(0), T(0), T(-1), T(0), T(0), T(0), T(-1);
  return Rotation<Camera, Body, T>(m);
}

/// The default nominal mounting of iso: `nominal_mounting(Mounting::kNadirImageXForward)`.
template <class T = double>
Rotation<Camera, Body, T> nadir_mounting() {
  return nominal_mounting<T>(Mounting::kNadirImageXForward);
}

/// Boresight from the nominal mounting M and the small misalignment delta (angle-axis, rad, in the
/// camera frame c): R_b^c = exp([delta]x) M, the one definition of iso (`method::SystemCalibration`,
/// the adjustment's boresight block, the boresight calibration): a small positive delta_z turns
/// the camera counter-clockwise about its own z axis (x towards y) relative to the nominal one.
template <class T>
Rotation<Camera, Body, T> camera_from_body(const Rotation<Camera, Body, T>& nominal_mounting,
                                           const Eigen::Matrix<T, 3, 1>& delta_in_c) {
  const Eigen::Matrix<T, 3, 3> d = lie::rotation_from_angle_axis<T>(delta_in_c);  // R_c0^c
  return Rotation<Camera, Body, T>(d * nominal_mounting.matrix());
}
/// The same with the three components of delta (rad).
template <class T>
Rotation<Camera, Body, T> camera_from_body(const Rotation<Camera, Body, T>& nominal_mounting, const T& dx, const T& dy,
                                           const T& dz) {
  return camera_from_body(nominal_mounting, Eigen::Matrix<T, 3, 1>(dx, dy, dz));
}

}  // namespace iso::frames
