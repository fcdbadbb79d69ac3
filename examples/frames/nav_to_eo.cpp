// nav_to_eo: from one GNSS/IMU epoch to the photogrammetric exterior orientation (the CAMEO step of
// thesis §7.2.3), printed in the Swiss LV95 frame (EPSG:2056, CH1903+ ellipsoidal height) and in a
// local Cartesian tangent-plane frame.
//   Estimated: nothing (a deterministic conversion).
//   Fixed:     boresight (FW1, Tab. 7.9) on a nadir mount, lever-arm camera -> antenna (§7.3.2).
//   Input:     one navigation epoch: antenna position (WGS 84) and roll/pitch/yaw w.r.t. NED.
//   Backend:   none (iso::frames, iso::geodesy).
// The EO is converted back to a navigation epoch to show the round trip.
#include <cmath>
#include <cstdio>

#include <iso/frames.hpp>
#include <iso/geodesy.hpp>

namespace fr = iso::frames;
namespace geo = iso::geodesy;

namespace {
double deg(double rad) { return iso::core::rad_to_deg(rad); }

bool print_eo(const char* name, const iso::core::Result<fr::ExteriorOrientation>& eo) {
  if (!eo.ok()) {
    std::fprintf(stderr, "%s: %s\n", name, eo.status().to_string().c_str());
    return false;
  }
  const auto opk = fr::omega_phi_kappa(*eo);
  if (!opk.ok()) {
    std::fprintf(stderr, "%s: %s\n", name, opk.status().to_string().c_str());
    return false;
  }
  const Eigen::Vector3d& x0 = eo->translation();
  std::printf("%-18s X0 = %14.4f %14.4f %10.4f m   omega %9.5f  phi %9.5f  kappa %10.5f deg\n", name, x0.x(), x0.y(),
              x0.z(), deg(opk->omega), deg(opk->phi), deg(opk->kappa));
  return true;
}
}  // namespace

int main() {
  // One epoch over the Lausanne area: antenna position and attitude from the GNSS/IMU solution.
  const fr::NavEpoch nav{geo::geodetic_from_deg(46.5217, 6.5665, 612.30),
                         {iso::core::deg_to_rad(1.20), iso::core::deg_to_rad(-2.35), iso::core::deg_to_rad(63.40)}};
  fr::SensorCalibration cal;
  cal.camera_from_body = fr::camera_from_body(fr::nadir_mounting(), iso::core::deg_to_rad(-0.021),
                                              iso::core::deg_to_rad(0.635), iso::core::deg_to_rad(0.942));
  cal.camera_to_reference_in_camera = fr::Vector<fr::Camera>(-0.433, -0.031, 0.147);  // a_CAM-ARP^c [m]

  std::printf("navigation epoch: lat %.8f deg, lon %.8f deg, h %.3f m (WGS 84), roll %.3f, pitch %.3f, yaw %.3f deg\n",
              deg(nav.position.lat), deg(nav.position.lon), nav.position.h, deg(nav.attitude.roll),
              deg(nav.attitude.pitch), deg(nav.attitude.yaw));

  const auto lv95 = fr::lv95_mapping();
  const auto eo_lv95 = fr::eo_from_nav(nav, cal, lv95);
  auto local = fr::LocalCartesianMapping::create(geo::kWgs84, geo::geodetic_from_deg(46.52, 6.565, 400.0));
  if (!local.ok()) {
    std::fprintf(stderr, "local frame: %s\n", local.status().to_string().c_str());
    return 1;
  }
  const auto eo_local = fr::eo_from_nav(nav, cal, *local);
  if (!print_eo("LV95 (EPSG:2056)", eo_lv95) || !print_eo("local ENU frame", eo_local)) return 1;

  // In LV95, kappa differs from the local frame's by the meridian convergence (plus the tilt between
  // the local frame's axes and the ENU axes at the camera, small near the origin).
  const Eigen::Vector3d camera_in_ecef = local->local_cartesian().ecef_from_local(eo_local->translation());
  const auto pp = lv95.projected_point(fr::Point<fr::Ecef>(camera_in_ecef));
  if (pp.ok())
    std::printf("LV95 meridian convergence at the camera %.5f deg, point scale %.8f\n", deg(pp->convergence), pp->scale);

  // Round trip EO -> navigation epoch.
  const auto back = fr::nav_from_eo(*eo_lv95, cal, lv95);
  if (!back.ok()) {
    std::fprintf(stderr, "nav_from_eo: %s\n", back.status().to_string().c_str());
    return 1;
  }
  const double dpos = std::hypot(back->position.lat - nav.position.lat, back->position.lon - nav.position.lon) * 6.4e6;
  std::printf("round trip LV95 -> nav: position %.2e m, height %.2e m, yaw %.2e rad\n", dpos,
              std::abs(back->position.h - nav.position.h), std::abs(back->attitude.yaw - nav.attitude.yaw));
  return (dpos < 1e-6 && std::abs(back->position.h - nav.position.h) < 1e-6) ? 0 : 1;
}
