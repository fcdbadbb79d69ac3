// iso_plan: plan a photogrammetric block or corridor from a JSON configuration and write the waypoints
// (CSV, QGroundControl .plan, MAVLink "QGC WPL 110"), GeoJSON, SVG pictures and, with a DEM or flat
// ground, the overlap/GSD maps (thesis ch. 3). Estimated: nothing (planning). Fixed: everything in the
// config (camera, platform, area, GSD or height, overlaps, pattern). Observations: none. Backend: none.
//
//   iso_plan CONFIG [--out DIR]
//
// The configuration is documented in docs/planning.md. Everything is built in memory first; files are
// written only when the whole plan succeeded. Exit codes: 0 ok, 1 input error (config, a value beyond
// a limit: the message names the value and the limit), 2 an output file cannot be written.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "iso/io/elevation_grid.hpp"
#include "iso/planning/corridor.hpp"
#include "iso/planning/export.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"
#include "iso/planning/photo_geometry.hpp"
#include "iso/planning/quality_map.hpp"
// (the planning headers, not the facade iso/planning.hpp: that one also pulls the adjustment in)

namespace pl = iso::planning;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct InputError {
  std::string message;
};

[[noreturn]] void fail(const std::string& m) { throw InputError{m}; }

template <class V>
V need(iso::core::Result<V> r, const std::string& what) {
  if (!r.ok()) fail(what + ": " + r.status().message());
  return std::move(r).value();
}

double num(const json& j, const char* key, double fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) fail(std::string("config: '") + key + "' must be a number");
  return j[key].get<double>();
}

std::string text(const json& j, const char* key, const std::string& fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_string()) fail(std::string("config: '") + key + "' must be a string");
  return j[key].get<std::string>();
}

std::vector<std::pair<double, double>> lat_lon_list(const json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_array()) fail(std::string("config: '") + key + "' must be an array of [lat, lon] in degrees");
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < j[key].size(); ++i) {
    const json& p = j[key][i];
    if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
      fail(std::string("config: '") + key + "'[" + std::to_string(i) + "] must be [lat, lon] in degrees");
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return out;
}

/// ESRI ASCII grid (io::read_esri_ascii_grid: cell centres as nodes, NODATA -> NaN).
iso::frames::ElevationGrid read_asc(const std::string& path) { return need(iso::io::read_esri_ascii_grid(path), "dem"); }

struct Output {
  std::vector<std::pair<std::string, std::string>> files;  // name, content
  std::string summary;
};

