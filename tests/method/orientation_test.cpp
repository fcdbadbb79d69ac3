#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "iso/method/direct.hpp"
#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_orientation_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
sim::SimulatedBlock make(const char* name, unsigned seed = 7) {
  auto o = *sim::preset(name);
  o.seed = seed;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  return *s;
}
}  // namespace

TEST_CASE("orientation: indirect SO converges with sigma0 near 1 and cm-level check points") {
  auto s = make("cr1");
  auto r = iso::test::orient_lm(s.block, m::OrientationConfig::indirect_so());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->summary.usable());
  CHECK(r->redundancy > 500);
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
  CHECK(r->checkpoints.count >= 8);
  CHECK(r->checkpoints.rms_m.maxCoeff() < 0.08);  // GSD 1.8 cm, 5 GCPs at the block edges
  CHECK(r->checkpoints.rms_m.maxCoeff() > 1e-4);  // noise is there
}

TEST_CASE("orientation: without GCP and absolute control the missing datum is named") {
  auto s = make("cr1");
  auto c = m::OrientationConfig::iso_relative_position();
  c.use_control_points = false;
  auto r = iso::test::orient_lm(s.block, c);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().code() == iso::core::StatusCode::kRankDeficient);
  CHECK(r.status().message().find("no datum") != std::string::npos);
}

TEST_CASE("orientation: ISO with absolute GNSS positions needs no GCP and estimates the lever-arm-free EO") {
  auto o = *sim::preset("cr1");
  o.num_control = 0;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;  // calibrated lever-arm
  auto r = iso::test::orient_lm(s->block, m::OrientationConfig::iso_absolute_position());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  CHECK(r->checkpoints.rms_m.head<2>().maxCoeff() < 0.05);
  CHECK(r->checkpoints.rms_m.z() < 0.1);
}

TEST_CASE("orientation: full aerial control recovers the boresight misalignment") {
  auto s = make("fw2");
  s.block.system.lever_arm_in_c = s.truth.system.lever_arm_in_c;
  auto r = iso::test::orient_lm(s.block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const Eigen::Vector3d err = r->adjusted.system.boresight_delta - s.truth.system.boresight_delta;
  MESSAGE("boresight error (rad): " << err.transpose());
  CHECK(err.norm() < 2e-4);  // truth about 1.1e-2 rad, IMU noise 2.5e-4 rad per image
}

TEST_CASE("orientation: relative position control removes a GNSS bias that spoils absolute control") {
  auto o = *sim::preset("cr1");
  o.num_control = 3;
  o.gnss_bias_m = Eigen::Vector3d(0.3, -0.2, 0.5);  // float-ambiguity-like offset on all epochs
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  auto abs_cfg = m::OrientationConfig::iso_absolute_position();
  abs_cfg.use_control_points = false;
  auto a = iso::test::orient_lm(s->block, abs_cfg);
  auto rel = iso::test::orient_lm(s->block, m::OrientationConfig::iso_relative_position());
  REQUIRE(a.ok());
  REQUIRE_MESSAGE(rel.ok(), rel.status().to_string());
  MESSAGE("abs RMS " << a->checkpoints.rms_m.transpose() << " / rel RMS " << rel->checkpoints.rms_m.transpose());
  CHECK(a->checkpoints.rms_m.z() > 0.3);   // the bias goes straight into the block
  CHECK(rel->checkpoints.rms_m.z() < 0.15);  // relative control + 3 GCPs: bias cancels
}

TEST_CASE("orientation: spatio-temporal ISO recovers an injected delay within 1 ms") {
  for (double dt : {-0.02, 0.0062, 0.02}) {
    auto o = *sim::preset("cr1");
    o.delay_s = dt;
    o.speed_mps = 10;
    o.speed_variation_mps = 4;
    o.acceleration_mps2 = 0.4;
    auto s = sim::simulate(o);
    REQUIRE(s.ok());
    s.value().block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
    auto r = iso::test::orient_lm(s->block, m::OrientationConfig::spatio_temporal());
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    MESSAGE("dt true " << dt << " estimated " << r->adjusted.system.delay_s);
    CHECK(std::abs(r->adjusted.system.delay_s - dt) < 1e-3);
  }
}

TEST_CASE("orientation: FW1 corridor, attitude control lowers the check-point RMS (Tab. 7.11)") {
  auto s = make("fw1-corridor");
  s.block.system.lever_arm_in_c = s.truth.system.lever_arm_in_c;
  auto p = iso::test::orient_lm(s.block, m::OrientationConfig::iso_absolute_position());
  auto pa = iso::test::orient_lm(s.block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE(p.ok());
  REQUIRE(pa.ok());
  MESSAGE("position only " << p->checkpoints.rms_m.transpose() << " / + attitude " << pa->checkpoints.rms_m.transpose());
  CHECK(pa->checkpoints.rms_m.norm() < p->checkpoints.rms_m.norm());
  CHECK(pa->checkpoints.rms_m.y() < p->checkpoints.rms_m.y());  // across the corridor
}

TEST_CASE("orientation: direct georeferencing with the true calibration is decimetre-level") {
  auto s = make("fw2");
  s.block.system = s.truth.system;
  auto d = m::direct_georeferencing(s.block);
  REQUIRE(d.ok());
  CHECK(d->checkpoints.count >= 10);
  MESSAGE("DiSO RMS " << d->checkpoints.rms_m.transpose());
  CHECK(d->checkpoints.rms_m.maxCoeff() < 0.5);
  CHECK(d->checkpoints.rms_m.maxCoeff() > 0.005);
}
}  // namespace iso_tests_method_orientation_test
