// Composing an adjustment: control chosen per event (CR1 B2/C2: absolute on some images, relative
// on the others), the datum decided by the normal equations (relative position + 1 GCP, Tab. 7.8),
// Fast AT as §7.4 defines it (boresight known, check points optionally as ties), a user-defined
// group (a taped distance) reported by name, the before_solve hook, and every combination of
// settings that would be ignored as an error naming both.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "iso/method/orientation.hpp"
#include "iso/observation/distance.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_composition_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
sim::SimulatedBlock simulate(const std::function<void(sim::ScenarioOptions&)>& change, const char* preset = "cr1") {
  auto o = *sim::preset(preset);
  o.seed = 21;
  if (change) change(o);
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;  // calibrated lever-arm
  return *s;
}
const m::ObservationGroup* group(const m::OrientationResult& r, const std::string& name) {
  for (const auto& g : r.groups)
    if (g.name == name) return &g;
  return nullptr;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("composition: CR1 mixed control, 6 events absolute and the others relative, in one block") {
  auto s = simulate([](sim::ScenarioOptions& o) { o.num_control = 0; });
  REQUIRE(s.block.aerial.size() > 40);
  auto cfg = m::OrientationConfig::iso_relative_position();
  cfg.use_control_points = false;
  // six events spread over the block keep their absolute position
  const std::size_t n = s.block.aerial.size();
  for (int k = 0; k < 6; ++k) s.block.aerial[k * (n - 1) / 5].position_control = m::EventControl::kAbsolute;
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto* abs = group(*r, "absolute_position");
  const auto* rel = group(*r, "relative_position");
  REQUIRE(abs != nullptr);
  REQUIRE(rel != nullptr);
  CHECK(abs->count == 6);
  CHECK(rel->count > 30);
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  // the six absolute positions give the datum: the check points are at the cm level
  CHECK(r->checkpoints.count >= 8);
  CHECK(r->checkpoints.rms_m.maxCoeff() < 0.08);
  // all relative and no GCP: the translations are free, named before solving
  auto only_rel = s.block;
  for (auto& a : only_rel.aerial) a.position_control = m::EventControl::kFromConfig;
  auto bad = iso::test::orient_lm(only_rel, cfg);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().code() == iso::core::StatusCode::kRankDeficient);
  CHECK(has(bad.status().message(), "no datum"));
}

TEST_CASE("composition: relative position control with 1 GCP (Tab. 7.8) is decided by the datum check") {
  // strips and cross strips: the relative baselines run in two directions and fix the rotation
  auto s = simulate([](sim::ScenarioOptions& o) {
    o.num_control = 1;
    o.pattern = sim::Pattern::kBlockWithCrossStrips;
  });
  auto cfg = m::OrientationConfig::iso_relative_position();
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  CHECK(r->checkpoints.rms_m.maxCoeff() < 0.15);  // thesis: about 1.5 px; here GSD ~1 cm
  // a single straight strip: the rotation about the strip axis is free, and the error says what
  auto c = simulate(
      [](sim::ScenarioOptions& o) {
        o.num_control = 1;
        o.terrain = sim::Terrain::kPlane;
        o.roll_pitch_amplitude_rad = 0.0;
        o.speed_variation_mps = 0.0;
      },
      "fw1-corridor");
  auto bad = iso::test::orient_lm(c.block, cfg);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().code() == iso::core::StatusCode::kRankDeficient);
  CHECK(has(bad.status().message(), "no datum"));
  CHECK(has(bad.status().message(), "free mainly:"));
  MESSAGE(bad.status().message());
}

