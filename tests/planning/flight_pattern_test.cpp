// Block patterns: line counts and spacings computed by hand, headings, orders, turns (r = v^2 / (g tan bank)),
// levels, terrain following, endurance split.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/mission.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_flight_pattern_test {

namespace pl = iso::planning;
using iso::core::deg_to_rad;

namespace {
iso::geodesy::LocalCartesian frame() {
  return *iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(46.5, 6.6, 400));
}
struct Setup {
  pl::FrameCamera cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  pl::FlightParameters fp;
  Setup() {
    uav.speed = 12, uav.max_height = 150;
    fp = *pl::top_down(cam, uav, 100, 0.4 * 146.7475, 0.2 * 97.512);  // 60 % side, 80 % forward at 100 m
  }
};
double circumradius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector2d p = a.head<2>(), q = b.head<2>(), r = c.head<2>();
  const double ab = (q - p).norm(), bc = (r - q).norm(), ca = (p - r).norm();
  const double cross = std::abs((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
  return cross < 1e-12 ? 1e300 : ab * bc * ca / (2 * cross);
}
}  // namespace

TEST_CASE("parallel lines over a rectangle: count, spacing and exposures computed by hand") {
  Setup s;
  auto rect = pl::Polygon::rectangle(0, 0, 400, 300);
  REQUIRE(rect.ok());
  pl::BlockOptions opt;
  opt.heading = 0;  // lines south-north, spaced along x
  auto m = pl::plan_block(frame(), *rect, s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  // n = ceil((400 - 146.7475) / 58.699) + 1 = ceil(4.314) + 1 = 6
  REQUIRE(m->lines.size() == 6);
  std::vector<double> xs;
  for (const auto& l : m->lines) xs.push_back(l.start.x());
  std::sort(xs.begin(), xs.end());
  for (std::size_t i = 0; i < xs.size(); ++i) CHECK(xs[i] == doctest::Approx(200 + (i - 2.5) * 58.699).epsilon(1e-9));
  // Exposures per line: ceil((300 + 97.512) / 19.5024) + 1 = ceil(20.383) + 1 = 22, centred on y = 150.
  CHECK(m->exposures.size() == 6 * 22);
  int first_line = 0;
  for (const auto& e : m->exposures) first_line += e.line == 0 ? 1 : 0;
  CHECK(first_line == 22);
  CHECK(m->exposures[0].position.y() == doctest::Approx(150 - 10.5 * 19.5024).epsilon(1e-9));
  CHECK(m->exposures[0].position.z() == doctest::Approx(100.0));
  // Boustrophedon: consecutive lines fly in opposite directions.
  for (std::size_t i = 1; i < m->lines.size(); ++i) {
    const double d0 = m->lines[i - 1].end.y() - m->lines[i - 1].start.y();
    const double d1 = m->lines[i].end.y() - m->lines[i].start.y();
    CHECK(d0 * d1 < 0);
    CHECK(std::abs(m->lines[i].start.x() - m->lines[i - 1].start.x()) == doctest::Approx(58.699));
  }
  // East-west lines: n = ceil((300 - 146.7475) / 58.699) + 1 = 4.
  opt.heading = deg_to_rad(90.0);
  auto ew = pl::plan_block(frame(), *rect, s.cam, s.uav, s.fp, opt);
  REQUIRE(ew.ok());
  CHECK(ew->lines.size() == 4);
}

TEST_CASE("lines at any heading are parallel, spaced by the line spacing and carry the heading") {
  Setup s;
  auto poly = pl::Polygon::create({{0, 0}, {500, -50}, {650, 300}, {200, 420}, {-50, 250}});
  REQUIRE(poly.ok());
  pl::BlockOptions opt;
  opt.heading = deg_to_rad(37.0);
  auto m = pl::plan_block(frame(), *poly, s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  const Eigen::Vector2d u(std::sin(opt.heading), std::cos(opt.heading)), n(u.y(), -u.x());
  std::set<long> offsets;
  for (const auto& l : m->lines) {
    const Eigen::Vector2d d = (l.end - l.start).head<2>().normalized();
    CHECK(std::abs(d.dot(u)) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(std::remainder(l.heading - opt.heading, M_PI)) < 1e-12);
    offsets.insert(std::lround(n.dot(l.start.head<2>()) / s.fp.line_spacing * 1e6));
  }
  std::vector<long> v(offsets.begin(), offsets.end());
  for (std::size_t i = 1; i < v.size(); ++i) CHECK(v[i] - v[i - 1] == 1000000);
  // Camera attitude: image x across track to the right, image y forward, z up (R_c^m columns).
  const auto& e = m->exposures.front();
  const Eigen::Vector3d fwd = (m->lines[0].end - m->lines[0].start).normalized();
  CHECK((e.mapping_from_camera.col(1) - fwd).norm() < 1e-12);
  CHECK((e.mapping_from_camera.col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
  CHECK(e.mapping_from_camera.determinant() == doctest::Approx(1.0));
}

TEST_CASE("skip-line order flies every second line out and the skipped ones back (Fig 3.8)") {
  Setup s;
  pl::BlockOptions opt;
  opt.order = pl::LineOrder::kSkipOne;
  auto m = pl::plan_block(frame(), *pl::Polygon::rectangle(0, 0, 400, 300), s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  REQUIRE(m->lines.size() == 6);
  std::vector<int> order;
  for (const auto& l : m->lines) order.push_back(static_cast<int>(std::lround((l.start.x() - 200) / 58.699 + 2.5)));
  CHECK(order == std::vector<int>{0, 2, 4, 5, 3, 1});
}

TEST_CASE("smoothed fixed-wing turns never curve tighter than the turning radius (Fig 3.7)") {
  Setup s;
  s.uav.fixed_wing = true, s.uav.speed = 15, s.uav.max_bank = deg_to_rad(30.0);  // r = 39.74 m > spacing / 2
  const double r = s.uav.turn_radius();
  for (auto order : {pl::LineOrder::kSequential, pl::LineOrder::kSkipOne}) {
    pl::BlockOptions opt;
    opt.turns = pl::TurnStyle::kSmoothed, opt.order = order, opt.overshoot = 30, opt.heading = deg_to_rad(15.0);
    auto poly = pl::Polygon::create({{0, 0}, {400, 0}, {450, 350}, {-30, 300}});
    auto m = pl::plan_block(frame(), *poly, s.cam, s.uav, s.fp, opt);
    REQUIRE(m.ok());
    int turns = 0;
    for (std::size_t i = 2; i < m->waypoints.size(); ++i) {
      turns += m->waypoints[i].kind == pl::WaypointKind::kTurn;
      CHECK(circumradius(m->waypoints[i - 2].position, m->waypoints[i - 1].position, m->waypoints[i].position) >=
            r * (1 - 1e-9));
    }
    CHECK(turns > 0);
    // Overshoot: each line starts 30 m before its first exposure.
    CHECK((m->waypoints.front().position - m->exposures.front().position).norm() == doctest::Approx(30));
  }
}

TEST_CASE("two flight levels keep the mean GSD and the upper level flies perpendicular (Fig 3.6 B)") {
  Setup s;
  pl::BlockOptions opt;
  opt.second_level = 0.2;
  auto m = pl::plan_block(frame(), *pl::Polygon::rectangle(0, 0, 400, 300), s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  REQUIRE(m->levels.size() == 2);
  CHECK(m->levels[0].height == doctest::Approx(80));
  CHECK(m->levels[1].height == doctest::Approx(120));
  CHECK(0.5 * (m->levels[0].gsd + m->levels[1].gsd) == doctest::Approx(s.fp.gsd).epsilon(1e-12));
  CHECK(m->levels[1].side_overlap == doctest::Approx(0.6));
  bool saw_upper = false;
  for (const auto& l : m->lines)
    if (l.level == 1) {
      saw_upper = true;
      CHECK(l.start.z() == doctest::Approx(120));
      CHECK(std::abs(std::remainder(l.heading - M_PI / 2, M_PI)) < 1e-12);
    }
  CHECK(saw_upper);
  // Cross strips: two east-west lines at the first level.
  pl::BlockOptions cross;
  cross.cross_strips = 2;
  auto c = pl::plan_block(frame(), *pl::Polygon::rectangle(0, 0, 400, 300), s.cam, s.uav, s.fp, cross);
  REQUIRE(c.ok());
  REQUIRE(c->lines.size() == 8);
  CHECK(c->lines[6].start.y() == doctest::Approx(225));  // slot centres of [0, 300] / 2
  CHECK(c->lines[7].start.y() == doctest::Approx(75));
}

TEST_CASE("terrain following keeps the height above the DEM, a level is relative to terrain or home (Fig 3.6 C)") {
  Setup s;
  std::vector<double> h;
  for (int i = 0; i < 61; ++i)
    for (int j = 0; j < 61; ++j) h.push_back(300 + 0.1 * (j * 10.0) + 0.05 * (i * 10.0));  // plane, slope 10 % / 5 %
  auto dem = iso::frames::ElevationGrid::create(-100, -100, 10, 10, 61, 61, h);
  REQUIRE(dem.ok());
  pl::BlockOptions opt;
  opt.reference = pl::HeightReference::kTerrainFollowing;
  auto rect = pl::Polygon::rectangle(0, 0, 300, 300);
  auto m = pl::plan_block(frame(), *rect, s.cam, s.uav, s.fp, opt, &*dem);
  REQUIRE(m.ok());
  for (const auto& e : m->exposures) {
    const double terrain = 300 + 0.1 * (e.position.x() + 100) + 0.05 * (e.position.y() + 100);
    CHECK(e.position.z() - terrain == doctest::Approx(100).epsilon(1e-9));
  }
  opt.reference = pl::HeightReference::kHome;
  opt.home = Eigen::Vector3d(-50, -50, 290);
  auto home = pl::plan_block(frame(), *rect, s.cam, s.uav, s.fp, opt, &*dem);
  REQUIRE(home.ok());
  for (const auto& e : home->exposures) CHECK(e.position.z() == doctest::Approx(390));
  opt.reference = pl::HeightReference::kHighestTerrain;  // max inside the AOI = 300 + 40 + 20 = 360
  auto top = pl::plan_block(frame(), *rect, s.cam, s.uav, s.fp, opt, &*dem);
  REQUIRE(top.ok());
  CHECK(top->exposures[0].position.z() == doctest::Approx(460).epsilon(1e-3));
}

TEST_CASE("the AOI from WGS84 is converted to the local frame with its area preserved") {
  // 0.01 deg x 0.01 deg at 46.5 deg: M dlat x N cos(lat) dlon on WGS 84.
  auto a = pl::area_from_wgs84({{46.50, 6.60}, {46.50, 6.61}, {46.51, 6.61}, {46.51, 6.60}}, 400);
  REQUIRE(a.ok());
  const double e2 = iso::geodesy::kWgs84.e2(), lat = deg_to_rad(46.505), w = std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  const double mer = 6378137.0 * (1 - e2) / (w * w * w), nor = 6378137.0 / w;
  const double expect = mer * deg_to_rad(0.01) * nor * std::cos(lat) * deg_to_rad(0.01);
  CHECK(a->polygon.area() == doctest::Approx(expect).epsilon(2e-4));
  auto g = a->frame.geodetic_from_local(Eigen::Vector3d(a->polygon.vertices()[0].x(), a->polygon.vertices()[0].y(), 0.0));
  REQUIRE(g.ok());
  CHECK(iso::core::rad_to_deg(g->lat) == doctest::Approx(46.50).epsilon(1e-9));
  CHECK(iso::core::rad_to_deg(g->lon) == doctest::Approx(6.60).epsilon(1e-9));
}

TEST_CASE("a long mission is split at line boundaries into missions within the endurance") {
  Setup s;
  auto m = pl::plan_block(frame(), *pl::Polygon::rectangle(0, 0, 1000, 600), s.cam, s.uav, s.fp);
  REQUIRE(m.ok());
  s.uav.endurance = m->flight_time() / 3.2;
  m->platform = s.uav;
  auto parts = pl::split_by_endurance(*m);
  REQUIRE(parts.ok());
  CHECK(parts->size() >= 4);
  std::size_t wps = 0, shots = 0;
  for (const auto& p : *parts) {
    CHECK(p.flight_time() <= s.uav.endurance);
    wps += p.waypoints.size(), shots += p.exposures.size();
  }
  CHECK(wps == m->waypoints.size());
  CHECK(shots == m->exposures.size());
  m->platform.endurance = 10;  // not even one line
  auto none = pl::split_by_endurance(*m);
  REQUIRE_FALSE(none.ok());
  CHECK(none.status().message().find("line 0 alone needs") == 0);
  CHECK(none.status().message().find("more than the platform's endurance 10 s") != std::string::npos);
}
}  // namespace iso_tests_planning_flight_pattern_test
