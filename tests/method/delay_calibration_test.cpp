// Synchronisation delay (delay_calibration.hpp, thesis §7.5): methods I-IV recover an injected delay
// (+12 ms, -8 ms) with the right sign through the re-extraction loop of Fig. 7.23; the camera-frame
// sign convention of method I; the observability warning with constant speed and a free lever-arm,
// absent with varying wind speed; bad input. orient comes from tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/method/delay_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "iso/trajectory/trajectory.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_delay_calibration_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
auto orient = [](const m::ImageBlock& b, const m::OrientationConfig& c) { return iso::test::orient_lm(b, c); };

struct Case {
  sim::SimulatedBlock s;
  iso::trajectory::Trajectory traj;
};

// A small multicopter block (cr1 at reduced size) with a 20 Hz navigation solution; the lever-arm
// and IO are known (the thesis' §7.5.1 strategy), the boresight is estimated.
Case make(double dt, unsigned seed, double speed_variation = 1.5, double acceleration = 0.15, bool fast = false) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  o.area_length_m = 120;
  o.area_width_m = 90;
  if (fast) {
    // method I sees dt only through the EO of an indirect SO (a few cm): it needs speed, and speed
    // variation (the thesis: up to 13 m/s), and a well-controlled block
    o.area_length_m = 160;
    o.speed_mps = 10;
    speed_variation = 4;
    acceleration = 0.4;
    o.num_control = 8;
    o.image_sigma_px = 0.5;
  }
  o.delay_s = dt;
  o.speed_variation_mps = speed_variation;
  o.acceleration_mps2 = acceleration;
  o.navigation_rate_hz = 20;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  auto t = iso::trajectory::Trajectory::create(s->navigation);
  REQUIRE_MESSAGE(t.ok(), t.status().to_string());
  return {*s, *t};
}

m::DelayCalibrationResult run(const Case& c, m::DelayMethod method) {
  m::DelayCalibrationOptions o;
  o.method = method;
  o.iteration.tolerance_s = 2e-4;
  auto r = m::calibrate_delay(c.s.block, c.traj, o, orient);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE("method " << std::string(m::roman(method)) << ": dt " << 1e3 * r->delay_s << " +- " << 1e3 * r->sigma_s << " ms (true "
                    << 1e3 * c.s.truth.system.delay_s << "), passes " << r->iterations << ", speed " << r->speed_mean_mps
                    << " +- " << r->speed_std_mps << " m/s");
  return *r;
}

void check_recovered(const m::DelayCalibrationResult& r, double dt_true, double k_sigma, double max_sigma_s = 3e-3) {
  CHECK(r.re_extracted);
  CHECK(r.converged);
  CHECK(r.sigma_s > 0);
  CHECK(r.sigma_s < max_sigma_s);
  CHECK((r.delay_s > 0) == (dt_true > 0));  // the sign
  CHECK(std::abs(r.delay_s - dt_true) < k_sigma * r.sigma_s + 2e-4);
  CHECK(r.observable());
}
}  // namespace

TEST_CASE("simulated navigation: interpolated at t_mark + dt it is the antenna at the exposure") {
  Case c = make(0.012, 3);
  const auto& t = c.s.truth;
  double ss = 0;
  for (std::size_t k = 0; k < t.aerial.size(); ++k) {
    const auto& im = t.images[static_cast<std::size_t>(t.aerial[k].image)];
    auto st = c.traj.at(im.time_s + t.system.delay_s);
    REQUIRE(st.ok());
    const Eigen::Vector3d ant = im.x0_in_m + iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c) * t.system.lever_arm_in_c;
    ss += (st->position_in_n - ant).squaredNorm();
  }
  const double rms = std::sqrt(ss / static_cast<double>(t.aerial.size()));
  // the navigation noise: 2/2/4 cm, Gauss-Markov (smooth), so interpolation does not average it down
  CHECK(rms < 1.4 * std::sqrt(0.02 * 0.02 + 0.02 * 0.02 + 0.04 * 0.04));
  // at the mark itself the antenna is V dt behind (5 m/s * 12 ms = 6 cm): the mean along-track offset shows it
  double along = 0;
  for (std::size_t k = 0; k < t.aerial.size(); ++k) {
    const auto& im = t.images[static_cast<std::size_t>(t.aerial[k].image)];
    auto st = c.traj.at(im.time_s);
    REQUIRE(st.ok());
    const Eigen::Vector3d ant = im.x0_in_m + iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c) * t.system.lever_arm_in_c;
    along += (ant - st->position_in_n).dot(st->velocity_in_n.normalized());
  }
  along /= static_cast<double>(t.aerial.size());
  CHECK(along == doctest::Approx(0.012 * 5.0).epsilon(0.3));
}

TEST_CASE("delay method I: residual trend in the camera frame, dt = +12 ms and -8 ms with the sign right") {
  for (double dt : {0.012, -0.008}) {
    Case c = make(dt, 11, 0, 0, true);
    const auto r = run(c, m::DelayMethod::kResidualTrend);
    // method I sees dt only through the EO of the indirect SO: the weakest (Tab. 7.18, "the mean of dt")
    check_recovered(r, dt, 4.0, 6e-3);
    // sign convention: the camera-derived antenna is ahead of the GNSS mark along track (x^c
    // forward) for dt > 0: in the first pass (states at the marks) r_x^c / V_x^c averages to +dt
    REQUIRE(r.trend.size() > 10);
    double ratio = 0;
    for (const auto& p : r.trend) ratio += p.residual_in_c_m.x() / p.velocity_in_c_mps.x();
    ratio /= static_cast<double>(r.trend.size());
    CHECK(ratio == doctest::Approx(dt).epsilon(0.3));
  }
}

