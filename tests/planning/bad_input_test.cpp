// Bad input: each error names the value and the limit, and nothing is planned half-way.
#include <doctest/doctest.h>

#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/photo_geometry.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_bad_input_test {

namespace pl = iso::planning;

namespace {
iso::geodesy::LocalCartesian frame() {
  return *iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(46.5, 6.6, 400));
}
}  // namespace

TEST_CASE("a self-intersecting area polygon is rejected naming the crossing edges") {
  auto p = pl::Polygon::create({{0, 0}, {100, 100}, {100, 0}, {0, 100}});  // bow tie
  REQUIRE_FALSE(p.ok());
  CHECK(p.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(p.status().message() == "area polygon is self-intersecting: edge 0-1 crosses edge 2-3");
}

TEST_CASE("an empty or degenerate area polygon is rejected") {
  auto e = pl::Polygon::create({});
  REQUIRE_FALSE(e.ok());
  CHECK(e.status().message() == "area polygon is empty (need >= 3 vertices)");
  auto two = pl::Polygon::create({{0, 0}, {1, 1}});
  REQUIRE_FALSE(two.ok());
  CHECK(two.status().message() == "area polygon has 2 vertices (need >= 3)");
  auto flat = pl::Polygon::create({{0, 0}, {1, 0}, {2, 0}});
  REQUIRE_FALSE(flat.ok());
  CHECK(flat.status().message() == "area polygon has zero area");
  auto wgs = pl::area_from_wgs84({});
  REQUIRE_FALSE(wgs.ok());
  CHECK(wgs.status().message() == "area polygon is empty (need >= 3 vertices)");
}

TEST_CASE("a GSD the camera cannot reach under the height limits names GSD, height and limit") {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.speed = 10, uav.min_height = 30, uav.max_height = 150;
  auto high = pl::bottom_up(cam, uav, 0.05, 0.8, 0.6);  // needs 167.4 m
  REQUIRE_FALSE(high.ok());
  CHECK(high.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(high.status().message() ==
        "GSD 0.05 m needs a height of 167.364 m above ground, above the platform's maximum 150 m "
        "(reachable GSD range [0.0089625, 0.0448125] m)");
  auto low = pl::bottom_up(cam, uav, 0.005, 0.8, 0.6);  // needs 16.7 m
  REQUIRE_FALSE(low.ok());
  CHECK(low.status().message() ==
        "GSD 0.005 m needs a height of 16.7364 m above ground, below the platform's minimum 30 m "
        "(reachable GSD range [0.0089625, 0.0448125] m)");
}

TEST_CASE("a trigger interval below the camera minimum names both intervals") {
  auto cam = pl::FrameCamera::sony_nex5r_16mm();
  cam.min_trigger_interval = 2.0;
  pl::Platform uav;
  uav.speed = 20, uav.max_height = 150;
  // base = 3264 * 0.02 * 0.2 = 13.056 m, at 20 m/s dt = 0.6528 s < 2 s.
  auto fp = pl::bottom_up(cam, uav, 0.02, 0.8, 0.6);
  REQUIRE_FALSE(fp.ok());
  CHECK(fp.status().message() ==
        "trigger interval 0.6528 s is below the camera's minimum 2 s (fly higher, slower or with less forward overlap)");
  // The same check guards plan_block for parameters built by hand.
  cam.min_trigger_interval = 0;
  auto ok = pl::bottom_up(cam, uav, 0.02, 0.8, 0.6);
  REQUIRE(ok.ok());
  cam.min_trigger_interval = 2.0;
  auto m = pl::plan_block(frame(), *pl::Polygon::rectangle(0, 0, 200, 200), cam, uav, *ok);
  REQUIRE_FALSE(m.ok());
  CHECK(m.status().message() ==
        "trigger interval 0.6528 s is below the camera's minimum 2 s (fly higher, slower or with less forward overlap)");
}

TEST_CASE("a DEM that does not cover the area names the point and the DEM extent") {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.speed = 10, uav.max_height = 150;
  auto fp = pl::bottom_up(cam, uav, 0.03, 0.8, 0.6);
  REQUIRE(fp.ok());
  auto dem = iso::frames::ElevationGrid::create(0, 0, 10, 10, 21, 21, std::vector<double>(441, 500.0));  // [0, 200]^2
  REQUIRE(dem.ok());
  auto m = pl::plan_block(frame(), *pl::Polygon::rectangle(50, 50, 250, 150), cam, uav, *fp, {}, &*dem);
  REQUIRE_FALSE(m.ok());
  CHECK(m.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(m.status().message() ==
        "the DEM does not cover the area: AOI vertex 1 at (250, 50) m is outside the DEM [0, 200] x [0, 200] m or has no data");
  pl::BlockOptions follow;
  follow.reference = pl::HeightReference::kTerrainFollowing;
  auto no_dem = pl::plan_block(frame(), *pl::Polygon::rectangle(50, 50, 150, 150), cam, uav, *fp, follow);
  REQUIRE_FALSE(no_dem.ok());
  CHECK(no_dem.status().message() == "terrain following needs a DEM");
}
}  // namespace iso_tests_planning_bad_input_test
