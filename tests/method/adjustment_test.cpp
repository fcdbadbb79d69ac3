// The builder (method::Adjustment, adjustment.hpp): the presets as lists of groups flatten to the
// configurations they always were; a composition and the flat configuration give the same
// adjustment; the problem is reachable before the solve and may carry the datum itself; any backend
// through method::AnyBackend gives the same result; every composition that would ignore a setting
// is an error naming it.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>

#include "iso/method/adjustment.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "iso/solve/gauss_newton.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_adjustment_test {

namespace m = iso::method;
namespace sim = iso::simulation;
using Lm = iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>;

namespace {
sim::SimulatedBlock simulate_block(const std::function<void(sim::ScenarioOptions&)>& change = {}, const char* preset = "cr1") {
  auto o = *sim::preset(preset);
  o.seed = 5;
  if (change) change(o);
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  return *s;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The flat presets as they were written before they became compositions (the independent truth).
struct Flat {
  bool tie = true, control = true, delay = false, velocity = true, rate = true, bore = false;
  m::ControlMode position = m::ControlMode::kNone, attitude = m::ControlMode::kNone;
};
void check_flat(const m::OrientationConfig& c, const Flat& f, const char* name) {
  INFO(name);
  CHECK(c.name == name);
  CHECK(c.use_tie_points == f.tie);
  CHECK(c.use_control_points == f.control);
  CHECK(!c.check_points_as_ties);
  CHECK(c.position == f.position);
  CHECK(c.attitude == f.attitude);
  CHECK(c.estimate_delay == f.delay);
  CHECK(c.use_velocity == f.velocity);
  CHECK(c.use_angular_rate == f.rate);
  CHECK(c.free_boresight == f.bore);
  CHECK(!c.free_lever_arm);
  CHECK(!c.gnss_shift_per_strip);
  CHECK(!c.gnss_drift_per_strip);
  CHECK(!c.shared_boresight);
  CHECK(c.max_pair_separation_s == 10.0);
  CHECK(c.covariance);
  CHECK(c.redundancy_numbers);
  CHECK(!c.data_snooping);
  CHECK(c.user_groups.empty());
}
}  // namespace

TEST_CASE("adjustment: the presets of Tab. 4.1 / ch. 7 are lists of groups that flatten to the known configurations") {
  using CM = m::ControlMode;
  check_flat(m::OrientationConfig::indirect_so(), {}, "indirect_so");
  check_flat(m::OrientationConfig::iso_absolute_position(), {true, true, false, true, true, false, CM::kAbsolute, CM::kNone},
             "iso_absolute_position");
  check_flat(m::OrientationConfig::iso_relative_position(), {true, true, false, true, true, false, CM::kRelative, CM::kNone},
             "iso_relative_position");
  check_flat(m::OrientationConfig::iso_full_aerial_control(),
             {true, true, false, true, true, true, CM::kAbsolute, CM::kAbsolute}, "iso_full_aerial_control");
  check_flat(m::OrientationConfig::iso_relative_attitude(),
             {true, true, false, true, true, false, CM::kAbsolute, CM::kRelative}, "iso_relative_attitude");
  check_flat(m::OrientationConfig::fast_at(), {false, true, false, true, true, false, CM::kAbsolute, CM::kAbsolute},
             "fast_at");
  check_flat(m::OrientationConfig::spatio_temporal(), {true, true, true, true, true, true, CM::kAbsolute, CM::kAbsolute},
             "spatio_temporal");
  // the groups of a preset, by kind
  const m::Composition st = m::presets::spatio_temporal();
  CHECK(st.has<m::group::ImagePoints>());
  CHECK(st.has<m::group::GroundControl>());
  CHECK(st.has<m::group::GnssPosition>());
  CHECK(st.has<m::group::ImuAttitude>());
  CHECK(!m::presets::indirect_so().has<m::group::GnssPosition>());
  // only the attitude spatio-temporal: dt from the body rates, the positions without velocity
  m::Composition c = m::presets::iso_absolute_position();
  m::group::ImuAttitude att;
  att.spatio_temporal = true;
  c.add(att);
  auto flat = c.to_config();
  REQUIRE_MESSAGE(flat.ok(), flat.status().to_string());
  CHECK(flat->estimate_delay);
  CHECK(!flat->use_velocity);
  CHECK(flat->use_angular_rate);
  // bias models
  m::Composition d = m::presets::indirect_so();
  m::group::GnssPosition gp;
  gp.bias = m::group::GnssBiasModel::kShiftDriftPerStrip;
  d.add(gp);
  CHECK(d.to_config()->gnss_drift_per_strip);
  CHECK(!d.to_config()->estimate_delay);
}

TEST_CASE("adjustment: a composition, the flat preset through orient, and the builder with the flat preset agree") {
  const auto s = simulate_block({}, "fw2");
  auto flat = iso::test::orient_lm(s.block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(flat.ok(), flat.status().to_string());
  m::Adjustment adj(s.block, "iso_full_aerial_control");
  adj.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(m::group::GnssPosition{}).add(m::group::ImuAttitude{});
  adj.unknowns().free_boresight = true;
  auto built = adj.solve(Lm{});
  REQUIRE_MESSAGE(built.ok(), built.status().to_string());
  m::Adjustment from_flat(s.block, m::OrientationConfig::iso_full_aerial_control());
  auto built_flat = from_flat.solve(Lm{});
  REQUIRE(built_flat.ok());
  CHECK(built->method == "iso_full_aerial_control");
  CHECK(built->sigma0 == doctest::Approx(flat->sigma0).epsilon(1e-12));
  CHECK(built_flat->sigma0 == doctest::Approx(flat->sigma0).epsilon(1e-12));
  CHECK(built->redundancy == flat->redundancy);
  REQUIRE(built->adjusted.images.size() == flat->adjusted.images.size());
  double dx = 0;
  for (std::size_t i = 0; i < flat->adjusted.images.size(); ++i)
    dx = std::max(dx, (built->adjusted.images[i].x0_in_m - flat->adjusted.images[i].x0_in_m).norm());
  CHECK(dx < 1e-9);
  CHECK((built->adjusted.system.boresight_delta - flat->adjusted.system.boresight_delta).norm() < 1e-12);
  // the boresight is recovered (the composition means what it says)
  CHECK((built->adjusted.system.boresight_delta - s.truth.system.boresight_delta).norm() < 3e-4);
}

TEST_CASE("adjustment: any backend through AnyBackend, the same minimum") {
  const auto s = simulate_block();
  m::Adjustment dense(s.block, m::presets::iso_absolute_position());
  m::Adjustment sparse(s.block, m::presets::iso_absolute_position());
  m::Adjustment gn(s.block, m::presets::iso_absolute_position());
  auto a = dense.solve(Lm{});
  auto b = sparse.solve(iso::solve::LevenbergMarquardt<iso::solve::linear::SchurSparse>{});
  iso::solve::SolverOptions two;
  two.num_threads = 2;
  const m::AnyBackend erased = iso::solve::GaussNewton<iso::solve::linear::SchurDense>{two};
  CHECK(erased.num_threads() == 2);
  auto c = gn.solve(erased);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  REQUIRE_MESSAGE(b.ok(), b.status().to_string());
  REQUIRE_MESSAGE(c.ok(), c.status().to_string());
  CHECK(b->sigma0 == doctest::Approx(a->sigma0).epsilon(1e-7));
  CHECK(c->sigma0 == doctest::Approx(a->sigma0).epsilon(1e-7));
  CHECK(a->sigma0 == doctest::Approx(1.0).epsilon(0.15));
}

TEST_CASE("adjustment: the problem before the solve, a datum given through it is accepted") {
  // no GCP image observations and no aerial control: the count rule has no datum
  const auto s = simulate_block();
  m::group::ImagePoints ties;
  ties.control_points = false;
  {
    m::Adjustment adj(s.block, "ties only");
    adj.add(ties);
    CHECK(adj.problem() == nullptr);  // before build
    auto r = adj.solve(Lm{});
    REQUIRE(!r.ok());
    CHECK(r.status().code() == iso::core::StatusCode::kRankDeficient);
    CHECK(has(r.status().message(), "no datum"));
  }
  // the same with three well-spread tie points held at their true coordinates through the problem
  m::Adjustment adj(s.block, "ties + 3 fixed points");
  adj.add(ties);
  REQUIRE(adj.build().ok());
  iso::solve::Problem* problem = adj.problem();
  REQUIRE(problem != nullptr);
  const m::UserGroupContext* ctx = adj.context();
  REQUIRE(ctx != nullptr);
  // three tie points far apart, moved to the truth and held constant
  std::vector<int> fixed;
  for (std::size_t p = 0; p < s.truth.points.size() && fixed.size() < 3; ++p) {
    if (s.truth.points[p].role != m::PointRole::kTie || ctx->point(static_cast<int>(p)) == nullptr) continue;
    bool far = true;
    for (int q : fixed)
      far = far && (s.truth.points[p].x_in_m - s.truth.points[static_cast<std::size_t>(q)].x_in_m).norm() > 40;
    if (far) fixed.push_back(static_cast<int>(p));
  }
  REQUIRE(fixed.size() == 3);
  for (int p : fixed) {
    double* x = ctx->point(p);
    for (int k = 0; k < 3; ++k) x[k] = s.truth.points[static_cast<std::size_t>(p)].x_in_m[k];
    REQUIRE(problem->set_constant(x).ok());
  }
  auto r = adj.solve(Lm{});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  for (int p : fixed) CHECK((r->adjusted.points[static_cast<std::size_t>(p)].x_in_m - s.truth.points[static_cast<std::size_t>(p)].x_in_m).norm() < 1e-12);
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  // the datum of three error-free points: the check points at the level of the image noise
  CHECK(r->checkpoints.count > 3);
  CHECK(r->checkpoints.rms_m.norm() < 0.1);
  // one adjustment per object
  auto again = adj.solve(Lm{});
  REQUIRE(!again.ok());
  CHECK(has(again.status().message(), "runs once"));
}

TEST_CASE("adjustment: compositions that would ignore a setting are errors naming it") {
  const auto s = simulate_block();
  auto error_of = [&](m::Composition c) {
    m::Adjustment adj(s.block, std::move(c));
    const iso::core::Status st = adj.build();
    REQUIRE(!st.ok());
    CHECK(st.code() == iso::core::StatusCode::kInvalidArgument);
    return st.message();
  };
  {
    m::Composition c = m::presets::indirect_so();
    c.add(m::group::ImagePoints{});
    CHECK(has(error_of(c), "group::ImagePoints twice"));
  }
  {
    m::Composition c;
    c.name = "no images";
    c.add(m::group::GnssPosition{});
    CHECK(has(error_of(c), "needs group::ImagePoints"));
  }
  {
    m::Composition c;
    c.add(m::group::ImagePoints{});
    CHECK(has(error_of(c), "without group::GroundControl"));
  }
  {
    m::Composition c;
    m::group::ImagePoints ip;
    ip.control_points = false;
    c.add(ip).add(m::group::GroundControl{});
    CHECK(has(error_of(c), "control_points = false"));
  }
  {
    m::Composition c = m::presets::indirect_so();
    m::group::GnssPosition gp;
    gp.mode = m::ControlMode::kNone;
    c.add(gp);
    CHECK(has(error_of(c), "mode kNone (GnssPosition)"));
  }
  {
    m::Composition c = m::presets::indirect_so();
    m::group::GnssPosition gp;
    gp.mode = m::ControlMode::kRelative;
    m::group::ImuAttitude ia;
    ia.mode = m::ControlMode::kRelative;
    ia.max_pair_separation_s = 5;
    c.add(gp).add(ia);
    CHECK(has(error_of(c), "max_pair_separation_s = 5"));
  }
  {
    m::Composition c = m::presets::iso_full_aerial_control();
    c.unknowns.delay_prior_sigma_s = 0.001;
    CHECK(has(error_of(c), "delay_prior_sigma_s with no spatio-temporal group"));
  }
  {
    m::Composition c = m::presets::indirect_so();
    c.unknowns.free_lever_arm = true;  // no position observation reaches it (engine's check)
    CHECK(has(error_of(c), "free_lever_arm"));
  }
  {
    // an image asks for absolute position control, the composition has no GNSS group
    auto b = s.block;
    b.aerial[0].position_control = m::EventControl::kAbsolute;
    m::Adjustment adj(b, m::presets::indirect_so());
    const iso::core::Status st = adj.build();
    REQUIRE(!st.ok());
    CHECK(has(st.message(), "has no group::GnssPosition"));
    CHECK(has(st.message(), "'" + b.images[static_cast<std::size_t>(b.aerial[0].image)].id + "'"));
  }
  {
    m::Adjustment adj(s.block, m::OrientationConfig::indirect_so());
    adj.add(m::group::GnssPosition{});
    const iso::core::Status st = adj.build();
    REQUIRE(!st.ok());
    CHECK(has(st.message(), "groups added to an adjustment made from an OrientationConfig"));
  }
}

}  // namespace iso_tests_method_adjustment_test
