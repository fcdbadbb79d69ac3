// Step-wise self-calibration (method/self_calibration.hpp) on a simulated 3D target field with the
// thesis' Brown camera (CR2-like: K3 = 0 in the simulation, P1/P2 clearly present), and the
// comparison of calibrations (method/calibration_comparison.hpp, Tab. 7.20). The adjustment is the
// shared test instantiation iso::test::orient_lm.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "iso/camera/distortion/brown.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/calibration_comparison.hpp"
#include "iso/camera/models.hpp"
#include "iso/method/self_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_self_calibration_test {

namespace m = iso::method;

namespace {

constexpr std::array<double, 8> kTrueIo{15.88, -0.17, 0.12, -2.7e-4, 1.5e-6, 0.0, 3.0e-5, -3.2e-5};

Eigen::Vector3d angle_axis(const Eigen::Matrix3d& r) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rm = r;
  Eigen::Vector3d w;
  iso::lie::so3_log(rm.data(), w.data());
  return w;
}

/// 3D target field 12 x 12 m with heights up to 1.5 m (81 surveyed targets, sigma 1 mm), 16
/// convergent images from 9-11 m with kappa 0/90/180/270 deg, 0.3 px (1.43 um) image noise.
m::ImageBlock target_field(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  m::ImageBlock b;
  m::CameraIo cam;
  cam.id = "nex5r";
  cam.io = {15.8, 0, 0, 0, 0, 0, 0, 0};
  cam.width_mm = 23.5;
  cam.height_mm = 15.6;
  b.cameras.push_back(cam);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) {
      m::ObjectPoint p;
      p.id = "T" + std::to_string(9 * i + j);
      p.role = m::PointRole::kControl;
      p.x_in_m = Eigen::Vector3d(-6 + 1.5 * i, -6 + 1.5 * j, 1.5 * u(rng));
      p.reference_in_m = p.x_in_m;
      p.has_estimate = true;
      p.sigma_m = Eigen::Vector3d::Constant(0.001);
      b.points.push_back(p);
    }
  const double sigma_mm = 0.3 * 4.78e-3;
  const iso::camera::distortion::Brown<> brown;
  int k = 0;
  for (int ring = 0; ring < 4; ++ring)
    for (int kap = 0; kap < 4; ++kap, ++k) {
      const double az = 1.5708 * ring + 0.4;
      const Eigen::Vector3d x0(4.0 * std::cos(az), 4.0 * std::sin(az), 9.0 + 0.7 * ring);
      const Eigen::Vector3d z = (x0 - Eigen::Vector3d(0, 0, 0.7)).normalized();  // camera looks along -z
      Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z);
      if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
      x.normalize();
      const Eigen::Matrix3d r0 = (Eigen::Matrix3d() << x, z.cross(x), z).finished();
      const Eigen::Matrix3d r = r0 * Eigen::AngleAxisd(1.5708 * kap, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      m::Image im;
      im.id = "img" + std::to_string(k);
      im.has_eo = true;
      im.x0_in_m = x0 + 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng));
      im.w_m_from_c = angle_axis(r) + 0.005 * Eigen::Vector3d(g(rng), g(rng), g(rng));
      b.images.push_back(im);
      for (std::size_t p = 0; p < b.points.size(); ++p) {
        const Eigen::Vector3d n = r.transpose() * (b.points[p].x_in_m - x0);
        if (n.z() >= 0) continue;
        const double ideal[2] = {-kTrueIo[0] * n.x() / n.z(), -kTrueIo[0] * n.y() / n.z()};
        double meas[2] = {0.0, 0.0};
        if (!brown.project(ideal, kTrueIo.data() + 3, meas).ok()) continue;
        const Eigen::Vector2d xy(kTrueIo[1] + meas[0], kTrueIo[2] + meas[1]);
        if (std::abs(xy.x()) > 11.5 || std::abs(xy.y()) > 7.6) continue;
        m::ImageMeasurement mm;
        mm.image = k;
        mm.point = static_cast<int>(p);
        mm.xy = xy + sigma_mm * Eigen::Vector2d(g(rng), g(rng));
        mm.sigma = sigma_mm;
        b.measurements.push_back(mm);
      }
    }
  return b;
}

auto orient_fn() {
  return [](const m::ImageBlock& b, const m::OrientationConfig& c) {
    iso::solve::SolverOptions so;
    so.max_iterations = 100;
    return iso::test::orient_lm(b, c, so);
  };
}

}  // namespace

