// Target calibration (method/planar_calibration.hpp) on simulated chessboard views with known K,
// OpenCV distortion and poses: closed-form initialisation exact on noise-free data, recovery within
// 3 sigma at 0.3 px noise, sigmas against a small Monte-Carlo, the OpenCV options, a 3D target, and
// the degenerate inputs. The one LM instantiation of this TU: Backend below.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "iso/camera/distortion/open_cv.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/planar_calibration.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/linear.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_planar_calibration_test {

namespace m = iso::method;

namespace {

using Backend = iso::solve::LevenbergMarquardt<iso::solve::linear::DenseLdlt>;
Backend backend() {
  Backend b;
  b.options.max_iterations = 100;
  b.options.function_tolerance = 1e-12;
  b.options.parameter_tolerance = 1e-12;
  return b;
}

struct Truth {
  std::array<double, 4> k{820.0, 810.0, 322.0, 236.0};
  std::array<double, 12> d{-0.25, 0.08, 1.2e-3, -8e-4, 0.0, 0, 0, 0, 0, 0, 0, 0};
  std::vector<Eigen::Matrix3d> r;
  std::vector<Eigen::Vector3d> t;
};

Eigen::Matrix3d rot(double ax_deg, double ay_deg, double az_deg) {
  const double d = 3.14159265358979323846 / 180.0;
  return (Eigen::AngleAxisd(ax_deg * d, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(ay_deg * d, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(az_deg * d, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

/// 9 x 6 inner corners, 30 mm squares (Z = 0), views tilted by the given angles at ~0.5 m.
void add_views(Truth& tr, const std::vector<std::array<double, 4>>& views) {
  const Eigen::Vector3d centre(0.12, 0.075, 0.0);
  for (const auto& v : views) {
    const Eigen::Matrix3d r = rot(v[0], v[1], v[2]);
    tr.r.push_back(r);
    tr.t.push_back(Eigen::Vector3d(0.01, -0.01, v[3]) - r * centre);
  }
}
Truth standard_truth() {
  Truth tr;
  add_views(tr, {{25, 0, 0, 0.50}, {-25, 5, 10, 0.55}, {0, 30, -5, 0.50}, {5, -30, 5, 0.52}, {20, 20, 30, 0.60},
                 {-20, -20, -20, 0.58}, {15, -15, 80, 0.55}, {-10, 25, -60, 0.50}, {30, 10, 0, 0.65},
                 {-5, -10, 45, 0.45}});
  return tr;
}

/// The 9 x 6 corners (30 mm; `planar` false: a 3D target with steps up to 4 cm) in every view of
/// `tr`, imaged by `pixel(x_cam, uv) -> bool` (false: not imaged), inside 640 x 480, with noise.
template <class Pixel>
std::vector<m::TargetObservation> observe_board(const Truth& tr, double noise_px, unsigned seed, bool planar,
                                                Pixel&& pixel) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<m::TargetObservation> obs;
  for (std::size_t j = 0; j < tr.r.size(); ++j)
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 6; ++b) {
        const double z = planar ? 0.0 : 0.04 * ((a * 7 + b * 3) % 5) / 4.0;
        const Eigen::Vector3d x(0.03 * a, 0.03 * b, z);
        Eigen::Vector2d uv;
        if (!pixel(Eigen::Vector3d(tr.r[j] * x + tr.t[j]), uv)) continue;
        if (uv.x() < 0 || uv.x() > 639 || uv.y() < 0 || uv.y() > 479) continue;
        m::TargetObservation o;
        o.image = "view" + std::to_string(j);
        o.point = std::to_string(a) + "_" + std::to_string(b);
        o.x_in_target = x;
        o.uv_px = uv + noise_px * Eigen::Vector2d(g(rng), g(rng));
        obs.push_back(o);
      }
  return obs;
}

/// Through the perspective OpenCV camera of `tr`.
std::vector<m::TargetObservation> observe(const Truth& tr, double noise_px, unsigned seed, bool planar = true) {
  return observe_board(tr, noise_px, seed, planar, [&](const Eigen::Vector3d& xc, Eigen::Vector2d& uv) {
    const double n[2] = {xc.x() / xc.z(), xc.y() / xc.z()};
    double dd[2] = {0.0, 0.0};
    REQUIRE(iso::camera::distortion::OpenCv::closed_form(n, tr.d.data(), dd).ok());
    uv = Eigen::Vector2d(tr.k[0] * dd[0] + tr.k[2], tr.k[1] * dd[1] + tr.k[3]);
    return true;
  });
}

Eigen::Matrix3d rot_of(const Eigen::Vector3d& w) {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r;
  iso::lie::so3_exp(w.data(), r.data());
  return r;
}

double truth_of(const Truth& tr, const std::string& name) {
  const char* names[12] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  for (int i = 0; i < 12; ++i)
    if (name == names[i]) return i < 4 ? tr.k[static_cast<std::size_t>(i)] : tr.d[static_cast<std::size_t>(i - 4)];
  return NAN;
}

bool contains(const std::string& s, const char* what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("planar calibration: homography initialisation is exact on noise-free undistorted views") {
  Truth tr = standard_truth();
  tr.d.fill(0.0);
  const auto obs = observe(tr, 0.0, 1);
  auto init = m::initialise_planar_calibration(obs);
  REQUIRE(init.ok());
  CHECK(init->planar_target);
  for (int i = 0; i < 4; ++i) CHECK(init->focal_centre[static_cast<std::size_t>(i)] == doctest::Approx(tr.k[static_cast<std::size_t>(i)]).epsilon(1e-7));
  REQUIRE(init->views.size() == tr.r.size());
  for (std::size_t j = 0; j < tr.r.size(); ++j) {
    CHECK((rot_of(init->views[j].w_cam_from_target) - tr.r[j]).norm() < 1e-7);
    CHECK((init->views[j].t_cam_from_target - tr.t[j]).norm() < 1e-7);
  }
}

TEST_CASE("planar calibration: recovers K and distortion within 3 sigma at 0.3 px noise") {
  const Truth tr = standard_truth();
  const auto obs = observe(tr, 0.3, 7);
  m::PlanarCalibrationOptions o;
  auto r = m::calibrate_planar(obs, o, backend());
  REQUIRE(r.ok());
  REQUIRE(r->parameters.size() == 9);
  for (const auto& p : r->parameters) {
    INFO(p.name, " = ", p.value, " +- ", p.sigma, " truth ", truth_of(tr, p.name));
    REQUIRE(p.free);
    CHECK(p.sigma > 0);
    CHECK(std::abs(p.value - truth_of(tr, p.name)) < 3.0 * p.sigma);
  }
  // a-posteriori sigma0 ~ the simulated 0.3 px; rms over points = sqrt(2) x that (two components)
  CHECK(r->sigma0 == doctest::Approx(0.3).epsilon(0.1));
  CHECK(r->rms_px == doctest::Approx(0.3 * std::sqrt(2.0)).epsilon(0.12));
  REQUIRE(r->views.size() == 10);
  for (const auto& v : r->views) CHECK(v.rms_px < 0.7);
  // OpenCV's rms: sqrt(Σ N_j rms_j² / N)
  double s = 0;
  for (const auto& v : r->views) s += v.num_points * v.rms_px * v.rms_px;
  CHECK(std::sqrt(s / r->num_points) == doctest::Approx(r->rms_px).epsilon(1e-12));
  // k1-k2-k3 are strongly correlated: the report names them
  bool k2k3 = false;
  for (const auto& c : r->correlations) k2k3 = k2k3 || (c.a == "k2" && c.b == "k3");
  CHECK(k2k3);
  for (std::size_t j = 0; j < tr.r.size(); ++j) CHECK((r->views[j].t_cam_from_target - tr.t[j]).norm() < 2e-3);
}

TEST_CASE("planar calibration: sigmas agree with a small Monte-Carlo") {
  const Truth tr = standard_truth();
  m::PlanarCalibrationOptions o;
  o.fix_k3 = true;
  o.zero_tangential = true;
  Truth tr2 = tr;
  tr2.d[2] = tr2.d[3] = 0.0;
  const int runs = 16;
  std::array<double, 5> sum{}, sum2{}, sig{};
  for (int k = 0; k < runs; ++k) {
    auto r = m::calibrate_planar(observe(tr2, 0.3, 100u + static_cast<unsigned>(k)), o, backend());
    REQUIRE(r.ok());
    const int ids[5] = {0, 1, 2, 3, 4};  // fx fy cx cy k1
    for (int i = 0; i < 5; ++i) {
      const auto& p = r->parameters[static_cast<std::size_t>(ids[i])];
      const double e = p.value - truth_of(tr2, p.name);
      sum[static_cast<std::size_t>(i)] += e;
      sum2[static_cast<std::size_t>(i)] += e * e;
      sig[static_cast<std::size_t>(i)] += p.sigma / runs;
    }
  }
  for (int i = 0; i < 5; ++i) {
    const double rmse = std::sqrt(sum2[static_cast<std::size_t>(i)] / runs);
    INFO("parameter ", i, ": Monte-Carlo RMS error ", rmse, ", mean sigma ", sig[static_cast<std::size_t>(i)]);
    CHECK(rmse > 0.55 * sig[static_cast<std::size_t>(i)]);  // chi-square(16) bounds, ~99 %
    CHECK(rmse < 1.5 * sig[static_cast<std::size_t>(i)]);
  }
}

TEST_CASE("planar calibration: OpenCV options fix what they name") {
  Truth tr = standard_truth();
  tr.k[1] = tr.k[0];
  tr.d[2] = tr.d[3] = 0.0;
  const auto obs = observe(tr, 0.3, 11);
  m::PlanarCalibrationOptions o;
  o.fix_aspect_ratio = true;
  o.zero_tangential = true;
  o.fix_principal_point = true;
  o.initial_intrinsics = std::array<double, 4>{800.0, 800.0, 322.0, 236.0};
  auto r = m::calibrate_planar(obs, o, backend());
  REQUIRE(r.ok());
  CHECK(r->focal_centre[1] == doctest::Approx(r->focal_centre[0]).epsilon(1e-14));
  CHECK(r->focal_centre[2] == 322.0);
  CHECK(r->focal_centre[3] == 236.0);
  CHECK(r->distortion[2] == 0.0);
  CHECK(r->distortion[3] == 0.0);
  CHECK_FALSE(r->parameters[2].free);
  CHECK_FALSE(r->parameters[6].free);
  CHECK(r->parameters[1].sigma == doctest::Approx(r->parameters[0].sigma));
  CHECK(std::abs(r->focal_centre[0] - tr.k[0]) < 3 * r->parameters[0].sigma);

  m::PlanarCalibrationOptions rat;
  rat.rational_model = true;
  rat.fix_k3 = true;
  // k1 k2 / k4 k5 k6 of a moderate lens are nearly inseparable: either estimated with sigmas or a
  // rank defect naming the cause, never a silent result
  auto rr = m::calibrate_planar(obs, rat, backend());
  if (rr.ok()) {
    CHECK(rr->parameters.size() == 12);
    CHECK(rr->parameters[9].free);        // k4
    CHECK_FALSE(rr->parameters[8].free);  // k3
    CHECK(rr->rms_px < 0.5);
  } else {
    MESSAGE(rr.status().to_string());
    CHECK(rr.status().code() == iso::core::StatusCode::kRankDeficient);
    CHECK(contains(rr.status().message(), "not separable"));
  }
}

TEST_CASE("planar calibration: a non-planar target is initialised by the 3D DLT") {
  const Truth tr = standard_truth();
  const auto obs = observe(tr, 0.3, 5, false);
  auto r = m::calibrate_planar(obs, {}, backend());
  REQUIRE(r.ok());
  CHECK_FALSE(r->initial.planar_target);
  CHECK(std::abs(r->initial.focal_centre[0] - tr.k[0]) < 0.1 * tr.k[0]);
  for (const auto& p : r->parameters) {
    INFO(p.name, " = ", p.value, " +- ", p.sigma);
    CHECK(std::abs(p.value - truth_of(tr, p.name)) < 3.0 * p.sigma);
  }
}

TEST_CASE("planar calibration: degenerate inputs give errors naming the cause") {
  const Truth tr = standard_truth();
  const auto obs = observe(tr, 0.3, 3);
  SUBCASE("no observations") {
    auto r = m::calibrate_planar({}, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "no observations"));
  }
  SUBCASE("two views for the full model") {
    std::vector<m::TargetObservation> two;
    for (const auto& x : obs)
      if (x.image == "view0" || x.image == "view1") two.push_back(x);
    auto r = m::calibrate_planar(two, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "2 view(s), at least 3"));
  }
  SUBCASE("all views parallel to the board") {
    Truth fp;
    add_views(fp, {{0, 0, 0, 0.5}, {0, 0, 30, 0.6}, {0, 0, -20, 0.55}, {0, 0, 90, 0.7}});
    fp.d.fill(0.0);
    for (double noise : {0.0, 0.3}) {
      auto r = m::calibrate_planar(observe(fp, noise, 9), {}, backend());
      REQUIRE_FALSE(r.ok());
      CHECK(contains(r.status().message(), "parallel to the target plane"));
    }
  }
  SUBCASE("too few points in a view") {
    auto few = obs;
    int kept = 0;
    few.erase(std::remove_if(few.begin(), few.end(), [&](const m::TargetObservation& x) {
                return x.image == "view3" && ++kept > 3;
              }),
              few.end());
    auto r = m::calibrate_planar(few, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "image 'view3' has 3 points, at least 4"));
  }
  SUBCASE("collinear points in a view") {
    auto col = obs;
    col.erase(std::remove_if(col.begin(), col.end(), [&](const m::TargetObservation& x) {
                return x.image == "view2" && x.x_in_target.y() > 0.001;
              }),
              col.end());
    auto r = m::calibrate_planar(col, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "image 'view2' are collinear"));
  }
  SUBCASE("duplicate point") {
    auto dup = obs;
    dup.push_back(obs.front());
    auto r = m::calibrate_planar(dup, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "observed twice"));
  }
  SUBCASE("non-finite pixel") {
    auto bad = obs;
    bad[5].uv_px.x() = NAN;
    auto r = m::calibrate_planar(bad, {}, backend());
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "non-finite"));
  }
}

