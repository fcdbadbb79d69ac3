// Relative spatio-temporal control (eqs 4.8.1-4.8.2), which the thesis defined but did not test:
// dt is observed only through the change of velocity and body rate between consecutive events, so
// it is recovered, with a larger sigma than with the absolute models (method IV), and a GNSS offset
// common to the strip cancels.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_relative_spatio_temporal_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
const m::ParameterEstimate* find(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}
int count(const m::OrientationResult& r, m::ObservationType t) {
  for (const auto& g : r.groups)
    if (g.type == t) return g.count;
  return 0;
}
}  // namespace

TEST_CASE("orientation: relative spatio-temporal control (eqs 4.8.1-4.8.2) recovers dt and cancels a GNSS offset") {
  const double dt = 0.015;
  auto o = *sim::preset("cr1");
  o.num_control = 3;
  o.delay_s = dt;
  o.speed_mps = 10;
  o.speed_variation_mps = 4;
  o.acceleration_mps2 = 0.8;
  o.gnss_bias_m = Eigen::Vector3d(0.3, -0.2, 0.5);
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  s->block.system.boresight_delta = s->truth.system.boresight_delta;

  auto rel = m::OrientationConfig::spatio_temporal();
  rel.position = m::ControlMode::kRelative;
  rel.attitude = m::ControlMode::kRelative;
  rel.free_boresight = false;
  auto absolute = m::OrientationConfig::spatio_temporal();
  absolute.free_boresight = false;
  absolute.use_control_points = false;
  auto r = iso::test::orient_lm(s->block, rel);
  auto a = iso::test::orient_lm(s->block, absolute);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  CHECK(count(*r, m::ObservationType::kRelativeSpatioTemporalPosition) > 10);
  CHECK(count(*r, m::ObservationType::kRelativeSpatioTemporalAttitude) > 10);
  CHECK(count(*r, m::ObservationType::kRelativePosition) == 0);
  CHECK(count(*r, m::ObservationType::kRelativeAttitude) == 0);
  const auto* dr = find(*r, "delay_s");
  const auto* da = find(*a, "delay_s");
  REQUIRE(dr != nullptr);
  REQUIRE(da != nullptr);
  MESSAGE("dt true " << dt << ": relative " << dr->value << " +- " << dr->sigma << ", absolute " << da->value << " +- "
                     << da->sigma << "; check-point RMS relative " << r->checkpoints.rms_m.transpose() << " absolute "
                     << a->checkpoints.rms_m.transpose());
  REQUIRE(dr->sigma > 0);
  CHECK(std::abs(dr->value - dt) < 3 * dr->sigma);
  CHECK(dr->sigma < 0.005);
  CHECK(dr->sigma > da->sigma);  // only the changes of V and omega carry dt
  // the offset common to the strips cancels in the relative models, not in the absolute ones
  CHECK(r->checkpoints.rms_m.z() < 0.15);
  CHECK(a->checkpoints.rms_m.z() > 0.3);
}
}  // namespace iso_tests_method_relative_spatio_temporal_test
