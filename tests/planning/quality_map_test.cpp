// Overlap-count and GSD maps (§3.4.5, eq 3.4.1): geometric invariants of planned blocks, the closed-form
// GSD on flat ground and of a tilted image, and a terrain-following block on the Olinda DEM.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "asc_grid.hpp"
#include "iso/frames/frame.hpp"
#include "iso/frames/transform.hpp"
#include "iso/geodesy/crs.hpp"
#include "iso/planning/flight_pattern.hpp"
#include "iso/planning/quality_map.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_quality_map_test {

namespace pl = iso::planning;
using iso::core::deg_to_rad;

namespace {
iso::geodesy::LocalCartesian frame() {
  return *iso::geodesy::LocalCartesian::create(iso::geodesy::kWgs84, iso::geodesy::geodetic_from_deg(46.5, 6.6, 400));
}
iso::frames::ElevationGrid flat(double z) {
  return *iso::frames::ElevationGrid::create(-200, -200, 5, 5, 201, 201, std::vector<double>(201 * 201, z));
}
}  // namespace

TEST_CASE("every AOI cell is seen by at least floor(L / base) images and the GSD is p H / c on flat ground") {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.speed = 10, uav.max_height = 150;
  const double forward = 0.78, side = 0.6;  // L / base = 4.545 -> 4 images per strip; W / d = 2.5
  auto fp = pl::bottom_up(cam, uav, 0.03, forward, side);
  REQUIRE(fp.ok());
  const int k_along = static_cast<int>(std::floor(1 / (1 - forward)));
  CHECK(k_along == 4);
  const auto dem = flat(20);
  auto poly = pl::Polygon::create({{0, 0}, {400, 20}, {380, 300}, {40, 320}});
  REQUIRE(poly.ok());
  for (double heading_deg : {0.0, 30.0, 125.0}) {
    pl::BlockOptions opt;
    opt.heading = deg_to_rad(heading_deg);
    opt.ground_z = 20;
    auto m = pl::plan_block(frame(), *poly, cam, uav, *fp, opt);
    REQUIRE(m.ok());
    auto q = pl::quality_map(dem, m->exposures, cam, &*poly);
    REQUIRE(q.ok());
    const auto st = q->statistics();
    CHECK(st.cells > 3000);
    CHECK(st.uncovered == 0);
    CHECK(st.min_count >= k_along);
    CHECK(q->fraction_at_least(k_along) == 1.0);
    CHECK(q->fraction_at_least(2 * k_along) > 0.5);  // inside: two strips (side overlap 60 %)
    CHECK(st.gsd_min == doctest::Approx(0.03).epsilon(1e-9));
    CHECK(st.gsd_max == doctest::Approx(0.03).epsilon(1e-9));
  }
}

TEST_CASE("the GSD map of a flown tilted image matches p H / (c cos^1.5 tilt) under the principal ray") {
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  const double tilt = deg_to_rad(20.0), h = 100;
  // Camera at (0, 0, h) rolled about the mapping x axis: R_c^m = Rx(tilt); the principal ray hits the
  // ground at y = h tan(tilt) (camera looks along -z_c = (0, sin, -cos)).
  Eigen::Matrix3d rx;
  rx << 1, 0, 0, 0, std::cos(tilt), -std::sin(tilt), 0, std::sin(tilt), std::cos(tilt);
  using Tr = iso::frames::Transform<iso::frames::Mapping, iso::frames::Camera, double>;
  const Tr eo(iso::frames::Rotation<iso::frames::Mapping, iso::frames::Camera, double>(rx),
              iso::frames::Point<iso::frames::Mapping, double>(0, 0, h));
  const auto shots = pl::exposures_from_eo({eo});
  REQUIRE(shots.size() == 1);
  CHECK((shots[0].position - Eigen::Vector3d(0, 0, h)).norm() == 0);
  // A fine flat DEM around the principal point, cell 0.5 m.
  const double yc = h * std::tan(tilt);
  auto dem = iso::frames::ElevationGrid::create(-10.25, yc - 10.25, 0.5, 0.5, 42, 42, std::vector<double>(42 * 42, 0.0));
  REQUIRE(dem.ok());
  auto q = pl::quality_map(*dem, shots, cam);
  REQUIRE(q.ok());
  const double expect = 4.78e-6 * h / (0.016 * std::pow(std::cos(tilt), 1.5));
  const double g = q->gsd_best[q->index(20, 20)];  // cell centred on (0, yc)
  CHECK(q->centre(20, 20).x() == doctest::Approx(0.0));
  CHECK(q->centre(20, 20).y() == doctest::Approx(yc));
  CHECK(g == doctest::Approx(expect).epsilon(1e-3));
  CHECK(q->count[q->index(20, 20)] == 1);
  CHECK_FALSE(pl::quality_map(*dem, {}, cam).ok());
}

