// Stochastic output of method::orient (orientation_result.hpp): residual groups recomputed
// independently from the observation models, redundancy numbers summing to r, a-posteriori sigmas
// of the boresight against the scatter of a Monte-Carlo of noisy blocks, data snooping finding an
// injected blunder by its image and point ids.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_orientation_stochastic_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
sim::SimulatedBlock make(unsigned seed) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;  // calibrated lever-arm
  return *s;
}
const m::ObservationGroup* group(const m::OrientationResult& r, m::ObservationType t) {
  for (const auto& g : r.groups)
    if (g.type == t) return &g;
  return nullptr;
}
const m::ParameterEstimate* param(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("orientation output: residual groups, redundancy numbers and precision are consistent") {
  auto s = make(3);
  auto r = iso::test::orient_lm(s.block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto* img = group(*r, m::ObservationType::kImagePoint);
  const auto* gcp = group(*r, m::ObservationType::kControlPoint);
  const auto* pos = group(*r, m::ObservationType::kAbsolutePosition);
  const auto* att = group(*r, m::ObservationType::kAbsoluteAttitude);
  REQUIRE(img != nullptr);
  REQUIRE(gcp != nullptr);
  REQUIRE(pos != nullptr);
  REQUIRE(att != nullptr);
  CHECK(group(*r, m::ObservationType::kRelativePosition) == nullptr);
  // image residuals: recomputed from the observation model at the adjusted block
  const auto& b = r->adjusted;
  REQUIRE(r->image_residuals.size() == b.measurements.size());
  double ss = 0;
  int n = 0, checked = 0;
  for (std::size_t k = 0; k < b.measurements.size(); ++k) {
    const auto& meas = b.measurements[k];
    const auto& pt = b.points[static_cast<std::size_t>(meas.point)];
    if (pt.role == m::PointRole::kCheck) {
      CHECK(std::isnan(r->image_residuals[k].x()));
      continue;
    }
    if (std::isnan(r->image_residuals[k].x())) continue;
    const auto& im = b.images[static_cast<std::size_t>(meas.image)];
    iso::observation::ImagePointBrown o;
    o.measured_mm = {meas.xy.x(), meas.xy.y()};
    double v[2];
    REQUIRE(o(im.x0_in_m.data(), im.w_m_from_c.data(), pt.x_in_m.data(), b.cameras[0].io.data(), v));
    if (checked < 50) {
      CHECK(v[0] == doctest::Approx(r->image_residuals[k].x()).epsilon(1e-9).scale(1e-6));
      CHECK(v[1] == doctest::Approx(r->image_residuals[k].y()).epsilon(1e-9).scale(1e-6));
      ++checked;
    }
    ss += v[0] * v[0];
    ++n;
  }
  REQUIRE(n == img->count);
  CHECK(img->rms[0] == doctest::Approx(std::sqrt(ss / n)).epsilon(1e-9));
  // whitened RMS near 1 for correctly weighted data; the sum of r_i over all groups is r = n - u
  CHECK(img->rms_normalised == doctest::Approx(1.0).epsilon(0.15));
  double rsum = 0;
  for (const auto& g : r->groups) rsum += g.redundancy_sum;
  CHECK(rsum == doctest::Approx(static_cast<double>(r->redundancy)).epsilon(1e-6));
  CHECK(r->num_observations - r->num_unknowns == r->redundancy);
  // named parameters: boresight free with a sigma, c fixed
  const auto* bo = param(*r, "boresight_dx_rad");
  const auto* c = param(*r, "c_mm");
  REQUIRE(bo != nullptr);
  REQUIRE(c != nullptr);
  CHECK(bo->free);
  CHECK(bo->sigma > 0);
  CHECK_FALSE(c->free);
  CHECK(c->sigma == 0.0);
  for (const auto& cr : r->correlations) {
    CHECK(std::abs(cr.rho) >= 0.8);
    CHECK(std::abs(cr.rho) <= 1.0 + 1e-12);
  }
  // precision: GCP-held points are at most as uncertain as their survey, EO sigmas are positive
  REQUIRE(r->has_covariance);
  REQUIRE(r->point_precision.size() == b.points.size());
  for (std::size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].role == m::PointRole::kControl && r->point_precision[p].sigma_m().maxCoeff() > 0)
      CHECK((r->point_precision[p].sigma_m().array() <= b.points[p].sigma_m.array() * 1.05).all());
  for (const auto& e : r->eo_precision) {
    CHECK(e.sigma_x0_m.minCoeff() > 0);
    CHECK(e.sigma_w_rad.minCoeff() > 0);
  }
  CHECK(r->checkpoint_residuals.size() == static_cast<std::size_t>(r->checkpoints.count));
  CHECK(r->seconds > 0);
}

TEST_CASE("orientation output: boresight sigma agrees with the Monte-Carlo scatter of the estimates") {
  const int runs = 12;
  std::vector<double> est;
  double predicted = 0;
  for (int k = 0; k < runs; ++k) {
    auto s = make(100 + static_cast<unsigned>(k));
    auto cfg = m::OrientationConfig::iso_full_aerial_control();
    cfg.redundancy_numbers = false;
    auto r = iso::test::orient_lm(s.block, cfg);
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    const auto* bk = param(*r, "boresight_dz_rad");
    REQUIRE(bk != nullptr);
    est.push_back(bk->value - s.truth.system.boresight_delta.z());
    predicted += bk->sigma / runs;
  }
  double mean = 0, var = 0;
  for (double e : est) mean += e / runs;
  for (double e : est) var += (e - mean) * (e - mean) / (runs - 1);
  const double empirical = std::sqrt(var);
  INFO("predicted ", predicted, " rad, empirical ", empirical, " rad");
  CHECK(empirical > 0.55 * predicted);  // 12 runs: the std estimate scatters by ~20 %
  CHECK(empirical < 1.6 * predicted);
}

TEST_CASE("orientation output: data snooping rejects an injected 30 sigma image blunder by its ids") {
  auto s = make(5);
  std::size_t k = 0;
  for (; k < s.block.measurements.size(); ++k)
    if (s.block.points[static_cast<std::size_t>(s.block.measurements[k].point)].role == m::PointRole::kTie) break;
  REQUIRE(k < s.block.measurements.size());
  s.block.measurements[k].xy.x() += 30 * s.block.measurements[k].sigma;
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  cfg.data_snooping = true;
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  REQUIRE(r->rejected.size() >= 1);
  const auto& rj = r->rejected.front();
  CHECK(rj.type == m::ObservationType::kImagePoint);
  CHECK(rj.index == static_cast<int>(k));
  CHECK(rj.image == s.block.images[static_cast<std::size_t>(s.block.measurements[k].image)].id);
  CHECK(rj.point == s.block.points[static_cast<std::size_t>(s.block.measurements[k].point)].id);
  CHECK(std::abs(rj.w) > 3.29);
  CHECK(std::isnan(r->image_residuals[k].x()));  // rejected: not in the final adjustment
  CHECK(r->rejected.size() <= 3);                     // and (almost) nothing else
}
}  // namespace iso_tests_method_orientation_stochastic_test
