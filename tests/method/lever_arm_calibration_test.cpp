// Lever-arm calibration (lever_arm_calibration.hpp): the pseudo-measurement closed form of eqs
// 6.2.2-6.2.4 against constructed stations and a Monte-Carlo of its covariance, the static
// calibration and the in-flight cases I-III (Tab. 7.6, 7.7) on simulated blocks with a known
// lever-arm. orient comes from tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/lever_arm_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_lever_arm_calibration_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
auto orient = [](const m::ImageBlock& b, const m::OrientationConfig& c) { return iso::test::orient_lm(b, c); };

sim::SimulatedBlock small_cr1(unsigned seed) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  o.area_length_m = 120;
  o.area_width_m = 90;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  return *s;
}
// The static calibration geometry (§6.2.2): a close-range target field seen from 12 m, so that the
// station EO are known to millimetres (a 3D field with 0.5 m relief, 2 mm GCPs).
sim::SimulatedBlock close_range(unsigned seed) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  o.height_m = 12;
  o.area_length_m = 24;
  o.area_width_m = 18;
  o.tie_spacing_m = 3;
  o.terrain_amplitude_m = 0.5;
  o.terrain_wavelength_m = 15;
  o.control_sigma_m = 0.002;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  return *s;
}
}  // namespace

TEST_CASE("lever-arm pseudo-measurement: one station reproduces eqs 6.2.2-6.2.3 exactly") {
  const Eigen::Vector3d a_true(-0.433, -0.031, 0.147);
  const Eigen::Matrix3d m_from_c = iso::lie::from_opk(0.3, -0.2, 2.1);  // R_c^m, eq 4.2.2
  const Eigen::Vector3d x_cam(100.0, 200.0, 50.0);
  m::LeverArmPseudoObservation o;
  o.id = "station1";
  o.camera_in_m = x_cam;
  o.m_from_c = m_from_c;
  o.antenna_in_m = x_cam + m_from_c * a_true;  // the ARP seen from the mapping frame
  auto r = m::lever_arm_from_pseudo_observations({o});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK((r->lever_arm_in_c_m - a_true).norm() < 1e-12);
  CHECK(r->equal_weights);
  CHECK(r->redundancy == 0);
  REQUIRE(r->stations.size() == 1);
  CHECK(r->stations[0].residual_m.norm() < 1e-12);
}

TEST_CASE("lever-arm pseudo-measurements: weighted mean and sigma0 of two stations against the closed form") {
  // R = I and no attitude uncertainty: C_i = C_ARP + C_X0 is diagonal, so the mean is per axis
  // a = sum(a_i / s_i^2) / sum(1 / s_i^2), formal sigma = 1 / sqrt(sum 1 / s_i^2).
  const Eigen::Vector3d a1(0.10, 0.20, 0.30), a2(0.12, 0.17, 0.33);
  const Eigen::Vector3d s1(0.01, 0.02, 0.03), s2(0.02, 0.01, 0.03);
  std::vector<m::LeverArmPseudoObservation> obs(2);
  obs[0].camera_in_m = Eigen::Vector3d(1, 2, 3);
  obs[0].antenna_in_m = obs[0].camera_in_m + a1;
  obs[0].covariance_antenna_m2 = s1.cwiseProduct(s1).asDiagonal();
  obs[1].camera_in_m = Eigen::Vector3d(-4, 5, 6);
  obs[1].antenna_in_m = obs[1].camera_in_m + a2;
  obs[1].covariance_camera_m2 = s2.cwiseProduct(s2).asDiagonal();
  auto r = m::lever_arm_from_pseudo_observations(obs);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  double vtpv = 0;
  for (int k = 0; k < 3; ++k) {
    const double w1 = 1 / (s1[k] * s1[k]), w2 = 1 / (s2[k] * s2[k]);
    const double mean = (w1 * a1[k] + w2 * a2[k]) / (w1 + w2);
    CHECK(r->lever_arm_in_c_m[k] == doctest::Approx(mean).epsilon(1e-12));
    CHECK(r->formal_sigma_m[k] == doctest::Approx(1 / std::sqrt(w1 + w2)).epsilon(1e-12));
    vtpv += w1 * (a1[k] - mean) * (a1[k] - mean) + w2 * (a2[k] - mean) * (a2[k] - mean);
  }
  const double s0 = std::sqrt(vtpv / 3.0);
  CHECK(r->redundancy == 3);
  CHECK(r->sigma0 == doctest::Approx(s0).epsilon(1e-12));
  CHECK(r->sigma_m.x() == doctest::Approx(s0 * r->formal_sigma_m.x()).epsilon(1e-12));
}