TEST_CASE("delay method II (P, A, V): dt = +12 ms and -8 ms recovered") {
  for (double dt : {0.012, -0.008}) check_recovered(run(make(dt, 12), m::DelayMethod::kPositionVelocity), dt, 4.0);
}

TEST_CASE("delay method III (P, A, Ar): dt = +12 ms and -8 ms recovered") {
  for (double dt : {0.012, -0.008}) check_recovered(run(make(dt, 13), m::DelayMethod::kAttitudeRate), dt, 4.0);
}

TEST_CASE("delay method IV (P, V, A, Ar): dt = +12 ms and -8 ms recovered") {
  for (double dt : {0.012, -0.008}) check_recovered(run(make(dt, 14), m::DelayMethod::kPositionVelocityAttitudeRate), dt, 4.0);
}

TEST_CASE("delay observability: constant speed with a free lever-arm warns, varying wind speed does not") {
  m::DelayCalibrationOptions o;
  o.method = m::DelayMethod::kPositionVelocity;
  o.base.free_lever_arm = true;
  Case constant = make(0.010, 21, 0.0, 0.0);
  auto rc = m::calibrate_delay(constant.s.block, o, orient);  // one pass at the marks
  REQUIRE_MESSAGE(rc.ok(), rc.status().to_string());
  Case windy = make(0.010, 21, 2.5, 0.15);
  auto rw = m::calibrate_delay(windy.s.block, o, orient);
  REQUIRE_MESSAGE(rw.ok(), rw.status().to_string());
  MESSAGE("constant speed: " << m::format_delay_table({*rc}) << "windy: " << m::format_delay_table({*rw}));
  for (const auto& w : rc->warnings) MESSAGE(w.id << ": " << w.message);
  CHECK(rc->speed_std_mps < 0.1);
  CHECK(rw->speed_std_mps > 0.5);
  CHECK(rc->has_warning("ground_speed_variation_small"));
  CHECK(rc->has_warning("delay_not_observable"));
  CHECK_FALSE(rc->observable());
  CHECK(rc->has_warning("lever_arm_free"));
  CHECK_FALSE(rw->has_warning("ground_speed_variation_small"));
  CHECK_FALSE(rw->has_warning("delay_not_observable"));
  CHECK(rw->has_warning("lever_arm_free"));  // still named: the thesis fixes it for a precise dt
  CHECK(std::abs(rw->delay_s - 0.010) < 4 * rw->sigma_s + 2e-4);
  CHECK(rc->sigma_s > 3 * rw->sigma_s);  // the constant-speed estimate is much weaker
  // method I at constant speed: the trend offset takes the place of the lever-arm
  m::DelayCalibrationOptions o1;
  o1.method = m::DelayMethod::kResidualTrend;
  auto r1 = m::calibrate_delay(constant.s.block, o1, orient);
  REQUIRE_MESSAGE(r1.ok(), r1.status().to_string());
  CHECK(r1->has_warning("delay_not_observable"));
}

TEST_CASE("delay calibration: bad input (no velocities, no attitude, too few images, events outside the trajectory)") {
  Case c = make(0.0, 31);
  bool called = false;
  auto never = [&](const m::ImageBlock&, const m::OrientationConfig&) -> iso::core::Result<m::OrientationResult> {
    called = true;
    return iso::core::Status::invalid_argument("must not run");
  };
  m::ImageBlock b = c.s.block;
  for (auto& a : b.aerial) a.has_velocity = false;
  m::DelayCalibrationOptions o;
  o.method = m::DelayMethod::kPositionVelocity;
  auto r = m::calibrate_delay(b, o, never);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("no velocity observations") != std::string::npos);
  for (auto& a : b.aerial) a.has_attitude = false;
  o.method = m::DelayMethod::kAttitudeRate;
  auto r3 = m::calibrate_delay(b, o, never);
  REQUIRE_FALSE(r3.ok());
  CHECK(r3.status().message().find("needs images with attitude and angular rates (0 with attitude") != std::string::npos);
  for (auto& a : b.aerial) a.has_position = false;
  auto r0 = m::calibrate_delay(b, o, never);
  REQUIRE_FALSE(r0.ok());
  CHECK(r0.status().message().find("no aerial observation of IMU set 0 with a GNSS position") != std::string::npos);
  CHECK_FALSE(called);
  // method I with 3 GNSS positions: the indirect SO runs, the trend needs 4 images
  m::ImageBlock few = c.s.block;
  few.aerial.resize(3);
  o.method = m::DelayMethod::kResidualTrend;
  auto r1 = m::calibrate_delay(few, o, orient);
  REQUIRE_FALSE(r1.ok());
  CHECK(r1.status().message().find("3 images with an adjusted EO, a GNSS position and a velocity, need at least 4") !=
        std::string::npos);
  // a trajectory that ends before the last event
  std::vector<iso::trajectory::NavSample> part(c.s.navigation.begin(), c.s.navigation.begin() + 100);
  auto short_traj = iso::trajectory::Trajectory::create(part);
  REQUIRE(short_traj.ok());
  o.method = m::DelayMethod::kPositionVelocityAttitudeRate;
  auto rt = m::calibrate_delay(c.s.block, *short_traj, o, never);
  REQUIRE_FALSE(rt.ok());
  CHECK(rt.status().message().find("outside the trajectory") != std::string::npos);
}
}  // namespace iso_tests_method_delay_calibration_test