Output plan(const json& cfg, const fs::path& config_dir) {
  Output out;
  // Camera.
  const json cj = cfg.value("camera", json::object());
  pl::FrameCamera cam;
  cam.principal_distance = num(cj, "focal_length_mm", 16) * 1e-3;
  cam.pixel_size = num(cj, "pixel_size_um", 4.78) * 1e-6;
  cam.width_px = static_cast<int>(num(cj, "width_px", 4912));
  cam.height_px = static_cast<int>(num(cj, "height_px", 3264));
  cam.min_trigger_interval = num(cj, "min_trigger_interval_s", 0);
  cam.exposure_time = num(cj, "exposure_time_s", 1.0 / 1000);
  const std::string mount = text(cj, "mount", "standard");
  if (mount != "standard" && mount != "sideways") fail("camera.mount = '" + mount + "' (expected standard or sideways)");
  cam.mount = mount == "sideways" ? pl::CameraMount::kNadirImageXForward : pl::CameraMount::kNadirImageXRight;
  if (auto s = cam.check(); !s.ok()) fail(s.message());
  // Platform.
  const json pj = cfg.value("platform", json::object());
  pl::Platform uav;
  const std::string type = text(pj, "type", "multirotor");
  if (type != "multirotor" && type != "fixed_wing") fail("platform.type = '" + type + "' (expected multirotor or fixed_wing)");
  uav.fixed_wing = type == "fixed_wing";
  uav.speed = num(pj, "speed_mps", 10);
  uav.min_speed = num(pj, "min_speed_mps", 0);
  uav.max_speed = num(pj, "max_speed_mps", 1e9);
  uav.min_height = num(pj, "min_height_m", 0);
  uav.max_height = num(pj, "max_height_m", 120);
  uav.endurance = num(pj, "endurance_min", 1e7) * 60;
  uav.max_bank = iso::core::deg_to_rad(num(pj, "max_bank_deg", 30));
  if (auto s = uav.check(); !s.ok()) fail(s.message());
  // Flight parameters: bottom-up from gsd_m, or top-down from height_m.
  const double fo = num(cfg, "forward_overlap", 0.8), so = num(cfg, "side_overlap", 0.6);
  pl::FlightParameters fp;
  if (cfg.contains("gsd_m")) {
    fp = need(pl::bottom_up(cam, uav, num(cfg, "gsd_m", 0), fo, so), "gsd_m");
  } else if (cfg.contains("height_m")) {
    const double h = num(cfg, "height_m", 0);
    if (!(h > 0)) fail("height_m = " + std::to_string(h) + " (must be > 0)");
    const auto f = pl::footprint(cam, h);
    fp = need(pl::top_down(cam, uav, h, num(cfg, "line_spacing_m", f.across * (1 - so)), num(cfg, "base_m", f.along * (1 - fo))),
              "height_m");
  } else {
    fail("config: give 'gsd_m' (bottom-up) or 'height_m' (top-down)");
  }
  const std::string pattern = text(cfg, "pattern", "block");
  if (pattern != "block" && pattern != "corridor") fail("pattern = '" + pattern + "' (expected block or corridor)");
  const double ground_h = num(cfg, "ground_height_m", 0);
  const auto vertices = lat_lon_list(cfg, pattern == "block" ? "area" : "centreline");
  auto area = pattern == "block" ? need(pl::area_from_wgs84(vertices, ground_h), "area") : pl::Area{
      need(iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(vertices.empty() ? 0.0 : vertices[0].first,
                                                                                                        vertices.empty() ? 0.0 : vertices[0].second, ground_h)),
           "centreline"),
      need(pl::Polygon::rectangle(0, 0, 1, 1), "")};
  const auto& frame = area.frame;
  auto to_local = [&](double lat, double lon, double h) {
    auto x = need(frame.local_from_geodetic(iso::geodesy::geodetic_from_deg(lat, lon, h)), "coordinates");
    return x;
  };
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
  if (cfg.contains("home")) {
    const auto hl = lat_lon_list(json{{"home", json::array({cfg["home"]})}}, "home");
    home = to_local(hl[0].first, hl[0].second, ground_h);
  }
  // DEM (optional), resampled into the mission frame around the area.
  std::optional<iso::frames::ElevationGrid> dem;
  pl::HeightReference reference = pl::HeightReference::kMeanTerrain;
  if (cfg.contains("dem")) {
    const json dj = cfg["dem"];
    fs::path file = text(dj, "file", "");
    if (file.empty()) fail("dem.file is missing");
    if (file.is_relative()) file = config_dir / file;
    const auto crs = need(iso::geodesy::Crs::parse(text(dj, "crs", "EPSG:4326")), "dem.crs");
    const std::string ref = text(dj, "reference", "mean_terrain");
    if (ref == "mean_terrain") reference = pl::HeightReference::kMeanTerrain;
    else if (ref == "highest_terrain") reference = pl::HeightReference::kHighestTerrain;
    else if (ref == "home") reference = pl::HeightReference::kHome;
    else if (ref == "terrain_following") reference = pl::HeightReference::kTerrainFollowing;
    else fail("dem.reference = '" + ref + "' (expected mean_terrain, highest_terrain, home or terrain_following)");
    const double spacing = num(dj, "spacing_m", 20);
    const auto src = read_asc(file.string());
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& v : area.polygon.vertices())
      x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
    const double margin = fp.footprint.across;
    dem = need(pl::resample_dem(src, crs, frame, x0 - margin, y0 - margin, x1 + margin, y1 + margin, spacing), "dem");
    if (reference == pl::HeightReference::kHome) {
      auto hz = dem->height_at(home.x(), home.y());
      if (!hz.ok()) fail("home: " + hz.status().message());
      home.z() = *hz;
    }
  }
  // Mission.
  pl::Mission mission;
  const std::string turns = text(cfg, "turns", uav.fixed_wing ? "smoothed" : "classical");
  if (turns != "smoothed" && turns != "classical") fail("turns = '" + turns + "' (expected smoothed or classical)");
  if (pattern == "block") {
    pl::BlockOptions opt;
    opt.heading = iso::core::deg_to_rad(num(cfg, "heading_deg", 0));
    opt.overshoot = num(cfg, "overshoot_m", 0);
    opt.cross_strips = static_cast<int>(num(cfg, "cross_strips", 0));
    opt.second_level = num(cfg, "second_level", 0);
    opt.turns = turns == "smoothed" ? pl::TurnStyle::kSmoothed : pl::TurnStyle::kClassical;
    const std::string order = text(cfg, "order", "sequential");
    if (order != "sequential" && order != "skip_one") fail("order = '" + order + "' (expected sequential or skip_one)");
    opt.order = order == "skip_one" ? pl::LineOrder::kSkipOne : pl::LineOrder::kSequential;
    opt.reference = reference;
    opt.home = home;
    mission = need(pl::plan_block(frame, area.polygon, cam, uav, fp, opt, dem ? &*dem : nullptr), "plan");
  } else {
    std::vector<Eigen::Vector2d> line;
    for (const auto& v : vertices) line.push_back(to_local(v.first, v.second, ground_h).head<2>());
    const json kj = cfg.value("corridor", json::object());
    pl::CorridorOptions opt;
    opt.strips = static_cast<int>(num(kj, "strips", 0));
    opt.width = num(kj, "width_m", 0);
    if (opt.strips == 0 && !(opt.width > 0)) fail("corridor: give 'strips' (1-3) or 'width_m'");
    opt.overshoot = num(cfg, "overshoot_m", 0);
    opt.turns = turns == "smoothed" ? pl::TurnStyle::kSmoothed : pl::TurnStyle::kClassical;
    opt.home = home;
    mission = need(pl::plan_corridor(frame, line, cam, uav, fp, opt), "plan");
  }
  const auto parts = need(pl::split_by_endurance(mission), "platform.endurance_min");
  // Exports of every part.
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string stem = parts.size() == 1 ? "mission" : "mission_" + std::to_string(i + 1);
    out.files.emplace_back(stem + ".plan", need(pl::qgc_plan(parts[i]), "export"));
    out.files.emplace_back(stem + ".waypoints", need(pl::qgc_wpl(parts[i]), "export"));
    out.files.emplace_back(stem + "_waypoints.csv", need(pl::waypoints_csv(parts[i]), "export"));
  }
  pl::GeoJsonOptions go;
  go.footprints = true;
  go.footprint_ground_z = mission.exposures.empty() ? 0 : mission.exposures[0].position.z() - fp.height;
  if (pattern == "block") go.area = &area.polygon;
  out.files.emplace_back("mission.geojson", need(pl::mission_geojson(mission, go), "export"));
  out.files.emplace_back("exposures.csv", need(pl::exposures_csv(mission), "export"));
  out.files.emplace_back("mission.svg", pl::mission_svg(mission, pattern == "block" ? &area.polygon : nullptr));
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "height %.1f m, GSD %.4f m, base %.2f m, line spacing %.2f m, trigger %.2f s, blur %.2f px\n"
                "%zu lines, %zu exposures, %.0f m, %.1f min, %zu mission(s)\n",
                fp.height, fp.gsd, fp.base, fp.line_spacing, fp.trigger_interval, fp.blur_px, mission.lines.size(),
                mission.exposures.size(), mission.path_length(), mission.flight_time() / 60, parts.size());
  out.summary = buf;
  // Quality maps on the DEM (or flat ground) for blocks.
  if (pattern == "block" && cfg.value("quality_map", true)) {
    iso::frames::ElevationGrid grid = dem ? *dem : [&] {
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& v : area.polygon.vertices())
        x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
      const double step = std::max((x1 - x0), (y1 - y0)) / 150;
      const int cols = static_cast<int>((x1 - x0) / step) + 3, rows = static_cast<int>((y1 - y0) / step) + 3;
      return need(iso::frames::ElevationGrid::create(x0 - step, y0 - step, step, step, cols, rows,
                                                     std::vector<double>(static_cast<std::size_t>(cols) * rows, 0.0)),
                  "ground grid");
    }();
    const auto q = need(pl::quality_map(grid, mission.exposures, cam, &area.polygon), "quality map");
    const auto st = q.statistics();
    out.files.emplace_back("quality_map.geojson", need(pl::quality_map_geojson(q, frame), "export"));
    out.files.emplace_back("overlap.svg", pl::quality_map_svg(q, pl::MapLayer::kCount));
    out.files.emplace_back("gsd.svg", pl::quality_map_svg(q, pl::MapLayer::kGsdBest));
    std::snprintf(buf, sizeof buf, "quality map: %d cells, images per cell %d..%d (mean %.1f), %d uncovered, GSD %.4f..%.4f m\n",
                  st.cells, st.min_count, st.max_count, st.mean_count, st.uncovered, st.gsd_min, st.gsd_max);
    out.summary += buf;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config, out_dir = ".";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::printf("usage: iso_plan CONFIG [--out DIR]   (configuration: docs/planning.md)\n");
      return 0;
    } else if (config.empty() && a.rfind("--", 0) != 0) config = a;
    else {
      std::fprintf(stderr, "iso_plan: unexpected argument '%s' (usage: iso_plan CONFIG [--out DIR])\n", a.c_str());
      return 1;
    }
  }
  if (config.empty()) {
    std::fprintf(stderr, "iso_plan: missing CONFIG (usage: iso_plan CONFIG [--out DIR])\n");
    return 1;
  }
  Output out;
  try {
    std::ifstream in(config);
    if (!in) throw InputError{"cannot open config '" + config + "'"};
    json cfg;
    try {
      cfg = json::parse(in);
    } catch (const json::exception& e) {
      throw InputError{"config '" + config + "' is not valid JSON: " + e.what()};
    }
    out = plan(cfg, fs::path(config).parent_path());
  } catch (const InputError& e) {
    std::fprintf(stderr, "iso_plan: %s\n", e.message.c_str());
    return 1;
  } catch (const json::exception& e) {
    std::fprintf(stderr, "iso_plan: config '%s': %s\n", config.c_str(), e.what());
    return 1;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "iso_plan: cannot create '%s': %s\n", out_dir.c_str(), ec.message().c_str());
    return 2;
  }
  for (const auto& [name, content] : out.files) {
    const fs::path p = fs::path(out_dir) / name;
    std::ofstream f(p, std::ios::binary);
    f << content;
    if (!f) {
      std::fprintf(stderr, "iso_plan: cannot write '%s'\n", p.string().c_str());
      return 2;
    }
  }
  std::printf("%s", out.summary.c_str());
  for (const auto& f : out.files) std::printf("wrote %s\n", (fs::path(out_dir) / f.first).string().c_str());
  return 0;
}
