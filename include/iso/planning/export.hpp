#pragma once
/// \file
/// Mission exports, all built in memory as text (the caller writes the files, so no plan is written
/// half-way): waypoints and exposures CSV, GeoJSON (flight path, lines, exposures, footprints; quality
/// map cells), QGroundControl `.plan` (JSON, written by hand), MAVLink "QGC WPL 110" waypoint text,
/// SVG pictures of the plan and of the maps. Geographic coordinates are WGS 84 through the mission
/// frame; GeoJSON uses [lon, lat, h] (RFC 7946 order). QGC altitudes are relative to home (MAV_FRAME
/// 3, GLOBAL_RELATIVE_ALT); the home altitude is the ellipsoidal height of `Mission::home`.
/// Every function returns invalid_argument when the mission has no frame.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/core/units.hpp"
#include "iso/geodesy/geodetic.hpp"
#include "iso/geodesy/local_cartesian.hpp"
#include "iso/planning/detail/format.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/quality_map.hpp"

namespace iso::planning {

namespace detail {
struct Llh {
  double lat_deg, lon_deg, h;
};
inline core::Result<std::vector<Llh>> to_llh(const geodesy::LocalCartesian& f, const std::vector<Eigen::Vector3d>& pts) {
  std::vector<Llh> out;
  out.reserve(pts.size());
  for (const auto& p : pts) {
    auto g = f.geodetic_from_local(p);
    if (!g.ok()) return g.status();
    out.push_back({core::rad_to_deg(g->lat), core::rad_to_deg(g->lon), g->h});
  }
  return out;
}
inline std::string ll(double v) { return fixed(v, 9); }
inline std::string lonlat(const Llh& g, bool with_h = true) {
  return "[" + ll(g.lon_deg) + "," + ll(g.lat_deg) + (with_h ? "," + fixed(g.h, 3) : std::string()) + "]";
}
inline const char* kind_name(WaypointKind k) {
  switch (k) {
    case WaypointKind::kLineStart: return "line_start";
    case WaypointKind::kLineEnd: return "line_end";
    case WaypointKind::kTurn: return "turn";
    case WaypointKind::kExposure: return "exposure";
    case WaypointKind::kTransit: return "transit";
  }
  return "transit";
}
inline core::Status need_frame(const Mission& m) {
  if (!m.frame) return core::Status::invalid_argument("export: the mission has no frame (geographic conversion impossible)");
  return {};
}
inline std::vector<Eigen::Vector3d> waypoint_positions(const Mission& m) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& w : m.waypoints) p.push_back(w.position);
  return p;
}
/// omega, phi, kappa [deg] of R_c^m (eq 4.2.2): r13 = sin(phi), r23 = -sin(om) cos(phi), r12 = -cos(phi) sin(ka).
inline Eigen::Vector3d opk_deg(const Eigen::Matrix3d& r) {
  return Eigen::Vector3d(core::rad_to_deg(std::atan2(-r(1, 2), r(2, 2))), core::rad_to_deg(std::asin(std::clamp(r(0, 2), -1.0, 1.0))),
                         core::rad_to_deg(std::atan2(-r(0, 1), r(0, 0))));
}
}  // namespace detail

/// Waypoints CSV: `index,kind,line,x_m,y_m,z_m,lat_deg,lon_deg,h_m` (one header line, one line per waypoint).
inline core::Result<std::string> waypoints_csv(const Mission& m) {
  if (core::Status s = detail::need_frame(m); !s.ok()) return s;
  auto g = detail::to_llh(*m.frame, detail::waypoint_positions(m));
  if (!g.ok()) return g.status();
  std::string out = "index,kind,line,x_m,y_m,z_m,lat_deg,lon_deg,h_m\n";
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
    const auto& w = m.waypoints[i];
    out += core::to_text(i) + "," + detail::kind_name(w.kind) + "," + core::to_text(w.line) + "," +
           detail::fixed(w.position.x(), 3) + "," + detail::fixed(w.position.y(), 3) + "," + detail::fixed(w.position.z(), 3) +
           "," + detail::ll((*g)[i].lat_deg) + "," + detail::ll((*g)[i].lon_deg) + "," + detail::fixed((*g)[i].h, 3) + "\n";
  }
  return out;
}