namespace {
/// OpenCV's fisheye projection written out (cv::fisheye docs), independent of the library's stages.
bool fisheye_pixel(const std::array<double, 4>& k, const std::array<double, 4>& d, const Eigen::Vector3d& xc,
                   Eigen::Vector2d& uv) {
  const double rho = std::hypot(xc.x(), xc.y());
  const double theta = std::atan2(rho, xc.z());
  const double t2 = theta * theta;
  const double theta_d = theta * (1 + d[0] * t2 + d[1] * t2 * t2 + d[2] * t2 * t2 * t2 + d[3] * t2 * t2 * t2 * t2);
  const double s = rho > 0 ? theta_d / rho : 1.0 / xc.z();
  uv = Eigen::Vector2d(k[0] * s * xc.x() + k[2], k[1] * s * xc.y() + k[3]);
  return xc.z() > 0;
}

/// 9 x 6 board (30 mm) close to a 640 x 480 fisheye camera: rays up to ~60 deg off axis.
std::vector<m::TargetObservation> observe_fisheye(const std::array<double, 4>& k, const std::array<double, 4>& d,
                                                  double noise_px, unsigned seed) {
  Truth tr;
  add_views(tr, {{25, 0, 0, 0.16}, {-25, 5, 10, 0.17}, {0, 30, -5, 0.15}, {5, -30, 5, 0.16}, {20, 20, 30, 0.20},
                 {-20, -20, -20, 0.18}, {15, -15, 80, 0.17}, {-10, 25, -60, 0.15}, {30, 10, 0, 0.22},
                 {-5, -10, 45, 0.14}, {0, 0, 0, 0.13}, {35, -20, 15, 0.19}});
  return observe_board(tr, noise_px, seed, true, [&](const Eigen::Vector3d& xc, Eigen::Vector2d& uv) {
    return fisheye_pixel(k, d, xc, uv);
  });
}
}  // namespace

