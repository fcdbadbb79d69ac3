#pragma once
/// \file
/// Corridor flights (thesis §2.8.4, Fig. 2.20): 1-3 strips parallel to a centreline polyline, offset
/// by the line spacing (strip k at (k - (n - 1) / 2) * spacing to the right of the centreline, mitred
/// at the vertices), exposures every base along each strip from half a footprint before the start to
/// half a footprint after the end, strips flown alternately forward and back, smoothed turns between
/// them for fixed wings.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/detail/format.hpp"
#include "iso/planning/detail/turns.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"

namespace iso::planning {

struct CorridorOptions {
  int strips = 0;        ///< 1..3; 0: the fewest strips whose coverage (n - 1) spacing + W >= width
  double width = 0;      ///< corridor width to cover when strips = 0 [m]
  double overshoot = 0;  ///< run-in/run-out [m]
  TurnStyle turns = TurnStyle::kSmoothed;
  double ground_z = 0;   ///< flat ground height [m]
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
  double max_turn_step = core::deg_to_rad(15.0);
};

/// Number of strips for a corridor `width` [m] at the level `fp`: the smallest n with
/// (n - 1) line_spacing + footprint.across >= width; out_of_domain above 3 (names width and spacing).
inline core::Result<int> corridor_strips(const FlightParameters& fp, double width) {
  using detail::num;
  if (!(width > 0)) return core::Status::invalid_argument("corridor width = " + num(width) + " m (must be > 0)");
  const int n = width <= fp.footprint.across ? 1
                                             : static_cast<int>(std::ceil((width - fp.footprint.across) / fp.line_spacing - 1e-9)) + 1;
  if (n > 3)
    return core::Status::out_of_domain("corridor width " + num(width) + " m needs " + core::to_text(n) +
                                       " strips at line spacing " + num(fp.line_spacing) + " m and footprint " +
                                       num(fp.footprint.across) + " m (at most 3: plan a block)");
  return n;
}

namespace detail {
/// Polyline offset by `t` to the right (mitred joints).
inline std::vector<Eigen::Vector2d> offset_polyline(const std::vector<Eigen::Vector2d>& p, double t) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t n = p.size();
  auto right = [&](std::size_t i) {
    const Eigen::Vector2d d = (p[i + 1] - p[i]).normalized();
    return Eigen::Vector2d(d.y(), -d.x());
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) { out.push_back(p[0] + t * right(0)); continue; }
    if (i == n - 1) { out.push_back(p[i] + t * right(i - 1)); continue; }
    const Eigen::Vector2d n1 = right(i - 1), n2 = right(i), m = (n1 + n2).normalized();
    out.push_back(p[i] + t / std::max(m.dot(n1), 0.2) * m);
  }
  return out;
}
}  // namespace detail

/// Plan a corridor along `centreline` (mission frame, >= 2 points, consecutive points distinct).
inline core::Result<Mission> plan_corridor(const geodesy::LocalCartesian& frame, const std::vector<Eigen::Vector2d>& centreline,
                                           const FrameCamera& cam, const Platform& pf, const FlightParameters& fp,
                                           const CorridorOptions& opt = {}) {
  using detail::num;
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (core::Status s = pf.check(); !s.ok()) return s;
  if (centreline.size() < 2)
    return core::Status::invalid_argument("corridor centreline has " + core::to_text(centreline.size()) +
                                          " points (need >= 2)");
  for (std::size_t i = 0; i < centreline.size(); ++i) {
    if (!centreline[i].allFinite()) return core::Status::invalid_argument("corridor centreline: point " + core::to_text(i) + " is not finite");
    if (i > 0 && (centreline[i] - centreline[i - 1]).norm() == 0)
      return core::Status::invalid_argument("corridor centreline: points " + core::to_text(i - 1) + " and " +
                                            core::to_text(i) + " coincide");
  }
  int strips = opt.strips;
  if (strips == 0) {
    auto n = corridor_strips(fp, opt.width);
    if (!n.ok()) return n.status();
    strips = *n;
  }
  if (strips < 1 || strips > 3)
    return core::Status::invalid_argument("corridor strips = " + core::to_text(strips) + " (must be 1, 2 or 3)");
  if (core::Status s = check_trigger_interval(cam, fp.base / pf.speed); !s.ok()) return s;
  if (fp.height < pf.min_height || fp.height > pf.max_height)
    return core::Status::out_of_domain("corridor height " + num(fp.height) + " m outside the platform's limits [" +
                                       num(pf.min_height) + ", " + num(pf.max_height) + "] m");

  Mission m;
  m.frame = frame, m.camera = cam, m.platform = pf, m.home = opt.home, m.levels = {fp}, m.trigger_distance = fp.base;
  const double z = opt.ground_z + fp.height;
  for (int k = 0; k < strips; ++k) {
    auto path = detail::offset_polyline(centreline, (k - 0.5 * (strips - 1)) * fp.line_spacing);
    if (k % 2 == 1) std::reverse(path.begin(), path.end());
    // Extend both ends by half a footprint along the end segments.
    const Eigen::Vector2d d0 = (path[1] - path[0]).normalized();
    const Eigen::Vector2d d1 = (path[path.size() - 1] - path[path.size() - 2]).normalized();
    path.front() -= 0.5 * fp.footprint.along * d0;
    path.back() += 0.5 * fp.footprint.along * d1;
    double len = 0;
    for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
    const int shots = static_cast<int>(std::ceil(len / fp.base - 1e-9)) + 1;
    const double step = len / (shots - 1);
    std::size_t seg = 0;
    double seg_start = 0;
    for (int s = 0; s < shots; ++s) {
      const double at = std::min(s * step, len);
      while (seg + 2 < path.size() && seg_start + (path[seg + 1] - path[seg]).norm() < at)
        seg_start += (path[seg + 1] - path[seg]).norm(), ++seg;
      const Eigen::Vector2d u = (path[seg + 1] - path[seg]).normalized();
      const Eigen::Vector2d p = path[seg] + (at - seg_start) * u;
      m.exposures.push_back({Eigen::Vector3d(p.x(), p.y(), z), detail::nadir_attitude(u, cam.mount), k});
    }
    const Eigen::Vector3d start(path.front().x() - opt.overshoot * d0.x(), path.front().y() - opt.overshoot * d0.y(), z);
    const Eigen::Vector3d end(path.back().x() + opt.overshoot * d1.x(), path.back().y() + opt.overshoot * d1.y(), z);
    if (k > 0 && opt.turns == TurnStyle::kSmoothed) {
      const Eigen::Vector2d ua = (m.waypoints.back().position - m.waypoints[m.waypoints.size() - 2].position).head<2>().normalized();
      detail::append_turn(m.waypoints, ua, start, d0, pf.turn_radius(), opt.max_turn_step, k);
    }
    m.waypoints.push_back({start, WaypointKind::kLineStart, k});
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
      m.waypoints.push_back({Eigen::Vector3d(path[i].x(), path[i].y(), z), WaypointKind::kTransit, k});
    m.waypoints.push_back({end, WaypointKind::kLineEnd, k});
    const double heading = std::atan2(d0.x(), d0.y());
    m.lines.push_back({Eigen::Vector3d(path.front().x(), path.front().y(), z), Eigen::Vector3d(path.back().x(), path.back().y(), z),
                       0, heading});
  }
  return m;
}

}  // namespace iso::planning
