#pragma once
/// \file
/// Visual line of sight between the operator and the platform along a planned path (thesis §3.4.7,
/// §2.3 safety): the path is sampled, and the segment eye -> platform is tested against the DEM
/// like the GNSS rays (`terrain_blocks_segment`). Reports per sample the distance and visibility,
/// the maximal distance (to compare with the regulatory VLOS limit, e.g. 500 m) and the blocked
/// parts. Coordinates: the local frame of the DEM (x east, y north, z up, metres).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/planning/visibility.hpp"

namespace iso::planning {

struct LineOfSightOptions {
  double eye_height_m = 1.7;     ///< operator's eye above the terrain at the operator position
  double sample_spacing_m = 5;   ///< path sampling between waypoints
  double ray_step_m = 0;         ///< <= 0: half the smaller grid spacing
  double max_distance_m = 500;   ///< allowed horizontal-or-slant distance (slant distance is used)
};

struct LineOfSightSample {
  Eigen::Vector3d x_in_local = Eigen::Vector3d::Zero();
  double distance_m = 0;  ///< slant distance eye -> platform
  bool visible = false;   ///< not masked by the DEM
};

struct LineOfSight {
  Eigen::Vector3d eye_in_local = Eigen::Vector3d::Zero();
  std::vector<LineOfSightSample> samples;
  double max_distance_m = 0;          ///< over all samples
  int farthest_sample = -1;
  int num_blocked = 0;
  int num_too_far = 0;                ///< samples beyond options.max_distance_m
  bool ok() const { return num_blocked == 0 && num_too_far == 0; }
};

/// Line of sight from an operator standing at (x, y) of `operator_xy` (height from the DEM plus the
/// eye height) to the polyline `path` (local frame, z = platform altitude). Errors: empty path, the
/// operator outside the DEM, non-positive sample spacing.
inline core::Result<LineOfSight> line_of_sight(const frames::ElevationGrid& dem, const Eigen::Vector2d& operator_xy,
                                               const std::vector<Eigen::Vector3d>& path,
                                               const LineOfSightOptions& opt = {}) {
  if (path.empty()) return core::Status::invalid_argument("line of sight: empty path");
  if (!(opt.sample_spacing_m > 0))
    return core::Status::invalid_argument("line of sight: sample spacing " + core::to_text(opt.sample_spacing_m) +
                                          " m must be > 0");
  auto h = dem.height_at(operator_xy.x(), operator_xy.y());
  if (!h.ok()) return h.status().with_context("line of sight: operator position");
  LineOfSight los;
  los.eye_in_local = Eigen::Vector3d(operator_xy.x(), operator_xy.y(), *h + opt.eye_height_m);
  auto add = [&](const Eigen::Vector3d& x) {
    LineOfSightSample s;
    s.x_in_local = x;
    s.distance_m = (x - los.eye_in_local).norm();
    s.visible = !terrain_blocks_segment(dem, los.eye_in_local, x, opt.ray_step_m);
    if (s.distance_m > los.max_distance_m) {
      los.max_distance_m = s.distance_m;
      los.farthest_sample = static_cast<int>(los.samples.size());
    }
    los.num_blocked += s.visible ? 0 : 1;
    los.num_too_far += s.distance_m > opt.max_distance_m ? 1 : 0;
    los.samples.push_back(s);
  };
  add(path.front());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector3d d = path[k] - path[k - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / opt.sample_spacing_m)));
    for (int j = 1; j <= n; ++j) add(path[k - 1] + d * (static_cast<double>(j) / n));
  }
  return los;
}

}  // namespace iso::planning
