// Planar-target (chessboard) calibration of a computer-vision camera on simulated data.
// Estimated: fx fy cx cy, OpenCV distortion k1 k2 p1 p2 k3 and the pose of each of 10 views; fixed:
// the 9 x 6 board corners (30 mm squares). Observations: the corners' pixels with 0.3 px noise.
// Closed-form Zhang start (homographies), then iso's Levenberg-Marquardt (dense LDLT).
// Prints the recovered values against the truth. `--write-obs FILE` also writes the observations
// in iso_calibrate's OBS format (`image_id point_id X Y Z u v`).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <iso/camera/distortion/open_cv.hpp>
#include <iso/method/planar_calibration.hpp>
#include <iso/solve/levenberg_marquardt.hpp>
#include <iso/solve/linear.hpp>

int main(int argc, char** argv) {
  const double k_true[4] = {820.0, 810.0, 322.0, 236.0};                       // fx fy cx cy [px]
  const double d_true[12] = {-0.25, 0.08, 1.2e-3, -8e-4, 0.0, 0, 0, 0, 0, 0, 0, 0};  // k1 k2 p1 p2 k3 ...
  const double tilt[10][4] = {{25, 0, 0, 0.50},  {-25, 5, 10, 0.55},   {0, 30, -5, 0.50}, {5, -30, 5, 0.52},
                              {20, 20, 30, 0.60}, {-20, -20, -20, 0.58}, {15, -15, 80, 0.55}, {-10, 25, -60, 0.50},
                              {30, 10, 0, 0.65},  {-5, -10, 45, 0.45}};  // rotations about x, y, z [deg], distance [m]
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<iso::method::TargetObservation> obs;
  const double deg = 3.14159265358979323846 / 180.0;
  for (int j = 0; j < 10; ++j) {
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(tilt[j][0] * deg, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(tilt[j][1] * deg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(tilt[j][2] * deg, Eigen::Vector3d::UnitZ())).toRotationMatrix();
    const Eigen::Vector3d t = Eigen::Vector3d(0.01, -0.01, tilt[j][3]) - r * Eigen::Vector3d(0.12, 0.075, 0.0);
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 6; ++b) {
        const Eigen::Vector3d x(0.03 * a, 0.03 * b, 0.0), xc = r * x + t;
        const double n[2] = {xc.x() / xc.z(), xc.y() / xc.z()};
        double dd[2] = {0.0, 0.0};
        if (!iso::camera::distortion::OpenCv::closed_form(n, d_true, dd).ok()) continue;
        iso::method::TargetObservation o;
        o.image = "view" + std::to_string(j);
        o.point = "c" + std::to_string(a) + "_" + std::to_string(b);
        o.x_in_target = x;
        o.uv_px = Eigen::Vector2d(k_true[0] * dd[0] + k_true[2] + noise(rng), k_true[1] * dd[1] + k_true[3] + noise(rng));
        if (o.uv_px.x() < 0 || o.uv_px.x() > 639 || o.uv_px.y() < 0 || o.uv_px.y() > 479) continue;
        obs.push_back(o);
      }
  }
  if (argc == 3 && std::strcmp(argv[1], "--write-obs") == 0) {
    FILE* f = std::fopen(argv[2], "w");
    if (f == nullptr) {
      std::fprintf(stderr, "planar_calibration: cannot write %s\n", argv[2]);
      return 1;
    }
    std::fprintf(f, "# simulated 9x6 chessboard, 30 mm squares; truth fx fy cx cy 820 810 322 236, "
                    "k1 k2 p1 p2 k3 -0.25 0.08 0.0012 -0.0008 0; noise 0.3 px\n# image_id point_id X Y Z u v\n");
    for (const auto& o : obs)
      std::fprintf(f, "%s %s %.3f %.3f %.3f %.4f %.4f\n", o.image.c_str(), o.point.c_str(), o.x_in_target.x(),
                   o.x_in_target.y(), o.x_in_target.z(), o.uv_px.x(), o.uv_px.y());
    std::fclose(f);
  }

  iso::solve::LevenbergMarquardt<iso::solve::linear::DenseLdlt> lm;
  lm.options.max_iterations = 100;
  auto r = iso::method::calibrate_planar(obs, {}, lm);
  if (!r.ok()) {
    std::fprintf(stderr, "planar_calibration: %s\n", r.status().to_string().c_str());
    return 2;
  }
  std::printf("%zu views, %d corners: rms %.3f px (OpenCV's definition), sigma0 %.3f px\n", r->views.size(),
              r->num_points, r->rms_px, r->sigma0);
  std::printf("%-4s %12s %12s %10s %8s\n", "", "true", "estimated", "sigma", "diff/sig");
  for (std::size_t i = 0; i < r->parameters.size(); ++i) {
    const auto& p = r->parameters[i];
    const double truth = i < 4 ? k_true[i] : d_true[i - 4];
    std::printf("%-4s %12.6g %12.6g %10.3g %8.2f\n", p.name.c_str(), truth, p.value, p.sigma,
                (p.value - truth) / p.sigma);
  }
  std::printf("closed-form start: fx %.1f fy %.1f cx %.1f cy %.1f\n", r->initial.focal_centre[0],
              r->initial.focal_centre[1], r->initial.focal_centre[2], r->initial.focal_centre[3]);
  for (const auto& c : r->correlations) std::printf("correlation %s-%s %+.3f\n", c.a.c_str(), c.b.c_str(), c.rho);
  return 0;
}