TEST_CASE("planar calibration: fisheye model (cv::fisheye) recovers K and k1..k4 from a pinhole start") {
  const std::array<double, 4> k{300.0, 298.0, 321.0, 242.0};
  const std::array<double, 4> d{0.06, -0.03, 0.012, -0.004};
  m::PlanarCalibrationOptions o;
  o.lens = m::TargetLensModel::kFisheye;
  const char* names[8] = {"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"};
  auto truth = [&](int i) { return i < 4 ? k[static_cast<std::size_t>(i)] : d[static_cast<std::size_t>(i - 4)]; };
  {
    const auto obs = observe_fisheye(k, d, 0.0, 1);
    double max_theta = 0;  // the data reach far off axis, where fisheye and pinhole differ
    for (const auto& x : obs)
      max_theta = std::max(max_theta, std::hypot((x.uv_px.x() - k[2]) / k[0], (x.uv_px.y() - k[3]) / k[1]));
    CHECK(max_theta > 0.9);
    auto r = m::calibrate_planar(obs, o, backend());
    REQUIRE(r.ok());
    CHECK(r->lens == m::TargetLensModel::kFisheye);
    REQUIRE(r->parameters.size() == 8);
    for (int i = 0; i < 8; ++i) {
      INFO(names[i], " = ", r->parameters[static_cast<std::size_t>(i)].value, " truth ", truth(i));
      CHECK(r->parameters[static_cast<std::size_t>(i)].name == names[i]);
      CHECK(std::abs(r->parameters[static_cast<std::size_t>(i)].value - truth(i)) < 1e-6 * std::max(1.0, std::abs(truth(i))));
    }
    CHECK(r->rms_px < 1e-6);
    // the equidistant-to-perspective passes bring the pinhole closed form closer to the truth
    CHECK(std::abs(r->initial.focal_centre[0] - k[0]) < 0.05 * k[0]);
    m::PlanarCalibrationOptions one = o;
    one.fisheye_init_passes = 1;
    auto pinhole_start = m::initialise_planar_calibration(obs, one);
    REQUIRE(pinhole_start.ok());
    MESSAGE("fx start: pinhole " << pinhole_start->focal_centre[0] << ", after the passes " << r->initial.focal_centre[0]
                                 << ", truth " << k[0]);
    CHECK(std::abs(pinhole_start->focal_centre[0] - k[0]) > 2 * std::abs(r->initial.focal_centre[0] - k[0]));
    // the perspective OpenCV model (k1 k2 p1 p2 k3) cannot represent these rays exactly: measured
    // 0.075 px of systematic residual here, against < 1e-6 px with the fisheye model
    auto pin = m::calibrate_planar(obs, {}, backend());
    if (pin.ok()) CHECK(pin->rms_px > 0.01);
  }
  const auto obs = observe_fisheye(k, d, 0.2, 9);
  auto r = m::calibrate_planar(obs, o, backend());
  REQUIRE(r.ok());
  CHECK(r->sigma0 == doctest::Approx(0.2).epsilon(0.15));
  for (int i = 0; i < 8; ++i) {
    const auto& p = r->parameters[static_cast<std::size_t>(i)];
    INFO(p.name, " = ", p.value, " +- ", p.sigma, " truth ", truth(i));
    CHECK(p.free);
    CHECK(std::abs(p.value - truth(i)) < 3.0 * p.sigma);
  }
  // fix_k4: k4 = 0, not a parameter; the others still estimated
  o.fix_k4 = true;
  auto f4 = m::calibrate_planar(obs, o, backend());
  REQUIRE(f4.ok());
  CHECK(f4->distortion[3] == 0.0);
  CHECK_FALSE(f4->parameters[7].free);
  CHECK(f4->parameters[6].free);
  // options that do not exist for the fisheye model are errors naming them
  m::PlanarCalibrationOptions bad;
  bad.lens = m::TargetLensModel::kFisheye;
  bad.rational_model = true;
  auto e1 = m::calibrate_planar(obs, bad, backend());
  REQUIRE_FALSE(e1.ok());
  CHECK(contains(e1.status().message(), "rational_model does not apply to the fisheye model"));
  bad.rational_model = false;
  bad.zero_tangential = true;
  auto e2 = m::calibrate_planar(obs, bad, backend());
  REQUIRE_FALSE(e2.ok());
  CHECK(contains(e2.status().message(), "zero_tangential does not apply to the fisheye model"));
}
}  // namespace iso_tests_method_planar_calibration_test
