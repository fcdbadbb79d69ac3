#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "fixture.hpp"
#include "iso/report/statistics.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_statistics_test {

namespace rep = iso::report;
namespace m = iso::method;

TEST_CASE("report statistics: mean and poorest point precision per role (Tab. 7.10)") {
  const auto r = iso::test::hand_result();
  const auto tie = rep::point_precision_summary(r, m::PointRole::kTie);
  CHECK(tie.count == 2);
  CHECK(tie.mean_sigma_m.x() == doctest::Approx(0.020));
  CHECK(tie.mean_sigma_m.y() == doctest::Approx(0.015));
  CHECK(tie.mean_sigma_m.z() == doctest::Approx(0.020));
  CHECK(tie.max_sigma_m.x() == doctest::Approx(0.030));
  CHECK(tie.max_sigma_m.y() == doctest::Approx(0.020));
  CHECK(tie.max_sigma_m.z() == doctest::Approx(0.030));
  const auto gcp = rep::point_precision_summary(r, m::PointRole::kControl);
  CHECK(gcp.count == 1);
  CHECK(gcp.max_sigma_m.z() == doctest::Approx(0.004));
  CHECK(rep::point_precision_summary(r, m::PointRole::kCheck).count == 0);  // no covariance
  m::OrientationResult empty;
  CHECK(rep::point_precision_summary(empty, m::PointRole::kTie).count == 0);
}

TEST_CASE("report statistics: position and image residual statistics skip NaN entries") {
  const auto r = iso::test::hand_result();
  const auto p = rep::position_residual_stats(r);
  CHECK(p.count == 3);
  CHECK(p.rms.x() == doctest::Approx(0.138));
  CHECK(p.rms.y() == doctest::Approx(0.0276 / std::sqrt(3.0)));
  CHECK(p.mean.x() == doctest::Approx(-0.138 / 3.0));
  CHECK(p.max_abs.y() == doctest::Approx(0.0276));
  const auto im = rep::image_residual_stats(r);
  CHECK(im.count == 3);
  CHECK(im.unit == "mm");  // the thesis camera
  CHECK(im.rms.x() == doctest::Approx(1e-3 * std::sqrt(46.0 / 3.0)));
  CHECK(im.rms.y() == doctest::Approx(1e-3 * std::sqrt(28.0)));
  CHECK(im.max_abs.y() == doctest::Approx(0.008));
  // no px camera in the block: nothing in px
  const auto px = rep::image_residual_stats(r, "px");
  CHECK(px.unit == "px");
  CHECK(px.count == 0);
}

TEST_CASE("report statistics: image residuals of mm and px cameras are never mixed") {
  // image 2 (measurement 3: v = (0.006, 0.008)) taken by a pinhole camera in px, the others in mm
  auto r = iso::test::hand_result();
  m::CameraIo px = m::CameraIo::of_model(m::CameraModel::kPinhole, "px");
  px.io = {1000.0, 1000.0, 6.0, 8.0};
  r.adjusted.cameras.push_back(px);
  r.adjusted.images[2].camera = 1;
  const auto mm = rep::image_residual_stats(r);  // mixed block: the mm cameras
  CHECK(mm.unit == "mm");
  CHECK(mm.count == 2);
  CHECK(mm.rms.x() == doctest::Approx(std::sqrt((0.003 * 0.003 + 0.001 * 0.001) / 2)));
  CHECK(mm.rms.y() == doctest::Approx(std::sqrt((0.004 * 0.004 + 0.002 * 0.002) / 2)));
  CHECK(mm.max_abs.x() == doctest::Approx(0.003));
  const auto p = rep::image_residual_stats(r, "px");
  CHECK(p.unit == "px");
  CHECK(p.count == 1);
  CHECK(p.rms.x() == doctest::Approx(0.006));
  CHECK(p.rms.y() == doctest::Approx(0.008));
  // a block of px cameras only: px by default
  r.adjusted.cameras[0] = px;
  const auto all = rep::image_residual_stats(r);
  CHECK(all.unit == "px");
  CHECK(all.count == 3);
}