/// Exposures CSV: `index,line,x_m,y_m,z_m,lat_deg,lon_deg,h_m,omega_deg,phi_deg,kappa_deg` (eq 4.2.2 angles of R_c^m).
inline core::Result<std::string> exposures_csv(const Mission& m) {
  if (core::Status s = detail::need_frame(m); !s.ok()) return s;
  std::vector<Eigen::Vector3d> p;
  for (const auto& e : m.exposures) p.push_back(e.position);
  auto g = detail::to_llh(*m.frame, p);
  if (!g.ok()) return g.status();
  std::string out = "index,line,x_m,y_m,z_m,lat_deg,lon_deg,h_m,omega_deg,phi_deg,kappa_deg\n";
  for (std::size_t i = 0; i < m.exposures.size(); ++i) {
    const auto& e = m.exposures[i];
    const Eigen::Vector3d a = detail::opk_deg(e.mapping_from_camera);
    out += core::to_text(i) + "," + core::to_text(e.line) + "," + detail::fixed(e.position.x(), 3) + "," +
           detail::fixed(e.position.y(), 3) + "," + detail::fixed(e.position.z(), 3) + "," + detail::ll((*g)[i].lat_deg) + "," +
           detail::ll((*g)[i].lon_deg) + "," + detail::fixed((*g)[i].h, 3) + "," + detail::fixed(a.x(), 6) + "," +
           detail::fixed(a.y(), 6) + "," + detail::fixed(a.z(), 6) + "\n";
  }
  return out;
}

struct GeoJsonOptions {
  bool path = true;        ///< the flight path (home, waypoints, home) as a LineString
  bool lines = true;       ///< each flight line as a LineString (properties: line, level, heading_deg)
  bool exposures = true;   ///< exposures as Points (properties: index, line)
  bool footprints = false; ///< image footprints on the plane z = footprint_ground_z as Polygons
  double footprint_ground_z = 0;
  const Polygon* area = nullptr;  ///< the AOI as a Polygon feature
};

namespace detail {
/// Ground points of the sensor corners of `e` on the plane z = ground (pinhole, principal point centred).
inline std::vector<Eigen::Vector3d> footprint_corners(const Exposure& e, const FrameCamera& cam, double ground) {
  const double hw = 0.5 * cam.sensor_width(), hh = 0.5 * cam.sensor_height(), c = cam.principal_distance;
  const double xs[4] = {-hw, hw, hw, -hw}, ys[4] = {-hh, -hh, hh, hh};
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d d = e.mapping_from_camera * Eigen::Vector3d(xs[k], ys[k], -c);
    if (!(d.z() < 0)) return {};
    const double s = (ground - e.position.z()) / d.z();
    if (!(s > 0)) return {};
    out.push_back(e.position + s * d);
  }
  return out;
}
inline std::string ring(const std::vector<Llh>& g) {
  std::string s = "[[";
  for (std::size_t i = 0; i <= g.size(); ++i) s += (i ? "," : "") + lonlat(g[i % g.size()], false);
  return s + "]]";
}
}  // namespace detail

/// GeoJSON FeatureCollection of the mission (see `GeoJsonOptions`).
inline core::Result<std::string> mission_geojson(const Mission& m, const GeoJsonOptions& o = {}) {
  using namespace detail;
  if (core::Status s = need_frame(m); !s.ok()) return s;
  std::vector<std::string> f;
  if (o.area != nullptr) {
    std::vector<Eigen::Vector3d> p;
    for (const auto& v : o.area->vertices()) p.emplace_back(v.x(), v.y(), 0.0);
    auto g = to_llh(*m.frame, p);
    if (!g.ok()) return g.status();
    f.push_back(R"({"type":"Feature","properties":{"name":"area"},"geometry":{"type":"Polygon","coordinates":)" + ring(*g) + "}}");
  }
  if (o.path) {
    std::vector<Eigen::Vector3d> p{m.home};
    for (const auto& w : m.waypoints) p.push_back(w.position);
    p.push_back(m.home);
    auto g = to_llh(*m.frame, p);
    if (!g.ok()) return g.status();
    std::string c;
    for (std::size_t i = 0; i < g->size(); ++i) c += (i ? "," : "") + lonlat((*g)[i]);
    f.push_back(R"({"type":"Feature","properties":{"name":"path"},"geometry":{"type":"LineString","coordinates":[)" + c + "]}}");
  }
  if (o.lines)
    for (std::size_t i = 0; i < m.lines.size(); ++i) {
      auto g = to_llh(*m.frame, {m.lines[i].start, m.lines[i].end});
      if (!g.ok()) return g.status();
      f.push_back(R"({"type":"Feature","properties":{"name":"line","line":)" + core::to_text(i) + R"(,"level":)" +
                  core::to_text(m.lines[i].level) + R"(,"heading_deg":)" + fixed(core::rad_to_deg(m.lines[i].heading), 3) +
                  R"(},"geometry":{"type":"LineString","coordinates":[)" + lonlat((*g)[0]) + "," + lonlat((*g)[1]) + "]}}");
    }
  if (o.exposures || o.footprints)
    for (std::size_t i = 0; i < m.exposures.size(); ++i) {
      const auto& e = m.exposures[i];
      if (o.exposures) {
        auto g = to_llh(*m.frame, {e.position});
        if (!g.ok()) return g.status();
        f.push_back(R"({"type":"Feature","properties":{"name":"exposure","index":)" + core::to_text(i) + R"(,"line":)" +
                    core::to_text(e.line) + R"(},"geometry":{"type":"Point","coordinates":)" + lonlat((*g)[0]) + "}}");
      }
      if (o.footprints) {
        const auto corners = footprint_corners(e, m.camera, o.footprint_ground_z);
        if (corners.empty()) continue;
        auto g = to_llh(*m.frame, corners);
        if (!g.ok()) return g.status();
        f.push_back(R"({"type":"Feature","properties":{"name":"footprint","index":)" + core::to_text(i) +
                    R"(},"geometry":{"type":"Polygon","coordinates":)" + ring(*g) + "}}");
      }
    }
  std::string out = R"({"type":"FeatureCollection","features":[)";
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? ",\n" : "\n") + f[i];
  return out + "\n]}\n";
}

