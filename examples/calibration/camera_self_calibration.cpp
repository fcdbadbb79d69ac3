// Step-wise self-calibration of the thesis camera (Brown: c x0 y0 K1 K2 K3 P1 P2, eq 4.3.1) on a
// simulated 3D target field, the CR2 procedure of thesis §6.5.1 (Tab. 6.7). Estimated: the IO
// parameters of the accepted set, the EO of 12 convergent images and the target coordinates (with
// 1 mm priors); fixed: the IO parameters not (yet) accepted. Observations: image points (0.3 px),
// target coordinates. Starting with c x0 y0, then K1, K2, K3 and P1+P2 are added in turn and kept
// only if significant and if they change the residuals; K3 is zero in the simulation and is
// dropped. Backend: iso_examples::orient("lm-schur-dense") (LM, dense Schur complement).
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <iso/camera/distortion/brown.hpp>
#include <iso/lie/so3.hpp>
#include <iso/method/self_calibration.hpp>

#include "orient_backends.hpp"

int main() {
  const std::array<double, 8> truth{15.88, -0.17, 0.12, -2.7e-4, 1.5e-6, 0.0, 3.0e-5, -3.2e-5};
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  iso::method::ImageBlock b;
  iso::method::CameraIo cam;
  cam.id = "nex5r";
  cam.io = {15.8, 0, 0, 0, 0, 0, 0, 0};
  cam.width_mm = 23.5;
  cam.height_mm = 15.6;
  b.cameras.push_back(cam);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      iso::method::ObjectPoint p;
      p.id = "T" + std::to_string(8 * i + j);
      p.role = iso::method::PointRole::kControl;
      p.x_in_m = Eigen::Vector3d(-6 + 12.0 / 7 * i, -6 + 12.0 / 7 * j, 1.5 * u(rng));
      p.reference_in_m = p.x_in_m;
      p.has_estimate = true;
      p.sigma_m = Eigen::Vector3d::Constant(0.001);
      b.points.push_back(p);
    }
  const double sigma_mm = 0.3 * 4.78e-3;
  const iso::camera::distortion::Brown<> brown;
  for (int k = 0; k < 12; ++k) {
    const double az = 1.5708 * (k / 3) + 0.4;
    const Eigen::Vector3d x0(4.0 * std::cos(az), 4.0 * std::sin(az), 9.0 + 0.5 * (k % 3));
    const Eigen::Vector3d z = (x0 - Eigen::Vector3d(0, 0, 0.7)).normalized();  // camera looks along -z
    const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
    const Eigen::Matrix3d r = (Eigen::Matrix3d() << x, z.cross(x), z).finished() *
                              Eigen::AngleAxisd(1.5708 * (k % 4), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    iso::method::Image im;
    im.id = "img" + std::to_string(k);
    im.has_eo = true;
    im.x0_in_m = x0 + 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rm = r;
    iso::lie::so3_log(rm.data(), im.w_m_from_c.data());
    b.images.push_back(im);
    for (std::size_t p = 0; p < b.points.size(); ++p) {
      const Eigen::Vector3d n = r.transpose() * (b.points[p].x_in_m - x0);
      if (n.z() >= 0) continue;
      const double ideal[2] = {-truth[0] * n.x() / n.z(), -truth[0] * n.y() / n.z()};
      double meas[2] = {0.0, 0.0};
      if (!brown.project(ideal, truth.data() + 3, meas).ok()) continue;
      const Eigen::Vector2d xy(truth[1] + meas[0], truth[2] + meas[1]);
      if (std::abs(xy.x()) > 11.5 || std::abs(xy.y()) > 7.6) continue;
      iso::method::ImageMeasurement mm;
      mm.image = k;
      mm.point = static_cast<int>(p);
      mm.xy = xy + sigma_mm * Eigen::Vector2d(g(rng), g(rng));
      mm.sigma = sigma_mm;
      b.measurements.push_back(mm);
    }
  }
  iso::method::OrientationConfig cfg = iso::method::OrientationConfig::indirect_so();
  cfg.redundancy_numbers = false;
  auto rep = iso::method::self_calibrate_stepwise(b, cfg, {}, [](const auto& block, const auto& config) {
    iso::solve::SolverOptions so;
    so.max_iterations = 100;
    return iso_examples::orient("lm-schur-dense", block, config, so);
  });
  if (!rep.ok()) {
    std::fprintf(stderr, "camera_self_calibration: %s\n", rep.status().to_string().c_str());
    return 2;
  }
  for (const auto& s : rep->steps) {
    // residuals in the camera's image unit (s.unit): mm shown in micrometres, px as they are
    const bool mm = s.unit == "mm";
    const double f = mm ? 1e3 : 1.0;
    const char* u = mm ? "um" : "px";
    std::printf("+ %-8s RMS x/y %.2f/%.2f %s  %s\n", s.added.c_str(), f * s.rms_x, f * s.rms_y, u, s.reason.c_str());
    std::printf("    radial bins [%s]: ", s.unit.c_str());
    for (const auto& bin : s.radial)
      std::printf("%.0f-%.0f: %.1f %s (radial %+.1f)  ", bin.r_min, bin.r_max, f * bin.rms, u, f * bin.mean_radial);
    std::printf("\n");
  }
  std::printf("%-6s %12s %12s %10s\n", "", "true", "estimated", "sigma");
  for (std::size_t i = 0; i < 8; ++i) {
    double sigma = 0;
    for (const auto& p : rep->result.parameters)
      if (p.name == iso::method::CameraIo::kNames[i]) sigma = p.sigma;
    std::printf("%-6s %12.6g %12.6g %10.3g%s\n", std::string(iso::method::CameraIo::kNames[i]).c_str(), truth[i], rep->camera.io[i], sigma,
                rep->camera.free[i] ? "" : "  (dropped / fixed)");
  }
  for (const auto& c : rep->result.correlations) std::printf("correlation %s-%s %+.2f\n", c.a.c_str(), c.b.c_str(), c.rho);
  return 0;
}
