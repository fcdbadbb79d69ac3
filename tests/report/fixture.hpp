#pragma once
// A hand-built OrientationResult with round numbers, so the report tests can assert closed-form
// values (means, RMS, precision summaries, the delay in v = V dt, pixel conversions).
#include <cmath>
#include <limits>

#include "iso/method/image_block.hpp"
#include "iso/method/orientation_result.hpp"

namespace iso::test {

inline method::OrientationResult hand_result() {
  namespace m = iso::method;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m::OrientationResult r;
  r.method = "iso_full_aerial_control";
  r.summary.termination = iso::solve::Termination::kConvergence;
  r.summary.iterations = 7;
  r.summary.successful_iterations = 6;
  r.summary.message = "relative cost decrease below 1e-6";
  r.seconds = 1.25;
  r.sigma0 = 1.05;
  r.num_observations = 1000;
  r.num_unknowns = 400;
  r.redundancy = 600;

  m::CameraIo cam;
  cam.id = "cam0";
  cam.io = {15.8352, 0.0, 0.0, -2.62e-4, 1.42e-6, 0, 0, 0};
  cam.width_mm = 20.0;
  cam.height_mm = 10.0;
  r.adjusted.cameras.push_back(cam);
  auto image = [&](const char* id, double x, double t, int strip) {
    m::Image im;
    im.id = id;
    im.x0_in_m = Eigen::Vector3d(x, 0, 120);
    im.time_s = t;
    im.strip = strip;
    im.has_eo = true;
    r.adjusted.images.push_back(im);
  };
  image("img0", 0, 1000, 0);
  image("img1", 20, 1002, 0);
  image("img2", 40, 1100, 1);
  auto point = [&](const char* id, m::PointRole role, Eigen::Vector3d x) {
    m::ObjectPoint p;
    p.id = id;
    p.role = role;
    p.x_in_m = x;
    p.reference_in_m = x;
    p.has_estimate = role != m::PointRole::kCheck;
    r.adjusted.points.push_back(p);
  };
  point("t0", m::PointRole::kTie, {10, 5, 0});
  point("gcp1", m::PointRole::kControl, {0, 0, 1});
  point("chp2", m::PointRole::kCheck, {50, 30, 2});
  point("chp3", m::PointRole::kCheck, {-20, 10, 0});
  point("t4", m::PointRole::kTie, {30, -5, 1});
  auto meas = [&](int i, int p, double x, double y) {
    m::ImageMeasurement mm;
    mm.image = i;
    mm.point = p;
    mm.xy = Eigen::Vector2d(x, y);
    r.adjusted.measurements.push_back(mm);
  };
  meas(0, 0, 2.0, 1.0);
  meas(1, 0, -3.0, 4.0);
  meas(0, 2, 5.0, -2.0);  // check point: not in the adjustment
  meas(2, 4, 6.0, 8.0);
  r.image_residuals = {{0.003, -0.004}, {-0.001, 0.002}, {nan, nan}, {0.006, 0.008}};

  // GNSS residuals v = V dt with dt = -9.2 ms (exact), V = +-15 m/s along X.
  for (int i = 0; i < 3; ++i) {
    m::AerialObservation a;
    a.image = i;
    a.has_position = a.has_velocity = true;
    a.velocity_in_m = Eigen::Vector3d(i < 2 ? 15.0 : -15.0, i == 1 ? 3.0 : 0.0, 0.0);
    r.adjusted.aerial.push_back(a);
    r.position_residuals_m.push_back(a.velocity_in_m * -0.0092);
  }

  r.checkpoint_residuals = {{2, {0.010, -0.020, 0.030}, 2}, {3, {-0.030, 0.000, -0.010}, 3}};
  r.checkpoints.count = 2;
  r.checkpoints.mean_m = Eigen::Vector3d(-0.010, -0.010, 0.010);
  r.checkpoints.rms_m = Eigen::Vector3d(std::sqrt(5e-4), std::sqrt(2e-4), std::sqrt(5e-4));
  r.checkpoints.max_abs_m = Eigen::Vector3d(0.030, 0.020, 0.030);

  m::ObservationGroup g;
  g.type = m::ObservationType::kImagePoint;
  g.name = "image_point";
  g.unit = "mm";
  g.count = 3;
  g.rms = Eigen::Vector2d(0.00478, 0.00239);  // 1 px and 0.5 px of 4.78 um
  g.rms_normalised = 0.98;
  g.redundancy_sum = 2.5;
  r.groups.push_back(g);
  m::ObservationGroup ga;
  ga.type = m::ObservationType::kAbsoluteAttitude;
  ga.name = "absolute_attitude";
  ga.unit = "rad";
  ga.count = 3;
  ga.rms = Eigen::Vector3d(3.14159265358979323846 / 180.0, 0.0, 0.0);  // 1 deg
  r.groups.push_back(ga);

  using U = m::ParameterUnit;
  r.parameters = {{"c_mm", 15.8352, 0.0003, true, U::kMillimetre},
                  {"K1", -2.62e-4, 6.81e-7, true, U::kPerMm2},
                  {"boresight_dx_rad", -0.021 * 3.14159265358979323846 / 180.0,
                   0.001 * 3.14159265358979323846 / 180.0, true, U::kRadian},
                  {"delay_s", -0.0092, 0.0002, true, U::kSecond},
                  {"lever_arm_x_m", 0.12, 0.0, false, U::kMetre}};
  r.correlations = {{"P2", "x0_mm", 0.91}, {"c_mm", "y0_mm", -0.75}};
  r.rejected.push_back({m::ObservationType::kImagePoint, 5, "img1", "t7", 1, 4.2, 1, "image_point"});

  r.has_covariance = true;
  r.point_precision.resize(r.adjusted.points.size());
  r.point_precision[0].covariance_m2 = Eigen::Vector3d(1e-4, 4e-4, 9e-4).asDiagonal();    // 10/20/30 mm
  r.point_precision[4].covariance_m2 = Eigen::Vector3d(9e-4, 1e-4, 1e-4).asDiagonal();    // 30/10/10 mm
  r.point_precision[1].covariance_m2 = Eigen::Vector3d(1e-6, 4e-6, 1.6e-5).asDiagonal();  // 1/2/4 mm
  r.eo_precision.resize(3);
  for (auto& e : r.eo_precision) {
    e.sigma_x0_m = Eigen::Vector3d(0.01, 0.01, 0.02);
    e.sigma_w_rad = Eigen::Vector3d::Constant(1e-4);
    e.covariance_w_rad2 = Eigen::Matrix3d::Identity() * 1e-8;
    e.sigma_opk_rad = Eigen::Vector3d(1e-4, 2e-4, 3e-4);
  }
  r.eo_precision[2].sigma_opk_rad.x() = std::numeric_limits<double>::quiet_NaN();  // gimbal lock: left out
  r.notes = {"2 tie points with fewer than 2 rays excluded (§4.11.1)"};
  return r;
}

}  // namespace iso::test
