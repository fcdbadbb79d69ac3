#pragma once
/// \file
/// Area of interest and block flight patterns (thesis §3.3.2, §3.4.3-3.4.4): parallel lines at any
/// heading covering a polygon, cross strips, two flight levels (Fig. 3.6 B), terrain following from a
/// DEM (Fig. 3.6 C) or a level relative to the terrain or the home altitude, overshoot and smoothed
/// turns for a fixed-wing turning radius (Fig. 3.7), the skip-line pattern (Fig. 3.8).
///
/// Geometry. The mission frame is ENU (x east, y north, z up [m]). A line heading psi is an azimuth
/// (clockwise from north): flight direction u = (sin psi, cos psi), right n = (cos psi, -sin psi).
/// Lines are spaced `line_spacing` across track, centred on the AOI's across-track extent, with
/// n = ceil((T - W) / spacing) + 1 lines for an extent T and a footprint width W (one line if T <= W),
/// so every AOI point lies inside at least one strip. Along each line the exposures are spaced by
/// the base and span the AOI's extent inside the strip extended by half a footprint on both ends:
/// every AOI point (flat ground at the planned height) is seen by at least floor(L / base) images of
/// the line, L the along-track footprint.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/geodesy/crs.hpp"
#include "iso/geodesy/ellipsoid.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/detail/format.hpp"
#include "iso/planning/detail/polygon.hpp"
#include "iso/planning/detail/turns.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"

