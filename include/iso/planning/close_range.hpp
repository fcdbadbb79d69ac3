#pragma once
/// \file
/// Close-range multi-level orbits around an object (thesis §3.3.2, Fig. 3.4): n circular levels
/// around a vertical object of radius r_o and height H_o; each camera looks at the object's surface
/// point at the level's aim height z_k on its side, from the distance D, with the depression angle
/// delta below the horizon (0: horizontal views).
///   footprint at the object: W = sensor extent * D / c (along the orbit), V (vertical);
///   level spacing dz = V (1 - side overlap), n = max(1, ceil(H_o / dz)), aim heights
///   z_k = ground + H_o (k + 1/2) / n; images per orbit N = max(8, ceil(2 pi r_o / (W (1 - forward)))).
/// Camera at horizontal radius r_o + D cos(delta), height z_k + D sin(delta); image x along the
/// counter-clockwise orbit direction (kStandard) or up (kSideways).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/detail/format.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"

namespace iso::planning {

struct OrbitOptions {
  Eigen::Vector3d object_base = Eigen::Vector3d::Zero();  ///< object axis at the ground [m]
  double object_radius = 10;   ///< r_o [m]
  double object_height = 20;   ///< H_o [m]
  double distance = 15;        ///< D, camera to object surface [m]
  double depression = 0;       ///< delta [rad], in [0, pi/2)
  double forward_overlap = 0.8;
  double side_overlap = 0.6;
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
};

inline core::Result<Mission> plan_orbits(const geodesy::LocalCartesian& frame, const FrameCamera& cam, const Platform& pf,
                                         const OrbitOptions& o) {
  using detail::num;
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (core::Status s = pf.check(); !s.ok()) return s;
  if (!(o.object_radius >= 0) || !(o.object_height > 0) || !(o.distance > 0))
    return core::Status::invalid_argument("orbit: object radius " + num(o.object_radius) + " m, height " +
                                          num(o.object_height) + " m, distance " + num(o.distance) +
                                          " m (need radius >= 0, height > 0, distance > 0)");
  if (!(o.depression >= 0 && o.depression < core::kPi<double> / 2))
    return core::Status::invalid_argument("orbit: depression = " + num(o.depression) + " rad (must be in [0, pi/2))");
  if (core::Status s = detail::check_overlap("forward", o.forward_overlap); !s.ok()) return s;
  if (core::Status s = detail::check_overlap("side", o.side_overlap); !s.ok()) return s;
  const bool standard = cam.mount == CameraMount::kNadirImageXRight;
  const double w = (standard ? cam.sensor_width() : cam.sensor_height()) * o.distance / cam.principal_distance;
  const double v = (standard ? cam.sensor_height() : cam.sensor_width()) * o.distance / cam.principal_distance;
  const double dz = v * (1 - o.side_overlap);
  const int levels = std::max(1, static_cast<int>(std::ceil(o.object_height / dz - 1e-9)));
  const double base = w * (1 - o.forward_overlap);
  const int per_orbit = std::max(8, static_cast<int>(std::ceil(2 * core::kPi<double> * o.object_radius / base - 1e-9)));
  const double radius = o.object_radius + o.distance * std::cos(o.depression);
  const double arc = 2 * core::kPi<double> * radius / per_orbit;
  if (core::Status s = check_trigger_interval(cam, arc / pf.speed); !s.ok()) return s;

  Mission m;
  m.frame = frame, m.camera = cam, m.platform = pf, m.home = o.home, m.trigger_distance = arc;
  for (int k = 0; k < levels; ++k) {
    const double z_aim = o.object_base.z() + o.object_height * (k + 0.5) / levels;
    const double z_cam = z_aim + o.distance * std::sin(o.depression);
    if (z_cam - o.object_base.z() > pf.max_height)
      return core::Status::out_of_domain("orbit level " + core::to_text(k) + " at " + num(z_cam - o.object_base.z()) +
                                         " m above ground exceeds the platform's maximum " + num(pf.max_height) + " m");
    FlightParameters fp;
    fp.height = o.distance, fp.gsd = cam.pixel_size * o.distance / cam.principal_distance;
    fp.footprint = {w, v}, fp.base = base, fp.line_spacing = dz, fp.forward_overlap = o.forward_overlap;
    fp.side_overlap = o.side_overlap, fp.trigger_interval = arc / pf.speed;
    m.levels.push_back(fp);
    for (int i = 0; i < per_orbit; ++i) {
      const double th = 2 * core::kPi<double> * i / per_orbit;
      const Eigen::Vector3d r_hat(std::cos(th), std::sin(th), 0), t_hat(-std::sin(th), std::cos(th), 0);
      const Eigen::Vector3d p = o.object_base + Eigen::Vector3d(radius * r_hat.x(), radius * r_hat.y(), z_cam - o.object_base.z());
      const Eigen::Vector3d view = (-std::cos(o.depression) * r_hat - std::sin(o.depression) * Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d zc = -view, xc = t_hat, yc = zc.cross(xc);
      Eigen::Matrix3d rot;
      if (standard) rot << xc, yc, zc;
      else rot << yc, -xc, zc;
      m.exposures.push_back({p, rot, k});
      m.waypoints.push_back({p, i == 0 ? WaypointKind::kLineStart : WaypointKind::kExposure, k});
    }
    m.waypoints.push_back({m.waypoints[m.waypoints.size() - static_cast<std::size_t>(per_orbit)].position,
                           WaypointKind::kLineEnd, k});
    m.lines.push_back({m.waypoints.back().position, m.waypoints.back().position, k, 0});
  }
  return m;
}

}  // namespace iso::planning
