// rolling_shutter: ISO of a drone block whose camera exposes its rows one after the other (a DJI-like
// 33 ms readout at 10 m/s: the last row sees the scene from 0.33 m further on). Every image point is
// a rolling-shutter image point (observation/rolling_shutter_image_point.hpp): its row is exposed
// tau s after the image's time and the pose moves by the velocity and body rates of the aerial
// control over that time (the spatio-temporal physics of eqs 4.7.1-4.7.4, per row). Estimated: EO,
// tie points, the readout time tau (started at 20 ms). Fixed: camera IO, lever-arm, boresight.
// Observations: image points in px (OpenCV camera), GCPs, GNSS positions with velocities, IMU
// attitudes with body rates. Backend: iso LM + dense Schur. Data: simulated 'cr1' block, every row
// projected at its own exact pose; the same block adjusted as a global shutter for comparison.
#include <cstdio>

#include "example_runner.hpp"

int main() {
  namespace m = iso::method;
  m::CameraIo dji = m::CameraIo::of_model(m::CameraModel::kOpenCv, "dji");
  dji.width_px = 4000;
  dji.height_px = 3000;
  for (auto [name, value] : {std::pair{"fx", 2950.0}, {"fy", 2950.0}, {"cx", 1999.5}, {"cy", 1499.5}})
    dji.io[static_cast<std::size_t>(*dji.index_of(name))] = value;
  auto sim = iso_examples::simulate({"cr1", [&](iso::simulation::ScenarioOptions& o) {
                                       o.camera = dji;
                                       o.readout_s = 0.033;
                                       o.speed_mps = 10;
                                     }});
  if (!sim) return 1;
  sim->block.system = sim->truth.system;  // calibrated lever-arm and boresight

  m::ImageBlock global = sim->block;
  global.cameras[0].readout_s = 0;  // as if the shutter were global
  m::Adjustment as_global(global, "global shutter");
  as_global.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(m::group::GnssPosition{}).add(m::group::ImuAttitude{});
  if (iso_examples::solve_and_print(as_global, *sim) != 0) return 2;

  m::ImageBlock rolling = sim->block;
  rolling.cameras[0].readout_s = 0.020;  // start value
  rolling.cameras[0].free_readout = true;
  m::Adjustment adj(rolling, "rolling shutter");
  adj.add(m::group::ImagePoints{}).add(m::group::GroundControl{}).add(m::group::GnssPosition{}).add(m::group::ImuAttitude{});
  return iso_examples::solve_and_print(adj, *sim, [](const m::OrientationResult& r) {
    for (const auto& p : r.parameters)
      if (p.name == "readout_s")
        std::printf("  readout time: %.2f +- %.2f ms (true 33.00 ms)\n", 1e3 * p.value, 1e3 * p.sigma);
  });
}