TEST_CASE("composition: Fast AT (§7.4) with a known boresight, check points optionally as ties") {
  auto s = simulate({}, "fw2");
  s.block.system.boresight_delta = s.truth.system.boresight_delta;  // calibrated beforehand
  auto fast = m::OrientationConfig::fast_at();
  CHECK_FALSE(fast.free_boresight);
  auto r = iso::test::orient_lm(s.block, fast);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  for (const auto& p : r->parameters)
    if (p.name.rfind("boresight_", 0) == 0) CHECK_FALSE(p.free);
  // of the same order as ISO with full aerial control and ties (§7.4)
  auto iso_cfg = m::OrientationConfig::iso_full_aerial_control();
  auto full = iso::test::orient_lm(s.block, iso_cfg);
  REQUIRE(full.ok());
  MESSAGE("Fast AT ChP RMS " << r->checkpoints.rms_m.transpose() << ", ISO " << full->checkpoints.rms_m.transpose());
  CHECK(r->checkpoints.count == full->checkpoints.count);
  CHECK(r->checkpoints.rms_m.maxCoeff() < 3.0 * full->checkpoints.rms_m.maxCoeff() + 0.01);
  // the check points' image observations as tie points: estimated, still reported as check points
  fast.check_points_as_ties = true;
  auto t = iso::test::orient_lm(s.block, fast);
  REQUIRE_MESSAGE(t.ok(), t.status().to_string());
  CHECK(t->checkpoints.count == r->checkpoints.count);
  CHECK(t->num_observations > r->num_observations);
  int estimated = 0;
  for (const auto& p : t->adjusted.points) estimated += p.role == m::PointRole::kCheck && p.has_estimate;
  CHECK(estimated == t->checkpoints.count);
  CHECK(t->checkpoints.rms_m.maxCoeff() < 3.0 * full->checkpoints.rms_m.maxCoeff() + 0.01);
}

TEST_CASE("composition: a user-defined group (a taped distance) changes the result and is reported by name") {
  auto s = simulate({});
  // two tie points about 40 m apart
  int a = -1, b = -1;
  for (std::size_t p = 0; p < s.truth.points.size() && b < 0; ++p) {
    if (s.truth.points[p].role != m::PointRole::kTie) continue;
    if (a < 0) {
      a = static_cast<int>(p);
    } else if ((s.truth.points[p].x_in_m - s.truth.points[static_cast<std::size_t>(a)].x_in_m).norm() > 40) {
      b = static_cast<int>(p);
    }
  }
  REQUIRE(b >= 0);
  const double truth = (s.truth.points[static_cast<std::size_t>(b)].x_in_m - s.truth.points[static_cast<std::size_t>(a)].x_in_m).norm();
  auto run = [&](double observed_m, double sigma_m) {
    auto cfg = m::OrientationConfig::indirect_so();
    cfg.user_groups.push_back({"taped distance", [=](m::UserGroupContext& ctx) {
                                 iso::observation::Distance d;
                                 d.observed_m = observed_m;
                                 return ctx.add(d, Eigen::Matrix<double, 1, 1>::Constant(sigma_m), ctx.point(a), ctx.point(b));
                               }});
    auto r = iso::test::orient_lm(s.block, cfg);
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    return *r;
  };
  auto adjusted = [&](const m::OrientationResult& r) {
    return (r.adjusted.points[static_cast<std::size_t>(b)].x_in_m - r.adjusted.points[static_cast<std::size_t>(a)].x_in_m).norm();
  };
  const auto plain = iso::test::orient_lm(s.block, m::OrientationConfig::indirect_so());
  REQUIRE(plain.ok());
  const double free_d = adjusted(*plain);
  // the true distance taped to 1 mm: the group is there, by name, its residual small
  const auto good = run(truth, 0.001);
  const auto* g = group(good, "taped distance");
  REQUIRE(g != nullptr);
  CHECK(g->type == m::ObservationType::kUser);
  CHECK(g->count == 1);
  CHECK(g->rms[0] < 0.005);
  CHECK(std::abs(adjusted(good) - truth) < std::abs(free_d - truth) + 1e-3);
  // a distance 5 cm longer with 1 mm: the points move apart, most of the way
  const auto longer = run(truth + 0.05, 0.001);
  CHECK(adjusted(longer) - free_d > 0.03);
  // the redundancy of a single tight observation is small but reported
  CHECK(group(longer, "taped distance")->rms[0] < 0.02);
  // a point not in the adjustment is an error naming the group
  auto cfg = m::OrientationConfig::indirect_so();
  cfg.user_groups.push_back({"bad", [](m::UserGroupContext& ctx) {
                               iso::observation::Distance d;
                               d.observed_m = 1.0;
                               return ctx.add(d, Eigen::Matrix<double, 1, 1>::Constant(0.01), ctx.point(0), ctx.point(-1));
                             }});
  auto e = iso::test::orient_lm(s.block, cfg);
  REQUIRE_FALSE(e.ok());
  CHECK(has(e.status().message(), "user group 'bad'"));
}

