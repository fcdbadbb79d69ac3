// Redundant IMUs in one adjustment (thesis §7.4.3, Tab. 7.14: every IMU set its own boresight) and
// the EO rows of the named-parameter covariance (Tab. 7.7: lever-arm vs X0, Y0, Z0 of an image),
// the latter against a dense covariance (J^T J)^-1 computed here independently of orient and of
// solve::covariance (own pinhole + GNSS model, central differences). orient comes from
// tests/support (one instantiation).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/boresight_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_imu_sets_eo_correlation_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
Eigen::Matrix3d rot(const Eigen::Vector3d& w) { return iso::lie::rotation_from_angle_axis<double>(w); }

const m::ParameterEstimate* param(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

// The reduced cr1 block plus a second IMU (set 1, attitude only) mounted with its own misalignment.
struct TwoImus {
  sim::SimulatedBlock s;
  Eigen::Vector3d delta1;
};
TwoImus two_imu_block(unsigned seed) {
  auto o = *sim::preset("cr1");
  o.seed = seed;
  o.area_length_m = 120;
  o.area_width_m = 90;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  s->block.system.lever_arm_in_c = s->truth.system.lever_arm_in_c;
  TwoImus t{*s, Eigen::Vector3d(0.004, -0.006, 0.010)};
  const Eigen::Matrix3d c_from_b1 = rot(t.delta1) * t.s.truth.system.nominal_c_from_b;
  std::mt19937_64 rng(seed + 100);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n = t.s.block.aerial.size();
  for (std::size_t k = 0; k < n; ++k) {
    m::AerialObservation a = t.s.truth.aerial[k];
    const auto& im = t.s.truth.images[static_cast<std::size_t>(a.image)];
    a.set = 1;
    a.has_position = a.has_velocity = a.has_angular_rate = false;
    a.m_from_b = rot(im.w_m_from_c) * c_from_b1 * rot(a.sigma_attitude_rad.cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng))));
    t.s.block.aerial.push_back(a);
  }
  return t;
}
}  // namespace