TEST_CASE("self-calibration: step report drops K3 (zero in the simulation) and keeps K1 K2 P1 P2") {
  const m::ImageBlock block = target_field(3);
  REQUIRE(block.validate().ok());
  REQUIRE(block.measurements.size() > 600);
  m::OrientationConfig cfg = m::OrientationConfig::indirect_so();
  cfg.redundancy_numbers = false;
  auto rep = m::self_calibrate_stepwise(block, cfg, m::SelfCalibrationOptions{}, orient_fn());
  REQUIRE(rep.ok());
  REQUIRE(rep->steps.size() == 5);
  for (const auto& s : rep->steps) MESSAGE(s.added, ": ", s.reason, " (RMS ", 1e3 * s.rms, " um)");
  CHECK(rep->steps[1].added == "K1");
  CHECK(rep->steps[1].kept);
  CHECK(rep->steps[2].kept);  // K2
  CHECK(rep->steps[3].added == "K3");
  CHECK_FALSE(rep->steps[3].kept);
  CHECK(rep->steps[3].max_t < 3.0);
  CHECK(rep->steps[3].reason.find("not significant") != std::string::npos);
  CHECK(rep->steps[4].added == "P1+P2");
  CHECK(rep->steps[4].kept);
  CHECK(rep->kept == std::vector<int>{0, 1, 2, 3, 4, 6, 7});
  CHECK_FALSE(rep->camera.free[5]);
  CHECK(rep->camera.io[5] == 0.0);  // dropped K3 stays at its start value
  // final model: residual RMS at the simulated noise (1.43 um per component), IO within 3 sigma
  const auto& last = rep->steps[4];
  CHECK(last.unit == "mm");
  CHECK(last.rms_x == doctest::Approx(0.3 * 4.78e-3).epsilon(0.15));
  for (int i : rep->kept) {
    const auto& e = last.io[static_cast<std::size_t>(i)];
    INFO(e.name, " = ", e.value, " +- ", e.sigma, " truth ", kTrueIo[static_cast<std::size_t>(i)]);
    REQUIRE(e.sigma > 0);
    CHECK(std::abs(e.value - kTrueIo[static_cast<std::size_t>(i)]) < 3.0 * e.sigma);
  }
  // radial residual trend: large with c x0 y0 only, gone in the final model
  double base_trend = 0, final_trend = 0;
  for (const auto& bin : rep->steps[0].radial) base_trend = std::max(base_trend, std::abs(bin.mean_radial));
  for (const auto& bin : last.radial) final_trend = std::max(final_trend, std::abs(bin.mean_radial));
  CHECK(base_trend > 0.01);
  CHECK(final_trend < 1e-3);
  int counted = 0;
  for (const auto& bin : last.radial) counted += bin.count;
  CHECK(counted == static_cast<int>(block.measurements.size()));
}

