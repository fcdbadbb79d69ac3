#pragma once
/// \file
/// 2D polygon helpers of the planner (private): signed area, segment intersection, half-plane clip.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace iso::planning::detail {

inline double signed_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// True when the closed segments [a, b] and [c, d] share a point (touching counts).
inline bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                               const Eigen::Vector2d& d) {
  const double scale = std::max({(b - a).norm(), (d - c).norm(), 1e-300});
  const double eps = 1e-12 * scale * scale;
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  auto on = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) - 1e-12 * scale <= r.x() && r.x() <= std::max(p.x(), q.x()) + 1e-12 * scale &&
           std::min(p.y(), q.y()) - 1e-12 * scale <= r.y() && r.y() <= std::max(p.y(), q.y()) + 1e-12 * scale;
  };
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  if (std::abs(d1) <= eps && on(a, b, c)) return true;
  if (std::abs(d2) <= eps && on(a, b, d)) return true;
  if (std::abs(d3) <= eps && on(c, d, a)) return true;
  if (std::abs(d4) <= eps && on(c, d, b)) return true;
  return false;
}

/// Sutherland-Hodgman clip of a polygon by the half-plane {p : n.p <= c}.
inline std::vector<Eigen::Vector2d> clip_half_plane(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& n,
                                                    double c) {
  std::vector<Eigen::Vector2d> out;
  const std::size_t m = poly.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % m];
    const double fp = n.dot(p) - c, fq = n.dot(q) - c;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) out.push_back(p + (q - p) * (fp / (fp - fq)));
  }
  return out;
}

/// Point in polygon (even-odd rule); boundary points may go either way.
inline bool point_in_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& x) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace iso::planning::detail