TEST_CASE("terrain-following block on the Olinda DEM: overlap and GSD statistics") {
  const std::string path = ISO_REQUIRE_DATA("dem_small/olinda_dem_utm25s.asc");
  auto src = iso::test::read_asc_grid(path);
  REQUIRE(src.ok());
  auto crs = iso::geodesy::Crs::parse("EPSG:32725");
  REQUIRE(crs.ok());
  // AOI around the DEM centre (UTM 25 S), 1.2 km x 0.9 km.
  const double e0 = 0.5 * (src->x_min() + src->x_max()), n0 = 0.5 * (src->y_min() + src->y_max());
  std::vector<std::pair<double, double>> ll;
  for (auto [de, dn] : std::vector<std::pair<double, double>>{{-600, -450}, {600, -450}, {600, 450}, {-600, 450}}) {
    auto g = crs->to_wgs84(Eigen::Vector3d(e0 + de, n0 + dn, 0));
    REQUIRE(g.ok());
    ll.emplace_back(iso::core::rad_to_deg(g->lat), iso::core::rad_to_deg(g->lon));
  }
  auto area = pl::area_from_wgs84(ll, 0);
  REQUIRE(area.ok());
  auto dem = pl::resample_dem(*src, *crs, area->frame, -900, -700, 900, 700, 20);
  REQUIRE(dem.ok());
  const auto cam = pl::FrameCamera::sony_nex5r_16mm();
  pl::Platform uav;
  uav.speed = 12, uav.max_height = 150;
  auto fp = pl::bottom_up(cam, uav, 0.03, 0.78, 0.6);
  REQUIRE(fp.ok());
  pl::BlockOptions opt;
  opt.heading = deg_to_rad(20.0);
  opt.reference = pl::HeightReference::kTerrainFollowing;
  auto m = pl::plan_block(area->frame, area->polygon, cam, uav, *fp, opt, &*dem);
  REQUIRE(m.ok());
  for (const auto& e : m->exposures)
    CHECK(e.position.z() - *dem->height_at(e.position.x(), e.position.y()) == doctest::Approx(fp->height));
  auto q = pl::quality_map(*dem, m->exposures, cam, &area->polygon);
  REQUIRE(q.ok());
  const auto st = q->statistics();
  MESSAGE("Olinda: cells " << st.cells << ", images per cell " << st.min_count << ".." << st.max_count << " (mean "
                           << st.mean_count << "), GSD " << st.gsd_min << ".." << st.gsd_max << " m");
  CHECK(st.cells > 2000);
  CHECK(st.uncovered == 0);
  CHECK(st.min_count >= 3);  // floor(L / base) = 4 on flat ground; slopes may cost one image at a strip edge
  CHECK(q->fraction_at_least(4) > 0.95);
  // Bounds in closed form. For a pinhole the area GSD of a surface element is
  // p d / c sqrt(cos(alpha) / cos(theta)) (d depth along the axis, alpha the ray's off-axis angle,
  // theta its incidence angle on the surface). With terrain following, d lies in [H - relief, H + relief]
  // (relief = max - min terrain height of the AOI's cells); alpha <= alpha_max (the sensor's
  // half-diagonal field angle) and theta <= alpha_max + slope_max. Hence
  //   p (H - relief) / c sqrt(cos alpha_max) <= GSD <= p (H + relief) / c / sqrt(cos(alpha_max + slope_max)).
  double h_min = 1e300, h_max = -1e300, slope_max = 0;
  for (int i = 0; i < q->rows; ++i)
    for (int j = 0; j < q->cols; ++j) {
      if (!q->evaluated[q->index(j, i)]) continue;
      const double h00 = dem->node(j, i), h10 = dem->node(j + 1, i), h01 = dem->node(j, i + 1), h11 = dem->node(j + 1, i + 1);
      h_min = std::min({h_min, h00, h10, h01, h11}), h_max = std::max({h_max, h00, h10, h01, h11});
      const double gx = 0.5 * (h10 - h00 + h11 - h01) / dem->dx(), gy = 0.5 * (h01 - h00 + h11 - h10) / dem->dy();
      slope_max = std::max(slope_max, std::atan(std::hypot(gx, gy)));
    }
  const double relief = h_max - h_min;
  const double alpha_max = std::atan(0.5 * std::hypot(cam.sensor_width(), cam.sensor_height()) / cam.principal_distance);
  const double g_lo = cam.pixel_size * (fp->height - relief) / cam.principal_distance * std::sqrt(std::cos(alpha_max));
  const double g_hi =
      cam.pixel_size * (fp->height + relief) / cam.principal_distance / std::sqrt(std::cos(alpha_max + slope_max));
  MESSAGE("Olinda AOI: relief " << relief << " m, max slope " << iso::core::rad_to_deg(slope_max) << " deg, GSD bounds ["
                                << g_lo << ", " << g_hi << "] m");
  CHECK(relief > 10);  // the test needs real terrain
  CHECK(st.gsd_min >= 0.99 * g_lo);  // 1 %: finite 20 m cells instead of surface elements
  CHECK(st.gsd_max <= 1.01 * g_hi);
  // The mean over the AOI stays at the planned GSD (terrain following, mostly gentle slopes).
  CHECK(st.gsd_mean == doctest::Approx(0.03).epsilon(0.05));
  // The same AOI with a DEM that stops short: the plan is refused.
  auto small = pl::resample_dem(*src, *crs, area->frame, -900, -700, 300, 700, 20);
  REQUIRE(small.ok());
  auto refused = pl::plan_block(area->frame, area->polygon, cam, uav, *fp, opt, &*small);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().message().find("the DEM does not cover the area: AOI vertex") == 0);
}
}  // namespace iso_tests_planning_quality_map_test