TEST_CASE("lever-arm pseudo-measurement: the propagated station covariance matches a Monte-Carlo") {
  const Eigen::Vector3d a_true(-0.6, 0.25, 0.4);
  const Eigen::Matrix3d R = iso::lie::from_opk(0.1, 0.4, -1.2);
  m::LeverArmPseudoObservation o;
  o.camera_in_m = Eigen::Vector3d(10, 20, 30);
  o.m_from_c = R;
  o.antenna_in_m = o.camera_in_m + R * a_true;
  o.covariance_camera_m2 = Eigen::Vector3d(4e-4, 1e-4, 9e-4).asDiagonal();
  o.covariance_antenna_m2 = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();
  o.covariance_attitude_rad2 = Eigen::Vector3d(1e-3, 4e-3, 2e-3).cwiseAbs2().asDiagonal();
  auto r = m::lever_arm_from_pseudo_observations({o});
  REQUIRE(r.ok());
  // Monte-Carlo: perturb X_CAM, X_ARP and the attitude (right perturbation), recompute eq 6.2.2
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 40000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d dx = o.covariance_camera_m2.diagonal().cwiseSqrt().cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng)));
    const Eigen::Vector3d da = o.covariance_antenna_m2.diagonal().cwiseSqrt().cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng)));
    const Eigen::Vector3d dw = o.covariance_attitude_rad2.diagonal().cwiseSqrt().cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng)));
    const Eigen::Matrix3d Ri = R * iso::lie::rotation_from_angle_axis<double>(dw);
    samples.push_back(Ri.transpose() * (o.antenna_in_m + da - o.camera_in_m - dx));
    mean += samples.back();
  }
  mean /= n;
  for (const auto& s : samples) cov += (s - mean) * (s - mean).transpose();
  cov /= (n - 1);
  const Eigen::Vector3d predicted = r->stations[0].sigma_m;
  for (int k = 0; k < 3; ++k) CHECK(std::sqrt(cov(k, k)) == doctest::Approx(predicted[k]).epsilon(0.03));
}

TEST_CASE("lever-arm eq 6.2.4: the IMU -> antenna offset from the camera lever-arm, calliper offset and boresight") {
  const Eigen::Vector3d imu_to_ant_b(0.35, -0.12, -0.20);  // truth, body frame
  const Eigen::Vector3d cam_to_imu_c(0.03, 0.05, -0.02);   // calliper
  const Eigen::Matrix3d c_from_b = iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(0.01, -0.02, 0.015)) *
                                   (Eigen::Matrix3d() << 1, 0, 0, 0, -1, 0, 0, 0, -1).finished();
  const Eigen::Vector3d a_c = c_from_b * imu_to_ant_b + cam_to_imu_c;  // eq 6.2.1
  m::LeverArmPseudoObservation o;
  o.antenna_in_m = a_c;  // camera at the origin, R = I
  m::ImuMounting imu;
  imu.name = "navchip1";
  imu.camera_to_imu_in_c_m = cam_to_imu_c;
  imu.c_from_b = c_from_b;
  auto r = m::lever_arm_from_pseudo_observations({o}, {imu});
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  REQUIRE(r->imus.size() == 1);
  CHECK(r->imus[0].name == "navchip1");
  CHECK((r->imus[0].imu_to_antenna_in_b_m - imu_to_ant_b).norm() < 1e-12);
  CHECK(r->imus[0].sigma_m.minCoeff() > 0.0009);  // the calliper sigma (1 mm) propagates
}

