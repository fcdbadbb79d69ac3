// The adjustments go through iso::test::orient_lm (LM + dense Schur, instantiated once in
// tests/support/orient.cpp): this TU instantiates no method::orient itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "iso/planning/accuracy_prediction.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_planning_accuracy_prediction_test {

namespace pl = iso::planning;
namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
iso::core::Result<m::OrientationResult> adjust(const m::ImageBlock& b, const m::OrientationConfig& c) {
  return iso::test::orient_lm(b, c);
}
}  // namespace

namespace {
// A small multicopter block (4 strips, ~30 images, ~50 tie points): cheap enough for 25 adjustments.
sim::ScenarioOptions small_block() {
  sim::ScenarioOptions o;
  o.name = "small";
  o.height_m = 50;
  o.area_length_m = 90;
  o.area_width_m = 50;
  o.speed_mps = 5;
  o.speed_variation_mps = 1;
  o.forward_overlap = 0.75;
  o.tie_spacing_m = 15;
  o.num_control = 4;
  o.num_check = 0;
  o.terrain_amplitude_m = 3;
  return o;
}
}  // namespace

TEST_CASE("accuracy prediction: predicted point precision matches a Monte-Carlo of noisy adjustments") {
  auto s = sim::simulate(small_block());
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const m::ImageBlock nf = pl::noise_free_block(*s);
  for (const auto& cfg : {m::OrientationConfig::indirect_so(), m::OrientationConfig::iso_full_aerial_control()}) {
    INFO(cfg.name);
    auto pred = pl::predict_accuracy(nf, cfg, adjust);
    REQUIRE_MESSAGE(pred.ok(), pred.status().to_string());
    auto mc = pl::monte_carlo_accuracy(nf, cfg, adjust, 25, 7);
    REQUIRE_MESSAGE(mc.ok(), mc.status().to_string());
    // predicted RMS over the same tie points
    Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
    int n = 0;
    for (int p : mc->points)
      for (const auto& pp : pred->points)
        if (pp.point == p) sum2 += pp.sigma_m.cwiseProduct(pp.sigma_m), ++n;
    REQUIRE(n == static_cast<int>(mc->points.size()));
    const Eigen::Vector3d predicted = (sum2 / n).cwiseSqrt();
    MESSAGE(cfg.name << ": " << n << " tie points, predicted RMS sigma X/Y/Z " << 1e3 * predicted.transpose()
                     << " mm, Monte-Carlo (25 runs) RMS error " << 1e3 * mc->rms_error_m.transpose() << " mm");
    CHECK(n > 30);
    for (int k = 0; k < 3; ++k) {
      CHECK(mc->rms_error_m[k] > 0.85 * predicted[k]);
      CHECK(mc->rms_error_m[k] < 1.15 * predicted[k]);
    }
    // the map bins the same sigmas: every point lands in a cell, cell RMS within the point range
    int binned = 0;
    for (int c : pred->map.count) binned += c;
    CHECK(binned == static_cast<int>(pred->points.size()));
  }
}

namespace {
// Fig. 2.18 layout: two GCPs across the strip at each end of a corridor, at the corners of the tie
// points' extent. (The preset's corridor GCPs lie on the strip axis: collinear, they leave the roll
// about the axis undetermined without aerial control, a rank defect of 1.)
iso::core::Status corridor_end_gcps(m::ImageBlock& nf, double* x_min, double* x_max) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : nf.points)
    if (p.role == m::PointRole::kTie)
      x0 = std::min(x0, p.x_in_m.x()), x1 = std::max(x1, p.x_in_m.x()), y0 = std::min(y0, p.x_in_m.y()),
      y1 = std::max(y1, p.x_in_m.y());
  *x_min = x0, *x_max = x1;
  return pl::set_control_layout(nf, {{x0, y0}, {x0, y1}, {x1, y0}, {x1, y1}}, Eigen::Vector3d::Constant(0.01), 40.0);
}
}  // namespace

