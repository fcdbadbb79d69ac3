#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "iso/frames/elevation_grid.hpp"
#include "iso/planning/line_of_sight.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_line_of_sight_test {

namespace pl = iso::planning;

namespace {
// Flat terrain at 400 m with a 30 m high wall (x in [200, 210] m), grid 2 m over [-100, 600] x [-200, 200].
iso::frames::ElevationGrid wall_dem(double wall_h) {
  const int cols = 351, rows = 201;
  std::vector<double> h(static_cast<std::size_t>(cols * rows), 400.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double x = -100 + 2.0 * c;
      if (x >= 200 && x <= 210) h[static_cast<std::size_t>(r * cols + c)] = 400.0 + wall_h;
    }
  auto g = iso::frames::ElevationGrid::create(-100, -200, 2, 2, cols, rows, std::move(h));
  REQUIRE(g.ok());
  return *g;
}
}  // namespace

TEST_CASE("line of sight: flat terrain, every sample visible, maximal distance in closed form") {
  const auto dem = wall_dem(0.0);
  const std::vector<Eigen::Vector3d> path{{0, -150, 480}, {500, -150, 480}, {500, 150, 480}};
  pl::LineOfSightOptions opt;
  opt.sample_spacing_m = 10;
  auto los = pl::line_of_sight(dem, Eigen::Vector2d(0, 0), path, opt);
  REQUIRE(los.ok());
  CHECK(los->samples.size() == 1 + 50 + 30);
  CHECK(los->num_blocked == 0);
  // farthest: the corner (500, +-150) at 480 - 401.7 m above the eye
  const double expect = std::sqrt(500.0 * 500 + 150.0 * 150 + 78.3 * 78.3);
  CHECK(los->max_distance_m == doctest::Approx(expect).epsilon(1e-12));
  CHECK(los->num_too_far > 0);  // beyond 500 m
  CHECK(!los->ok());
}

TEST_CASE("line of sight: a wall hides the samples below the sight line over its near top edge") {
  const auto dem = wall_dem(30.0);
  // path along x at 440 m (40 m above ground), from the operator's side across the wall
  std::vector<Eigen::Vector3d> path{{-50, 20, 440}, {590, 20, 440}};
  pl::LineOfSightOptions opt;
  opt.sample_spacing_m = 10;
  opt.ray_step_m = 0.25;
  auto los = pl::line_of_sight(dem, Eigen::Vector2d(0, 0), path, opt);
  REQUIRE(los.ok());
  // Independent: eye at z = 401.7 over x = 0; a sample at (x, 20, 440) beyond the wall is hidden iff
  // the sight line is below 430 m at the near top edge x = 200 (or, for x inside the wall, at x itself
  // which the line reaches above the wall: the line rises): z(200) = 401.7 + 38.3 * 200 / x.
  int expect_blocked = 0;
  for (const auto& s : los->samples) {
    const double x = s.x_in_local.x();
    bool hidden = false;
    if (x > 212) hidden = 401.7 + 38.3 * 200.0 / x < 430.0;
    expect_blocked += hidden ? 1 : 0;
    INFO("x " << x);
    if (std::abs(x - 200 * 38.3 / 28.3) > 3 && x > 212) CHECK(s.visible == !hidden);
  }
  CHECK(expect_blocked > 10);
  CHECK(std::abs(los->num_blocked - expect_blocked) <= 1);
}

TEST_CASE("line of sight: bad input is an error naming the value") {
  const auto dem = wall_dem(0.0);
  auto empty = pl::line_of_sight(dem, Eigen::Vector2d(0, 0), {});
  REQUIRE(!empty.ok());
  CHECK(empty.status().message() == "line of sight: empty path");
  auto outside = pl::line_of_sight(dem, Eigen::Vector2d(1000, 0), {{0, 0, 450}});
  REQUIRE(!outside.ok());
  CHECK(outside.status().message().find("line of sight: operator position: elevation grid: point (1000, 0) "
                                        "outside the grid") == 0);
  pl::LineOfSightOptions opt;
  opt.sample_spacing_m = 0;
  auto spacing = pl::line_of_sight(dem, Eigen::Vector2d(0, 0), {{0, 0, 450}}, opt);
  REQUIRE(!spacing.ok());
  CHECK(spacing.status().message() == "line of sight: sample spacing 0 m must be > 0");
}
}  // namespace iso_tests_planning_line_of_sight_test