namespace iso::planning {

/// A simple polygon in the mission frame (x, y [m]), counter-clockwise after validation.
class Polygon {
 public:
  /// Validated polygon: >= 3 distinct finite vertices (a repeated closing vertex is dropped), non-zero
  /// area, no self-intersection (names the two crossing edges).
  static core::Result<Polygon> create(std::vector<Eigen::Vector2d> v) {
    using detail::num;
    if (v.size() >= 2 && (v.front() - v.back()).norm() == 0) v.pop_back();
    if (v.empty()) return core::Status::invalid_argument("area polygon is empty (need >= 3 vertices)");
    if (v.size() < 3)
      return core::Status::invalid_argument("area polygon has " + core::to_text(v.size()) + " vertices (need >= 3)");
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!v[i].allFinite()) return core::Status::invalid_argument("area polygon: vertex " + core::to_text(i) + " is not finite");
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
        if (adjacent) {
          if ((v[i] - v[(i + 1) % n]).norm() == 0)
            return core::Status::invalid_argument("area polygon: vertices " + core::to_text(i) + " and " +
                                                  core::to_text((i + 1) % n) + " coincide");
          continue;
        }
        if (detail::segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
          return core::Status::invalid_argument("area polygon is self-intersecting: edge " + core::to_text(i) + "-" +
                                                core::to_text((i + 1) % n) + " crosses edge " + core::to_text(j) + "-" +
                                                core::to_text((j + 1) % n));
      }
    const double a = detail::signed_area(v);
    if (!(std::abs(a) > 0)) return core::Status::invalid_argument("area polygon has zero area");
    if (a < 0) std::reverse(v.begin(), v.end());
    Polygon p;
    p.v_ = std::move(v);
    return p;
  }
  /// Axis-aligned rectangle [x0, x1] x [y0, y1].
  static core::Result<Polygon> rectangle(double x0, double y0, double x1, double y1) {
    return create({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  }
  const std::vector<Eigen::Vector2d>& vertices() const { return v_; }
  double area() const { return detail::signed_area(v_); }  ///< [m^2], > 0
  bool contains(const Eigen::Vector2d& x) const { return detail::point_in_polygon(v_, x); }

 private:
  std::vector<Eigen::Vector2d> v_;
};

/// An area of interest: the mission frame and the polygon in it.
struct Area {
  geodesy::LocalCartesian frame;
  Polygon polygon;
};

/// AOI from WGS 84 vertices (lat, lon [deg] pairs) converted to a local ENU frame whose origin is the
/// vertices' mean latitude/longitude at ellipsoidal height `ground_h` [m] (x, y of the local frame;
/// the z of the polygon, the Earth's curvature, is dropped: < 8 cm per km from the origin).
inline core::Result<Area> area_from_wgs84(const std::vector<std::pair<double, double>>& lat_lon_deg, double ground_h = 0) {
  if (lat_lon_deg.empty()) return core::Status::invalid_argument("area polygon is empty (need >= 3 vertices)");
  double lat = 0, lon = 0;
  for (const auto& p : lat_lon_deg) {
    if (!(std::abs(p.first) < 90) || !(std::abs(p.second) <= 180))
      return core::Status::out_of_domain("area polygon: vertex (" + detail::num(p.first) + ", " + detail::num(p.second) +
                                         ") deg outside lat (-90, 90), lon [-180, 180]");
    lat += p.first, lon += p.second;
  }
  const double k = 1.0 / static_cast<double>(lat_lon_deg.size());
  auto frame = geodesy::LocalCartesian::create(geodesy::kWgs84, geodesy::geodetic_from_deg(lat * k, lon * k, ground_h));
  if (!frame.ok()) return frame.status();
  std::vector<Eigen::Vector2d> v;
  for (const auto& p : lat_lon_deg) {
    auto x = frame->local_from_geodetic(geodesy::geodetic_from_deg(p.first, p.second, ground_h));
    if (!x.ok()) return x.status();
    v.emplace_back((*x)[0], (*x)[1]);
  }
  auto poly = Polygon::create(std::move(v));
  if (!poly.ok()) return poly.status();
  return Area{*frame, *poly};
}

/// A DEM given in a CRS (grid x, y = easting, northing; for a geographic CRS x = lon, y = lat [deg])
/// resampled onto a regular grid of the mission frame covering [x0, x1] x [y0, y1] with `spacing` [m].
/// Node height = local z of the DEM point (lat, lon, h_DEM) (DEM heights taken as ellipsoidal).
/// Nodes outside the source DEM get no data (NaN).
inline core::Result<frames::ElevationGrid> resample_dem(const frames::ElevationGrid& dem, const geodesy::Crs& dem_crs,
                                                        const geodesy::LocalCartesian& frame, double x0, double y0,
                                                        double x1, double y1, double spacing) {
  if (!(spacing > 0) || !(x1 > x0) || !(y1 > y0))
    return core::Status::invalid_argument("resample_dem: empty extent or spacing " + detail::num(spacing) + " m <= 0");
  const int cols = static_cast<int>(std::ceil((x1 - x0) / spacing)) + 1;
  const int rows = static_cast<int>(std::ceil((y1 - y0) / spacing)) + 1;
  if (static_cast<double>(cols) * rows > 4e7)
    return core::Status::invalid_argument("resample_dem: " + core::to_text(cols) + " x " + core::to_text(rows) +
                                          " nodes (limit 4e7): choose a larger spacing");
  std::vector<double> h(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows),
                        std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const Eigen::Vector3d x(x0 + j * spacing, y0 + i * spacing, 0.0);
      auto g = frame.geodetic_from_local(x);
      if (!g.ok()) continue;
      auto c = dem_crs.from_wgs84(*g);
      if (!c.ok()) continue;
      const double gx = dem_crs.is_geographic() ? (*c)[1] : (*c)[0];
      const double gy = dem_crs.is_geographic() ? (*c)[0] : (*c)[1];
      auto z = dem.height_at(gx, gy);
      if (!z.ok()) continue;
      auto p = frame.local_from_geodetic(geodesy::Geodetic<double>{g->lat, g->lon, *z});
      if (p.ok()) h[static_cast<std::size_t>(i) * cols + j] = (*p)[2];
    }
  auto grid = frames::ElevationGrid::create(x0, y0, spacing, spacing, cols, rows, std::move(h));
  if (!grid.ok()) return core::Status(grid.status()).with_context("the DEM does not cover the area");
  return grid;
}

/// Height of the flight level(s) relative to: the mean or highest terrain inside the AOI, the home
/// altitude (`BlockOptions::home`), or the terrain under each exposure (terrain following, Fig. 3.6 C).
/// Without a DEM the ground is the plane z = `ground_z`.
enum class HeightReference { kMeanTerrain, kHighestTerrain, kHome, kTerrainFollowing };
/// Turns between lines: straight connections (classical) or smoothed arcs of the turning radius (Fig. 3.7).
enum class TurnStyle { kClassical, kSmoothed };
/// Order of the lines: boustrophedon, or skip every second line out and fly the skipped ones back (Fig. 3.8).
enum class LineOrder { kSequential, kSkipOne };

struct BlockOptions {
  double heading = 0;              ///< azimuth of the flight lines [rad]
  double overshoot = 0;            ///< run-in and run-out beyond the exposures of each line [m]
  int cross_strips = 0;            ///< perpendicular lines spread over the block (same level)
  double second_level = 0;         ///< f > 0: two levels at H (1 -+ f), mean GSD kept (Fig. 3.6 B)
  bool second_level_perpendicular = true;  ///< the upper level flies heading + 90 deg
  TurnStyle turns = TurnStyle::kClassical;
  LineOrder order = LineOrder::kSequential;
  HeightReference reference = HeightReference::kMeanTerrain;
  double ground_z = 0;             ///< ground height without a DEM [m]
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  ///< take-off point (on the ground) [m]
  double max_turn_step = core::deg_to_rad(15.0);   ///< angular step of the turn waypoints [rad]
};

namespace detail {

struct LinePlan {
  std::vector<Eigen::Vector2d> shots;  // exposure positions (x, y), in flight order
  Eigen::Vector2d u = Eigen::Vector2d::UnitY();
  double heading = 0;
  int level = 0;
  double height = 0;  // above the reference
};

/// R_c^m of a level nadir exposure flown along u: R_b^m M^T with the body b = (forward, right,
/// down) in m and the nominal mounting M = frames::nominal_mounting(mount) (the block's
/// convention, so the exposure is the EO of a block whose nominal_c_from_b is M).
inline Eigen::Matrix3d nadir_attitude(const Eigen::Vector2d& u, CameraMount mount) {
  const Eigen::Vector3d fwd(u.x(), u.y(), 0), right(u.y(), -u.x(), 0), down(0, 0, -1);
  Eigen::Matrix3d m_from_b;
  m_from_b << fwd, right, down;  // columns
  return m_from_b * frames::nominal_mounting(mount).matrix().transpose();
}

/// Lines (unordered, all flown along +u) covering `poly` at heading psi.
inline std::vector<LinePlan> cover(const Polygon& poly, double psi, const FlightParameters& fp, int level) {
  const Eigen::Vector2d u(std::sin(psi), std::cos(psi)), n(std::cos(psi), -std::sin(psi));
  double tmin = 1e300, tmax = -1e300;
  for (const auto& p : poly.vertices()) tmin = std::min(tmin, n.dot(p)), tmax = std::max(tmax, n.dot(p));
  const double w = fp.footprint.across, d = fp.line_spacing, ext = tmax - tmin;
  const int count = ext <= w ? 1 : static_cast<int>(std::ceil((ext - w) / d - 1e-9)) + 1;
  const double tc = 0.5 * (tmin + tmax);
  std::vector<LinePlan> lines;
  for (int i = 0; i < count; ++i) {
    const double t = tc + (i - 0.5 * (count - 1)) * d;
    auto band = clip_half_plane(poly.vertices(), n, t + 0.5 * w);
    band = clip_half_plane(band, -n, -(t - 0.5 * w));
    if (band.size() < 3) continue;
    double smin = 1e300, smax = -1e300;
    for (const auto& p : band) smin = std::min(smin, u.dot(p)), smax = std::max(smax, u.dot(p));
    const double len = smax - smin + fp.footprint.along;
    const int shots = static_cast<int>(std::ceil(len / fp.base - 1e-9)) + 1;
    const double sc = 0.5 * (smin + smax);
    LinePlan lp;
    lp.u = u, lp.heading = psi, lp.level = level, lp.height = fp.height;
    for (int k = 0; k < shots; ++k) lp.shots.push_back(t * n + (sc + (k - 0.5 * (shots - 1)) * fp.base) * u);
    lines.push_back(std::move(lp));
  }
  return lines;
}

inline void reverse_line(LinePlan& l) {
  std::reverse(l.shots.begin(), l.shots.end());
  l.u = -l.u;
  l.heading = std::remainder(l.heading + 3.14159265358979323846, 2 * 3.14159265358979323846);
}

}  // namespace detail

/// Plan a block over `poly` (mission frame `frame`). `params` is the nominal level (from `bottom_up`
/// or `top_down`); `dem` (optional) is in the mission frame. Errors: invalid options, a level outside
/// the platform's height limits, a trigger interval below the camera's minimum, a DEM that does not
/// cover the area (names the point and the DEM extent).
inline core::Result<Mission> plan_block(const geodesy::LocalCartesian& frame, const Polygon& poly,
                                        const FrameCamera& cam, const Platform& pf, const FlightParameters& params,
                                        const BlockOptions& opt = {}, const frames::ElevationGrid* dem = nullptr) {
  using detail::num;
  if (core::Status s = cam.check(); !s.ok()) return s;
  if (core::Status s = pf.check(); !s.ok()) return s;
  if (!std::isfinite(opt.heading)) return core::Status::invalid_argument("heading is not finite");
  if (!(opt.overshoot >= 0)) return core::Status::invalid_argument("overshoot = " + num(opt.overshoot) + " m (must be >= 0)");
  if (opt.cross_strips < 0) return core::Status::invalid_argument("cross strips = " + core::to_text(opt.cross_strips) + " (must be >= 0)");
  if (!(opt.second_level >= 0 && opt.second_level < 1))
    return core::Status::invalid_argument("second level fraction = " + num(opt.second_level) + " (must be in [0, 1))");
  if (opt.reference == HeightReference::kTerrainFollowing && dem == nullptr)
    return core::Status::invalid_argument("terrain following needs a DEM");
  if (core::Status s = check_trigger_interval(cam, params.base / pf.speed); !s.ok()) return s;

  // Terrain: check coverage of the AOI (vertices and edges sampled at the DEM spacing, interior grid).
  double ref_z = opt.ground_z;
  if (dem != nullptr) {
    const auto& v = poly.vertices();
    double sum = 0, hmax = -1e300;
    int count = 0;
    auto probe = [&](const Eigen::Vector2d& p, const std::string& what) -> core::Status {
      auto h = dem->height_at(p.x(), p.y());
      if (h.ok()) hmax = std::max(hmax, *h);
      if (!h.ok())
        return core::Status::out_of_domain("the DEM does not cover the area: " + what + " at (" + num(p.x()) + ", " +
                                           num(p.y()) + ") m is outside the DEM [" + num(dem->x_min()) + ", " +
                                           num(dem->x_max()) + "] x [" + num(dem->y_min()) + ", " + num(dem->y_max()) +
                                           "] m or has no data");
      return {};
    };
    for (std::size_t i = 0; i < v.size(); ++i)
      if (core::Status s = probe(v[i], "AOI vertex " + core::to_text(i)); !s.ok()) return s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d a = v[i], b = v[(i + 1) % v.size()];
      const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / std::abs(dem->dx()))));
      for (int j = 1; j < k; ++j)
        if (core::Status s = probe(a + (b - a) * (double(j) / k), "AOI edge " + core::to_text(i)); !s.ok()) return s;
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : v) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    const double step = std::max({std::abs(dem->dx()), (x1 - x0) / 200, (y1 - y0) / 200});
    for (double y = y0; y <= y1; y += step)
      for (double x = x0; x <= x1; x += step)
        if (poly.contains({x, y})) {
          auto h = dem->height_at(x, y);
          if (!h.ok()) return core::Status(probe({x, y}, "AOI point")).with_context("plan_block");
          sum += *h, hmax = std::max(hmax, *h), ++count;
        }
    if (count == 0)
      for (const auto& p : v) sum += *dem->height_at(p.x(), p.y()), ++count;
    ref_z = opt.reference == HeightReference::kHighestTerrain ? hmax : sum / count;
  }
  if (opt.reference == HeightReference::kHome) ref_z = opt.home.z();

  // Levels.
  std::vector<std::pair<FlightParameters, double>> levels;  // parameters, heading
  if (opt.second_level > 0) {
    for (int k = 0; k < 2; ++k) {
      const double h = params.height * (k == 0 ? 1 - opt.second_level : 1 + opt.second_level);
      auto p = top_down(cam, pf, h, spacing_for_overlap(footprint(cam, h).across, params.side_overlap),
                        spacing_for_overlap(footprint(cam, h).along, params.forward_overlap));
      if (!p.ok()) return core::Status(p.status()).with_context("flight level " + core::to_text(k));
      levels.emplace_back(*p, k == 1 && opt.second_level_perpendicular ? opt.heading + core::kPi<double> / 2 : opt.heading);
    }
  } else {
    levels.emplace_back(params, opt.heading);
  }

  std::vector<detail::LinePlan> all;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    auto lines = detail::cover(poly, levels[k].second, levels[k].first, static_cast<int>(k));
    if (opt.order == LineOrder::kSkipOne && lines.size() > 2) {
      std::vector<detail::LinePlan> ordered;
      for (std::size_t i = 0; i < lines.size(); i += 2) ordered.push_back(lines[i]);
      for (std::size_t i = (lines.size() % 2 == 0 ? lines.size() - 1 : lines.size() - 2);; i -= 2) {
        ordered.push_back(lines[i]);
        if (i < 2) break;
      }
      lines = std::move(ordered);
    }
    for (auto& l : lines) all.push_back(std::move(l));
    if (k == 0 && opt.cross_strips > 0) {
      // Cross strips: perpendicular lines at the first level, spread evenly over the along-track extent.
      const double psi = opt.heading + core::kPi<double> / 2;
      const Eigen::Vector2d n(std::cos(psi), -std::sin(psi));
      double tmin = 1e300, tmax = -1e300;
      for (const auto& p : poly.vertices()) tmin = std::min(tmin, n.dot(p)), tmax = std::max(tmax, n.dot(p));
      FlightParameters fp = levels[0].first;
      // One line per slot of width extent / count, at the slot centre.
      for (int c = 0; c < opt.cross_strips; ++c) {
        const double t = tmin + (c + 0.5) * (tmax - tmin) / opt.cross_strips;
        detail::LinePlan best;
        auto strip = detail::clip_half_plane(poly.vertices(), n, t + 0.5 * fp.footprint.across);
        strip = detail::clip_half_plane(strip, -n, -(t - 0.5 * fp.footprint.across));
        if (strip.size() < 3) continue;
        const Eigen::Vector2d u(std::sin(psi), std::cos(psi));
        double smin = 1e300, smax = -1e300;
        for (const auto& p : strip) smin = std::min(smin, u.dot(p)), smax = std::max(smax, u.dot(p));
        const int shots = static_cast<int>(std::ceil((smax - smin + fp.footprint.along) / fp.base - 1e-9)) + 1;
        best.u = u, best.heading = psi, best.level = 0, best.height = fp.height;
        for (int s = 0; s < shots; ++s)
          best.shots.push_back(t * n + (0.5 * (smin + smax) + (s - 0.5 * (shots - 1)) * fp.base) * u);
        all.push_back(std::move(best));
      }
    }
  }
  if (all.empty()) return core::Status::invalid_argument("no flight line intersects the area polygon");

  // Alternate directions in flight order (each new set of parallel lines starts with its own parity).
  for (std::size_t i = 1; i < all.size(); ++i)
    if (std::abs(all[i].heading - all[i - 1].heading) < 1e-9 ||
        std::abs(std::remainder(all[i].heading - all[i - 1].heading, core::kPi<double>)) < 1e-9) {
      if (all[i].u.dot(all[i - 1].u) > 0) detail::reverse_line(all[i]);
    }

  Mission m;
  m.frame = frame, m.camera = cam, m.platform = pf, m.home = opt.home;
  for (const auto& l : levels) m.levels.push_back(l.first);
  m.trigger_distance = levels[0].first.base;
  auto ground = [&](const Eigen::Vector2d& p) -> core::Result<double> {
    if (dem == nullptr || opt.reference != HeightReference::kTerrainFollowing) return ref_z;
    auto h = dem->height_at(p.x(), p.y());
    if (!h.ok())
      return core::Status::out_of_domain("the DEM does not cover the area: exposure at (" + num(p.x()) + ", " +
                                         num(p.y()) + ") m is outside the DEM [" + num(dem->x_min()) + ", " +
                                         num(dem->x_max()) + "] x [" + num(dem->y_min()) + ", " + num(dem->y_max()) +
                                         "] m or has no data");
    return *h;
  };
  const double r = pf.turn_radius();
  for (std::size_t li = 0; li < all.size(); ++li) {
    const auto& l = all[li];
    const int id = static_cast<int>(li);
    std::vector<Eigen::Vector3d> shots;
    for (const auto& s : l.shots) {
      auto g = ground(s);
      if (!g.ok()) return g.status();
      shots.emplace_back(s.x(), s.y(), *g + l.height);
      const double z = *g + l.height;
      if (l.height < pf.min_height || l.height > pf.max_height)
        return core::Status::out_of_domain("flight level " + core::to_text(l.level) + " height " + num(l.height) +
                                           " m outside the platform's limits");
      m.exposures.push_back({Eigen::Vector3d(s.x(), s.y(), z), detail::nadir_attitude(l.u, cam.mount), id});
    }
    const Eigen::Vector3d u3(l.u.x(), l.u.y(), 0);
    const Eigen::Vector3d start = shots.front() - opt.overshoot * u3, end = shots.back() + opt.overshoot * u3;
    // Turn from the previous line into this one.
    if (li > 0 && !m.waypoints.empty() && opt.turns == TurnStyle::kSmoothed)
      detail::append_turn(m.waypoints, all[li - 1].u, start, l.u, r, opt.max_turn_step, id);
    m.waypoints.push_back({start, WaypointKind::kLineStart, id});
    if (opt.reference == HeightReference::kTerrainFollowing)
      for (const auto& s : shots) m.waypoints.push_back({s, WaypointKind::kExposure, id});
    m.waypoints.push_back({end, WaypointKind::kLineEnd, id});
    m.lines.push_back({shots.front(), shots.back(), l.level, l.heading});
  }
  return m;
}

}  // namespace iso::planning