/// GeoJSON of the evaluated cells of a quality map (Polygons with properties count, gsd_best_m, gsd_mean_m).
inline core::Result<std::string> quality_map_geojson(const QualityMap& q, const geodesy::LocalCartesian& frame) {
  using namespace detail;
  std::string out = R"({"type":"FeatureCollection","features":[)";
  bool first = true;
  for (int i = 0; i < q.rows; ++i)
    for (int j = 0; j < q.cols; ++j) {
      const std::size_t k = q.index(j, i);
      if (!q.evaluated[k]) continue;
      const double x0 = q.x0 + j * q.dx, y0 = q.y0 + i * q.dy;
      auto g = to_llh(frame, {{x0, y0, 0}, {x0 + q.dx, y0, 0}, {x0 + q.dx, y0 + q.dy, 0}, {x0, y0 + q.dy, 0}});
      if (!g.ok()) return g.status();
      auto val = [](double v) { return std::isfinite(v) ? num(v) : std::string("null"); };
      out += std::string(first ? "\n" : ",\n") + R"({"type":"Feature","properties":{"count":)" + core::to_text(q.count[k]) +
             R"(,"gsd_best_m":)" + val(q.gsd_best[k]) + R"(,"gsd_mean_m":)" + val(q.gsd_mean[k]) +
             R"(},"geometry":{"type":"Polygon","coordinates":)" + ring(*g) + "}}";
      first = false;
    }
  return out + "\n]}\n";
}

namespace detail {
struct MavItem {
  int command;
  int frame;
  double p[4];
  bool has_position;
  Llh position;
};
/// The MAVLink mission items: takeoff, per line DO_SET_CAM_TRIGG_DIST (206) on at its start and off at
/// its end, NAV_WAYPOINT (16) for every waypoint, RETURN_TO_LAUNCH (20).
inline core::Result<std::vector<MavItem>> mav_items(const Mission& m, double& home_h, Llh& home) {
  if (core::Status s = need_frame(m); !s.ok()) return s;
  auto hg = to_llh(*m.frame, {m.home});
  if (!hg.ok()) return hg.status();
  home = (*hg)[0], home_h = home.h;
  auto g = to_llh(*m.frame, waypoint_positions(m));
  if (!g.ok()) return g.status();
  std::vector<MavItem> it;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!m.waypoints.empty()) {
    Llh t = home;
    t.h = (*g)[0].h;
    it.push_back({22, 3, {m.platform.fixed_wing ? 15.0 : 0.0, 0, 0, nan}, true, t});
  }
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
    const auto& w = m.waypoints[i];
    it.push_back({16, 3, {0, 0, 0, nan}, true, (*g)[i]});
    if (w.kind == WaypointKind::kLineStart) it.push_back({206, 2, {m.trigger_distance, 0, 1, 0}, false, {}});
    if (w.kind == WaypointKind::kLineEnd) it.push_back({206, 2, {0, 0, 0, 0}, false, {}});
  }
  it.push_back({20, 2, {0, 0, 0, 0}, false, {}});
  return it;
}
}  // namespace detail

