#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie/so3.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/simulation/block_simulator.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_simulation_block_simulator_test {

namespace sim = iso::simulation;

TEST_CASE("simulation: presets exist, unknown names are rejected with the list") {
  for (const char* n : {"cr1", "fw1", "fw2", "fw1-corridor"}) CHECK(sim::preset(n).ok());
  auto bad = sim::preset("fw3");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("fw1-corridor") != std::string::npos);
  auto o = *sim::preset("cr1");
  o.forward_overlap = 1.2;
  CHECK_FALSE(sim::simulate(o).ok());
}

TEST_CASE("simulation: the truth is self-consistent (collinearity, lever-arm, boresight, delay)") {
  auto o = *sim::preset("cr1");
  o.delay_s = 0.0;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  const auto& t = s->truth;
  CHECK(t.images.size() > 20);
  CHECK(t.measurements.size() > 500);
  REQUIRE(t.validate().ok());
  REQUIRE(s->block.validate().ok());
  // noise-free measurements reproject exactly through eq 4.2.1 + 4.3.1
  double max_r = 0;
  for (const auto& m : t.measurements) {
    iso::observation::ImagePointBrown ob;
    ob.measured_mm = {m.xy.x(), m.xy.y()};
    const auto& im = t.images[static_cast<std::size_t>(m.image)];
    double r[2] = {0, 0};
    REQUIRE(ob(im.x0_in_m.data(), im.w_m_from_c.data(), t.points[static_cast<std::size_t>(m.point)].x_in_m.data(),
               t.cameras[0].io.data(), r));
    max_r = std::max(max_r, std::hypot(r[0], r[1]));
  }
  MESSAGE("max reprojection residual " << max_r << " mm");
  CHECK(max_r < 1e-9);
  // GNSS antenna = X0 + R A; IMU attitude = R_c^m exp(delta) M (delay 0)
  const Eigen::Matrix3d c_from_b =
      iso::lie::rotation_from_angle_axis<double>(t.system.boresight_delta) * t.system.nominal_c_from_b;
  for (const auto& a : t.aerial) {
    const auto& im = t.images[static_cast<std::size_t>(a.image)];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    CHECK((a.position_in_m - (im.x0_in_m + R * t.system.lever_arm_in_c)).norm() < 1e-9);
    CHECK((a.m_from_b - R * c_from_b).norm() < 1e-12);
  }
  // every control/check point is seen by at least two images
  std::vector<int> rays(t.points.size(), 0);
  for (const auto& m : t.measurements) ++rays[static_cast<std::size_t>(m.point)];
  for (std::size_t p = 0; p < t.points.size(); ++p)
    if (t.points[p].role != iso::method::PointRole::kTie) CHECK(rays[p] >= 2);
}

TEST_CASE("simulation: a delay shifts the marks and the observed antenna by about V dt") {
  auto o = *sim::preset("cr1");
  o.delay_s = 0.02;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  const auto& t = s->truth;
  for (const auto& a : t.aerial) {
    const auto& im = t.images[static_cast<std::size_t>(a.image)];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    const Eigen::Vector3d ant_exp = im.x0_in_m + R * t.system.lever_arm_in_c;
    // eq 4.7.1 to first order: X_gnss(t_mark) = X_ant(t_exp) - V dt
    CHECK((a.position_in_m - (ant_exp - a.velocity_in_m * o.delay_s)).norm() < 2e-3);
    CHECK((a.position_in_m - ant_exp).norm() > 0.05);  // 5 m/s x 20 ms = 10 cm
  }
}
}  // namespace iso_tests_simulation_block_simulator_test
