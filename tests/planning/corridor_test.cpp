// Corridors (1-3 strips along a polyline) and close-range orbits (Fig. 3.4).
#include <doctest/doctest.h>

#include <cmath>

#include "iso/planning/close_range.hpp"
#include "iso/planning/corridor.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_corridor_test {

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
    fp = *pl::top_down(cam, uav, 100, 0.4 * 146.7475, 0.2 * 97.512);
  }
};
}  // namespace

TEST_CASE("a straight corridor with three strips: offsets and exposure counts by hand") {
  Setup s;
  pl::CorridorOptions opt;
  opt.strips = 3;
  auto m = pl::plan_corridor(frame(), {{0, 0}, {1000, 0}}, s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  REQUIRE(m->lines.size() == 3);
  // Strip k at (k - 1) * 58.699 m to the right of the eastward centreline (right = -y).
  CHECK(m->lines[0].start.y() == doctest::Approx(58.699));
  CHECK(m->lines[1].start.y() == doctest::Approx(0.0));
  CHECK(m->lines[2].start.y() == doctest::Approx(-58.699));
  // Alternating directions; each strip from -L/2 to 1000 + L/2 with ceil((1000 + 97.512) / 19.5024) + 1 = 58 images.
  CHECK(m->lines[0].start.x() == doctest::Approx(-48.756));
  CHECK(m->lines[1].start.x() == doctest::Approx(1048.756));
  CHECK(m->exposures.size() == 3 * 58);
  for (const auto& e : m->exposures) CHECK(e.position.z() == doctest::Approx(100));
}

TEST_CASE("corridor strip count from the width, at most three") {
  Setup s;
  CHECK(*pl::corridor_strips(s.fp, 100) == 1);
  CHECK(*pl::corridor_strips(s.fp, 200) == 2);  // ceil((200 - 146.75) / 58.7) + 1
  CHECK(*pl::corridor_strips(s.fp, 260) == 3);
  auto wide = pl::corridor_strips(s.fp, 400);
  REQUIRE_FALSE(wide.ok());
  CHECK(wide.status().message() ==
        "corridor width 400 m needs 6 strips at line spacing 58.699 m and footprint 146.746 m (at most 3: plan a block)");
  pl::CorridorOptions opt;
  opt.width = 400;
  CHECK_FALSE(pl::plan_corridor(frame(), {{0, 0}, {1000, 0}}, s.cam, s.uav, s.fp, opt).ok());
  auto one = pl::plan_corridor(frame(), {{0, 0}}, s.cam, s.uav, s.fp, opt);
  REQUIRE_FALSE(one.ok());
  CHECK(one.status().message() == "corridor centreline has 1 points (need >= 2)");
}

TEST_CASE("an L-shaped corridor offsets the corner by the mitre distance and keeps the base") {
  Setup s;
  pl::CorridorOptions opt;
  opt.strips = 2;
  auto m = pl::plan_corridor(frame(), {{0, 0}, {500, 0}, {500, 500}}, s.cam, s.uav, s.fp, opt);
  REQUIRE(m.ok());
  // Strip 0 at -d/2 (left of the path): the corner vertex moves by d/2 * sqrt(2) along the bisector.
  const double h = 0.5 * 58.699;
  bool found = false;
  for (const auto& w : m->waypoints)
    if (w.kind == pl::WaypointKind::kTransit && w.line == 0) {
      found = true;
      CHECK(w.position.x() == doctest::Approx(500 - h));
      CHECK(w.position.y() == doctest::Approx(h));
    }
  CHECK(found);
  // Consecutive exposures of a strip are one base apart along the path (chord <= base at the corner).
  for (std::size_t i = 1; i < m->exposures.size(); ++i)
    if (m->exposures[i].line == m->exposures[i - 1].line)
      CHECK((m->exposures[i].position - m->exposures[i - 1].position).norm() <= s.fp.base + 1e-9);
}

TEST_CASE("multi-level close-range orbits aim at the object axis (Fig 3.4)") {
  auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.speed = 3, uav.max_height = 120;
  pl::OrbitOptions o;
  o.object_base = Eigen::Vector3d(10, 20, 5);
  o.object_radius = 10, o.object_height = 40, o.distance = 20, o.depression = deg_to_rad(10.0);
  auto m = pl::plan_orbits(frame(), cam, uav, o);
  REQUIRE(m.ok());
  // Vertical footprint at 20 m: 15.602 mm * 20 / 16 = 19.50 m; dz = 7.80 m; levels = ceil(40 / 7.80) = 6.
  const double v = 3264 * 4.78e-6 * 20 / 0.016, w = 4912 * 4.78e-6 * 20 / 0.016;
  const int levels = static_cast<int>(std::ceil(40 / (0.4 * v)));
  const int per = std::max(8, static_cast<int>(std::ceil(2 * M_PI * 10 / (0.2 * w))));
  CHECK(levels == 6);
  CHECK(m->exposures.size() == static_cast<std::size_t>(levels * per));
  for (const auto& e : m->exposures) {
    const int k = e.line;
    Eigen::Vector3d r_hat = e.position - o.object_base;
    r_hat.z() = 0;
    r_hat.normalize();
    const Eigen::Vector3d aim = o.object_base + 10 * r_hat + Eigen::Vector3d(0, 0, 40 * (k + 0.5) / levels);
    const Eigen::Vector3d in_cam = e.mapping_from_camera.transpose() * (aim - e.position);
    CHECK(in_cam.z() < 0);
    CHECK(std::abs(in_cam.x()) < 1e-9);  // the surface point is on the principal ray
    CHECK(std::abs(in_cam.y()) < 1e-9);
    CHECK(in_cam.norm() == doctest::Approx(20.0).epsilon(1e-12));  // at the distance D
    CHECK(std::asin(-(e.mapping_from_camera * Eigen::Vector3d(0, 0, -1)).z()) == doctest::Approx(deg_to_rad(10.0)));
    CHECK(e.mapping_from_camera.determinant() == doctest::Approx(1.0));
  }
}
}  // namespace iso_tests_planning_corridor_test
