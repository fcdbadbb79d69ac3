// Priors (weighted a-priori values) on camera IO, boresight and dt; several EO observation sets per
// image (redundant IMUs, Tab. 7.14); FW2 (Tab. 7.13): relative attitude control removes a boresight
// error that absolute attitude control cannot. orient comes from tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_orientation_priors_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
sim::SimulatedBlock make(const char* name, unsigned seed) {
  auto o = *sim::preset(name);
  o.seed = seed;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  return *s;
}
const m::ParameterEstimate& param(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return p;
  FAIL("no parameter " << name);
  return r.parameters.front();
}
int group_count(const m::OrientationResult& r, m::ObservationType t) {
  for (const auto& g : r.groups)
    if (g.type == t) return g.count;
  return 0;
}
}  // namespace

TEST_CASE("orientation priors: a tight IO prior holds c at its a-priori value, a loose one lets it move") {
  auto s = make("cr1", 21);
  const double c_true = s.block.cameras[0].io[0];
  s.block.cameras[0].io[0] = c_true + 0.05;  // a-priori calibration 50 um off
  s.block.cameras[0].free[0] = true;
  auto cfg = m::OrientationConfig::iso_absolute_position();
  s.block.cameras[0].prior_sigma[0] = 1e-4;
  auto tight = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(tight.ok(), tight.status().to_string());
  const auto& ct = param(*tight, "c_mm");
  CHECK(ct.free);
  CHECK(std::abs(ct.value - (c_true + 0.05)) < 5e-4);
  CHECK(ct.sigma <= 1.3e-4);  // a-posteriori: at most ~ the prior (s0 about 1)
  CHECK(group_count(*tight, m::ObservationType::kPrior) == 1);
  s.block.cameras[0].prior_sigma[0] = 1.0;
  auto loose = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(loose.ok(), loose.status().to_string());
  const auto& cl = param(*loose, "c_mm");
  MESSAGE("c: prior " << c_true + 0.05 << ", tight " << ct.value << " +- " << ct.sigma << ", loose " << cl.value
                      << " +- " << cl.sigma << ", true " << c_true);
  CHECK(cl.sigma > 3 * ct.sigma);
  CHECK(std::abs(cl.value - c_true) < 0.5 * 0.05);  // the data pull it towards the truth
  CHECK(std::abs(cl.value - c_true) < 4 * cl.sigma);
}

TEST_CASE("orientation priors: a boresight prior keeps the a-priori boresight, without it the truth is found") {
  auto s = make("fw2", 4);
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  cfg.boresight_prior_sigma_rad = 1e-7;
  auto held = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(held.ok(), held.status().to_string());
  CHECK((held->adjusted.system.boresight_delta - s.block.system.boresight_delta).norm() < 1e-6);
  cfg.boresight_prior_sigma_rad = 0.0;
  auto free = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(free.ok(), free.status().to_string());
  CHECK((free->adjusted.system.boresight_delta - s.truth.system.boresight_delta).norm() < 2e-4);
  CHECK((s.block.system.boresight_delta - s.truth.system.boresight_delta).norm() > 5e-3);  // the test means something
}

TEST_CASE("orientation priors: a negative prior sigma is named, not used") {
  auto s = make("cr1", 1);
  auto cfg = m::OrientationConfig::spatio_temporal();
  cfg.delay_prior_sigma_s = -1e-3;
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("delay_prior_sigma_s") != std::string::npos);
  s.block.cameras[0].prior_sigma[3] = -1.0;
  auto r2 = iso::test::orient_lm(s.block, m::OrientationConfig::indirect_so());
  REQUIRE_FALSE(r2.ok());
  CHECK(r2.status().message().find("K1") != std::string::npos);
}

TEST_CASE("orientation: two IMU observation sets per image (Tab. 7.14) shrink the boresight sigma by about sqrt 2") {
  auto s = make("fw2", 9);
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  // both sets are simulated with the same mounting: one boresight for both (the default gives each
  // set its own, see imu_sets_eo_correlation_test.cpp)
  cfg.shared_boresight = true;
  auto one = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(one.ok(), one.status().to_string());
  // second navigation system: the true attitude with its own independent noise
  std::mt19937 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n = s.block.aerial.size();
  for (std::size_t k = 0; k < n; ++k) {
    m::AerialObservation a = s.truth.aerial[k];
    a.set = 1;
    a.has_position = false;
    a.has_velocity = a.has_angular_rate = false;
    const Eigen::Vector3d noise(g(rng), g(rng), g(rng));
    a.m_from_b = a.m_from_b * iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(noise.cwiseProduct(a.sigma_attitude_rad)));
    s.block.aerial.push_back(a);
  }
  auto two = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(two.ok(), two.status().to_string());
  CHECK(group_count(*two, m::ObservationType::kAbsoluteAttitude) == 2 * group_count(*one, m::ObservationType::kAbsoluteAttitude));
  const double ratio = param(*two, "boresight_dz_rad").sigma / param(*one, "boresight_dz_rad").sigma;
  MESSAGE("boresight kappa sigma ratio two sets / one set: " << ratio);
  CHECK(ratio > 0.6);
  CHECK(ratio < 0.85);
  CHECK((two->adjusted.system.boresight_delta - s.truth.system.boresight_delta).norm() < 2e-4);
}

TEST_CASE("orientation: FW2, relative attitude removes a boresight error that absolute attitude cannot (Tab. 7.13)") {
  auto s = make("fw2", 12);
  // the boresight is taken as known (not estimated) but the block's value is the nominal mounting
  // only: a ~0.64 deg misalignment is left in the attitude observations
  REQUIRE((s.block.system.boresight_delta - s.truth.system.boresight_delta).norm() > 5e-3);
  auto abs_cfg = m::OrientationConfig::iso_full_aerial_control();
  abs_cfg.free_boresight = false;
  auto rel_cfg = m::OrientationConfig::iso_relative_attitude();
  auto a = iso::test::orient_lm(s.block, abs_cfg);
  auto r = iso::test::orient_lm(s.block, rel_cfg);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE("check points, absolute attitude + wrong boresight: " << m::to_string(a->checkpoints)
                                                                << "; relative attitude: " << m::to_string(r->checkpoints));
  CHECK(r->checkpoints.rms_m.norm() < 0.5 * a->checkpoints.rms_m.norm());
  CHECK(a->sigma0 > 2 * r->sigma0);  // the inconsistency shows in sigma0
}
}  // namespace iso_tests_method_orientation_priors_test