TEST_CASE("orientation: two IMU sets get one boresight each in one adjustment, a shared boresight is biased") {
  auto t = two_imu_block(6);
  const Eigen::Vector3d delta0 = t.s.truth.system.boresight_delta;
  REQUIRE((delta0 - t.delta1).norm() > 0.01);  // the two mountings differ by ~0.6 deg
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  auto joint = iso::test::orient_lm(t.s.block, cfg);
  REQUIRE_MESSAGE(joint.ok(), joint.status().to_string());
  cfg.shared_boresight = true;
  auto shared = iso::test::orient_lm(t.s.block, cfg);
  REQUIRE_MESSAGE(shared.ok(), shared.status().to_string());

  // names: one boresight per set, prefixed; one lever-arm (common to the sets, not per set)
  CHECK(param(*joint, "boresight_dx_rad") == nullptr);
  CHECK(param(*joint, "imu1/lever_arm_x_m") == nullptr);
  REQUIRE(param(*joint, "lever_arm_x_m") != nullptr);
  CHECK(param(*shared, "boresight_dx_rad") != nullptr);
  CHECK(param(*shared, "imu1/boresight_dx_rad") == nullptr);
  const Eigen::Vector3d est0 = joint->adjusted.system.boresight_delta_of(0);
  const Eigen::Vector3d est1 = joint->adjusted.system.boresight_delta_of(1);
  CHECK(joint->adjusted.system.boresight_delta_per_set.size() == 1);
  CHECK((est0 - joint->adjusted.system.boresight_delta).norm() == 0.0);
  const char* axes[3] = {"dx", "dy", "dz"};
  Eigen::Vector3d sig0, sig1;
  for (int k = 0; k < 3; ++k) {
    const auto* p0 = param(*joint, std::string("imu0/boresight_") + axes[k] + "_rad");
    const auto* p1 = param(*joint, std::string("imu1/boresight_") + axes[k] + "_rad");
    REQUIRE(p0 != nullptr);
    REQUIRE(p1 != nullptr);
    CHECK(p0->free);
    CHECK(p1->free);
    CHECK(p0->value == est0[k]);
    CHECK(p1->value == est1[k]);
    sig0[k] = p0->sigma;
    sig1[k] = p1->sigma;
  }
  MESSAGE("joint: set 0 error [urad] " << 1e6 * (est0 - delta0).transpose() << " sigma " << 1e6 * sig0.transpose()
                                       << "; set 1 error " << 1e6 * (est1 - t.delta1).transpose() << " sigma "
                                       << 1e6 * sig1.transpose() << "; sigma0 " << joint->sigma0);
  const Eigen::Vector3d est_s = shared->adjusted.system.boresight_delta;
  MESSAGE("shared: estimate - set 0 truth [urad] " << 1e6 * (est_s - delta0).transpose() << ", sigma0 " << shared->sigma0);
  for (int k = 0; k < 3; ++k) {
    CHECK(sig0[k] > 0);
    CHECK(sig1[k] > 0);
    CHECK(std::abs(est0[k] - delta0[k]) < 3 * sig0[k]);
    CHECK(std::abs(est1[k] - t.delta1[k]) < 3 * sig1[k]);
    // stated tolerance: 0.2 mrad (0.011 deg) per axis, ~2.5e-4 rad IMU noise over ~30 images
    CHECK(std::abs(est0[k] - delta0[k]) < 2e-4);
    CHECK(std::abs(est1[k] - t.delta1[k]) < 2e-4);
  }
  // one boresight for both: a compromise between the two mountings (biased for both by far more
  // than their sigmas) and an inconsistent model (sigma0 well above the joint one, which is ~1)
  CHECK((est_s - delta0).norm() > 0.2 * (t.delta1 - delta0).norm());
  CHECK((est_s - t.delta1).norm() > 0.2 * (t.delta1 - delta0).norm());
  CHECK((est_s - delta0).norm() > 20 * sig0.norm());
  CHECK(joint->sigma0 < 1.3);
  CHECK(shared->sigma0 > 2 * joint->sigma0);
  // the joint result starts from each set's own value and writes each back
  m::ImageBlock again = joint->adjusted;
  auto cfg2 = m::OrientationConfig::iso_full_aerial_control();
  cfg2.free_boresight = false;
  auto fixed = iso::test::orient_lm(again, cfg2);
  REQUIRE_MESSAGE(fixed.ok(), fixed.status().to_string());
  CHECK((fixed->adjusted.system.boresight_delta_of(1) - est1).norm() == 0.0);
  CHECK(fixed->sigma0 == doctest::Approx(joint->sigma0).epsilon(0.05));
}

TEST_CASE("boresight self-calibration (eq 4.5.2): two IMUs in one joint adjustment, each within 3 sigma") {
  auto t = two_imu_block(8);
  auto orient = [](const m::ImageBlock& b, const m::OrientationConfig& c) { return iso::test::orient_lm(b, c); };
  auto r = m::boresight_self_calibration(t.s.block, orient);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  MESSAGE(m::format_boresight(*r));
  REQUIRE(r->adjustments.size() == 1);
  REQUIRE(r->sets.size() == 2);
  const auto* e0 = r->find(0);
  const auto* e1 = r->find(1);
  REQUIRE(e0 != nullptr);
  REQUIRE(e1 != nullptr);
  for (int k = 0; k < 3; ++k) {
    CHECK(e0->sigma_rad[k] > 0);
    CHECK(e1->sigma_rad[k] > 0);
    CHECK(std::abs(e0->delta_rad[k] - t.s.truth.system.boresight_delta[k]) < 3 * e0->sigma_rad[k]);
    CHECK(std::abs(e1->delta_rad[k] - t.delta1[k]) < 3 * e1->sigma_rad[k]);
    CHECK(e1->residual_rms_rad[k] < 3 * 2.5e-4);  // ~ the IMU noise once its own boresight is removed
  }
}

