#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "iso/frames/elevation_grid.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_elevation_grid_test {

namespace fr = iso::frames;

namespace {
// Plane h = 400 + 0.1 x - 0.05 y on a 20 x 15 grid, north-up (dy < 0).
fr::ElevationGrid plane_grid() {
  const double x0 = 1000, y0 = 5000, dx = 10, dy = -10;
  std::vector<double> h;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 20; ++j) h.push_back(400 + 0.1 * (x0 + j * dx - 1000) - 0.05 * (y0 + i * dy - 5000));
  return *fr::ElevationGrid::create(x0, y0, dx, dy, 20, 15, h);
}
}  // namespace

TEST_CASE("elevation grid: bilinear interpolation is exact for planes and reproduces nodes") {
  const fr::ElevationGrid g = plane_grid();
  CHECK(g.x_min() == 1000);
  CHECK(g.x_max() == 1190);
  CHECK(g.y_min() == 4860);
  CHECK(g.y_max() == 5000);
  for (double x : {1000.0, 1003.7, 1101.2, 1190.0})
    for (double y : {4860.0, 4933.3, 5000.0}) {
      auto s = g.sample(x, y);
      REQUIRE(s.ok());
      CHECK(s->height == doctest::Approx(400 + 0.1 * (x - 1000) - 0.05 * (y - 5000)).epsilon(1e-14));
      CHECK(s->dh_dx == doctest::Approx(0.1).epsilon(1e-12));
      CHECK(s->dh_dy == doctest::Approx(-0.05).epsilon(1e-12));
    }
  CHECK(*g.height_at(1010.0, 4990.0) == doctest::Approx(g.node(1, 1)).epsilon(1e-15));
  CHECK(g.min_height() == doctest::Approx(400.0));
  CHECK(g.max_height() == doctest::Approx(426.0));
}

TEST_CASE("elevation grid: bilinear cross term and a hand-computed cell") {
  // one cell with corner heights 0, 1 (x), 2 (y), 5 (xy): h(u, v) = u + 2 v + 2 u v
  const auto g = fr::ElevationGrid::create(0, 0, 2, 2, 2, 2, {0, 1, 2, 5});
  REQUIRE(g.ok());
  CHECK(*g->height_at(1.0, 1.0) == doctest::Approx(0.5 + 1.0 + 0.5));
  auto s = g->sample(0.5, 1.5);  // u = 0.25, v = 0.75
  REQUIRE(s.ok());
  CHECK(s->height == doctest::Approx(0.25 + 1.5 + 2 * 0.25 * 0.75));
  CHECK(s->dh_dx == doctest::Approx((1 + 2 * 0.75) / 2));
  CHECK(s->dh_dy == doctest::Approx((2 + 2 * 0.25) / 2));
}

TEST_CASE("elevation grid: outside, no data and invalid grids give statuses") {
  const fr::ElevationGrid g = plane_grid();
  auto out = g.height_at(999.0, 4900.0);
  CHECK(out.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(out.status().message().find("outside the grid") != std::string::npos);
  CHECK(g.height_at(std::nan(""), 4900.0).status().code() == iso::core::StatusCode::kOutOfDomain);
  std::vector<double> h(4, 1.0);
  h[3] = std::nan("");
  const auto nd = fr::ElevationGrid::create(0, 0, 1, 1, 2, 2, h);
  REQUIRE(nd.ok());
  CHECK(nd->height_at(0.5, 0.5).status().message().find("no data") != std::string::npos);
  CHECK(fr::ElevationGrid::create(0, 0, 1, 1, 2, 2, {1, 2, 3}).status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(fr::ElevationGrid::create(0, 0, -1, 1, 2, 2, {1, 2, 3, 4}).status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(fr::ElevationGrid::create(0, 0, 1, 0, 2, 2, {1, 2, 3, 4}).status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(fr::ElevationGrid::create(0, 0, 1, 1, 1, 2, {1, 2}).status().code() == iso::core::StatusCode::kInvalidArgument);
}
}  // namespace iso_tests_frames_elevation_grid_test
