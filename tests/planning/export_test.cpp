// Exports: CSV, GeoJSON, QGC .plan and "QGC WPL 110" parsed back (JSON by nlohmann, text by hand) and
// compared with the mission's geodetic coordinates; SVG well-formedness basics.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "iso/planning/export.hpp"
#include "iso/planning/flight_pattern.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_export_test {

namespace pl = iso::planning;
using iso::core::deg_to_rad;
using iso::core::rad_to_deg;

namespace {
struct Fixture {
  pl::Area area;
  pl::Mission mission;
};
Fixture make() {
  auto area = pl::area_from_wgs84({{46.520, 6.560}, {46.520, 6.566}, {46.524, 6.566}, {46.524, 6.560}}, 400);
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.fixed_wing = true, uav.speed = 14, uav.max_height = 150;
  auto fp = pl::bottom_up(cam, uav, 0.03, 0.8, 0.6);
  pl::BlockOptions opt;
  opt.heading = deg_to_rad(20.0), opt.turns = pl::TurnStyle::kSmoothed, opt.overshoot = 20;
  opt.home = Eigen::Vector3d(-300, -200, 0);
  auto m = pl::plan_block(area->frame, area->polygon, cam, uav, *fp, opt);
  return {*area, *m};
}
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}
}  // namespace

TEST_CASE("waypoints CSV has one row per waypoint with local and WGS84 coordinates") {
  const auto f = make();
  auto csv = pl::waypoints_csv(f.mission);
  REQUIRE(csv.ok());
  const auto rows = split(*csv, '\n');
  REQUIRE(rows.size() == f.mission.waypoints.size() + 1);
  CHECK(rows[0] == "index,kind,line,x_m,y_m,z_m,lat_deg,lon_deg,h_m");
  for (std::size_t i = 1; i < rows.size(); i += 7) {
    const auto c = split(rows[i], ',');
    REQUIRE(c.size() == 9);
    const auto& w = f.mission.waypoints[i - 1];
    auto g = f.mission.frame->geodetic_from_local(w.position);
    CHECK(std::abs(std::stod(c[3]) - w.position.x()) <= 5e-4);  // 3 decimals
    CHECK(std::stod(c[6]) == doctest::Approx(rad_to_deg(g->lat)).epsilon(1e-10));
    CHECK(std::stod(c[7]) == doctest::Approx(rad_to_deg(g->lon)).epsilon(1e-10));
  }
  auto ex = pl::exposures_csv(f.mission);
  REQUIRE(ex.ok());
  const auto erow = split(split(*ex, '\n')[1], ',');
  REQUIRE(erow.size() == 11);
  // Nadir, flight heading psi: kappa = -psi for image y forward (R = Rz(kappa), image y -> (-sin k, cos k)).
  const double psi = f.mission.lines[0].heading;
  CHECK(std::stod(erow[8]) == doctest::Approx(0.0));
  CHECK(std::stod(erow[9]) == doctest::Approx(0.0));
  CHECK(std::remainder(deg_to_rad(std::stod(erow[10])) + psi, 2 * M_PI) == doctest::Approx(0.0).epsilon(1e-6));
  pl::Mission no_frame;
  CHECK_FALSE(pl::waypoints_csv(no_frame).ok());
}

TEST_CASE("GeoJSON parses and carries the path, lines, exposures and footprints in lon lat order") {
  const auto f = make();
  pl::GeoJsonOptions o;
  o.footprints = true, o.footprint_ground_z = 0, o.area = &f.area.polygon;
  auto text = pl::mission_geojson(f.mission, o);
  REQUIRE(text.ok());
  const auto j = nlohmann::json::parse(*text);
  CHECK(j["type"] == "FeatureCollection");
  std::size_t lines = 0, points = 0, prints = 0;
  for (const auto& feat : j["features"]) {
    const std::string name = feat["properties"]["name"];
    if (name == "line") ++lines;
    if (name == "exposure") ++points;
    if (name == "footprint") {
      ++prints;
      CHECK(feat["geometry"]["coordinates"][0].size() == 5);  // closed ring
    }
    if (name == "path") CHECK(feat["geometry"]["coordinates"].size() == f.mission.waypoints.size() + 2);
  }
  CHECK(lines == f.mission.lines.size());
  CHECK(points == f.mission.exposures.size());
  CHECK(prints == f.mission.exposures.size());
  const auto& first = j["features"][0]["geometry"]["coordinates"][0][0];
  CHECK(first[0].get<double>() == doctest::Approx(6.56).epsilon(1e-3));   // lon first
  CHECK(first[1].get<double>() == doctest::Approx(46.52).epsilon(1e-4));  // then lat
}

