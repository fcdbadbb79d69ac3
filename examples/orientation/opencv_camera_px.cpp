// opencv_camera_px: ISO of a drone block whose camera is an OpenCV calibration in pixels (thesis
// eq 4.5.1 position control, §4.11 self-calibration), the usual case of a COLMAP/OpenCV user.
// Estimated: EO, tie points and the camera fx fy cx cy k1 k2 p1 p2 (px; started from the nominal
// focal length, the image centre and no distortion). Fixed: k3..s4 and the lever-arm (measured; a
// free lever-arm z would absorb the focal length, thesis Tab. 7.7: c - a_z 79 %). Observations: image
// points in px (sigma 1 px), GCPs, absolute GNSS positions with lever-arm, IMU attitude with the
// boresight. Backend: iso LM + dense Schur. Data: simulated 'cr1' block measured with the OpenCV
// model itself. The EO is that of the thesis camera frame (x right, y up, looking along -z) for
// every camera model: the image-point observation rotates it into OpenCV's frame (y down, +z).
#include <cstdio>
#include <string>

#include <iso/method/camera_model.hpp>
#include <iso/method/orientation.hpp>
#include <iso/simulation/block_simulator.hpp>

#include "orient_backends.hpp"

int main() {
  namespace m = iso::method;
  // the truth: a 4912 x 3264 px drone camera with a 16 mm lens, OpenCV distortion
  m::CameraIo truth = m::CameraIo::of_model(m::CameraModel::kOpenCv, "drone");
  truth.width_px = 4912;
  truth.height_px = 3264;
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"};
  const double values[] = {3313.0, 3314.2, 2469.5, 1619.4, -0.072, 0.081, 3.1e-4, -2.4e-4};
  for (int k = 0; k < 8; ++k) truth.io[static_cast<std::size_t>(*truth.index_of(names[k]))] = values[k];

  auto o = *iso::simulation::preset("cr1");
  o.camera = truth;
  auto sim = iso::simulation::simulate(o);
  if (!sim.ok()) {
    std::fprintf(stderr, "simulation: %s\n", sim.status().to_string().c_str());
    return 1;
  }
  // what the user knows: nominal values in px, no distortion, everything in `names` free
  m::ImageBlock block = sim->block;
  m::CameraIo& cam = block.cameras[0];
  const double nominal[] = {3300.0, 3300.0, 2455.5, 1631.5, 0.0, 0.0, 0.0, 0.0};
  for (int k = 0; k < 8; ++k) cam.io[static_cast<std::size_t>(*cam.index_of(names[k]))] = nominal[k];
  if (auto s = cam.free_only({"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"}); !s.ok()) return 1;

  block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;  // measured by tachymetry (§6.2)
  m::Adjustment adj(block, "iso_full_aerial_control");
  adj.add(m::group::ImagePoints{})  // in px: the OpenCV model's image unit
      .add(m::group::GroundControl{})
      .add(m::group::GnssPosition{})
      .add(m::group::ImuAttitude{});
  adj.unknowns().free_boresight = true;
  auto r = adj.solve(*iso_examples::backend("lm-schur-dense"));
  if (!r.ok()) {
    std::fprintf(stderr, "orient: %s\n", r.status().to_string().c_str());
    return 2;
  }
  std::printf("%s, camera %s (%s), sigma0 %.3f, redundancy %d\n", r->method.c_str(), cam.id.c_str(),
              std::string(cam.info().name).c_str(), r->sigma0, r->redundancy);
  for (const auto& g : r->groups)
    if (g.type == m::ObservationType::kImagePoint) std::printf("image residual RMS x/y: %.2f / %.2f %s\n", g.rms[0], g.rms[1], g.unit.c_str());
  std::printf("%-14s %12s %12s %10s\n", "parameter", "true", "estimated", "sigma");
  for (int k = 0; k < 8; ++k)
    for (const auto& p : r->parameters)
      if (p.name == names[k])
        std::printf("%-14s %12.5g %12.5g %10.2g %s\n", p.name.c_str(), values[k], p.value, p.sigma,
                    std::string(m::to_string(p.unit)).c_str());
  std::printf("check points: %s\n", m::to_string(r->checkpoints).c_str());
  return 0;
}
