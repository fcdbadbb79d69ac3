#pragma once
/// \file
/// GNSS satellite visibility along a planned trajectory (thesis §3.4.6, Figs. 3.12-3.13): azimuth and
/// elevation of the satellites from receiver positions, the elevation mask, terrain masking by ray
/// tests against a DEM, the number of visible satellites and the dilution of precision over a time
/// window, and the best survey start time.
///
/// Conventions
/// - Azimuth from north, clockwise (towards east), in [0, 2 pi); elevation above the ellipsoid's
///   tangent plane at the receiver (local ENU of the receiver's geodetic position).
/// - DOP (single epoch, unit weights): rows of the design matrix in the receiver's ENU frame
///   g_i = [-cos el sin az, -cos el cos az, -sin el, 1], Q = (G^T G)^-1,
///   GDOP = sqrt(tr Q), PDOP = sqrt(Q_ee + Q_nn + Q_uu), HDOP = sqrt(Q_ee + Q_nn), VDOP = sqrt(Q_uu),
///   TDOP = sqrt(Q_tt) (fewer than 4 satellites or a singular geometry: no DOP).
/// - Terrain: a `frames::ElevationGrid` whose x, y, height are the east, north, up coordinates of a
///   `geodesy::LocalCartesian` frame (a tangent-plane frame: adequate for the few km of a mission).
///   A satellite is masked when the straight ray from the receiver towards it passes below the DEM
///   within the grid (sampled every `ray_step_m`, default half a grid cell).
/// - Satellite positions come from a callable `positions_at(GpsSeconds) -> Result<vector<SatellitePosition>>`
///   (`almanac_positions`, `broadcast_positions` build one); positions are ECEF of the instant and
///   are rotated by Omega_e tau for the signal travel time (first order: x(t) instead of
///   x(t - tau), < 0.001 deg in azimuth/elevation; use `ecef_at_reception` for ranging).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/time.hpp"
#include "iso/core/units.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/geodesy/local_level.hpp"
#include "iso/planning/almanac.hpp"
#include "iso/planning/gps_orbit.hpp"
#include "iso/planning/rinex_nav.hpp"