TEST_CASE("composition: before_solve sees the whole problem and can stop the orientation") {
  auto s = simulate({});
  auto cfg = m::OrientationConfig::indirect_so();
  int blocks = 0;
  cfg.before_solve = [&](iso::solve::Problem& p, const m::UserGroupContext& ctx) {
    blocks = p.num_parameter_blocks();
    CHECK(ctx.x0(0) != nullptr);
    CHECK(p.block_id(ctx.x0(0)) >= 0);
    return iso::core::Status{};
  };
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE(r.ok());
  CHECK(blocks > static_cast<int>(2 * s.block.images.size()));
  cfg.before_solve = [](iso::solve::Problem&, const m::UserGroupContext&) {
    return iso::core::Status::invalid_argument("integrator says no");
  };
  auto e = iso::test::orient_lm(s.block, cfg);
  REQUIRE_FALSE(e.ok());
  CHECK(has(e.status().message(), "integrator says no"));
  CHECK(has(e.status().message(), "before_solve"));
}

TEST_CASE("composition: settings that would be ignored are errors naming both") {
  auto s = simulate({});
  auto expect = [&](const m::OrientationConfig& c, const std::string& a, const std::string& b) {
    auto r = iso::test::orient_lm(s.block, c);
    REQUIRE_FALSE(r.ok());
    INFO(r.status().message());
    CHECK(r.status().code() == iso::core::StatusCode::kInvalidArgument);
    CHECK(has(r.status().message(), a));
    CHECK(has(r.status().message(), b));
  };
  auto c = m::OrientationConfig::spatio_temporal();
  c.gnss_drift_per_strip = true;
  expect(c, "gnss_drift_per_strip", "estimate_delay");
  c = m::OrientationConfig::iso_full_aerial_control();
  c.free_boresight = false;
  c.boresight_prior_sigma_rad = 1e-3;
  expect(c, "boresight_prior_sigma_rad", "free_boresight");
  c = m::OrientationConfig::iso_absolute_position();
  c.delay_prior_sigma_s = 0.01;
  expect(c, "delay_prior_sigma_s", "estimate_delay");
  c = m::OrientationConfig::iso_absolute_position();
  c.lever_arm_prior_sigma_m = 0.1;
  expect(c, "lever_arm_prior_sigma_m", "free_lever_arm");
  c = m::OrientationConfig::iso_relative_position();
  c.gnss_shift_per_strip = true;
  expect(c, "gnss_shift_per_strip", "position");
  c = m::OrientationConfig::iso_absolute_position();
  c.free_boresight = true;
  expect(c, "free_boresight", "attitude");
  c = m::OrientationConfig::indirect_so();
  c.free_lever_arm = true;
  expect(c, "free_lever_arm", "position");
  // an event without velocity would silently lose dt
  auto no_v = s.block;
  no_v.aerial[3].has_velocity = false;
  auto st = iso::test::orient_lm(no_v, m::OrientationConfig::spatio_temporal());
  REQUIRE_FALSE(st.ok());
  CHECK(has(st.status().message(), "aerial observation 3"));
  CHECK(has(st.status().message(), "no velocity"));
}

}  // namespace iso_tests_method_composition_test