/// QGroundControl plan file (JSON, "fileType": "Plan", mission version 2) with the items of `mav_items`.
inline core::Result<std::string> qgc_plan(const Mission& m) {
  using namespace detail;
  double home_h = 0;
  Llh home{};
  auto items = mav_items(m, home_h, home);
  if (!items.ok()) return items.status();
  auto jnum = [](double v) { return std::isfinite(v) ? num(v) : std::string("null"); };
  std::string s = "{\n  \"fileType\": \"Plan\",\n  \"groundStation\": \"iso\",\n  \"version\": 1,\n";
  s += "  \"geoFence\": {\"circles\": [], \"polygons\": [], \"version\": 2},\n";
  s += "  \"rallyPoints\": {\"points\": [], \"version\": 2},\n";
  s += "  \"mission\": {\n    \"cruiseSpeed\": " + num(m.platform.speed) + ",\n    \"hoverSpeed\": " + num(m.platform.speed) +
       ",\n    \"firmwareType\": 12,\n    \"globalPlanAltitudeMode\": 1,\n    \"vehicleType\": " +
       (m.platform.fixed_wing ? "1" : "2") + ",\n    \"version\": 2,\n    \"plannedHomePosition\": [" + ll(home.lat_deg) + ", " +
       ll(home.lon_deg) + ", " + fixed(home.h, 3) + "],\n    \"items\": [";
  for (std::size_t i = 0; i < items->size(); ++i) {
    const MavItem& t = (*items)[i];
    double p5 = 0, p6 = 0, p7 = 0;
    if (t.has_position) p5 = t.position.lat_deg, p6 = t.position.lon_deg, p7 = t.position.h - home_h;
    s += std::string(i ? "," : "") + "\n      {\"type\": \"SimpleItem\", \"autoContinue\": true, \"command\": " +
         core::to_text(t.command) + ", \"doJumpId\": " + core::to_text(i + 1) + ", \"frame\": " + core::to_text(t.frame) +
         ", \"params\": [" + jnum(t.p[0]) + ", " + jnum(t.p[1]) + ", " + jnum(t.p[2]) + ", " + jnum(t.p[3]) + ", " +
         (t.has_position ? ll(p5) : "0") + ", " + (t.has_position ? ll(p6) : "0") + ", " + (t.has_position ? fixed(p7, 3) : "0") + "]";
    if (t.has_position) s += ", \"Altitude\": " + fixed(p7, 3) + ", \"AltitudeMode\": 1, \"AMSLAltAboveTerrain\": null";
    s += "}";
  }
  s += "\n    ]\n  }\n}\n";
  return s;
}

/// MAVLink waypoint text "QGC WPL 110": line 1 the header, then per item
/// `index<TAB>current<TAB>frame<TAB>command<TAB>p1..p4<TAB>lat<TAB>lon<TAB>alt<TAB>autocontinue`; item 0 is
/// home (frame 0, absolute altitude), the others as `mav_items` (altitude relative to home).
inline core::Result<std::string> qgc_wpl(const Mission& m) {
  using namespace detail;
  double home_h = 0;
  Llh home{};
  auto items = mav_items(m, home_h, home);
  if (!items.ok()) return items.status();
  auto f = [](double v) { return std::isfinite(v) ? fixed(v, 6) : std::string("0.000000"); };
  std::string s = "QGC WPL 110\n";
  s += "0\t1\t0\t16\t0.000000\t0.000000\t0.000000\t0.000000\t" + ll(home.lat_deg) + "\t" + ll(home.lon_deg) + "\t" +
       fixed(home.h, 6) + "\t1\n";
  for (std::size_t i = 0; i < items->size(); ++i) {
    const MavItem& t = (*items)[i];
    s += core::to_text(i + 1) + "\t0\t" + core::to_text(t.frame) + "\t" + core::to_text(t.command) + "\t" + f(t.p[0]) + "\t" +
         f(t.p[1]) + "\t" + f(t.p[2]) + "\t" + f(t.p[3]) + "\t" + (t.has_position ? ll(t.position.lat_deg) : "0.000000000") +
         "\t" + (t.has_position ? ll(t.position.lon_deg) : "0.000000000") + "\t" +
         (t.has_position ? fixed(t.position.h - home_h, 6) : "0.000000") + "\t1\n";
  }
  return s;
}

namespace detail {
struct SvgView {
  double x0, y1, scale;
  double px(double x) const { return (x - x0) * scale + 20; }
  double py(double y) const { return (y1 - y) * scale + 20; }
};
inline SvgView view(double x0, double y0, double x1, double y1, double width) {
  const double span = std::max({x1 - x0, y1 - y0, 1e-9});
  return {x0, y1, (width - 40) / span};
}
/// Colour ramp blue (0) -> green -> red (1).
inline std::string ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const int r = static_cast<int>(255 * std::clamp(2 * t - 1, 0.0, 1.0));
  const int g = static_cast<int>(255 * (1 - std::abs(2 * t - 1)));
  const int b = static_cast<int>(255 * std::clamp(1 - 2 * t, 0.0, 1.0));
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}
}  // namespace detail

