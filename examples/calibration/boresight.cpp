// boresight: IMU -> camera misalignment (thesis §6.3, eq 4.5.2), indirect and self-calibrating, for
// two IMUs with their own boresights (redundant IMU, Tab. 7.14).
//
// Estimated: indirect: per image R_m^c R_b^m M^T from an indirect SO (attitude not used), robust
//   geodesic mean on SO(3) with empirical sigmas and per-image residuals; self-calibrating: the
//   misalignment delta of each IMU as an unknown of one ISO adjustment with absolute position and
//   attitude control (a boresight block per IMU set, common EO).
// Fixed: camera IO, lever-arm (calibrated), nominal mounting M.
// Observations: image points, GCPs; GNSS positions; attitudes of IMU 0 and IMU 1.
// Backend: iso LM + dense Schur complement (examples/common, "lm-schur-dense").
// Data: simulated 'cr1' block (reduced), true misalignments known.
#include <cstdio>
#include <random>

#include <iso/method/boresight_calibration.hpp>
#include <iso/simulation/block_simulator.hpp>

#include "orient_backends.hpp"

int main() {
  auto options = iso::simulation::preset("cr1");
  if (!options.ok()) return 1;
  options->area_length_m = 120;
  options->area_width_m = 90;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  // a second IMU with another misalignment
  const Eigen::Vector3d delta1(0.004, -0.006, 0.010);
  const Eigen::Matrix3d c_from_b1 = iso::lie::rotation_from_angle_axis<double>(delta1) * sim->truth.system.nominal_c_from_b;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 2.5e-4);
  const std::size_t n = sim->block.aerial.size();
  for (std::size_t k = 0; k < n; ++k) {
    iso::method::AerialObservation a = sim->truth.aerial[k];
    const auto& im = sim->truth.images[static_cast<std::size_t>(a.image)];
    a.set = 1;
    a.has_position = a.has_velocity = a.has_angular_rate = false;
    a.m_from_b = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c) * c_from_b1 *
                 iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(g(rng), g(rng), g(rng)));
    sim->block.aerial.push_back(a);
  }
  auto orient = [](const iso::method::ImageBlock& b, const iso::method::OrientationConfig& c) {
    return iso_examples::orient("lm-schur-dense", b, c);
  };
  auto so = orient(sim->block, iso::method::OrientationConfig::indirect_so());
  if (!so.ok()) {
    std::fprintf(stderr, "%s\n", so.status().to_string().c_str());
    return 2;
  }
  auto ind = iso::method::boresight_indirect(so->adjusted, {}, &so->eo_precision);
  auto self = iso::method::boresight_self_calibration(sim->block, orient);
  if (!ind.ok() || !self.ok()) {
    std::fprintf(stderr, "%s\n", (!ind.ok() ? ind.status() : self.status()).to_string().c_str());
    return 2;
  }
  std::printf("%s%s", iso::method::format_boresight(*ind).c_str(), iso::method::format_boresight(*self).c_str());
  std::printf("joint self-calibrating adjustment: sigma0 %.3f, %d unknowns\n", self->adjustments[0].sigma0,
              self->adjustments[0].num_unknowns);
  const double d = 57.29577951308232;
  const Eigen::Vector3d t0 = sim->truth.system.boresight_delta;
  std::printf("truth [deg]:\n  set 0: %8.4f %8.4f %8.4f\n  set 1: %8.4f %8.4f %8.4f\n", d * t0.x(), d * t0.y(), d * t0.z(),
              d * delta1.x(), d * delta1.y(), d * delta1.z());
  // the first residuals of the plot (Fig. 7.19), set 0, indirect
  std::printf("indirect residuals, set 0 (first 5 images) [deg]:\n");
  const auto& res0 = ind->find(0)->residuals;
  for (std::size_t i = 0; i < res0.size() && i < 5; ++i)
    std::printf("  %-6s %8.4f %8.4f %8.4f  weight %.2f\n", res0[i].image_id.c_str(), d * res0[i].residual_rad.x(),
                d * res0[i].residual_rad.y(), d * res0[i].residual_rad.z(), res0[i].weight);
  return 0;
}
