// Project and unproject with the Sony NEX-5R + 16 mm lens calibrated in the thesis (Tab. 6.7, CR2
// self-calibration): c, x0, y0, K1, K2, K3, P1, P2 in the thesis' Brown convention (eq 4.3.1, a
// correction of the measurement), sensor 4912 x 3264 px of 4.78 um.
// Estimated: nothing (a forward/backward evaluation of a fixed, calibrated camera).
// Fixed: all interior orientation parameters of Tab. 6.7. Observations: none (synthetic points).
// Backend: none (module camera only).
#include <cmath>
#include <cstdio>

#include <iso/camera.hpp>

int main() {
  using namespace iso::camera;
  const Sensor sensor = Sensor::square(4912, 3264, 4.78e-3);
  Camera<PhotogrammetricBrown> cam(make_photogrammetric_brown(sensor),
                                   {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190});
  std::printf("camera model: PhotogrammetricBrown, parameters:");
  for (int i = 0; i < cam.kNumParams; ++i) std::printf(" %s=%.6g", std::string(cam.kParamNames[i]).c_str(), cam.params()[i]);
  std::printf("\n");

  // A nadir image 120 m above flat ground (camera frame: x right, y up, looking along -z).
  std::printf("\nproject: ground points 120 m below the camera -> pixels (column, row)\n");
  const double ground[][2] = {{0.0, 0.0}, {40.0, 0.0}, {0.0, 30.0}, {-80.0, -55.0}, {85.0, 57.0}};
  for (const auto& g : ground) {
    const double n[3] = {g[0], g[1], -120.0};
    double px[2];
    iso::core::Status s = cam.project(n, px);
    if (!s.ok()) {
      std::printf("  (%6.1f, %6.1f) m: %s\n", g[0], g[1], s.to_string().c_str());
      continue;
    }
    // Without distortion (collinearity only) for comparison.
    double ideal_mm[2] = {cam.params()[6] - cam.params()[0] * n[0] / n[2], cam.params()[7] - cam.params()[0] * n[1] / n[2]};
    double ideal_px[2];
    sensor.project(ideal_mm, static_cast<const double*>(nullptr), ideal_px).ignore();
    std::printf("  (%6.1f, %6.1f) m -> (%8.2f, %8.2f) px  on sensor: %s  distortion shift %.2f px\n", g[0], g[1], px[0],
                px[1], sensor.contains(px) ? "yes" : "no ", std::hypot(px[0] - ideal_px[0], px[1] - ideal_px[1]));
  }

  std::printf("\nunproject: image corners and centre -> rays, incidence angle and round trip\n");
  const auto corners = sensor.corners_px();
  const double probes[][2] = {{sensor.centre_col(), sensor.centre_row()}, {corners[0][0], corners[0][1]},
                              {corners[1][0], corners[1][1]}, {corners[2][0], corners[2][1]}, {corners[3][0], corners[3][1]}};
  double worst = 0;
  for (const auto& p : probes) {
    double ray[3], back[2];
    iso::core::Status s = cam.unproject(p, ray);
    if (!s.ok()) {
      std::printf("  %s\n", s.to_string().c_str());
      return 1;
    }
    const double angle = std::atan2(std::hypot(ray[0], ray[1]), -ray[2]) * 180.0 / iso::core::kPi<double>;
    const double far_point[3] = {ray[0] * 10, ray[1] * 10, ray[2] * 10};
    cam.project(far_point, back).ignore();
    const double err = std::hypot(back[0] - p[0], back[1] - p[1]);
    worst = std::max(worst, err);
    std::printf("  (%8.2f, %8.2f) px -> ray (%8.4f, %8.4f, %8.4f) mm, off-axis %5.2f deg, round trip %.1e px\n", p[0],
                p[1], ray[0], ray[1], ray[2], angle, err);
  }
  std::printf("\nworst round-trip error: %.2e px\n", worst);
  return worst < 1e-6 ? 0 : 1;
}
