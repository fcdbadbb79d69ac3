// Simulated blocks on a DEM (Terrain::kGrid): ground points lie on the grid (a tilted plane, which
// bilinear interpolation reproduces exactly, and the olinda DEM of ../shared/data/dem_small), a
// block on the olinda DEM adjusts with sigma0 ~ 1 and check points at the noise level, and every
// footprint problem (outside the grid, no-data cells, terrain above the flight) is a clear error.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "iso/frames/elevation_grid.hpp"
#include "iso/io/elevation_grid.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/data.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_simulation_terrain_grid_test {

namespace sim = iso::simulation;
namespace m = iso::method;
using iso::frames::ElevationGrid;

namespace {
// A grid in UTM-like coordinates with node heights h = h_c + a (E - E_c) + b (N - N_c).
std::shared_ptr<const ElevationGrid> tilted_plane(double a, double b, double nan_e = NAN, double nan_n = NAN) {
  const double e_c = 500000, n_c = 5000000, h_c = 300, step = 30;
  const int cols = 41, rows = 31;
  const double x0 = e_c - 20 * step, y0 = n_c + 15 * step;  // north-west node, dy < 0
  std::vector<double> h(static_cast<std::size_t>(cols * rows));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double e = x0 + j * step, n = y0 - i * step;
      h[static_cast<std::size_t>(i * cols + j)] =
          std::abs(e - nan_e) < 1 && std::abs(n - nan_n) < 1 ? std::numeric_limits<double>::quiet_NaN()
                                                           : h_c + a * (e - e_c) + b * (n - n_c);
    }
  auto g = ElevationGrid::create(x0, y0, step, -step, cols, rows, std::move(h));
  REQUIRE(g.ok());
  return std::make_shared<const ElevationGrid>(*g);
}

sim::ScenarioOptions on_grid(std::shared_ptr<const ElevationGrid> grid) {
  auto o = *sim::preset("cr1");
  o.terrain = sim::Terrain::kGrid;
  o.terrain_grid = std::move(grid);
  return o;
}
}  // namespace

TEST_CASE("simulation terrain grid: on a tilted-plane DEM the points follow the plane exactly") {
  const double a = 0.05, b = -0.03;
  auto o = on_grid(tilted_plane(a, b));
  o.terrain_grid_origin = Eigen::Vector2d(500030, 4999985);  // off the grid centre
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  // local (x, y) = (E - E0, N - N0), z = h(E, N) - h(E0, N0) = a x + b y for a plane
  double max_err = 0, zmin = 1e9, zmax = -1e9;
  for (const auto& p : s->truth.points) {
    const Eigen::Vector3d& x = p.x_in_m;
    max_err = std::max(max_err, std::abs(x.z() - (a * x.x() + b * x.y())));
    zmin = std::min(zmin, x.z()), zmax = std::max(zmax, x.z());
  }
  CHECK(s->truth.points.size() > 50);
  CHECK(max_err < 1e-9);
  CHECK(zmax - zmin > 8);  // 5 % and 3 % slopes over ~200 m
  CHECK(sim::terrain_grid_origin(o) == o.terrain_grid_origin);
  // default origin: the centre of the node extent (500000, 5000000), where h = 300
  o.terrain_grid_origin = Eigen::Vector2d::Constant(NAN);
  CHECK(sim::terrain_grid_origin(o) == Eigen::Vector2d(500000, 5000000));
}

TEST_CASE("simulation terrain grid: ground points of a cr1 block lie on the olinda DEM") {
  auto g = iso::io::read_esri_ascii_grid(ISO_REQUIRE_DATA("dem_small/olinda_dem_utm25s.asc"));
  REQUIRE_MESSAGE(g.ok(), g.status().to_string());
  auto grid = std::make_shared<const ElevationGrid>(*g);
  auto o = on_grid(grid);
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const Eigen::Vector2d e0 = sim::terrain_grid_origin(o);
  CHECK(e0.x() == doctest::Approx(0.5 * (grid->x_min() + grid->x_max())));
  const double h0 = *grid->height_at(e0.x(), e0.y());
  double max_err = 0, zmin = 1e9, zmax = -1e9;
  for (const auto& p : s->truth.points) {
    auto h = grid->height_at(e0.x() + p.x_in_m.x(), e0.y() + p.x_in_m.y());
    REQUIRE(h.ok());
    max_err = std::max(max_err, std::abs(p.x_in_m.z() + h0 - *h));
    zmin = std::min(zmin, p.x_in_m.z()), zmax = std::max(zmax, p.x_in_m.z());
  }
  MESSAGE("olinda cr1: " << s->truth.points.size() << " points, local heights " << zmin << " .. " << zmax << " m");
  CHECK(max_err < 1e-9);
  CHECK(zmax - zmin > 5);  // real relief, not a plane at 0
  REQUIRE(s->truth.validate().ok());
  REQUIRE(s->block.validate().ok());
}

