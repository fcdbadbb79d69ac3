// GNSS shift + drift per strip (eq 4.5.1): X_gnss = X0 + R_c^m A^c + S^m + D^m (t - t0).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/method/orientation.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_gnss_drift_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
const m::ParameterEstimate* find(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("orientation: GNSS shift and drift per strip are recovered and remove the drift from the block") {
  auto o = *sim::preset("fw2");
  o.seed = 11;
  o.gnss_bias_m = Eigen::Vector3d(0.25, -0.15, 0.40);
  o.gnss_drift_mps = Eigen::Vector3d(0.030, -0.025, 0.040);  // 0.6-1 m over a strip of ~25 s
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;

  auto shift_only = m::OrientationConfig::iso_absolute_position();
  shift_only.gnss_shift_per_strip = true;
  auto with_drift = shift_only;
  with_drift.gnss_drift_per_strip = true;
  auto a = iso::test::orient_lm(s->block, shift_only);
  auto b = iso::test::orient_lm(s->block, with_drift);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  REQUIRE_MESSAGE(b.ok(), b.status().to_string());
  MESSAGE("check-point RMS shift only " << a->checkpoints.rms_m.transpose() << " / shift + drift "
                                        << b->checkpoints.rms_m.transpose() << "; sigma0 " << a->sigma0 << " / "
                                        << b->sigma0);
  // The unmodelled drift inflates sigma0 (GNSS residuals of tenths of a metre against 2-4 cm sigmas);
  // modelled, sigma0 returns to about 1.
  CHECK(a->sigma0 > 1.5);
  CHECK(b->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  CHECK(b->checkpoints.rms_m.norm() < a->checkpoints.rms_m.norm());

  // Every strip: shift and drift within 4 sigma of the truth; names follow the shift's.
  int strips = 0;
  for (int st = 0;; ++st) {
    const std::string k = "gnss_drift_strip" + std::to_string(st) + "_";
    const m::ParameterEstimate* dz = find(*b, k + "z_m_per_s");
    if (dz == nullptr) break;
    ++strips;
    const char* xyz[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      const auto* d = find(*b, k + xyz[c] + "_m_per_s");
      const auto* sh = find(*b, "gnss_shift_strip" + std::to_string(st) + "_" + xyz[c] + "_m");
      REQUIRE(d != nullptr);
      REQUIRE(sh != nullptr);
      REQUIRE(d->sigma > 0);
      REQUIRE(sh->sigma > 0);
      CHECK(d->free);
      CHECK(std::abs(d->value - o.gnss_drift_mps[c]) < 4 * d->sigma);
      CHECK(std::abs(sh->value - o.gnss_bias_m[c]) < 4 * sh->sigma + 0.02);  // + the GCP datum (1 cm sigmas)
      CHECK(std::abs(o.gnss_drift_mps[c]) > 3 * d->sigma);  // the injected drift is significant
    }
  }
  CHECK(strips >= 3);
  CHECK(find(*a, "gnss_drift_strip0_z_m_per_s") == nullptr);
}
}  // namespace iso_tests_method_gnss_drift_test
