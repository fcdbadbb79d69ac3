#pragma once
/// \file
/// Turn geometry between antiparallel flight lines (private): U-turn of two quarter circles and a
/// straight for a lateral offset d >= 2r, "bulb" turn of three tangent circles of radius r for
/// d < 2r (Fig. 3.7, smoothed). Canonical frame: start (0, 0) heading +y, end (d, 0) heading -y.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "iso/planning/mission.hpp"

namespace iso::planning::detail {

inline void arc(std::vector<Eigen::Vector2d>& out, const Eigen::Vector2d& centre, double r, double a0, double a1,
                double max_step) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(a1 - a0) / max_step)));
  for (int k = 1; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    out.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
}

/// Intermediate turn points (excluding the start, including the end (d, 0)) for radius r > 0.
inline std::vector<Eigen::Vector2d> canonical_turn(double d, double r, double max_step) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<Eigen::Vector2d> p;
  if (d >= 2 * r) {
    arc(p, {r, 0}, r, kPi, kPi / 2, max_step);
    if (d > 2 * r) p.emplace_back(d - r, r);
    arc(p, {d - r, 0}, r, kPi / 2, 0, max_step);
    return p;
  }
  const double a = d / 2 + r, y2 = std::sqrt(std::max(0.0, 4 * r * r - a * a));
  const Eigen::Vector2d o1(-r, 0), o2(d / 2, y2), o3(d + r, 0);
  arc(p, o1, r, 0, std::atan2(y2, a), max_step);
  arc(p, o2, r, std::atan2(-y2, -a) + 2 * kPi, std::atan2(-y2, a), max_step);
  arc(p, o3, r, std::atan2(y2, -a), kPi, max_step);
  return p;
}

/// Smoothed turn from the last waypoint (heading ua) into a line starting at `start` with heading ub:
/// aligns the two ends along track with a straight, then the canonical turn of radius r (d / 2 when
/// r = 0). Only antiparallel headings get a turn; otherwise nothing is added (direct connection).
inline void append_turn(std::vector<Waypoint>& wps, const Eigen::Vector2d& ua, const Eigen::Vector3d& start,
                        const Eigen::Vector2d& ub, double r, double max_step, int id) {
  if (wps.empty() || ua.dot(ub) > -0.999) return;
  const Eigen::Vector3d a = wps.back().position;
  const Eigen::Vector2d a2(a.x(), a.y()), b2(start.x(), start.y());
  double e = (b2 - a2).dot(ua);
  if (std::abs(e) < 1e-6) e = 0;
  Eigen::Vector2d a_aligned = a2, b_aligned = b2;
  if (e > 0) a_aligned = a2 + e * ua;
  else if (e < 0) b_aligned = b2 + e * ub;
  const Eigen::Vector2d na(ua.y(), -ua.x());
  const double lateral = (b_aligned - a_aligned).dot(na);
  const double side = lateral >= 0 ? 1.0 : -1.0, d = std::abs(lateral);
  const double radius = r > 0 ? r : 0.5 * d;
  if (e > 0) wps.push_back({Eigen::Vector3d(a_aligned.x(), a_aligned.y(), a.z()), WaypointKind::kTurn, id});
  if (!(radius > 0)) return;
  const auto pts = canonical_turn(d, radius, max_step);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (e >= 0 && k + 1 == pts.size()) break;  // the last turn point is the line start itself
    const Eigen::Vector2d q = a_aligned + side * pts[k].x() * na + pts[k].y() * ua;
    const double z = a.z() + (start.z() - a.z()) * double(k + 1) / double(pts.size());
    wps.push_back({Eigen::Vector3d(q.x(), q.y(), z), WaypointKind::kTurn, id});
  }
}

}  // namespace iso::planning::detail