TEST_CASE("lever-arm static calibration: bad input names the cause") {
  auto s = small_cr1(2);
  bool called = false;
  auto never = [&](const m::ImageBlock&, const m::OrientationConfig&) -> iso::core::Result<m::OrientationResult> {
    called = true;
    return iso::core::Status::invalid_argument("must not run");
  };
  std::vector<m::LeverArmStation> two = {{0, Eigen::Vector3d(1, 2, 3)}, {5, Eigen::Vector3d(4, 5, 6)}};
  auto r = m::calibrate_lever_arm_static(s.block, two, never);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().message().find("too few static stations: 2 given, need at least 3") != std::string::npos);
  std::vector<m::LeverArmStation> dup = {{0, Eigen::Vector3d(1, 2, 3)}, {5, Eigen::Vector3d(4, 5, 6)}, {0, Eigen::Vector3d(1, 2, 3)}};
  auto d = m::calibrate_lever_arm_static(s.block, dup, never);
  REQUIRE_FALSE(d.ok());
  CHECK(d.status().message().find("same image") != std::string::npos);
  std::vector<m::LeverArmStation> out = {{0, Eigen::Vector3d(1, 2, 3)}, {5, Eigen::Vector3d(4, 5, 6)}, {9999, Eigen::Vector3d(1, 2, 3)}};
  auto o = m::calibrate_lever_arm_static(s.block, out, never);
  REQUIRE_FALSE(o.ok());
  CHECK(o.status().message().find("image index 9999 out of range") != std::string::npos);
  CHECK_FALSE(called);
  auto none = m::lever_arm_from_pseudo_observations({});
  REQUIRE_FALSE(none.ok());
  CHECK(none.status().message().find("0 static stations") != std::string::npos);
  std::vector<m::LeverArmPseudoObservation> mixed(2);
  mixed[0].covariance_antenna_m2 = Eigen::Matrix3d::Identity() * 1e-4;
  auto mx = m::lever_arm_from_pseudo_observations(mixed);
  REQUIRE_FALSE(mx.ok());
  CHECK(mx.status().message().find("covariances given for 1 of 2 stations") != std::string::npos);
}

TEST_CASE("lever-arm static calibration: the truth is recovered within 4 sigma from 3 simulated stations") {
  auto s = close_range(7);
  const Eigen::Vector3d a_true = s.truth.system.lever_arm_in_c;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<m::LeverArmStation> st;
  const int n_img = static_cast<int>(s.truth.images.size());
  for (int i : {n_img / 5, n_img / 2, 4 * n_img / 5}) {
    const auto& im = s.truth.images[static_cast<std::size_t>(i)];
    m::LeverArmStation x;
    x.image = i;
    x.sigma_antenna_m = Eigen::Vector3d::Constant(0.003);
    x.antenna_in_m = im.x0_in_m + iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c) * a_true +
                     0.003 * Eigen::Vector3d(g(rng), g(rng), g(rng));  // theodolite survey
    st.push_back(x);
  }
  m::StaticLeverArmOptions opt;
  m::ImuMounting imu;
  imu.camera_to_imu_in_c_m = Eigen::Vector3d(0.02, 0.01, -0.03);
  imu.c_from_b = s.truth.system.nominal_c_from_b;
  opt.imus.push_back(imu);
  auto r = m::calibrate_lever_arm_static(s.block, st, orient, opt);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto& la = r->lever_arm;
  MESSAGE("static lever-arm [mm]: " << 1e3 * la.lever_arm_in_c_m.transpose() << " sigma " << 1e3 * la.sigma_m.transpose()
                                    << " formal " << 1e3 * la.formal_sigma_m.transpose() << " sigma0 " << la.sigma0
                                    << "; truth " << 1e3 * a_true.transpose());
  CHECK(la.stations.size() == 3);
  CHECK(la.redundancy == 6);
  CHECK_FALSE(la.equal_weights);
  for (int k = 0; k < 3; ++k) {
    CHECK(la.formal_sigma_m[k] > 0.001);  // the 3 mm survey alone gives 1.7 mm
    CHECK(la.formal_sigma_m[k] < 0.02);
    CHECK(std::abs(la.lever_arm_in_c_m[k] - a_true[k]) < 4 * std::max(la.formal_sigma_m[k], la.sigma_m[k]));
  }
  REQUIRE(la.imus.size() == 1);
  const Eigen::Vector3d imu_true = imu.c_from_b->transpose() * (a_true - imu.camera_to_imu_in_c_m);  // eq 6.2.4
  CHECK((la.imus[0].imu_to_antenna_in_b_m - imu_true).norm() < 4 * la.formal_sigma_m.norm());
}

