// The robust similarity from a model frame (COLMAP/OpenSfM: arbitrary scale, orientation, origin)
// to the mapping frame: a simulated block moved by a known similarity is brought back to the truth
// from its GNSS positions despite gross errors, then adjusted; the errors of too few, collinear and
// disagreeing positions.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "iso/lie/so3.hpp"
#include "iso/method/adjustment.hpp"
#include "iso/method/alignment.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_alignment_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
// the block as an SfM program would hand it over: the true EO and points in a frame
// X^model = T^-1(X^m), EO and points "estimated"
m::ImageBlock to_model_frame(const sim::SimulatedBlock& s, const iso::solve::SimilarityTransform& m_from_model) {
  m::ImageBlock b = s.block;
  const Eigen::Matrix3d Rt = m_from_model.rotation.transpose();
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    b.images[i].x0_in_m = Rt * (s.truth.images[i].x0_in_m - m_from_model.translation) / m_from_model.scale;
    b.images[i].w_m_from_c = iso::lie::angle_axis_from_rotation<double>(
        Eigen::Matrix3d(Rt * iso::lie::rotation_from_angle_axis<double>(s.truth.images[i].w_m_from_c)));
    b.images[i].has_eo = true;
  }
  for (std::size_t p = 0; p < b.points.size(); ++p) {
    if (b.points[p].role != m::PointRole::kTie) continue;
    b.points[p].x_in_m = Rt * (s.truth.points[p].x_in_m - m_from_model.translation) / m_from_model.scale;
    b.points[p].has_estimate = true;
  }
  return b;
}
iso::solve::SimilarityTransform some_similarity() {
  iso::solve::SimilarityTransform T;
  T.scale = 27.3;  // model units are ~4 cm
  T.rotation = iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(0.4, -1.3, 2.1));
  T.translation = Eigen::Vector3d(2.6e6, 1.2e6, 480.0);
  return T;
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("alignment: a block in an arbitrary similarity frame comes back from its GNSS positions, outliers rejected") {
  auto o = *sim::preset("cr1");
  o.seed = 8;
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  const auto T = some_similarity();
  m::ImageBlock b = to_model_frame(*s, T);
  b.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  // two gross GNSS errors
  REQUIRE(b.aerial.size() > 20);
  b.aerial[3].position_in_m += Eigen::Vector3d(0, 40, 0);
  b.aerial[11].position_in_m += Eigen::Vector3d(25, 0, -30);
  auto a = m::align_to_positions(b);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  CHECK(a->num_correspondences >= static_cast<int>(b.aerial.size()));
  CHECK(a->num_inliers == a->num_correspondences - 2);
  for (const auto& r : a->residuals)
    if (r.kind == m::AlignmentResidual::Kind::kImagePosition &&
        (r.id == b.images[static_cast<std::size_t>(b.aerial[3].image)].id ||
         r.id == b.images[static_cast<std::size_t>(b.aerial[11].image)].id)) {
      CHECK(!r.inlier);
      CHECK(r.residual_m.norm() > 20);
    }
  // the similarity of the truth: the GNSS noise is cm-level, the model exact
  CHECK(a->m_from_model.scale == doctest::Approx(T.scale).epsilon(1e-4));
  const Eigen::Matrix3d dR = a->m_from_model.rotation * T.rotation.transpose();
  CHECK(iso::lie::angle_axis_from_rotation<double>(dR).norm() < 5e-4);  // 4 cm GNSS over ~100 m
  // (the translation itself is the image of the model origin, ~1e5 model units away: compare the
  // block's centre instead)
  const Eigen::Vector3d centre = b.images[b.images.size() / 2].x0_in_m;
  CHECK((a->m_from_model.apply(centre) - T.apply(centre)).norm() < 0.05);
  CHECK(a->rms_m < 0.1);
  m::apply_alignment(b, a->m_from_model);
  double dx = 0, dw = 0;
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    dx = std::max(dx, (b.images[i].x0_in_m - s->truth.images[i].x0_in_m).norm());
    const Eigen::Matrix3d e = iso::lie::rotation_from_angle_axis<double>(b.images[i].w_m_from_c).transpose() *
                              iso::lie::rotation_from_angle_axis<double>(s->truth.images[i].w_m_from_c);
    dw = std::max(dw, iso::lie::angle_axis_from_rotation<double>(e).norm());
  }
  CHECK(dx < 0.1);
  CHECK(dw < 5e-4);
  // and the adjustment from there: the two gross errors found by data snooping, sigma0 ~ 1
  m::Composition c = m::presets::iso_absolute_position();
  c.output.data_snooping = true;
  m::Adjustment adj(b, c);
  auto r = adj.solve(iso::solve::LevenbergMarquardt<iso::solve::linear::SchurDense>{});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  int rejected_positions = 0;
  for (const auto& rj : r->rejected) rejected_positions += rj.type == m::ObservationType::kAbsolutePosition ? 1 : 0;
  CHECK(rejected_positions >= 2);
}

TEST_CASE("alignment: too few, collinear and disagreeing positions are errors that say so") {
  auto o = *sim::preset("cr1");
  o.seed = 9;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  m::ImageBlock b = to_model_frame(*s, some_similarity());
  m::AlignmentOptions no_gcp;
  no_gcp.use_control_points = false;
  {
    m::ImageBlock few = b;
    for (std::size_t k = 2; k < few.aerial.size(); ++k) few.aerial[k].has_position = false;
    auto a = m::align_to_positions(few, no_gcp);
    REQUIRE(!a.ok());
    CHECK(has(a.status().message(), "needs at least 3 positions, found 2 (2 images with a GNSS position"));
  }
  {
    // five positions on one line (a straight strip without control)
    m::ImageBlock line = b;
    for (std::size_t k = 0; k < line.aerial.size(); ++k) {
      line.aerial[k].has_position = k < 5;
      line.images[static_cast<std::size_t>(line.aerial[k].image)].x0_in_m = Eigen::Vector3d(1.0 * static_cast<double>(k), 2, 3);
      line.aerial[k].position_in_m = Eigen::Vector3d(10.0 * static_cast<double>(k), 0, 100);
    }
    auto a = m::align_to_positions(line, no_gcp);
    REQUIRE(!a.ok());
    CHECK(a.status().code() == iso::core::StatusCode::kRankDeficient);
    CHECK(has(a.status().message(), "lie on a line"));
  }
  {
    // four positions that no similarity of the model explains
    m::ImageBlock bad = b;
    for (std::size_t k = 0; k < bad.aerial.size(); ++k) bad.aerial[k].has_position = k < 4;
    const Eigen::Vector3d junk[4] = {{0, 0, 0}, {500, 20, 3}, {-40, 900, -60}, {300, -700, 400}};
    for (std::size_t k = 0; k < 4; ++k) bad.aerial[k].position_in_m = junk[k];
    auto a = m::align_to_positions(bad, no_gcp);
    REQUIRE(!a.ok());
    CHECK(has(a.status().message(), "no 3 of the 4 positions agree"));
  }
  {
    m::AlignmentOptions neg;
    neg.inlier_threshold_m = -1;
    auto a = m::align_to_positions(b, neg);
    REQUIRE(!a.ok());
    CHECK(has(a.status().message(), "inlier_threshold_m = -1"));
  }
}

}  // namespace iso_tests_method_alignment_test
