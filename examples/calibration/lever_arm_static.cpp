// lever_arm_static: camera -> antenna lever-arm by static pseudo-measurements (thesis §6.2.2,
// eqs 6.2.2-6.2.4, Fig. 6.5).
//
// Estimated: the EO of a target-field block (indirect SO on the GCPs), then per static station
//   a^c = R_m^c (X_ARP - X_CAM), their weighted mean with sigmas, and the IMU -> antenna offset in
//   the body frame (eq 6.2.4) from a calliper-measured camera -> IMU offset.
// Fixed: camera IO, boresight (nominal mounting + known misalignment), survey of the antenna.
// Observations: image points and GCPs of the simulated close-range block 'cr1'; the antenna
//   reference point surveyed (3 mm) at 3 stations.
// Backend: iso LM + dense Schur complement (examples/common, "lm-schur-dense").
#include <cstdio>
#include <random>
#include <vector>

#include <iso/method/lever_arm_calibration.hpp>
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
  const Eigen::Vector3d a_true = sim->truth.system.lever_arm_in_c;
  // three stations: the antenna reference point surveyed by a theodolite (3 mm)
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.003);
  std::vector<iso::method::LeverArmStation> stations;
  const int n = static_cast<int>(sim->truth.images.size());
  for (int i : {n / 5, n / 2, 4 * n / 5}) {
    const auto& im = sim->truth.images[static_cast<std::size_t>(i)];
    iso::method::LeverArmStation s;
    s.image = i;
    s.antenna_in_m = im.x0_in_m + iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c) * a_true +
                     Eigen::Vector3d(g(rng), g(rng), g(rng));
    stations.push_back(s);
  }
  iso::method::StaticLeverArmOptions opt;
  iso::method::ImuMounting imu;
  imu.name = "imu0";
  imu.camera_to_imu_in_c_m = Eigen::Vector3d(0.020, 0.010, -0.030);  // calliper
  opt.imus.push_back(imu);
  auto orient = [](const iso::method::ImageBlock& b, const iso::method::OrientationConfig& c) {
    return iso_examples::orient("lm-schur-dense", b, c);
  };
  auto r = iso::method::calibrate_lever_arm_static(sim->block, stations, orient, opt);
  if (!r.ok()) {
    std::fprintf(stderr, "%s\n", r.status().to_string().c_str());
    return r.status().code() == iso::core::StatusCode::kInvalidArgument ? 1 : 2;
  }
  const auto& la = r->lever_arm;
  std::printf("static lever-arm calibration, %zu stations (sigma0 %.2f):\n", la.stations.size(), la.sigma0);
  for (const auto& s : la.stations)
    std::printf("  station %-6s a^c = %7.1f %7.1f %7.1f mm  (sigma %.1f %.1f %.1f)\n", s.id.c_str(), 1e3 * s.lever_arm_in_c_m.x(),
                1e3 * s.lever_arm_in_c_m.y(), 1e3 * s.lever_arm_in_c_m.z(), 1e3 * s.sigma_m.x(), 1e3 * s.sigma_m.y(),
                1e3 * s.sigma_m.z());
  std::printf("  estimate      a^c = %7.1f %7.1f %7.1f mm  (sigma %.1f %.1f %.1f)\n", 1e3 * la.lever_arm_in_c_m.x(),
              1e3 * la.lever_arm_in_c_m.y(), 1e3 * la.lever_arm_in_c_m.z(), 1e3 * la.sigma_m.x(), 1e3 * la.sigma_m.y(),
              1e3 * la.sigma_m.z());
  std::printf("  truth         a^c = %7.1f %7.1f %7.1f mm\n", 1e3 * a_true.x(), 1e3 * a_true.y(), 1e3 * a_true.z());
  for (const auto& i : la.imus)
    std::printf("  %s: a_IMU-ARP^b = %7.1f %7.1f %7.1f mm (eq 6.2.4)\n", i.name.c_str(), 1e3 * i.imu_to_antenna_in_b_m.x(),
                1e3 * i.imu_to_antenna_in_b_m.y(), 1e3 * i.imu_to_antenna_in_b_m.z());
  return 0;
}