namespace iso::planning {

/// Satellite direction seen from a receiver.
struct AzEl {
  double azimuth_rad = 0;    ///< from north, clockwise, [0, 2 pi)
  double elevation_rad = 0;  ///< [-pi/2, pi/2]
  double range_m = 0;
  Eigen::Vector3d unit_in_enu = Eigen::Vector3d::Zero();  ///< receiver ENU line-of-sight unit vector
};

/// Azimuth/elevation of `x_sat_in_ecef` from a receiver at geodetic position `rx` (kWgs84).
inline core::Result<AzEl> azel(const geodesy::Geodetic<double>& rx, const Eigen::Vector3d& x_sat_in_ecef,
                               const geodesy::Ellipsoid& ell = geodesy::kWgs84) {
  Eigen::Vector3d x_rx;
  const double llh[3] = {rx.lat, rx.lon, rx.h};
  if (core::Status s = geodesy::ecef_from_geodetic(ell, llh, x_rx.data()); !s.ok()) return s.with_context("azel receiver");
  const Eigen::Vector3d d = x_sat_in_ecef - x_rx;
  const double range = d.norm();
  if (!(range > 0)) return core::Status::invalid_argument("azel: satellite coincides with the receiver");
  AzEl a;
  a.unit_in_enu = geodesy::enu_from_ecef(rx.lat, rx.lon) * (d / range);
  a.range_m = range;
  a.elevation_rad = std::asin(std::clamp(a.unit_in_enu.z(), -1.0, 1.0));
  double az = std::atan2(a.unit_in_enu.x(), a.unit_in_enu.y());
  if (az < 0) az += 2 * core::kPi<double>;
  a.azimuth_rad = az;
  return a;
}

struct Dop {
  double gdop = 0, pdop = 0, hdop = 0, vdop = 0, tdop = 0;
  int num_satellites = 0;
};

/// DOP of a set of directions (see the file comment). Errors: fewer than 4 satellites, singular
/// geometry (e.g. all satellites in one plane).
inline core::Result<Dop> dop(const std::vector<AzEl>& sats) {
  if (sats.size() < 4)
    return core::Status::rank_deficient("DOP: " + core::to_text(sats.size()) + " satellites (need >= 4)");
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  for (const auto& s : sats) {
    const Eigen::Vector4d g(-s.unit_in_enu.x(), -s.unit_in_enu.y(), -s.unit_in_enu.z(), 1.0);
    n += g * g.transpose();
  }
  Eigen::FullPivLU<Eigen::Matrix4d> lu(n);
  if (lu.rank() < 4 || lu.rcond() < 1e-12)
    return core::Status::rank_deficient("DOP: singular satellite geometry (" + core::to_text(sats.size()) + " satellites)");
  const Eigen::Matrix4d q = lu.inverse();
  Dop d;
  d.num_satellites = static_cast<int>(sats.size());
  d.gdop = std::sqrt(q.trace());
  d.pdop = std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
  d.hdop = std::sqrt(q(0, 0) + q(1, 1));
  d.vdop = std::sqrt(q(2, 2));
  d.tdop = std::sqrt(q(3, 3));
  return d;
}

/// ECEF position of one satellite (of the instant of evaluation).
struct SatellitePosition {
  int prn = 0;
  Eigen::Vector3d x_in_ecef = Eigen::Vector3d::Zero();
};

/// Healthy satellites of an almanac at time t. `near` resolves the week numbers modulo 1024
/// (defaults to t).
inline core::Result<std::vector<SatellitePosition>> almanac_positions(const Almanac& alm, core::GpsSeconds t) {
  std::vector<SatellitePosition> out;
  for (const auto& a : alm.satellites) {
    if (a.health != 0) continue;
    auto x = ecef_from_almanac(a, resolve_gps_week(a.week, t), t);
    if (!x.ok()) return x.status().with_context("almanac PRN " + core::to_text(a.prn));
    out.push_back({a.prn, *x});
  }
  return out;
}

/// Satellites with a healthy broadcast ephemeris within 2 h of t.
inline core::Result<std::vector<SatellitePosition>> broadcast_positions(const GpsNavigation& nav, core::GpsSeconds t) {
  std::vector<SatellitePosition> out;
  for (int prn : nav.prns()) {
    const GpsEphemeris* e = nav.select(prn, t);
    if (e == nullptr) continue;
    auto x = ecef_from_ephemeris(*e, t);
    if (!x.ok()) return x.status();
    out.push_back({prn, *x});
  }
  return out;
}

/// A DEM in a local tangent-plane frame, for terrain masking.
struct Terrain {
  const frames::ElevationGrid* grid = nullptr;        ///< x = east, y = north, height = up of `frame`
  const geodesy::LocalCartesian* frame = nullptr;
  double ray_step_m = 0;                              ///< <= 0: half the smaller grid spacing
};

/// True when the segment a -> b (local frame) passes below the DEM somewhere strictly between its
/// ends (sampled every `step`; the part outside the grid is not tested). Both ends are not tested
/// themselves (an antenna on the ground is not self-masked).
inline bool terrain_blocks_segment(const frames::ElevationGrid& grid, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double step) {
  const double len = (b - a).norm();
  if (!(len > 0)) return false;
  if (!(step > 0)) step = 0.5 * std::min(grid.dx(), std::abs(grid.dy()));
  const Eigen::Vector3d u = (b - a) / len;
  for (double s = step; s < len - 0.5 * step; s += step) {
    const Eigen::Vector3d p = a + s * u;
    if (p.z() > grid.max_height()) {
      if (u.z() >= 0) return false;  // above the highest node and rising
      continue;
    }
    if (!grid.contains(p.x(), p.y())) {
      // left the grid: nothing more to test when moving away from it
      const bool leaving = (p.x() < grid.x_min() && u.x() <= 0) || (p.x() > grid.x_max() && u.x() >= 0) ||
                           (p.y() < grid.y_min() && u.y() <= 0) || (p.y() > grid.y_max() && u.y() >= 0);
      if (leaving) return false;
      continue;
    }
    auto h = grid.height_at(p.x(), p.y());
    if (h.ok() && *h > p.z()) return true;
  }
  return false;
}

struct VisibilityOptions {
  double elevation_mask_rad = 10.0 * core::kPi<double> / 180.0;
  Terrain terrain;              ///< grid == nullptr: no terrain masking
  double terrain_ray_length_m = 20000.0;  ///< ray tested up to this distance (beyond any mission DEM)
  bool earth_rotation_correction = true;  ///< rotate positions by Omega_e tau (signal travel time)
};

/// One satellite seen from one receiver position.
struct SatelliteView {
  int prn = 0;
  AzEl azel;
  bool above_mask = false;
  bool terrain_masked = false;
  bool visible() const { return above_mask && !terrain_masked; }
};

/// Views of all `sats` (ECEF of the instant) from receiver `rx`. Receivers inside the DEM frame are
/// converted to local coordinates for the terrain test.
inline core::Result<std::vector<SatelliteView>> satellite_views(const std::vector<SatellitePosition>& sats,
                                                                const geodesy::Geodetic<double>& rx,
                                                                const VisibilityOptions& opt = {}) {
  Eigen::Vector3d x_rx;
  const double llh[3] = {rx.lat, rx.lon, rx.h};
  if (core::Status s = geodesy::ecef_from_geodetic(geodesy::kWgs84, llh, x_rx.data()); !s.ok()) return s.with_context("receiver");
  std::vector<SatelliteView> out;
  out.reserve(sats.size());
  for (const auto& sp : sats) {
    Eigen::Vector3d x = sp.x_in_ecef;
    if (opt.earth_rotation_correction) {
      const double th = kOmegaEarthDot * (x - x_rx).norm() / kSpeedOfLight;
      x = Eigen::Vector3d(std::cos(th) * x.x() + std::sin(th) * x.y(), -std::sin(th) * x.x() + std::cos(th) * x.y(), x.z());
    }
    auto a = azel(rx, x);
    if (!a.ok()) return a.status().with_context("PRN " + core::to_text(sp.prn));
    SatelliteView v;
    v.prn = sp.prn;
    v.azel = *a;
    v.above_mask = a->elevation_rad >= opt.elevation_mask_rad;
    if (v.above_mask && opt.terrain.grid != nullptr && opt.terrain.frame != nullptr) {
      const Eigen::Vector3d p = opt.terrain.frame->local_from_ecef(x_rx);
      const Eigen::Vector3d dir = opt.terrain.frame->rotation_local_from_ecef() * (x - x_rx).normalized();
      v.terrain_masked =
          terrain_blocks_segment(*opt.terrain.grid, p, p + opt.terrain_ray_length_m * dir, opt.terrain.ray_step_m);
    }
    out.push_back(v);
  }
  return out;
}

/// Visibility summary of one epoch at one receiver position.
struct EpochVisibility {
  core::GpsSeconds t;
  int num_visible = 0;
  bool has_dop = false;
  Dop dop;  ///< of the visible satellites (valid when has_dop)
  std::vector<SatelliteView> satellites;
};

inline core::Result<EpochVisibility> epoch_visibility(const std::vector<SatellitePosition>& sats, core::GpsSeconds t,
                                                      const geodesy::Geodetic<double>& rx, const VisibilityOptions& opt = {}) {
  auto views = satellite_views(sats, rx, opt);
  if (!views.ok()) return views.status();
  EpochVisibility ev;
  ev.t = t;
  std::vector<AzEl> vis;
  for (const auto& v : *views)
    if (v.visible()) vis.push_back(v.azel);
  ev.num_visible = static_cast<int>(vis.size());
  auto d = dop(vis);
  if (d.ok()) {
    ev.has_dop = true;
    ev.dop = *d;
  }
  ev.satellites = std::move(*views);
  return ev;
}

/// A trajectory sample: receiver position and its time offset from the mission start.
struct TrajectorySample {
  double t_offset_s = 0;
  geodesy::Geodetic<double> position;
};

/// Worst case over a trajectory flown from `start`: the minimum visible count and the maximum
/// PDOP/GDOP over all samples (infinite DOP when a sample has fewer than 4 usable satellites).
struct MissionVisibility {
  core::GpsSeconds start;
  int min_visible = std::numeric_limits<int>::max();
  double max_pdop = 0, max_gdop = 0, max_hdop = 0, max_vdop = 0;
  int worst_sample = -1;  ///< index of the sample with the minimum count
};

template <class PositionsAt>
core::Result<MissionVisibility> mission_visibility(PositionsAt&& positions_at, core::GpsSeconds start,
                                                   const std::vector<TrajectorySample>& path,
                                                   const VisibilityOptions& opt = {}) {
  if (path.empty()) return core::Status::invalid_argument("mission visibility: empty trajectory");
  MissionVisibility mv;
  mv.start = start;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const core::GpsSeconds t = start + path[k].t_offset_s;
    core::Result<std::vector<SatellitePosition>> sats = positions_at(t);
    if (!sats.ok()) return sats.status();
    auto ev = epoch_visibility(*sats, t, path[k].position, opt);
    if (!ev.ok()) return ev.status().with_context("trajectory sample " + core::to_text(k));
    if (ev->num_visible < mv.min_visible) mv.min_visible = ev->num_visible, mv.worst_sample = static_cast<int>(k);
    mv.max_pdop = std::max(mv.max_pdop, ev->has_dop ? ev->dop.pdop : inf);
    mv.max_gdop = std::max(mv.max_gdop, ev->has_dop ? ev->dop.gdop : inf);
    mv.max_hdop = std::max(mv.max_hdop, ev->has_dop ? ev->dop.hdop : inf);
    mv.max_vdop = std::max(mv.max_vdop, ev->has_dop ? ev->dop.vdop : inf);
  }
  return mv;
}