TEST_CASE("lever-arm in flight: cases I-III of Tab. 7.6 and the correlations of Tab. 7.7") {
  auto s = small_cr1(5);
  s.block.cameras[0].free[0] = s.block.cameras[0].free[1] = s.block.cameras[0].free[2] = true;  // c, x0, y0
  m::LeverArmInFlightOptions opt;
  opt.known_lever_arm_m = s.truth.system.lever_arm_in_c;
  opt.known_sigma_m = 0.01;
  auto r = m::lever_arm_in_flight_cases(s.block, orient, opt);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE(m::format_lever_arm_table(*r));
  REQUIRE(r->rows.size() == 3);
  const auto& I = r->rows[0];
  const auto& II = r->rows[1];
  const auto& III = r->rows[2];
  CHECK(I.id == "I");
  CHECK(III.id == "III");
  CHECK(I.io.size() == 3);
  const Eigen::Vector3d a_true = s.truth.system.lever_arm_in_c;
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(I.lever_arm_m[k] - a_true[k]) < 4 * I.sigma_m[k]);
    CHECK(I.sigma_m[k] <= 1.2 * opt.known_sigma_m);  // the prior dominates (the data are weak)
    CHECK(II.sigma_m[k] > I.sigma_m[k]);
    CHECK(std::abs(II.lever_arm_m[k] - a_true[k]) < 4 * II.sigma_m[k]);
  }
  CHECK_FALSE(III.lever_arm_estimated);
  CHECK(III.lever_arm_m.norm() == 0.0);
  // without the lever-arm the principal point absorbs a_x (Tab. 7.6: x0 changes markedly between I
  // and III): a constant offset a_x along the camera x axis at height H moves x0 by c a_x / H
  const double h = 60.0;  // cr1 flying height above the mean terrain
  const double dx0_expected = s.truth.cameras[0].io[0] * a_true.x() / h;
  REQUIRE(I.io.size() == 3);
  REQUIRE(III.io.size() == 3);
  CHECK(III.io[1].value - I.io[1].value == doctest::Approx(dx0_expected).epsilon(0.25));
  // ... but a_z (15 cm) is not absorbed completely: the check-point heights get worse (Tab. 7.6, Z)
  CHECK(III.checkpoints.rms_m.z() > 1.5 * I.checkpoints.rms_m.z());
  // Tab. 7.7: the lever-arm correlates with the principal point (x0 - a_x 68 %, y0 - a_y 84 % there)
  double x0_ax = 0, y0_ay = 0;
  for (const auto& c : r->correlations) {
    if ((c.a == "x0_mm" && c.b == "lever_arm_x_m") || (c.b == "x0_mm" && c.a == "lever_arm_x_m")) x0_ax = std::abs(c.rho);
    if ((c.a == "y0_mm" && c.b == "lever_arm_y_m") || (c.b == "y0_mm" && c.a == "lever_arm_y_m")) y0_ay = std::abs(c.rho);
  }
  CHECK(x0_ax > 0.5);
  CHECK(y0_ay > 0.4);
  // ... and with the projection centre of one image (Tab. 7.7 first rows, X0 35 %, Y0 36 %, Z0 79 %
  // there): the block's middle image by default
  const std::string id = s.block.images[s.block.images.size() / 2].id;
  double x0 = 0, y0 = 0, z0 = 0;
  for (const auto& c : r->correlations) {
    if (c.a == "lever_arm_x_m" && c.b == id + "/X0_m") x0 = std::abs(c.rho);
    if (c.a == "lever_arm_y_m" && c.b == id + "/Y0_m") y0 = std::abs(c.rho);
    if (c.a == "lever_arm_z_m" && c.b == id + "/Z0_m") z0 = std::abs(c.rho);
  }
  CHECK(x0 > 0.3);
  CHECK(y0 > 0.3);
  CHECK(z0 > 0.3);
}
}  // namespace iso_tests_method_lever_arm_calibration_test
