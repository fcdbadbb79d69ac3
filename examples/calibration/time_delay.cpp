// time_delay: the camera synchronisation delay dt = t_exposure - t_mark by the four methods of the
// thesis §7.5.2, side by side as Tab. 7.18, each with the re-extraction loop of Fig. 7.23.
//
// Estimated: I  indirect SO on the GCPs, then the trend of the camera-frame position residuals
//               against the velocity (eq 7.5.1);
//            II EO, points, boresight, velocities and dt (spatio-temporal position, eq 4.7.1);
//            III the same with spatio-temporal attitude and angular rates (eqs 4.7.2-4.7.4);
//            IV both. After each adjustment the navigation states are re-interpolated at t_mark + dt.
// Fixed: camera IO and lever-arm (known, as in the thesis' §7.5.1).
// Observations: image points, GCPs, the 20 Hz GNSS/IMU trajectory (position, velocity, attitude,
//   angular rates) interpolated to the image events.
// Backend: iso LM + dense Schur complement (examples/common, "lm-schur-dense").
// Data: simulated 'cr1' block (reduced), varying ground speed, true dt = +6.2 ms.
#include <cstdio>
#include <vector>

#include <iso/method/delay_calibration.hpp>
#include <iso/simulation/block_simulator.hpp>
#include <iso/trajectory/trajectory.hpp>

#include "orient_backends.hpp"

int main() {
  auto options = iso::simulation::preset("cr1");
  if (!options.ok()) return 1;
  options->area_length_m = 120;
  options->area_width_m = 90;
  options->delay_s = 0.0062;
  options->speed_variation_mps = 1.5;
  options->navigation_rate_hz = 20;
  auto sim = iso::simulation::simulate(*options);
  if (!sim.ok()) {
    std::fprintf(stderr, "%s\n", sim.status().to_string().c_str());
    return 1;
  }
  sim->block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  auto traj = iso::trajectory::Trajectory::create(sim->navigation);
  if (!traj.ok()) {
    std::fprintf(stderr, "%s\n", traj.status().to_string().c_str());
    return 1;
  }
  auto orient = [](const iso::method::ImageBlock& b, const iso::method::OrientationConfig& c) {
    return iso_examples::orient("lm-schur-dense", b, c);
  };
  std::vector<iso::method::DelayCalibrationResult> rows;
  for (auto method : {iso::method::DelayMethod::kResidualTrend, iso::method::DelayMethod::kPositionVelocity,
                      iso::method::DelayMethod::kAttitudeRate, iso::method::DelayMethod::kPositionVelocityAttitudeRate}) {
    iso::method::DelayCalibrationOptions o;
    o.method = method;
    o.iteration.tolerance_s = 1e-4;
    auto r = iso::method::calibrate_delay(sim->block, *traj, o, orient);
    if (!r.ok()) {
      std::fprintf(stderr, "%s\n", r.status().to_string().c_str());
      return r.status().code() == iso::core::StatusCode::kInvalidArgument ? 1 : 2;
    }
    rows.push_back(std::move(*r));
  }
  std::printf("synchronisation delay, true dt = %.2f ms, ground speed %.1f +- %.1f m/s\n", 1e3 * sim->truth.system.delay_s,
              rows.front().speed_mean_mps, rows.front().speed_std_mps);
  std::printf("%s", iso::method::format_delay_table(rows).c_str());
  for (const auto& r : rows)
    for (const auto& w : r.warnings) std::printf("  %s %s: %s\n", iso::method::roman(r.method), w.id.c_str(), w.message.c_str());
  return 0;
}