TEST_CASE("simulation terrain grid: a block on the olinda DEM adjusts with sigma0 ~ 1 and noise-level check points") {
  auto g = iso::io::read_esri_ascii_grid(ISO_REQUIRE_DATA("dem_small/olinda_dem_utm25s.asc"));
  REQUIRE_MESSAGE(g.ok(), g.status().to_string());
  auto o = on_grid(std::make_shared<const ElevationGrid>(*g));
  o.terrain_grid_origin = Eigen::Vector2d(289600, 9120000);  // the hilly north-west corner (54..85 m)
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  auto r = iso::test::orient_lm(s->block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  // GSD = 60 m * 4.78 um / 15.84 mm = 1.8 cm, image noise 1 px
  const double gsd = o.height_m * o.pixel_mm / o.io[0];
  MESSAGE("olinda NW corner: sigma0 " << r->sigma0 << ", check-point RMS " << r->checkpoints.rms_m.transpose() << " m ("
                                      << r->checkpoints.count << " points), GSD " << gsd << " m");
  CHECK(r->summary.usable());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
  CHECK(r->checkpoints.count >= 10);
  CHECK(r->checkpoints.rms_m.head<2>().maxCoeff() < 1.0 * gsd);
  CHECK(r->checkpoints.rms_m.z() < 2.0 * gsd);
  CHECK(r->checkpoints.rms_m.minCoeff() > 0.02 * gsd);  // the noise is there
}

TEST_CASE("simulation terrain grid: outside the grid, no-data cells, terrain above the flight are errors") {
  auto grid = tilted_plane(0.0, 0.0);
  auto o = on_grid(grid);
  o.terrain_grid = nullptr;
  auto none = sim::simulate(o);
  REQUIRE_FALSE(none.ok());
  CHECK(none.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(none.status().message().find("terrain kGrid needs terrain_grid") != std::string::npos);

  o.terrain_grid = grid;
  o.terrain_grid_origin = Eigen::Vector2d(0, 0);  // origin far off the grid
  auto off = sim::simulate(o);
  REQUIRE_FALSE(off.ok());
  CHECK(off.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(off.status().message().find("terrain grid origin (E, N) = (0, 0) m under the block centre: elevation grid: point") !=
        std::string::npos);

  // origin inside, but 60 m from the eastern node edge: the 160 m cr1 block leaves the grid
  o.terrain_grid_origin = Eigen::Vector2d(grid->x_max() - 60, 5000000);
  auto edge = sim::simulate(o);
  REQUIRE_FALSE(edge.ok());
  CHECK(edge.status().code() == iso::core::StatusCode::kOutOfDomain);
  MESSAGE(edge.status().message());
  CHECK(edge.status().message().find("outside the grid") != std::string::npos);
  CHECK(edge.status().message().find("the block footprint must lie inside the grid") != std::string::npos);

  // a no-data node under the block
  auto hole = on_grid(tilted_plane(0.0, 0.0, 500030, 5000030));
  auto h = sim::simulate(hole);
  REQUIRE_FALSE(h.ok());
  CHECK(h.status().message().find("no data around") != std::string::npos);

  // a 45 deg slope climbs 80 m over the 160 m block: higher than the 60 m flight
  auto steep = on_grid(tilted_plane(1.0, 0.0));
  auto st = sim::simulate(steep);
  REQUIRE_FALSE(st.ok());
  CHECK(st.status().message().find("reaches the flight height 60") != std::string::npos);
}
}  // namespace iso_tests_simulation_terrain_grid_test