TEST_CASE("QGC plan file parses with home, takeoff, triggers, waypoints and RTL") {
  const auto f = make();
  auto text = pl::qgc_plan(f.mission);
  REQUIRE(text.ok());
  const auto j = nlohmann::json::parse(*text);
  CHECK(j["fileType"] == "Plan");
  CHECK(j["mission"]["version"] == 2);
  CHECK(j["mission"]["vehicleType"] == 1);
  const auto& items = j["mission"]["items"];
  const std::size_t n_lines = f.mission.lines.size(), n_wp = f.mission.waypoints.size();
  REQUIRE(items.size() == 1 + n_wp + 2 * n_lines + 1);
  CHECK(items[0]["command"] == 22);
  CHECK(items[items.size() - 1]["command"] == 20);
  int triggers = 0;
  std::size_t wp = 0;
  const double home_h = f.mission.frame->geodetic_from_local(f.mission.home)->h;
  for (const auto& it : items) {
    if (it["command"] == 206 && it["params"][0].get<double>() > 0) {
      ++triggers;
      CHECK(it["params"][0].get<double>() == doctest::Approx(f.mission.trigger_distance));
    }
    if (it["command"] == 16) {
      auto g = f.mission.frame->geodetic_from_local(f.mission.waypoints[wp++].position);
      CHECK(it["frame"] == 3);
      CHECK(it["params"][4].get<double>() == doctest::Approx(rad_to_deg(g->lat)).epsilon(1e-10));
      CHECK(it["params"][5].get<double>() == doctest::Approx(rad_to_deg(g->lon)).epsilon(1e-10));
      CHECK(std::abs(it["params"][6].get<double>() - (g->h - home_h)) <= 5e-4);  // mm
      CHECK(it["params"][3].is_null());
    }
  }
  CHECK(triggers == static_cast<int>(n_lines));
  CHECK(wp == n_wp);
}

TEST_CASE("QGC WPL 110 text has the header, a home row and twelve tab-separated fields per item") {
  const auto f = make();
  auto text = pl::qgc_wpl(f.mission);
  REQUIRE(text.ok());
  const auto rows = split(*text, '\n');
  CHECK(rows[0] == "QGC WPL 110");
  REQUIRE(rows.size() == 2 + 1 + f.mission.waypoints.size() + 2 * f.mission.lines.size() + 1);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto c = split(rows[i], '\t');
    REQUIRE(c.size() == 12);
    CHECK(std::stoi(c[0]) == static_cast<int>(i - 1));
  }
  const auto home = split(rows[1], '\t');
  CHECK(home[1] == "1");  // current
  CHECK(home[3] == "16");
  auto g = f.mission.frame->geodetic_from_local(f.mission.home);
  CHECK(std::stod(home[8]) == doctest::Approx(rad_to_deg(g->lat)).epsilon(1e-10));
  CHECK(std::abs(std::stod(home[10]) - g->h) <= 5e-7);  // written with 6 decimals (half a unit of the last digit)
}

TEST_CASE("SVG of the plan and of a quality map") {
  const auto f = make();
  const std::string svg = pl::mission_svg(f.mission, &f.area.polygon);
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  std::size_t circles = 0;
  for (std::size_t p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) ++circles;
  CHECK(circles == f.mission.exposures.size());
  auto dem = iso::frames::ElevationGrid::create(-400, -400, 20, 20, 41, 41, std::vector<double>(41 * 41, 0.0));
  auto q = pl::quality_map(*dem, f.mission.exposures, f.mission.camera, &f.area.polygon);
  REQUIRE(q.ok());
  const std::string map = pl::quality_map_svg(*q, pl::MapLayer::kCount);
  std::size_t rects = 0;
  for (std::size_t p = map.find("<rect x="); p != std::string::npos; p = map.find("<rect x=", p + 1)) ++rects;
  CHECK(rects == static_cast<std::size_t>(q->statistics().cells));
  auto gj = pl::quality_map_geojson(*q, f.mission.frame.value());
  REQUIRE(gj.ok());
  const auto j = nlohmann::json::parse(*gj);
  CHECK(j["features"].size() == static_cast<std::size_t>(q->statistics().cells));
}
}  // namespace iso_tests_planning_export_test
