#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "iso/lie/so3.hpp"
#include "iso/trajectory/trajectory.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_trajectory_trajectory_test {

using iso::trajectory::NavSample;
using iso::trajectory::Trajectory;

namespace {
// Cubic test motion p(t) = a + b t + c t^2 + d t^3 (exactly representable by cubic Hermite).
Eigen::Vector3d cubic(double t) {
  return Eigen::Vector3d(1 + 2 * t - 0.5 * t * t + 0.03 * t * t * t, -3 + 0.7 * t + 0.2 * t * t - 0.01 * t * t * t,
                         100 + 0.1 * t * t * t);
}
Eigen::Vector3d cubic_rate(double t) {
  return Eigen::Vector3d(2 - t + 0.09 * t * t, 0.7 + 0.4 * t - 0.03 * t * t, 0.3 * t * t);
}
// Attitude rotating at a constant body rate about a fixed axis: R(t) = R0 exp([w t]).
const Eigen::Vector3d kRate(0.02, -0.05, 0.3);
Eigen::Matrix3d attitude(double t) {
  const Eigen::Matrix3d r0 = iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(0.1, 0.2, -0.3));
  return r0 * iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(kRate * t));
}

std::vector<NavSample> make_samples(double t0, double t1, double dt, bool velocity) {
  std::vector<NavSample> s;
  for (double t = t0; t <= t1 + 1e-12; t += dt) {
    NavSample n;
    n.time_s = t;
    n.position_in_n = cubic(t);
    n.velocity_in_n = cubic_rate(t);
    n.has_velocity = velocity;
    n.n_from_b = attitude(t);
    n.has_attitude = true;
    n.angular_rate_in_b = kRate;
    n.has_angular_rate = true;
    n.sigma_position_m = Eigen::Vector3d(0.02, 0.02, 0.04 + 0.001 * t);
    s.push_back(n);
  }
  return s;
}
}  // namespace

TEST_CASE("trajectory: Hermite interpolation reproduces a cubic motion and its velocity") {
  auto traj = Trajectory::create(make_samples(0.0, 10.0, 0.5, true));
  REQUIRE(traj.ok());
  for (double t = 0.0; t <= 10.0; t += 0.0137) {
    auto s = traj->at(t);
    REQUIRE(s.ok());
    CHECK((s->position_in_n - cubic(t)).norm() < 1e-9);
    CHECK((s->velocity_in_n - cubic_rate(t)).norm() < 1e-9);
    CHECK(s->has_velocity);
  }
}

TEST_CASE("trajectory: without velocities position is linear between epochs") {
  auto traj = Trajectory::create(make_samples(0.0, 4.0, 1.0, false));
  REQUIRE(traj.ok());
  auto s = traj->at(2.25);
  REQUIRE(s.ok());
  const Eigen::Vector3d expect = 0.75 * cubic(2.0) + 0.25 * cubic(3.0);
  CHECK((s->position_in_n - expect).norm() < 1e-12);
  CHECK((s->velocity_in_n - (cubic(3.0) - cubic(2.0))).norm() < 1e-12);
}

TEST_CASE("trajectory: SLERP is exact for a constant body rate, sigmas are linear") {
  auto traj = Trajectory::create(make_samples(0.0, 10.0, 0.5, true));
  REQUIRE(traj.ok());
  for (double t = 0.01; t < 10.0; t += 0.377) {
    auto s = traj->at(t);
    REQUIRE(s.ok());
    REQUIRE(s->has_attitude);
    const Eigen::Matrix3d err = attitude(t).transpose() * s->n_from_b;
    CHECK(iso::lie::angle_axis_from_rotation<double>(err).norm() < 1e-12);
    CHECK((s->angular_rate_in_b - kRate).norm() < 1e-15);
    CHECK(s->sigma_position_m.z() == doctest::Approx(0.04 + 0.001 * t).epsilon(1e-12));
  }
  // exactly at the epochs the samples are returned
  auto first = traj->at(0.0);
  auto last = traj->at(10.0);
  REQUIRE(first.ok());
  REQUIRE(last.ok());
  CHECK((last->position_in_n - cubic(10.0)).norm() < 1e-12);
}

TEST_CASE("trajectory: invalid samples and queries are rejected naming index and value") {
  auto s = make_samples(0.0, 3.0, 1.0, true);
  CHECK_FALSE(Trajectory::create({s[0]}).ok());
  auto unsorted = s;
  unsorted[2].time_s = 0.5;
  auto r1 = Trajectory::create(unsorted);
  REQUIRE_FALSE(r1.ok());
  CHECK(r1.status().message().find("sample 2") != std::string::npos);
  CHECK(r1.status().message().find("strictly increasing") != std::string::npos);
  auto nan = s;
  nan[1].position_in_n.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(Trajectory::create(nan).status().message().find("position is not finite") != std::string::npos);
  auto bad_rot = s;
  bad_rot[3].n_from_b(0, 0) = 2.0;
  CHECK(Trajectory::create(bad_rot).status().message().find("not a proper rotation") != std::string::npos);
  auto neg_sigma = s;
  neg_sigma[0].sigma_velocity_mps.y() = -0.1;
  CHECK(Trajectory::create(neg_sigma).status().message().find("-0.1") != std::string::npos);
  auto traj = Trajectory::create(s);
  REQUIRE(traj.ok());
  auto out = traj->at(3.5);
  REQUIRE_FALSE(out.ok());
  CHECK(out.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(out.status().message().find("3.5") != std::string::npos);
  auto ev = traj->at_events({0.5, 1.0, 2.999}, 0.002);
  REQUIRE_FALSE(ev.ok());
  CHECK(ev.status().message().find("camera event 2") != std::string::npos);
}
}  // namespace iso_tests_trajectory_trajectory_test