TEST_CASE("accuracy prediction: the corridor lesson, GCPs only vs aerial attitude control") {
  // Single-strip corridor with 4 GCPs at the ends (Fig. 2.18): without aerial control the strip
  // bends and rolls between the GCPs; with GNSS/IMU position and attitude (Tab. 7.11, case II) the
  // precision in the middle of the corridor improves markedly.
  auto o = sim::preset("fw1-corridor");
  REQUIRE(o.ok());
  o->area_length_m = 600;
  o->tie_spacing_m = 30;
  o->num_check = 0;
  auto s = sim::simulate(*o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  m::ImageBlock nf = pl::noise_free_block(*s);
  double x0 = 0, x1 = 0;
  const auto layout = corridor_end_gcps(nf, &x0, &x1);
  REQUIRE_MESSAGE(layout.ok(), layout.to_string());
  int gcps = 0;
  for (const auto& p : nf.points) gcps += p.role == m::PointRole::kControl ? 1 : 0;
  CHECK(gcps == 4);
  auto gcp = pl::predict_accuracy(nf, m::OrientationConfig::indirect_so(), adjust);
  auto pos = pl::predict_accuracy(nf, m::OrientationConfig::iso_absolute_position(), adjust);
  auto att = pl::predict_accuracy(nf, m::OrientationConfig::iso_full_aerial_control(), adjust);
  REQUIRE_MESSAGE(gcp.ok(), gcp.status().to_string());
  REQUIRE_MESSAGE(pos.ok(), pos.status().to_string());
  REQUIRE_MESSAGE(att.ok(), att.status().to_string());
  MESSAGE("corridor RMS sigma X/Y/Z [mm]: GCP only " << 1e3 * gcp->rms_sigma_m.transpose() << ", + abs. position "
                                                     << 1e3 * pos->rms_sigma_m.transpose() << ", + abs. attitude "
                                                     << 1e3 * att->rms_sigma_m.transpose());
  MESSAGE("corridor max sigma X/Y/Z [mm]: GCP only " << 1e3 * gcp->max_sigma_m.transpose() << ", + abs. attitude "
                                                     << 1e3 * att->max_sigma_m.transpose());
  // the improvement: every axis, RMS and worst point
  for (int k = 0; k < 3; ++k) {
    CHECK(att->rms_sigma_m[k] < gcp->rms_sigma_m[k]);
    CHECK(att->max_sigma_m[k] < gcp->max_sigma_m[k]);
    CHECK(att->rms_sigma_m[k] <= pos->rms_sigma_m[k] * 1.0001);  // more observations never lower the precision
  }
  CHECK(att->rms_sigma_m.norm() < 0.7 * gcp->rms_sigma_m.norm());
  // Fig. 2.18: with GCPs only at the ends the precision is worst in the middle of the strip
  const double xc = 0.5 * (x0 + x1), half = 0.5 * (x1 - x0);
  double end_z = 0, mid_z = 0;
  int n_end = 0, n_mid = 0;
  for (const auto& p : gcp->points) {
    if (p.role != m::PointRole::kTie) continue;
    if (std::abs(p.x_in_m.x() - xc) < 0.3 * half) mid_z += p.sigma_m.z(), ++n_mid;
    if (std::abs(p.x_in_m.x() - xc) > 0.8 * half) end_z += p.sigma_m.z(), ++n_end;
  }
  REQUIRE(n_mid > 0);
  REQUIRE(n_end > 0);
  CHECK(mid_z / n_mid > end_z / n_end);
}

TEST_CASE("accuracy prediction: a noisy block and an impossible datum are errors") {
  auto s = sim::simulate(small_block());
  REQUIRE(s.ok());
  auto noisy = pl::predict_accuracy(s->block, m::OrientationConfig::indirect_so(), adjust);
  REQUIRE(!noisy.ok());
  CHECK(noisy.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(noisy.status().message().find("(expected ~0): the block is not noise free (use noise_free_block)") !=
        std::string::npos);
  m::ImageBlock nf = pl::noise_free_block(*s);
  for (auto& p : nf.points)
    if (p.role == m::PointRole::kControl) p.role = m::PointRole::kCheck;
  auto nodatum = pl::predict_accuracy(nf, m::OrientationConfig::indirect_so(), adjust);
  REQUIRE(!nodatum.ok());
  CHECK(nodatum.status().code() == iso::core::StatusCode::kRankDeficient);
  CHECK(nodatum.status().message().find("accuracy prediction: orient(indirect_so): no datum") == 0);
  // a GCP layout that cannot be met names the position, the nearest candidate and the limit
  const m::ImageBlock nf0 = pl::noise_free_block(*s);
  m::ImageBlock lay = nf0;
  std::vector<int> rays(lay.points.size(), 0);
  for (const auto& mm : lay.measurements) ++rays[static_cast<std::size_t>(mm.point)];
  const std::size_t best = static_cast<std::size_t>(std::max_element(rays.begin(), rays.end()) - rays.begin());
  REQUIRE(rays[best] >= 2);
  const Eigen::Vector2d at = lay.points[best].x_in_m.head<2>();  // the point measured in the most images
  auto far = pl::set_control_layout(lay, {at, {5000, 0}}, Eigen::Vector3d::Constant(0.01), 40.0);
  REQUIRE(!far.ok());
  CHECK(far.code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(far.message().find("control layout: GCP 1 wanted at (5000, 0) m: nearest point measured in >= 2 images is ") == 0);
  CHECK(far.message().find(" m away (limit 40 m)") != std::string::npos);
  CHECK(!pl::set_control_layout(lay, {}, Eigen::Vector3d::Constant(0.01), 40.0).ok());
  CHECK(!pl::set_control_layout(lay, {at}, Eigen::Vector3d(0.01, 0.0, 0.01), 40.0).ok());
  auto twice = pl::set_control_layout(lay, {at, at + Eigen::Vector2d(0.1, 0)}, Eigen::Vector3d::Constant(0.01), 40.0);
  REQUIRE(!twice.ok());
  CHECK(twice.message().find("control layout: GCPs 1 and an earlier one choose the same point") == 0);
  for (std::size_t p = 0; p < lay.points.size(); ++p) CHECK(lay.points[p].role == nf0.points[p].role);  // unchanged
  REQUIRE(pl::set_control_layout(lay, {at}, Eigen::Vector3d::Constant(0.01), 40.0).ok());
  CHECK(lay.points[best].role == m::PointRole::kControl);
  CHECK(lay.points[best].reference_in_m == nf0.points[best].x_in_m);
  for (std::size_t p = 0; p < lay.points.size(); ++p)
    if (p != best) CHECK(lay.points[p].role != m::PointRole::kControl);
  auto runs = pl::monte_carlo_accuracy(pl::noise_free_block(*s), m::OrientationConfig::indirect_so(), adjust, 1);
  REQUIRE(!runs.ok());
  CHECK(runs.status().message() == "Monte Carlo: runs = 1 (need >= 2)");
}
}  // namespace iso_tests_planning_accuracy_prediction_test
