// align_model_to_gnss: a block reconstructed by structure from motion (COLMAP, OpenSfM) lives in an
// arbitrary similarity frame; a robust 7-parameter similarity to its images' GNSS positions (RANSAC
// over triples, least squares on the consensus set, method/alignment.hpp) brings it into the
// mapping frame, then ISO with absolute position control adjusts it (eq 4.5.1) and data snooping
// removes the GNSS blunders the alignment already flagged. Estimated: the similarity, then EO and
// tie points. Fixed: camera IO, lever-arm. Observations: GNSS positions (two of them 40 m off),
// image points. Backend: iso LM + dense Schur. Data: simulated 'cr1' block moved into a model frame
// (scale 1/27, rotated, shifted) as an SfM program would hand it over.
#include <cstdio>

#include <iso/lie/so3.hpp>
#include <iso/method/alignment.hpp>

#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  auto sim = iso_examples::simulate({"cr1", [](iso::simulation::ScenarioOptions& o) { o.num_control = 0; }});
  if (!sim) return 1;
  // the SfM model: X^model = (R^T (X^m - t)) / s, its own EO and points
  const double s = 27.3;
  const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(0.4, -1.3, 2.1));
  const Eigen::Vector3d t(2.6e6, 1.2e6, 480.0);
  m::ImageBlock model = sim->block;
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    model.images[i].x0_in_m = R.transpose() * (sim->truth.images[i].x0_in_m - t) / s;
    const Eigen::Matrix3d r = R.transpose() * iso::lie::rotation_from_angle_axis<double>(sim->truth.images[i].w_m_from_c);
    model.images[i].w_m_from_c = iso::lie::angle_axis_from_rotation<double>(r);
  }
  model.aerial[3].position_in_m.y() += 40;  // two GNSS blunders
  model.aerial[11].position_in_m.z() -= 40;

  auto a = m::align_to_positions(model);
  if (!a.ok()) {
    std::fprintf(stderr, "%s\n", a.status().to_string().c_str());
    return 2;
  }
  std::printf("alignment: scale %.4f (true %.4f), %d of %d positions agree within %.2f m, RMS %.3f m\n",
              a->m_from_model.scale, s, a->num_inliers, a->num_correspondences, a->threshold_m, a->rms_m);
  for (const auto& r : a->residuals)
    if (!r.inlier) std::printf("  outlier %s: %.1f m\n", r.id.c_str(), r.residual_m.norm());
  m::apply_alignment(model, a->m_from_model);

  m::Adjustment adj(model, "iso_absolute_position");
  m::group::ImagePoints ties;
  ties.control_points = false;
  adj.add(ties).add(m::group::GnssPosition{});
  adj.output().data_snooping = true;
  return iso_examples::solve_and_print(adj, *sim, [](const m::OrientationResult& r) {
    for (const auto& rj : r.rejected)
      std::printf("  rejected: %s of image %s, w = %.1f\n", rj.group.c_str(), rj.image.c_str(), rj.w);
  });
}
