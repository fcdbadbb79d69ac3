// Boresight calibration (boresight_calibration.hpp): the indirect robust SO(3) mean against exact and
// noisy simulated attitudes (with a gross error), from an indirect SO adjustment, and the
// self-calibrating boresight with two IMUs of different boresights (one joint adjustment). orient comes from
// tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "iso/lie/so3.hpp"
#include "iso/method/boresight_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_boresight_calibration_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
auto orient = [](const m::ImageBlock& b, const m::OrientationConfig& c) { return iso::test::orient_lm(b, c); };

sim::SimulatedBlock small_cr1(unsigned seed) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  o.area_length_m = 120;
  o.area_width_m = 90;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  return *s;
}
Eigen::Matrix3d rot(const Eigen::Vector3d& w) { return iso::lie::rotation_from_angle_axis<double>(w); }
}  // namespace

TEST_CASE("boresight indirect: exact attitudes give the truth, noise gives sigma ~ sigma_imu / sqrt(n), a gross error is rejected") {
  auto s = small_cr1(3);
  m::ImageBlock t = s.truth;  // true EO and noise-free GNSS/IMU attitudes
  auto exact = m::boresight_indirect(t);
  REQUIRE_MESSAGE(exact.ok(), exact.status().to_string());
  REQUIRE(exact->sets.size() == 1);
  CHECK((exact->sets[0].delta_rad - s.truth.system.boresight_delta).norm() < 1e-9);
  // noisy IMU attitudes (right perturbation, sigma 2.5e-4 rad) and one image 1 deg off
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  const double sig = 2.5e-4;
  for (auto& a : t.aerial) {
    a.m_from_b = a.m_from_b * rot(sig * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    a.sigma_attitude_rad = Eigen::Vector3d::Constant(sig);
  }
  t.aerial[7].m_from_b = t.aerial[7].m_from_b * rot(Eigen::Vector3d(0.0, 0.0175, 0.0));
  auto r = m::boresight_indirect(t);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto& e = r->sets[0];
  const int n = static_cast<int>(t.aerial.size());
  MESSAGE("indirect boresight, " << n << " images: delta error [urad] " << 1e6 * (e.delta_rad - s.truth.system.boresight_delta).transpose()
                                 << ", sigma " << 1e6 * e.sigma_rad.transpose() << ", formal " << 1e6 * e.formal_sigma_rad.transpose());
  CHECK(e.num_outliers == 1);
  CHECK(e.residuals[7].outlier);
  CHECK(e.residuals[7].weight == 0.0);
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(e.delta_rad[k] - s.truth.system.boresight_delta[k]) < 4 * e.sigma_rad[k]);
    CHECK(e.sigma_rad[k] == doctest::Approx(sig / std::sqrt(n - 1.0)).epsilon(0.35));
    CHECK(e.formal_sigma_rad[k] == doctest::Approx(sig / std::sqrt(n - 1.0)).epsilon(0.1));
    CHECK(e.residual_rms_rad[k] == doctest::Approx(sig).epsilon(0.35));
  }
}

TEST_CASE("boresight indirect: from an indirect SO adjustment (attitude not used) the truth is recovered") {
  auto s = small_cr1(4);
  auto so = orient(s.block, m::OrientationConfig::indirect_so());
  REQUIRE_MESSAGE(so.ok(), so.status().to_string());
  auto r = m::boresight_indirect(so->adjusted, {}, &so->eo_precision);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto& e = r->sets[0];
  MESSAGE(m::format_boresight(*r));
  const Eigen::Vector3d err = e.delta_rad - s.truth.system.boresight_delta;
  MESSAGE("error [urad] " << 1e6 * err.transpose());
  CHECK(s.truth.system.boresight_delta.norm() > 0.01);  // ~0.64 deg misalignment to find
  for (int k = 0; k < 3; ++k) {
    // the EO attitude errors of a small block are correlated: allow the larger of the two sigmas
    CHECK(std::abs(err[k]) < 4 * std::max(e.sigma_rad[k], e.formal_sigma_rad[k]));
    // the empirical sigma agrees with the one propagated from the IMU and EO sigmas: the indirect
    // method is limited by the EO attitude of the adjustment (omega/phi correlate with X0, Y0)
    CHECK(e.sigma_rad[k] / e.formal_sigma_rad[k] > 0.5);
    CHECK(e.sigma_rad[k] / e.formal_sigma_rad[k] < 2.0);
  }
}