namespace {
// A small block flown at constant attitude (2 parallel strips, same heading, tilts < 1 deg), noise
// free, 4 corner GCPs (3 cm), GNSS positions (2 cm) through a lever-arm A^c: the weak case of
// Tab. 7.6/7.7, where A^c and the block translation are separated by the GCPs only.
struct Small {
  m::ImageBlock block;
  Eigen::Vector3d lever;
};
Small constant_attitude_block() {
  Small s;
  s.lever = Eigen::Vector3d(0.10, -0.05, 0.20);
  m::ImageBlock& b = s.block;
  m::CameraIo cam;
  cam.id = "cam";
  cam.io = {15.0, 0.01, -0.02, 0, 0, 0, 0, 0};
  cam.free[0] = true;  // c (Tab. 7.7: Z0 - c, c - a_z)
  cam.width_mm = 23.5;
  cam.height_mm = 15.6;
  b.cameras.push_back(cam);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const double h = 60.0;
  for (int strip = 0; strip < 2; ++strip)
    for (int k = 0; k < 5; ++k) {
      m::Image im;
      im.id = "s" + std::to_string(strip) + "_" + std::to_string(k);
      im.strip = strip;
      im.time_s = 100.0 * strip + 2.0 * k;
      im.x0_in_m = Eigen::Vector3d(15.0 * k, 30.0 * strip, h + 0.3 * g(rng));
      im.w_m_from_c = 0.01 * Eigen::Vector3d(g(rng), g(rng), g(rng));  // nadir, heading ~ 0
      im.has_eo = true;
      b.images.push_back(im);
    }
  for (int ix = 0; ix < 9; ++ix)
    for (int iy = 0; iy < 7; ++iy) {
      m::ObjectPoint p;
      const double x = -20.0 + 12.5 * ix, y = -25.0 + 13.3 * iy;
      p.id = "p" + std::to_string(ix) + "_" + std::to_string(iy);
      p.reference_in_m = Eigen::Vector3d(x, y, 3.0 * std::sin(x / 20.0) * std::cos(y / 15.0) + 2.0 * g(rng));
      const bool corner = (ix == 0 || ix == 8) && (iy == 0 || iy == 6);
      p.role = corner ? m::PointRole::kControl : m::PointRole::kTie;
      p.sigma_m = Eigen::Vector3d::Constant(0.03);
      b.points.push_back(p);
    }
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    const Eigen::Matrix3d r = rot(b.images[i].w_m_from_c);
    for (std::size_t p = 0; p < b.points.size(); ++p) {
      const Eigen::Vector3d n = r.transpose() * (b.points[p].reference_in_m - b.images[i].x0_in_m);
      const Eigen::Vector2d xy(cam.io[1] - cam.io[0] * n.x() / n.z(), cam.io[2] - cam.io[0] * n.y() / n.z());
      if (std::abs(xy.x()) > 0.5 * cam.width_mm || std::abs(xy.y()) > 0.5 * cam.height_mm) continue;
      b.measurements.push_back({static_cast<int>(i), static_cast<int>(p), xy, 0.003});
    }
    m::AerialObservation a;
    a.image = static_cast<int>(i);
    a.has_position = true;
    a.position_in_m = b.images[i].x0_in_m + r * s.lever;
    a.sigma_position_m = Eigen::Vector3d::Constant(0.02);
    b.aerial.push_back(a);
  }
  return s;
}

// Whitened residuals of the same model, written out here: image points (pinhole, no distortion),
// GCPs, GNSS with lever-arm. theta = [c | A (3) | per image X0 (3), d (3) | per point X (3)], the
// attitude as the right perturbation R = R(w) exp([d]x) about the adjusted w.
Eigen::VectorXd whitened(const m::ImageBlock& b, const Eigen::VectorXd& theta) {
  const std::size_t ni = b.images.size();
  auto x0 = [&](std::size_t i) { return Eigen::Vector3d(theta.segment<3>(static_cast<Eigen::Index>(4 + 6 * i))); };
  auto R = [&](std::size_t i) {
    return Eigen::Matrix3d(rot(b.images[i].w_m_from_c) * rot(theta.segment<3>(static_cast<Eigen::Index>(7 + 6 * i))));
  };
  auto X = [&](std::size_t p) { return Eigen::Vector3d(theta.segment<3>(static_cast<Eigen::Index>(4 + 6 * ni + 3 * p))); };
  const double c = theta[0];
  const Eigen::Vector3d lever = theta.segment<3>(1);
  std::vector<double> v;
  const auto& io = b.cameras[0].io;
  for (const auto& mm : b.measurements) {
    const auto i = static_cast<std::size_t>(mm.image);
    const Eigen::Vector3d n = R(i).transpose() * (X(static_cast<std::size_t>(mm.point)) - x0(i));
    v.push_back((io[1] - c * n.x() / n.z() - mm.xy.x()) / mm.sigma);
    v.push_back((io[2] - c * n.y() / n.z() - mm.xy.y()) / mm.sigma);
  }
  for (std::size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].role == m::PointRole::kControl)
      for (int k = 0; k < 3; ++k) v.push_back((X(p)[k] - b.points[p].reference_in_m[k]) / b.points[p].sigma_m[k]);
  for (const auto& a : b.aerial) {
    const auto i = static_cast<std::size_t>(a.image);
    const Eigen::Vector3d d = x0(i) + R(i) * lever - a.position_in_m;
    for (int k = 0; k < 3; ++k) v.push_back(d[k] / a.sigma_position_m[k]);
  }
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

