// Planning maths against closed forms (eqs 2.8.1-2.8.4, 3.3.1-3.3.4) and the thesis' numbers
// (§6.4.2: Figs. 6.9-6.10, Tab. 6.5).
#include <doctest/doctest.h>

#include <cmath>

#include "iso/planning/photo_geometry.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_photo_geometry_test {

namespace pl = iso::planning;
using iso::core::deg_to_rad;

namespace {
pl::FrameCamera nex() { return pl::FrameCamera::sony_nex5r_16mm(); }  // c 16 mm, 4.78 um, 4912 x 3264
}  // namespace

TEST_CASE("photo scale, GSD and footprint follow eqs 2.8.1-2.8.2") {
  const auto cam = nex();
  CHECK(pl::photo_scale(0.016, 100.0) == doctest::Approx(1.6e-4));
  CHECK(pl::gsd(cam, 100.0) == doctest::Approx(4.78e-6 * 100 / 0.016).epsilon(1e-14));  // 2.9875 cm
  CHECK(pl::gsd(cam, 100.0) == doctest::Approx(0.029875).epsilon(1e-12));
  CHECK(pl::height_for_gsd(cam, 0.029875) == doctest::Approx(100.0).epsilon(1e-12));
  const auto fp = pl::footprint(cam, 100.0);
  CHECK(fp.across == doctest::Approx(4912 * 4.78e-6 * 100 / 0.016).epsilon(1e-12));  // 146.747 m
  CHECK(fp.along == doctest::Approx(3264 * 4.78e-6 * 100 / 0.016).epsilon(1e-12));   // 97.512 m
  auto side = cam;
  side.mount = pl::CameraMount::kNadirImageXForward;
  CHECK(pl::footprint(side, 100.0).across == doctest::Approx(fp.along));
  CHECK(pl::footprint(side, 100.0).along == doctest::Approx(fp.across));
}

TEST_CASE("spacing for an overlap is footprint times one minus overlap (eq 3.3.1)") {
  CHECK(pl::spacing_for_overlap(100.0, 0.8) == doctest::Approx(20.0));
  CHECK(pl::spacing_for_overlap(146.0, 0.6) == doctest::Approx(58.4));
  CHECK(pl::overlap_for_spacing(100.0, 20.0) == doctest::Approx(0.8));
  CHECK(pl::trigger_interval(20.0, 12.5) == doctest::Approx(1.6));  // eq 3.3.2
}

TEST_CASE("bottom-up and top-down planning are inverse to each other") {
  const auto cam = nex();
  pl::Platform uav;
  uav.speed = 12, uav.max_height = 150;
  auto bu = pl::bottom_up(cam, uav, 0.03, 0.8, 0.6);
  REQUIRE(bu.ok());
  const double h = 0.03 * 0.016 / 4.78e-6;  // 100.418 m
  CHECK(bu->height == doctest::Approx(h).epsilon(1e-12));
  CHECK(bu->base == doctest::Approx(3264 * 0.03 * 0.2).epsilon(1e-12));          // along footprint = rows * GSD
  CHECK(bu->line_spacing == doctest::Approx(4912 * 0.03 * 0.4).epsilon(1e-12));  // across footprint = cols * GSD
  CHECK(bu->trigger_interval == doctest::Approx(3264 * 0.03 * 0.2 / 12).epsilon(1e-12));
  auto td = pl::top_down(cam, uav, bu->height, bu->line_spacing, bu->base);
  REQUIRE(td.ok());
  CHECK(td->gsd == doctest::Approx(0.03).epsilon(1e-12));
  CHECK(td->forward_overlap == doctest::Approx(0.8).epsilon(1e-12));
  CHECK(td->side_overlap == doctest::Approx(0.6).epsilon(1e-12));
  // Top-down with the FW1 flight height of the thesis (Tab. 6.1: 120 m -> about 3.6 cm with 16 mm).
  auto fw1 = pl::top_down(cam, uav, 120, 80, 20);
  REQUIRE(fw1.ok());
  CHECK(fw1->gsd == doctest::Approx(0.035850).epsilon(1e-6));
  CHECK(fw1->side_overlap == doctest::Approx(1 - 80 / (4912 * 4.78e-6 * 120 / 0.016)).epsilon(1e-12));
  auto gap = pl::top_down(cam, uav, 100, 200, 20);
  REQUIRE_FALSE(gap.ok());
  CHECK(gap.status().message() == "line spacing 200 m must be in (0, 146.746) m, the across-track footprint");
}

