#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "iso/trajectory/delay_iteration.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_trajectory_delay_iteration_test {

using iso::trajectory::NavSample;
using iso::trajectory::Trajectory;

namespace {
// A turning, accelerating flight (circle with varying speed): the delay is observable.
Eigen::Vector3d flight(double t) {
  const double phase = 0.05 * t + 0.002 * t * t;
  return Eigen::Vector3d(300 * std::cos(phase), 300 * std::sin(phase), 120 + 0.5 * std::sin(0.3 * t));
}
Eigen::Vector3d flight_velocity(double t) {
  const double phase = 0.05 * t + 0.002 * t * t, dphase = 0.05 + 0.004 * t;
  return Eigen::Vector3d(-300 * std::sin(phase) * dphase, 300 * std::cos(phase) * dphase, 0.15 * std::cos(0.3 * t));
}
}  // namespace

TEST_CASE("trajectory: delay iteration recovers injected delays from -20 to +20 ms") {
  std::vector<NavSample> samples;
  for (int k = 0; k <= 2000; ++k) {  // 200 s at 10 Hz
    NavSample s;
    s.time_s = 0.1 * k;
    s.position_in_n = flight(s.time_s);
    s.velocity_in_n = flight_velocity(s.time_s);
    s.has_velocity = true;
    samples.push_back(s);
  }
  auto traj = Trajectory::create(samples);
  REQUIRE(traj.ok());
  std::vector<double> t_mark;
  for (double t = 5.0; t < 190.0; t += 1.7) t_mark.push_back(t);

  for (double dt_true : {-0.020, -0.0062, 0.0, 0.0062, 0.015, 0.020}) {
    // "Adjusted" camera positions: the truth at the exposure times t_mark + dt_true.
    std::vector<Eigen::Vector3d> camera;
    for (double t : t_mark) camera.push_back(flight(t + dt_true));
    // One-parameter Gauss-Newton on camera = p(t_mark + dt): correction = sum v.(c - p) / sum |v|^2.
    auto estimator = [&](const std::vector<NavSample>& states, double) -> iso::core::Result<double> {
      double num = 0, den = 0;
      for (std::size_t i = 0; i < states.size(); ++i) {
        num += states[i].velocity_in_n.dot(camera[i] - states[i].position_in_n);
        den += states[i].velocity_in_n.squaredNorm();
      }
      return num / den;
    };
    auto r = iso::trajectory::iterate_delay(*traj, t_mark, estimator);
    REQUIRE(r.ok());
    CHECK(r->converged);
    CHECK(r->iterations <= 4);
    CHECK(std::abs(r->delay_s - dt_true) < 2e-6);  // Hermite error at 10 Hz is far below 1 ms
    CHECK(r->delay_history_s.size() == static_cast<std::size_t>(r->iterations + 1));
  }
}

TEST_CASE("trajectory: delay iteration reports estimator errors and divergence") {
  std::vector<NavSample> samples(3);
  for (int k = 0; k < 3; ++k) samples[k].time_s = k;
  auto traj = Trajectory::create(samples);
  REQUIRE(traj.ok());
  auto failing = [](const std::vector<NavSample>&, double) -> iso::core::Result<double> {
    return iso::core::Status::rank_deficient("dt not observable: constant ground speed");
  };
  auto r = iso::trajectory::iterate_delay(*traj, {0.5, 1.5}, failing);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("pass 1") != std::string::npos);
  CHECK(r.status().message().find("not observable") != std::string::npos);
  auto runaway = [](const std::vector<NavSample>&, double) -> iso::core::Result<double> { return 0.4; };
  auto d = iso::trajectory::iterate_delay(*traj, {0.5}, runaway);
  REQUIRE_FALSE(d.ok());
  CHECK(d.status().code() == iso::core::StatusCode::kNumericalFailure);
}
}  // namespace iso_tests_trajectory_delay_iteration_test
