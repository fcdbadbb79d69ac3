// Float-ambiguity periods (thesis §7.3, CR1 cases C/D): a GNSS offset on part of a strip spoils
// absolute position control; relative position control (eq 4.6.1) cancels it inside the period and
// data snooping rejects the two relative observations that straddle its edges.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_gnss_bias_segment_test {

namespace m = iso::method;
namespace sim = iso::simulation;

TEST_CASE("orientation: a float-ambiguity bias segment spoils absolute control, relative control with snooping rejects its edges") {
  auto o = *sim::preset("cr1");
  o.num_control = 3;
  auto clean = sim::simulate(o);
  REQUIRE(clean.ok());
  // the middle third of strip 1
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const auto& im : clean->block.images)
    if (im.strip == 1) {
      t0 = std::min(t0, im.time_s);
      t1 = std::max(t1, im.time_s);
    }
  REQUIRE(t1 > t0);
  sim::ScenarioOptions::BiasSegment seg;
  seg.t_begin_s = t0 + (t1 - t0) / 3;
  seg.t_end_s = t0 + 2 * (t1 - t0) / 3;
  seg.bias_m = Eigen::Vector3d(0.4, -0.3, 0.6);
  o.gnss_bias_segments = {seg};
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  int in_segment = 0;
  for (std::size_t k = 0; k < s->block.aerial.size(); ++k) {
    const auto& a = s->block.aerial[k];
    const double t = s->block.images[static_cast<std::size_t>(a.image)].time_s;
    const double d = (a.position_in_m - clean->block.aerial[k].position_in_m - seg.bias_m).norm();
    if (t >= seg.t_begin_s && t < seg.t_end_s) {
      ++in_segment;
      CHECK(d < 1e-9);  // same noise (same seed), plus exactly the segment's bias
    } else {
      CHECK((a.position_in_m - clean->block.aerial[k].position_in_m).norm() < 1e-9);
    }
  }
  REQUIRE(in_segment >= 2);
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;

  auto abs_cfg = m::OrientationConfig::iso_absolute_position();
  abs_cfg.use_control_points = false;
  auto rel_cfg = m::OrientationConfig::iso_relative_position();
  rel_cfg.data_snooping = true;
  clean->block.system.lever_arm_in_c = clean->truth.system.lever_arm_in_c;
  auto a0 = iso::test::orient_lm(clean->block, abs_cfg);
  auto a = iso::test::orient_lm(s->block, abs_cfg);
  auto r = iso::test::orient_lm(s->block, rel_cfg);
  REQUIRE_MESSAGE(a0.ok(), a0.status().to_string());
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE("check-point max |dZ| absolute without / with the segment " << a0->checkpoints.max_abs_m.z() << " / "
                                                                     << a->checkpoints.max_abs_m.z()
                                                                     << " m, relative + snooping " << r->checkpoints.max_abs_m.z()
                                                                     << " m; RMS absolute " << a->checkpoints.rms_m.transpose()
                                                                     << " relative " << r->checkpoints.rms_m.transpose()
                                                                     << ", rejected " << r->rejected.size());
  // Absolute control without GCP: the offset bends the block around strip 1 (measured: the maximal
  // height error grows by about 5 cm; tie points and the rest of the strip hold most of it).
  CHECK(a->checkpoints.max_abs_m.z() > a0->checkpoints.max_abs_m.z() + 0.03);
  CHECK(r->checkpoints.max_abs_m.z() < a->checkpoints.max_abs_m.z());
  CHECK(r->checkpoints.rms_m.norm() < 0.1);
  // The jumps at the segment's edges are the only rejections, both relative positions.
  REQUIRE(r->rejected.size() >= 1);
  CHECK(r->rejected.size() <= 2);
  for (const auto& rj : r->rejected) {
    CHECK(rj.type == m::ObservationType::kRelativePosition);
    CHECK(std::abs(rj.w) > rel_cfg.snooping_critical_value);
  }
}
}  // namespace iso_tests_method_gnss_bias_segment_test
