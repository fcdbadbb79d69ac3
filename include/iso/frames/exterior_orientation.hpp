#pragma once
/// \file
/// From navigation to photogrammetric exterior orientation and back (the role of CAMEO in §7.2.3).
///
/// Inputs of one GNSS/IMU epoch (`NavEpoch`): geodetic position of the navigation reference point
/// (IMU centre or antenna reference point) on the mapping frame's ellipsoid, and roll/pitch/yaw of
/// the body frame w.r.t. NED at that position (eqs 2.6.1-2.6.2). The sensor calibration
/// (`SensorCalibration`) holds the boresight R_b^c and the lever-arm a^c from the projection centre
/// to the navigation reference point in the camera frame (a_CAM-IMU^c, or a_CAM-ARP^c of eq 6.2.1).
///
///   R_c^m = R_e^m(X_CAM) R_NED^e(X_REF) R_b^NED(r, p, y) R_c^b
///   X_CAM^e = X_REF^e - R_c^e a^c            (eq 4.5.1 solved for the projection centre)
///   X0 = m(X_CAM^e),  (ω, φ, κ) = to_opk(R_c^m)
///
/// In a projected mapping frame R_e^m contains the meridian convergence at the projection centre
/// (ProjectedMapping), so κ differs from the local-level heading by γ. `nav_from_eo` inverts all
/// steps exactly (round trip to 1e-9 m / 1e-12 rad). Double precision (a boundary operation).

#include <Eigen/Core>
#include <cmath>

#include "iso/core/status.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/transform.hpp"
#include "iso/frames/vector.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_level.hpp"
#include "iso/lie/gimbal_lock.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"

namespace iso::frames {

/// One navigation epoch: position of the reference point and attitude of b w.r.t. NED there.
struct NavEpoch {
  geodesy::Geodetic<double> position;  ///< lat, lon [rad], ellipsoidal h [m]
  lie::RpyNed<double> attitude{0, 0, 0};  ///< roll, pitch, yaw [rad] of b w.r.t. NED at `position`
};

/// Boresight and lever-arm of the camera w.r.t. the navigation system.
struct SensorCalibration {
  Rotation<Camera, Body> camera_from_body = nadir_mounting();  ///< R_b^c (mounting x boresight)
  Vector<Camera> camera_to_reference_in_camera;              ///< a^c: projection centre -> nav reference point, in c [m]
};

/// Photogrammetric exterior orientation: R_c^m and the projection centre X0 (origin of c in m).
using ExteriorOrientation = Transform<Mapping, Camera, double>;

/// EO from the projection centre and omega-phi-kappa (eq 4.2.2).
inline ExteriorOrientation exterior_orientation_from_opk(const Point<Mapping>& projection_centre, double omega,
                                                         double phi, double kappa) {
  return ExteriorOrientation(Rotation<Mapping, Camera>(lie::from_opk(omega, phi, kappa)), projection_centre);
}

/// Omega-phi-kappa of an EO (eq 4.2.2); gimbal lock per lie::to_opk.
inline core::Result<lie::Opk<double>> omega_phi_kappa(const ExteriorOrientation& eo,
                                                      lie::GimbalLock policy = lie::GimbalLock::kChooseZero) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = eo.rotation().matrix();
  lie::Opk<double> a{0, 0, 0};
  if (core::Status s = lie::to_opk(r.data(), &a, policy); !s.ok()) return s;
  return a;
}

namespace detail {
inline core::Status check_nav(const NavEpoch& nav) {
  const lie::RpyNed<double>& a = nav.attitude;
  if (!std::isfinite(a.roll) || !std::isfinite(a.pitch) || !std::isfinite(a.yaw))
    return core::Status::invalid_argument("navigation attitude (roll, pitch, yaw) is not finite");
  return {};
}
inline Eigen::Matrix3d ned_from_body(const lie::RpyNed<double>& a) {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r;
  lie::from_rpy_ned(a.roll, a.pitch, a.yaw, r.data());
  return r;
}
}  // namespace detail

