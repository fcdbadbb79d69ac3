// EO precision of method::orient through two independent paths of the cofactor matrix: the joint
// covariance of the named EO of `config.correlated_images` (column solves of the reduced system)
// and the marginal EO precision of every image (S⁻¹ on the pattern of the reduced system, selected
// inversion), on a simulated aerial block with full aerial control.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_orientation_precision_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
const m::ParameterEstimate* param(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("orientation precision: marginal EO sigmas equal the joint covariance of the named images") {
  auto o = *sim::preset("cr1");
  o.seed = 11;
  o.tie_measurement_rate = 0.8;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  const std::vector<std::size_t> picks = {0, s->block.images.size() / 2, s->block.images.size() - 1};
  for (std::size_t i : picks) cfg.correlated_images.push_back(s->block.images[i].id);
  auto r = iso::test::orient_lm(s->block, cfg);
  REQUIRE(r.ok());
  REQUIRE(r->has_covariance);
  const char* x0_names[3] = {"X0_m", "Y0_m", "Z0_m"};
  const char* opk[3] = {"omega_rad", "phi_rad", "kappa_rad"};
  for (std::size_t i : picks) {
    const auto& e = r->eo_precision[i];
    for (int k = 0; k < 3; ++k) {
      const auto* px = param(*r, s->block.images[i].id + "/" + x0_names[k]);
      const auto* pw = param(*r, s->block.images[i].id + "/" + opk[k]);
      REQUIRE(px != nullptr);
      REQUIRE(pw != nullptr);
      REQUIRE(px->sigma > 0);
      REQUIRE(pw->sigma > 0);
      CHECK(e.sigma_x0_m[k] == doctest::Approx(px->sigma).epsilon(1e-9));
      CHECK(e.sigma_opk_rad[k] == doctest::Approx(pw->sigma).epsilon(1e-9));
    }
  }
  // the measured fraction of tie-point rays is the configured one (the simulation option)
  auto full = o;
  full.tie_measurement_rate = 1.0;
  auto sf = sim::simulate(full);
  REQUIRE(sf.ok());
  auto tie_rays = [](const m::ImageBlock& b) {
    double n = 0;
    for (const auto& mm : b.measurements) n += b.points[static_cast<std::size_t>(mm.point)].role == m::PointRole::kTie ? 1 : 0;
    return n;
  };
  CHECK(tie_rays(sf->block) > 500);
  CHECK(tie_rays(s->block) / tie_rays(sf->block) == doctest::Approx(0.8).epsilon(0.05));
  CHECK(s->block.points.size() == sf->block.points.size());
  // and a rate outside (0, 1] is rejected with its value
  auto bad = o;
  bad.tie_measurement_rate = 0.0;
  auto sb = sim::simulate(bad);
  REQUIRE_FALSE(sb.ok());
  CHECK(sb.status().message().find("tie_measurement_rate") != std::string::npos);
}
}  // namespace iso_tests_method_orientation_precision_test