TEST_CASE("motion blur from speed and angular rate follows eqs 3.3.3-3.3.4") {
  auto cam = nex();
  cam.exposure_time = 1.0 / 1000;
  // b = v eps c / (h p) = 15 * 1e-3 * 0.016 / (100 * 4.78e-6) = 0.50209 px: at the half-pixel rule of thumb.
  CHECK(pl::blur_from_speed_px(cam, 15, 100) == doctest::Approx(15 * 1e-3 * 0.016 / (100 * 4.78e-6)).epsilon(1e-12));
  CHECK(pl::blur_from_speed_px(cam, 15, 100) == doctest::Approx(0.502092).epsilon(1e-5));
  // Maximal roll rate of Tab. 6.5, 57.6 deg/s: b = c omega eps / p = 3.365 px.
  CHECK(pl::blur_from_rate_px(cam, deg_to_rad(57.6)) == doctest::Approx(0.016 * deg_to_rad(57.6) * 1e-3 / 4.78e-6).epsilon(1e-12));
  CHECK(pl::blur_from_rate_px(cam, deg_to_rad(57.6)) == doctest::Approx(3.3650).epsilon(1e-4));
}

TEST_CASE("expected ground precision follows eqs 2.8.3-2.8.4") {
  const auto cam = nex();
  // One pixel of image precision gives one GSD on the ground.
  CHECK(pl::sigma_xy(cam, 4.78e-6, 100) == doctest::Approx(pl::gsd(cam, 100)).epsilon(1e-12));
  // Normal case: h / b = 100 / 20 = 5 times the planimetric precision.
  CHECK(pl::sigma_z(cam, 4.78e-6, 100, 20) == doctest::Approx(5 * pl::gsd(cam, 100)).epsilon(1e-12));
}

TEST_CASE("ground errors of attitude and synchronisation errors match Figs 2.22, 6.9 and 6.10") {
  // Fig. 2.22: h tan(error); 0.1 deg from 100 m gives 17.45 cm.
  CHECK(pl::ground_error_from_attitude(100, deg_to_rad(0.1)) == doctest::Approx(100 * std::tan(deg_to_rad(0.1))));
  CHECK(pl::ground_error_from_attitude(100, deg_to_rad(0.1)) == doctest::Approx(0.174533).epsilon(1e-5));
  // §6.4.2: 1 ms at 10 and 20 m/s -> 1 and 2 cm; 5 ms -> 5 and 10 cm.
  CHECK(pl::position_error_from_sync(1e-3, 10) == doctest::Approx(0.01));
  CHECK(pl::position_error_from_sync(1e-3, 20) == doctest::Approx(0.02));
  CHECK(pl::position_error_from_sync(5e-3, 10) == doctest::Approx(0.05));
  CHECK(pl::position_error_from_sync(5e-3, 20) == doctest::Approx(0.10));
  // Tab. 6.5 and text: max roll rate 57.6 deg/s with 1 ms gives 0.058 deg; mean 7.9 deg/s with 1-2 ms about 0.01 deg.
  // (the thesis' attitude errors, projected from 100 m by h tan(error))
  CHECK(pl::ground_error_from_sync_rate(1e-3, deg_to_rad(57.6), 100) == doctest::Approx(100 * std::tan(deg_to_rad(0.0576))));
  CHECK(pl::ground_error_from_sync_rate(1.5e-3, deg_to_rad(7.9), 100) ==
        doctest::Approx(100 * std::tan(deg_to_rad(0.01))).epsilon(0.2));
  CHECK(pl::ground_error_from_sync_rate(-1e-3, deg_to_rad(57.6), 100) ==
        doctest::Approx(-pl::ground_error_from_sync_rate(1e-3, deg_to_rad(57.6), 100)));  // sign follows dt
}

TEST_CASE("turning radius of a coordinated turn is v squared over g tan bank") {
  CHECK(pl::turning_radius(15, deg_to_rad(30.0)) == doctest::Approx(225 / (9.80665 * std::tan(deg_to_rad(30.0)))).epsilon(1e-14));
  CHECK(pl::turning_radius(15, deg_to_rad(30.0)) == doctest::Approx(39.738).epsilon(1e-4));
  pl::Platform fw;
  fw.fixed_wing = true, fw.speed = 15, fw.max_bank = deg_to_rad(30.0);
  CHECK(fw.turn_radius() == doctest::Approx(39.738).epsilon(1e-4));
  fw.fixed_wing = false;
  CHECK(fw.turn_radius() == 0);
}
}  // namespace iso_tests_planning_photo_geometry_test