/// SVG of the plan in the mission frame (north up): AOI (if given), path, lines, exposures.
inline std::string mission_svg(const Mission& m, const Polygon* area = nullptr, double width_px = 800) {
  using namespace detail;
  double x0 = m.home.x(), x1 = m.home.x(), y0 = m.home.y(), y1 = m.home.y();
  auto grow = [&](double x, double y) { x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y); };
  for (const auto& w : m.waypoints) grow(w.position.x(), w.position.y());
  if (area) for (const auto& v : area->vertices()) grow(v.x(), v.y());
  const SvgView v = view(x0, y0, x1, y1, width_px);
  const double h = (y1 - y0) * v.scale + 40;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(width_px, 0) + "\" height=\"" + fixed(h, 0) +
                  "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (area) {
    s += "<polygon fill=\"#e0f0e0\" stroke=\"green\" points=\"";
    for (const auto& p : area->vertices()) s += fixed(v.px(p.x()), 1) + "," + fixed(v.py(p.y()), 1) + " ";
    s += "\"/>\n";
  }
  s += "<polyline fill=\"none\" stroke=\"#3050c0\" stroke-width=\"1\" points=\"" + fixed(v.px(m.home.x()), 1) + "," +
       fixed(v.py(m.home.y()), 1) + " ";
  for (const auto& w : m.waypoints) s += fixed(v.px(w.position.x()), 1) + "," + fixed(v.py(w.position.y()), 1) + " ";
  s += fixed(v.px(m.home.x()), 1) + "," + fixed(v.py(m.home.y()), 1) + "\"/>\n";
  for (const auto& e : m.exposures)
    s += "<circle cx=\"" + fixed(v.px(e.position.x()), 1) + "\" cy=\"" + fixed(v.py(e.position.y()), 1) + "\" r=\"1.5\" fill=\"red\"/>\n";
  s += "<rect x=\"" + fixed(v.px(m.home.x()) - 4, 1) + "\" y=\"" + fixed(v.py(m.home.y()) - 4, 1) +
       "\" width=\"8\" height=\"8\" fill=\"black\"/>\n</svg>\n";
  return s;
}

enum class MapLayer { kCount, kGsdBest };

/// SVG of a quality map layer (cells coloured blue -> red over the layer's range; unevaluated cells blank).
inline std::string quality_map_svg(const QualityMap& q, MapLayer layer, double width_px = 800) {
  using namespace detail;
  const double xa = q.x0, xb = q.x0 + q.cols * q.dx;
  const double ya = std::min(q.y0, q.y0 + q.rows * q.dy), yb = std::max(q.y0, q.y0 + q.rows * q.dy);
  const SvgView v = view(xa, ya, xb, yb, width_px);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto value = [&](std::size_t k) { return layer == MapLayer::kCount ? double(q.count[k]) : q.gsd_best[k]; };
  for (std::size_t k = 0; k < q.count.size(); ++k)
    if (q.evaluated[k] && std::isfinite(value(k))) lo = std::min(lo, value(k)), hi = std::max(hi, value(k));
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(width_px, 0) + "\" height=\"" +
                  fixed((yb - ya) * v.scale + 40, 0) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double w = std::abs(q.dx) * v.scale, h = std::abs(q.dy) * v.scale;
  for (int i = 0; i < q.rows; ++i)
    for (int j = 0; j < q.cols; ++j) {
      const std::size_t k = q.index(j, i);
      if (!q.evaluated[k]) continue;
      const double val = value(k);
      const std::string colour = std::isfinite(val) ? ramp(hi > lo ? (val - lo) / (hi - lo) : 0.5) : std::string("#808080");
      const double x = v.px(q.x0 + j * q.dx), y = v.py(std::max(q.y0 + i * q.dy, q.y0 + (i + 1) * q.dy));
      s += "<rect x=\"" + fixed(x, 2) + "\" y=\"" + fixed(y, 2) + "\" width=\"" + fixed(w + 0.05, 2) + "\" height=\"" +
           fixed(h + 0.05, 2) + "\" fill=\"" + colour + "\"/>\n";
    }
  s += "<text x=\"20\" y=\"14\" font-size=\"12\">" + std::string(layer == MapLayer::kCount ? "images per cell" : "GSD [m]") +
       ": " + (std::isfinite(lo) ? num(lo) : "-") + " (blue) .. " + (std::isfinite(hi) ? num(hi) : "-") + " (red)</text>\n</svg>\n";
  return s;
}

}  // namespace iso::planning