TEST_CASE("boresight self-calibration (eq 4.5.2): two IMUs with different boresights each get theirs") {
  auto s = small_cr1(6);
  // the second IMU is mounted with another misalignment
  const Eigen::Vector3d delta2(0.004, -0.006, 0.010);
  const Eigen::Matrix3d c_from_b2 = rot(delta2) * s.truth.system.nominal_c_from_b;
  std::mt19937_64 rng(21);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n = s.block.aerial.size();
  for (std::size_t k = 0; k < n; ++k) {
    m::AerialObservation a = s.truth.aerial[k];
    const auto& im = s.truth.images[static_cast<std::size_t>(a.image)];
    a.set = 1;
    a.has_position = a.has_velocity = a.has_angular_rate = false;
    a.m_from_b = rot(im.w_m_from_c) * c_from_b2 * rot(a.sigma_attitude_rad.cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng))));
    s.block.aerial.push_back(a);
  }
  auto r = m::boresight_self_calibration(s.block, orient);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE(m::format_boresight(*r));
  REQUIRE(r->sets.size() == 2);
  REQUIRE(r->adjustments.size() == 1);  // one joint adjustment, a boresight block per set
  const auto* e0 = r->find(0);
  const auto* e1 = r->find(1);
  REQUIRE(e0 != nullptr);
  REQUIRE(e1 != nullptr);
  CHECK(e0->num_images == static_cast<int>(n));
  CHECK(e1->num_images == static_cast<int>(n));
  for (int k = 0; k < 3; ++k) {
    CHECK(e0->sigma_rad[k] > 0);
    CHECK(std::abs(e0->delta_rad[k] - s.truth.system.boresight_delta[k]) < 4 * e0->sigma_rad[k]);
    CHECK(std::abs(e1->delta_rad[k] - delta2[k]) < 4 * e1->sigma_rad[k]);
    CHECK(e0->residual_rms_rad[k] < 3 * 2.5e-4);  // ~ the IMU noise once the boresight is removed
  }
  // the same block, indirect, from the self-calibrated EO of set 0: both IMUs again
  m::ImageBlock adj = r->adjustments[0].adjusted;
  adj.aerial = s.block.aerial;  // both IMUs' attitudes
  auto ind = m::boresight_indirect(adj);
  REQUIRE_MESSAGE(ind.ok(), ind.status().to_string());
  REQUIRE(ind->sets.size() == 2);
  CHECK((ind->find(1)->delta_rad - delta2).norm() < 2e-4);
}

TEST_CASE("boresight: bad input (no images with attitude, no attitude control, too few images) names the cause") {
  auto s = small_cr1(1);
  m::ImageBlock b = s.block;
  for (auto& a : b.aerial) a.has_attitude = false;
  auto r = m::boresight_indirect(b);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("no images with GNSS/IMU attitude") != std::string::npos);
  auto never = [](const m::ImageBlock&, const m::OrientationConfig&) -> iso::core::Result<m::OrientationResult> {
    return iso::core::Status::invalid_argument("must not run");
  };
  auto sc = m::boresight_self_calibration(b, never);
  REQUIRE_FALSE(sc.ok());
  CHECK(sc.status().message().find("no images with GNSS/IMU attitude") != std::string::npos);
  auto pos_only = m::boresight_self_calibration(s.block, never, m::OrientationConfig::iso_absolute_position());
  REQUIRE_FALSE(pos_only.ok());
  CHECK(pos_only.status().message().find("no absolute attitude control") != std::string::npos);
  m::ImageBlock few = s.truth;
  few.aerial.resize(2);
  auto f = m::boresight_indirect(few);
  REQUIRE_FALSE(f.ok());
  CHECK(f.status().message().find("IMU set 0 has 2 images with attitude and EO, need at least 3") != std::string::npos);
}
}  // namespace iso_tests_method_boresight_calibration_test