TEST_CASE("self-calibration: an OpenCV camera (px) keeps k1, k2 and drops the zero p1+p2 and k3") {
  // aerial block (cr1) measured in px with an OpenCV lens whose truth has k1, k2 and no tangential
  // distortion; the stepwise procedure takes the model's default groups: base fx fy cx cy, then
  // k1, k2, p1+p2, k3
  auto o = *iso::simulation::preset("cr1");
  o.seed = 7;
  m::CameraIo truth = m::CameraIo::of_model(m::CameraModel::kOpenCv, "drone");
  truth.width_px = 4912;
  truth.height_px = 3264;
  auto set = [](m::CameraIo& c, const char* n, double v) { c.io[static_cast<std::size_t>(*c.index_of(n))] = v; };
  auto get = [](const m::CameraIo& c, const char* n) { return c.io[static_cast<std::size_t>(*c.index_of(n))]; };
  set(truth, "fx", 3313.0), set(truth, "fy", 3314.2), set(truth, "cx", 2469.5), set(truth, "cy", 1619.4);
  set(truth, "k1", -0.072), set(truth, "k2", 0.081);
  o.camera = truth;
  auto s = iso::simulation::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  m::ImageBlock block = s->block;
  block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  m::CameraIo& cam = block.cameras[0];
  set(cam, "k1", 0.0), set(cam, "k2", 0.0);  // start: a calibration sheet without distortion
  set(cam, "fx", 3300.0), set(cam, "fy", 3300.0), set(cam, "cx", 2455.5), set(cam, "cy", 1631.5);
  m::OrientationConfig cfg = m::OrientationConfig::iso_full_aerial_control();
  cfg.redundancy_numbers = false;
  auto rep = m::self_calibrate_stepwise(block, cfg, m::SelfCalibrationOptions{}, orient_fn());
  REQUIRE_MESSAGE(rep.ok(), rep.status().to_string());
  REQUIRE(rep->steps.size() == 5);
  for (const auto& st : rep->steps) MESSAGE(st.added, ": ", st.reason, " (RMS ", st.rms, " ", st.unit, ")");
  CHECK(rep->steps[0].added == "fx+fy+cx+cy");
  CHECK(rep->steps[1].added == "k1");
  CHECK(rep->steps[1].kept);
  CHECK(rep->steps[2].added == "k2");
  CHECK(rep->steps[2].kept);
  CHECK(rep->steps[3].added == "p1+p2");
  CHECK_FALSE(rep->steps[3].kept);
  CHECK(rep->steps[4].added == "k3");
  CHECK_FALSE(rep->steps[4].kept);
  CHECK(rep->kept == std::vector<int>{12, 13, 14, 15, 0, 1});
  // dropped groups are fixed at their start values
  for (const char* n : {"p1", "p2", "k3"}) {
    const int k = *cam.index_of(n);
    CHECK_FALSE(rep->camera.free[static_cast<std::size_t>(k)]);
    CHECK(rep->camera.io[static_cast<std::size_t>(k)] == 0.0);
  }
  // kept values within 3 sigma of the truth (the kept step's estimates = the final adjustment)
  const auto& kept_step = rep->steps[2];
  for (int i : rep->kept) {
    const auto& e = kept_step.io[static_cast<std::size_t>(i)];
    const double t = truth.io[static_cast<std::size_t>(i)];
    INFO(e.name, " = ", e.value, " +- ", e.sigma, " truth ", t);
    REQUIRE(e.sigma > 0);
    CHECK(std::abs(e.value - t) < 3.0 * e.sigma);
    CHECK(rep->camera.io[static_cast<std::size_t>(i)] == doctest::Approx(e.value).epsilon(1e-12));
  }
  CHECK(std::abs(get(rep->camera, "k1") - get(truth, "k1")) < 0.01);
  // the step statistics are in px: equal to the residual RMS of the final adjustment computed here
  // with the OpenCV projection of the adjusted EO, points and IO (c rotated 180 deg about x)
  for (const auto& st : rep->steps) CHECK(st.unit == "px");
  const m::ImageBlock& adj = rep->result.adjusted;
  const iso::camera::OpenCvCamera model{};
  double sx = 0, sy = 0;
  int n = 0;
  for (std::size_t k = 0; k < adj.measurements.size(); ++k) {
    if (!rep->result.image_residuals[k].allFinite()) continue;  // not in the adjustment (check points)
    const auto& mm = adj.measurements[k];
    const auto& im = adj.images[static_cast<std::size_t>(mm.image)];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    const Eigen::Vector3d nc = R.transpose() * (adj.points[static_cast<std::size_t>(mm.point)].x_in_m - im.x0_in_m);
    const double ncv[3] = {nc.x(), -nc.y(), -nc.z()};
    double uv[2];
    REQUIRE(model.project(ncv, rep->camera.io.data(), uv).ok());
    sx += (uv[0] - mm.xy.x()) * (uv[0] - mm.xy.x());
    sy += (uv[1] - mm.xy.y()) * (uv[1] - mm.xy.y());
    ++n;
  }
  REQUIRE(n > 500);
  CHECK(kept_step.rms_x == doctest::Approx(std::sqrt(sx / n)).epsilon(1e-6));
  CHECK(kept_step.rms_y == doctest::Approx(std::sqrt(sy / n)).epsilon(1e-6));
  CHECK(kept_step.rms == doctest::Approx(std::sqrt((sx + sy) / n)).epsilon(1e-6));
  CHECK(kept_step.rms_x == doctest::Approx(o.image_sigma_px).epsilon(0.15));  // at the simulated noise (px)
  // the radial bins are in px too: up to the largest distance from (cx, cy), inside the image diagonal
  CHECK(kept_step.radial.back().r_max > 1000.0);
  CHECK(kept_step.radial.back().r_max < 0.5 * std::hypot(4912.0, 3264.0) + 50.0);
  CHECK(std::abs(rep->steps[0].radial.back().mean_radial) > 3.0 * std::abs(kept_step.radial.back().mean_radial));
}

TEST_CASE("self-calibration: bad step indices and camera index are errors") {
  const m::ImageBlock block = target_field(4);
  m::SelfCalibrationOptions o;
  o.steps = {{9}};
  auto r = m::self_calibrate_stepwise(block, m::OrientationConfig::indirect_so(), o, orient_fn());
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("index 9 outside [0, 8)") != std::string::npos);
  o = {};
  o.camera = 2;
  r = m::self_calibrate_stepwise(block, m::OrientationConfig::indirect_so(), o, orient_fn());
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("camera index 2") != std::string::npos);
}

TEST_CASE("calibration comparison: differences in units of the combined sigma (Tab. 7.20)") {
  // CR2 (Tab. 6.7) vs FW1 (Tab. 7.9) principal distance, and a parameter fixed in both
  std::vector<m::ParameterEstimate> a{{"c_mm", 15.8777, 0.0012, true}, {"K3", 0.0, 0.0, false}, {"x0_mm", -0.1694, 0.0006, true}};
  std::vector<m::ParameterEstimate> b{{"x0_mm", -0.0645, 0.0008, true}, {"c_mm", 15.8352, 0.0016, true}, {"K3", 0.0, 0.0, false}};
  const auto d = m::compare_calibrations(a, b);
  REQUIRE(d.size() == 3);
  CHECK(d[0].name == "c_mm");
  CHECK(d[0].difference == doctest::Approx(0.0425));
  CHECK(d[0].sigma == doctest::Approx(0.002));
  CHECK(d[0].z == doctest::Approx(21.25));
  CHECK(d[0].significant);
  CHECK_FALSE(d[1].comparable);
  CHECK(std::isnan(d[1].z));
  CHECK(d[2].z == doctest::Approx(-0.1049 / 0.001));
}
}  // namespace iso_tests_method_self_calibration_test