TEST_CASE("report statistics: radial and tangential components about the principal point") {
  auto r = iso::test::hand_result();
  auto all = rep::placed_image_residuals(r);
  REQUIRE(all.size() == 3);  // the NaN residual of the check point is skipped
  CHECK(all[1].measurement == 1);
  CHECK(all[1].radial_distance == doctest::Approx(5.0));
  CHECK(all[1].v_radial == doctest::Approx(0.0022));
  CHECK(all[1].v_tangential == doctest::Approx(-0.0004));
  CHECK(all[2].radial_distance == doctest::Approx(10.0));
  CHECK(all[2].v_radial == doctest::Approx(0.010));
  CHECK(std::abs(all[2].v_tangential) < 1e-15);
  // principal point shift moves the centre: (6, 8) - (3, 4) = (3, 4), r = 5
  r.adjusted.cameras[0].io[1] = 3.0;
  r.adjusted.cameras[0].io[2] = 4.0;
  all = rep::placed_image_residuals(r, 2);
  REQUIRE(all.size() == 1);
  CHECK(all[0].radial_distance == doctest::Approx(5.0));
  CHECK(rep::placed_image_residuals(r, 0).size() == 1);
  CHECK(rep::placed_image_residuals(r, -1, 1).empty());
}

TEST_CASE("report statistics: straight line of eq 7.5.1 with the slope sigma") {
  // y = 2x + 1 + e with e = (+1, -1, -1, +1) at x = 0..3: slope stays 2 (e is orthogonal to x - mean)
  const std::vector<double> x{0, 1, 2, 3}, y{2, 2, 4, 8};
  auto f = rep::fit_line(x, y);
  REQUIRE(f.ok());
  CHECK(f->a0 == doctest::Approx(2.0));
  CHECK(f->a1 == doctest::Approx(1.0));
  // s^2 = 4 / (4 - 2) = 2, sum (x - 1.5)^2 = 5 -> sigma = sqrt(2 / 5)
  CHECK(f->sigma_a0 == doctest::Approx(std::sqrt(0.4)));
  CHECK(f->count == 4);
  CHECK_FALSE(rep::fit_line({1.0}, {2.0}).ok());
  CHECK_FALSE(rep::fit_line({1.0, 1.0}, {2.0, 3.0}).ok());
  CHECK_FALSE(rep::fit_line({1.0, 2.0}, {2.0}).ok());
  const double nan = std::nan("");
  auto g = rep::fit_line({0.0, nan, 1.0}, {1.0, 5.0, 3.0});
  REQUIRE(g.ok());
  CHECK(g->a0 == doctest::Approx(2.0));
  CHECK(g->count == 2);
}

TEST_CASE("report statistics: the delay in GNSS residuals v = V dt") {
  auto r = iso::test::hand_result();
  auto d = rep::delay_from_position_residuals(r);
  REQUIRE(d.ok());
  CHECK(d->delay_s == doctest::Approx(-0.0092));
  CHECK(d->sigma_s < 1e-12);
  CHECK(d->count == 3);
  // noise orthogonal to V on event 0 (along Z) leaves dt and gives s^2 = e^2 / (3n - 1)
  r.position_residuals_m[0].z() += 0.02;
  d = rep::delay_from_position_residuals(r);
  REQUIRE(d.ok());
  CHECK(d->delay_s == doctest::Approx(-0.0092));
  const double svv = 15.0 * 15.0 * 3 + 9.0;
  CHECK(d->sigma_s == doctest::Approx(std::sqrt(0.02 * 0.02 / 8.0 / svv)));
  for (auto& a : r.adjusted.aerial) a.has_velocity = false;
  CHECK_FALSE(rep::delay_from_position_residuals(r).ok());
}
}  // namespace iso_tests_report_statistics_test