/// Visibility at one receiver position over [t0, t1] every `step_s` (the curves of Fig. 3.13).
template <class PositionsAt>
core::Result<std::vector<EpochVisibility>> visibility_window(PositionsAt&& positions_at, core::GpsSeconds t0,
                                                             core::GpsSeconds t1, double step_s,
                                                             const geodesy::Geodetic<double>& rx,
                                                             const VisibilityOptions& opt = {}) {
  if (!(step_s > 0) || !(t0.s <= t1.s))
    return core::Status::invalid_argument("visibility window: step " + core::to_text(step_s) +
                                          " s must be > 0 and t0 <= t1 (span " + core::to_text(t1 - t0) + " s)");
  std::vector<EpochVisibility> out;
  const int n = static_cast<int>(std::floor((t1 - t0) / step_s + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    const core::GpsSeconds t = t0 + k * step_s;
    core::Result<std::vector<SatellitePosition>> sats = positions_at(t);
    if (!sats.ok()) return sats.status();
    auto ev = epoch_visibility(*sats, t, rx, opt);
    if (!ev.ok()) return ev.status();
    out.push_back(std::move(*ev));
  }
  return out;
}

/// Best survey start in [t0, t1] (candidates every `step_s`) for a trajectory: maximise the minimum
/// visible count over the mission, then minimise the maximum PDOP. Returns all candidates' worst
/// cases too (ascending start time) when `all` is given.
template <class PositionsAt>
core::Result<MissionVisibility> best_start_time(PositionsAt&& positions_at, core::GpsSeconds t0, core::GpsSeconds t1,
                                                double step_s, const std::vector<TrajectorySample>& path,
                                                const VisibilityOptions& opt = {},
                                                std::vector<MissionVisibility>* all = nullptr) {
  if (!(step_s > 0) || !(t0.s <= t1.s))
    return core::Status::invalid_argument("best start time: step " + core::to_text(step_s) +
                                          " s must be > 0 and t0 <= t1 (span " + core::to_text(t1 - t0) + " s)");
  const int n = static_cast<int>(std::floor((t1 - t0) / step_s + 1e-9)) + 1;
  MissionVisibility best;
  bool have = false;
  for (int k = 0; k < n; ++k) {
    auto mv = mission_visibility(positions_at, t0 + k * step_s, path, opt);
    if (!mv.ok()) return mv.status();
    if (all != nullptr) all->push_back(*mv);
    if (!have || mv->min_visible > best.min_visible ||
        (mv->min_visible == best.min_visible && mv->max_pdop < best.max_pdop)) {
      best = *mv;
      have = true;
    }
  }
  return best;
}

}  // namespace iso::planning
