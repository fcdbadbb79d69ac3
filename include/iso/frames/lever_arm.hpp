#pragma once
/// \file
/// Lever-arm and boresight algebra (thesis §6.2). Lever-arms are free vectors between physical
/// points, named `<from>_to_<to>_in_<frame>`:
/// - a_CAM-IMU^c `camera_to_imu_in_camera`: projection centre -> IMU navigation centre, in c;
/// - a_IMU-ARP^b `imu_to_antenna_in_body`: IMU centre -> antenna reference point, in b;
/// - a_CAM-ARP^c `camera_to_antenna_in_camera`: projection centre -> ARP, in c (eq 4.5.1's A^c).
/// The boresight is R_b^c (`Rotation<Camera, Body>`); a nominal mounting (e.g. `nadir_mounting`)
/// times a small misalignment gives it (`camera_from_body`).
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

/// Nominal mounting of a nadir-looking camera: camera x = body right (y_b), camera y = body forward
/// (x_b), camera z = body up (-z_b), so the camera looks down and the top of the image points along
/// the flight direction. R_b^c = [0 1 0; 1 0 0; 0 0 -1] (symmetric, its own inverse).
template <class T = double>
Rotation<Camera, Body, T> nadir_mounting() {
  Eigen::Matrix<T, 3, 3> m;
  m << T(0), T(1), T(0), T(1), T(0), T(0), T(0), T(0), T(-1);
  return Rotation<Camera, Body, T>(m);
}

/// Boresight R_b^c from a nominal mounting R_b^c0 and small misalignment angles (rad) about the
/// nominal camera axes: R_c^b = (R_b^c0)ᵀ from_opk(ex, ey, ez), i.e. the actual camera frame is the
/// nominal one rotated by Rx(ex) Ry(ey) Rz(ez).
template <class T>
Rotation<Camera, Body, T> camera_from_body(const Rotation<Camera, Body, T>& nominal_mounting, const T& ex, const T& ey,
                                           const T& ez) {
  const Eigen::Matrix<T, 3, 3> d = lie::from_opk(ex, ey, ez);  // R_c^c0
  return Rotation<Camera, Body, T>(d.transpose() * nominal_mounting.matrix());
}

}  // namespace iso::frames