/// Nav epoch -> EO in `mapping` (LocalCartesianMapping, ProjectedMapping<...>). Errors: invalid
/// attitude, geodetic domain (latitude, NaN), projection domain — each named in the status.
template <class MappingFrame>
core::Result<ExteriorOrientation> eo_from_nav(const NavEpoch& nav, const SensorCalibration& cal,
                                              const MappingFrame& mapping) {
  if (core::Status s = detail::check_nav(nav); !s.ok()) return s.with_context("eo_from_nav");
  const double llh[3] = {nav.position.lat, nav.position.lon, nav.position.h};
  Point<Ecef> ref;
  if (core::Status s = geodesy::ecef_from_geodetic(mapping.ellipsoid(), llh, ref.xyz.data()); !s.ok())
    return s.with_context("eo_from_nav: navigation position");
  const Rotation<Ecef, LocalLevelNed> ecef_from_ned =
      Rotation<LocalLevelNed, Ecef>(geodesy::ned_from_ecef(llh[0], llh[1])).inverse();
  const Rotation<LocalLevelNed, Body> ned_from_body(detail::ned_from_body(nav.attitude));
  const Rotation<Ecef, Camera> ecef_from_camera = ecef_from_ned * ned_from_body * cal.camera_from_body.inverse();
  const Point<Ecef> cam = ref - ecef_from_camera * cal.camera_to_reference_in_camera;
  auto m_from_e = mapping.rotation_at(cam);
  if (!m_from_e.ok()) return core::Status(m_from_e.status()).with_context("eo_from_nav: projection centre");
  auto x0 = mapping.mapping_from_ecef(cam);
  if (!x0.ok()) return core::Status(x0.status()).with_context("eo_from_nav: projection centre");
  return ExteriorOrientation(*m_from_e * ecef_from_camera, *x0);
}

/// EO in `mapping` -> nav epoch (position of the reference point, roll/pitch/yaw w.r.t. NED there).
/// At pitch = +-90 deg the roll is set to 0 (lie::GimbalLock::kChooseZero).
template <class MappingFrame>
core::Result<NavEpoch> nav_from_eo(const ExteriorOrientation& eo, const SensorCalibration& cal,
                                   const MappingFrame& mapping) {
  if (!eo.translation().allFinite() || !eo.rotation().matrix().allFinite())
    return core::Status::invalid_argument("nav_from_eo: exterior orientation is not finite");
  auto cam = mapping.ecef_from_mapping(eo.origin_of_from());
  if (!cam.ok()) return core::Status(cam.status()).with_context("nav_from_eo: projection centre");
  auto m_from_e = mapping.rotation_at(*cam);
  if (!m_from_e.ok()) return core::Status(m_from_e.status()).with_context("nav_from_eo: projection centre");
  const Rotation<Ecef, Camera> ecef_from_camera = m_from_e->inverse() * eo.rotation();
  const Point<Ecef> ref = *cam + ecef_from_camera * cal.camera_to_reference_in_camera;
  NavEpoch nav;
  double llh[3];
  if (core::Status s = geodesy::geodetic_from_ecef(mapping.ellipsoid(), ref.xyz.data(), llh); !s.ok())
    return s.with_context("nav_from_eo: navigation reference point");
  nav.position = {llh[0], llh[1], llh[2]};
  const Rotation<LocalLevelNed, Ecef> ned_from_ecef(geodesy::ned_from_ecef(llh[0], llh[1]));
  const Rotation<LocalLevelNed, Body> ned_from_body = ned_from_ecef * ecef_from_camera * cal.camera_from_body;
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = ned_from_body.matrix();
  if (core::Status s = lie::to_rpy_ned(r.data(), &nav.attitude); !s.ok()) return s.with_context("nav_from_eo");
  return nav;
}

}  // namespace iso::frames
