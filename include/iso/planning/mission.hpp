#pragma once
/// \file
/// `Mission`: a planned flight in a local Cartesian ENU frame (x east, y north, z up, metres; the
/// frame's origin and ellipsoid convert to WGS 84 for the exports): waypoints the autopilot flies,
/// the planned exposures with their camera attitude, the flight lines, and the parameters they were
/// derived from. `split_by_endurance` cuts a mission at line boundaries into missions that each fit
/// the platform's endurance (§3.3 step 3; "splitting long flights into separate missions", §3.2).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/detail/format.hpp"
#include "iso/planning/photo_geometry.hpp"

namespace iso::planning {

enum class WaypointKind { kLineStart, kLineEnd, kTurn, kExposure, kTransit };

/// A point of the flight path in the mission frame [m]. `line` is the flight line it belongs to
/// (turn waypoints belong to the line they lead into).
struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  WaypointKind kind = WaypointKind::kTransit;
  int line = 0;
};

/// A planned (or flown) exposure: projection centre [m] and camera attitude R_c^m (columns: image x,
/// image y and the camera z axis, which points away from the scene) in the mission frame.
struct Exposure {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mapping_from_camera = Eigen::Matrix3d::Identity();
  int line = 0;
};

/// One flight line: from `start` to `end` [m] (exposure span), flight level index, heading
/// (azimuth, clockwise from north [rad]).
struct FlightLine {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  int level = 0;
  double heading = 0;
};

struct Mission {
  std::optional<geodesy::LocalCartesian> frame;  ///< the mission frame (ENU at an origin)
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  ///< take-off and landing point [m]
  std::vector<Waypoint> waypoints;
  std::vector<Exposure> exposures;
  std::vector<FlightLine> lines;
  FrameCamera camera;
  Platform platform;
  std::vector<FlightParameters> levels;  ///< parameters of each flight level
  double trigger_distance = 0;           ///< distance-triggering base (first level) [m]

  /// Length of home -> waypoints -> home [m].
  double path_length() const {
    double len = 0;
    Eigen::Vector3d prev = home;
    for (const Waypoint& w : waypoints) len += (w.position - prev).norm(), prev = w.position;
    return len + (home - prev).norm();
  }
  /// Flight time at the platform speed [s].
  double flight_time() const { return path_length() / platform.speed; }
};

/// Split at line boundaries into missions of at most `platform.endurance` seconds each (home ->
/// lines -> home at the platform speed). Every mission keeps the frame, home, camera and levels.
/// out_of_domain when one line alone (with its transits) exceeds the endurance, naming the line,
/// its time and the endurance. Line indices (`Waypoint::line`, `Exposure::line`) keep the numbering
/// of the input mission; `lines` holds the lines flown by each part, in order.
inline core::Result<std::vector<Mission>> split_by_endurance(const Mission& m) {
  using detail::num;
  std::vector<Mission> out;
  const double limit = m.platform.endurance;
  auto empty_like = [&] {
    Mission n;
    n.frame = m.frame, n.home = m.home, n.camera = m.camera, n.platform = m.platform, n.levels = m.levels;
    n.trigger_distance = m.trigger_distance;
    return n;
  };
  std::size_t i = 0;
  Mission cur = empty_like();
  while (i < m.waypoints.size()) {
    const int line = m.waypoints[i].line;
    std::size_t j = i;
    while (j < m.waypoints.size() && m.waypoints[j].line == line) ++j;
    Mission trial = cur;
    trial.waypoints.insert(trial.waypoints.end(), m.waypoints.begin() + static_cast<std::ptrdiff_t>(i),
                           m.waypoints.begin() + static_cast<std::ptrdiff_t>(j));
    if (trial.flight_time() > limit) {
      if (cur.waypoints.empty())
        return core::Status::out_of_domain("line " + core::to_text(line) + " alone needs " + num(trial.flight_time()) +
                                           " s with its transits, more than the platform's endurance " + num(limit) + " s");
      out.push_back(cur);
      cur = empty_like();
      continue;  // retry this line in a fresh mission
    }
    cur = std::move(trial);
    i = j;
  }
  if (!cur.waypoints.empty()) out.push_back(cur);
  for (Mission& part : out) {
    for (const Exposure& e : m.exposures)
      for (const Waypoint& w : part.waypoints)
        if (w.line == e.line) { part.exposures.push_back(e); break; }
    for (std::size_t l = 0; l < m.lines.size(); ++l)
      for (const Waypoint& w : part.waypoints)
        if (w.line == static_cast<int>(l)) { part.lines.push_back(m.lines[l]); break; }
  }
  return out;
}

}  // namespace iso::planning