TEST_CASE("orientation: EO of correlated_images in the named covariance equals a dense (J^T J)^-1 (Tab. 7.7)") {
  Small s = constant_attitude_block();
  auto cfg = m::OrientationConfig::iso_absolute_position();
  cfg.free_lever_arm = true;
  cfg.sigmas_from_a_priori = true;  // noise-free block: a-priori sigma0 = 1
  cfg.correlation_threshold = 0.0;  // all pairs
  const std::string id = "s0_2";
  cfg.correlated_images = {id};
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const m::ImageBlock& adj = r->adjusted;
  CHECK((adj.system.lever_arm_in_c - s.lever).norm() < 1e-6);  // noise free: the truth

  // the independent dense covariance at the adjusted values
  const std::size_t ni = adj.images.size(), np = adj.points.size();
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(4 + 6 * ni + 3 * np));
  theta[0] = adj.cameras[0].io[0];
  theta.segment<3>(1) = adj.system.lever_arm_in_c;
  for (std::size_t i = 0; i < ni; ++i) theta.segment<3>(static_cast<Eigen::Index>(4 + 6 * i)) = adj.images[i].x0_in_m;
  for (std::size_t p = 0; p < np; ++p)
    theta.segment<3>(static_cast<Eigen::Index>(4 + 6 * ni + 3 * p)) = adj.points[p].has_estimate ? adj.points[p].x_in_m
                                                                                                : adj.points[p].reference_in_m;
  const Eigen::VectorXd f0 = whitened(adj, theta);
  Eigen::MatrixXd J(f0.size(), theta.size());
  for (Eigen::Index q = 0; q < theta.size(); ++q) {
    const double hq = 1e-5;
    Eigen::VectorXd tp = theta, tm = theta;
    tp[q] += hq;
    tm[q] -= hq;
    J.col(q) = (whitened(adj, tp) - whitened(adj, tm)) / (2 * hq);
  }
  const Eigen::MatrixXd N = J.transpose() * J;
  Eigen::MatrixXd Q = N.ldlt().solve(Eigen::MatrixXd::Identity(N.rows(), N.cols()));
  std::size_t im = 0;
  while (adj.images[im].id != id) ++im;
  const Eigen::Index e = static_cast<Eigen::Index>(4 + 6 * im);
  // the named attitude is reported as omega-phi-kappa (eq 4.2.2): carry the tangent rows of Q over
  // with central differences of to_opk(R exp([d]x)) (independent of the library's closed form)
  auto opk_at = [&](const Eigen::Vector3d& d) {
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Rd = rot(adj.images[im].w_m_from_c) * rot(d);
    iso::lie::Opk<double> a{};
    REQUIRE(iso::lie::to_opk(Rd.data(), &a).ok());
    return Eigen::Vector3d(a.omega, a.phi, a.kappa);
  };
  Eigen::Matrix3d Jopk;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d h = 1e-6 * Eigen::Vector3d::Unit(k);
    Jopk.col(k) = (opk_at(h) - opk_at(-h)) / 2e-6;
  }
  CHECK((Jopk - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3);  // w ~ 0.01 rad: J is not I
  Q.middleRows(e + 3, 3) = (Jopk * Q.middleRows(e + 3, 3)).eval();
  Q.middleCols(e + 3, 3) = (Q.middleCols(e + 3, 3) * Jopk.transpose()).eval();
  // parameter name -> row of Q
  const std::vector<std::pair<std::string, Eigen::Index>> rows = {
      {"c_mm", 0},          {"lever_arm_x_m", 1},     {"lever_arm_y_m", 2},     {"lever_arm_z_m", 3},
      {id + "/X0_m", e},    {id + "/Y0_m", e + 1},    {id + "/Z0_m", e + 2},    {id + "/omega_rad", e + 3},
      {id + "/phi_rad", e + 4}, {id + "/kappa_rad", e + 5}};
  for (const auto& row : rows) {
    const std::string& name = row.first;
    const Eigen::Index q = row.second;
    const auto* p = param(*r, name);
    REQUIRE_MESSAGE(p != nullptr, name);
    CHECK(p->free);
    CHECK_MESSAGE(p->sigma == doctest::Approx(std::sqrt(Q(q, q))).epsilon(1e-4), name);
  }
  auto rho_of = [&](const std::string& a, const std::string& b) {
    for (const auto& c : r->correlations)
      if ((c.a == a && c.b == b) || (c.a == b && c.b == a)) return c.rho;
    return std::nan("");
  };
  int compared = 0;
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t b = a + 1; b < rows.size(); ++b) {
      const double dense = Q(rows[a].second, rows[b].second) / std::sqrt(Q(rows[a].second, rows[a].second) * Q(rows[b].second, rows[b].second));
      const double got = rho_of(rows[a].first, rows[b].first);
      CHECK_MESSAGE(std::abs(got - dense) < 1e-4, rows[a].first << " - " << rows[b].first << ": " << got << " vs dense " << dense);
      ++compared;
    }
  CHECK(compared == 45);
  const double rx = rho_of("lever_arm_x_m", id + "/X0_m"), ry = rho_of("lever_arm_y_m", id + "/Y0_m"),
               rz = rho_of("lever_arm_z_m", id + "/Z0_m");
  MESSAGE("constant attitude, 4 GCPs: rho(a_x, X0) " << rx << ", rho(a_y, Y0) " << ry << ", rho(a_z, Z0) " << rz
                                                  << ", rho(c, Z0) " << rho_of("c_mm", id + "/Z0_m"));
  // the weak case: with R_c^m ~ I the GNSS fixes X0 + A, so A and X0 move against each other and
  // only the 3 cm GCPs separate them
  CHECK(rx < -0.8);
  CHECK(ry < -0.8);
  // the same sigmas as EoPrecision (marginal covariance, another computation)
  const m::EoPrecision& ep = r->eo_precision[im];
  const char* xyz[3] = {"X0_m", "Y0_m", "Z0_m"};
  const char* opk[3] = {"omega_rad", "phi_rad", "kappa_rad"};
  const Eigen::Vector3d opk0 = opk_at(Eigen::Vector3d::Zero());
  for (int k = 0; k < 3; ++k) {
    CHECK(param(*r, id + "/" + xyz[k])->sigma == doctest::Approx(ep.sigma_x0_m[k]).epsilon(1e-8));
    CHECK(param(*r, id + "/" + opk[k])->sigma == doctest::Approx(ep.sigma_opk_rad[k]).epsilon(1e-8));
    CHECK(ep.sigma_w_rad[k] == doctest::Approx(std::sqrt(ep.covariance_w_rad2(k, k))).epsilon(1e-12));
    CHECK(param(*r, id + "/" + xyz[k])->value == adj.images[im].x0_in_m[k]);
    CHECK(param(*r, id + "/" + opk[k])->value == doctest::Approx(opk0[k]).epsilon(1e-12));
  }
  // an unknown image id names it
  cfg.correlated_images = {id, "nope"};
  auto bad = iso::test::orient_lm(s.block, cfg);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("correlated_images: no image with id 'nope'") != std::string::npos);
}
}  // namespace iso_tests_method_imu_sets_eo_correlation_test
