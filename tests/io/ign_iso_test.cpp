// IGN aerial block, real data (micmac_ign_aerial_ucem3; UltraCam Eagle M3, f = 123.9 mm, H ~ 6.7 km):
// ISO adjustment of the 20-image subset (ImAerien.xml, strips 15-17) with the GNSS/IMU orientations
// of trajectograhie.opk as absolute aerial control (positions and attitudes, eqs 4.5.1 and 4.5.2) in
// Lambert-93 with the list's heights (taken as ellipsoidal; the GCP is in the same system, see
// iso/io/micmac.hpp), boresight misalignment free, lever-arm 0 (the list holds projection centres).
// The single GCP 724046 is a check point (intersected from its 5 rays after the adjustment).
//
// Stochastic model (IgnBlockOptions defaults): image 0.5 px = 2 um, GNSS 0.10 m per axis, IMU
// 0.005 deg per axis. Mapping frame: Lambert-93 E, N and the list's heights, treated as Cartesian.
// That is NOT a Cartesian frame, and the check point shows it: the image residuals stay small (a
// horizontal scale k with vertical scale 1 looks, for near-vertical images, like a change of depth),
// but heights absorb it. At the GCP (45.216 N, 0.727 E) Lambert-93 has k = 0.999307, so horizontal
// bases are k times the true ones and intersected depths shrink by the same factor: the ground comes
// out (1 - k) H = 6.9e-4 x 6.5 km = +4.5 m too high; the ignored earth curvature adds the rest of
// the +6.3 m height miss. In a local Cartesian frame the same block misses the GCP by 0.12 / -0.15 /
// -0.52 m (tests/io/ign_local_frame_test.cpp). The golden values below are regression values of
// this (deliberately uncorrected) set-up, not an accuracy claim.
//
// Golden summary: tests/io/data/ign_golden.txt ("name value tolerance" per line, '#' comments; how
// the values were obtained and why the tolerances are what they are is written in the file). Every
// quantity printed below is compared with it; a missing name fails.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "iso/io/micmac.hpp"
#include "tests/io/ign_block.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/so3.hpp"
#include "iso/method/orientation.hpp"
#include "tests/support/data.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_ign_iso_test {

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), rms = Eigen::Vector3d::Zero(), max_abs = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const Eigen::Vector3d& v) {
    mean += v;
    rms += v.cwiseProduct(v);
    max_abs = max_abs.cwiseMax(v.cwiseAbs());
    ++n;
  }
  void finish() {
    if (n == 0) return;
    mean /= n;
    rms = (rms / n).cwiseSqrt();
  }
};

// name -> (value, tolerance) of the golden file.
std::map<std::string, std::pair<double, double>> read_golden(const std::string& path) {
  std::map<std::string, std::pair<double, double>> g;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string name;
    double v = 0, tol = 0;
    if (ls >> name >> v >> tol) g[name] = {v, tol};
  }
  return g;
}

void print(const char* what, const Stats& s, double scale, const char* unit) {
  MESSAGE(what << " [" << unit << "] n=" << s.n << " mean " << scale * s.mean.transpose() << " | rms "
               << scale * s.rms.transpose() << " | max " << scale * s.max_abs.transpose());
}
}  // namespace

TEST_CASE("IGN block: ISO with GNSS/IMU absolute control in Lambert-93 converges and matches the golden summary") {
  const iso::test::IgnBlock ign = iso::test::load_ign_block();
  const auto* cam = &ign.camera;
  const auto* opk = &ign.opk;
  const auto* block = &ign.block;

  auto config = iso::method::OrientationConfig::iso_full_aerial_control();
  config.covariance = false;
  config.redundancy_numbers = false;
  iso::solve::SolverOptions so;
  so.max_iterations = 50;
  so.function_tolerance = 1e-10;
  so.parameter_tolerance = 1e-10;
  // method::orient with solve::LevenbergMarquardt<solve::linear::SchurDense> (instantiated once in
  // tests/support/orient.cpp).
  auto r = iso::test::orient_lm(*block, config, so);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  const auto& res = *r;
  const auto& adj = res.adjusted;
  MESSAGE("termination " << res.summary.message << ", iterations " << res.summary.iterations << ", sigma0 " << res.sigma0
                         << ", redundancy " << res.redundancy << ", cost " << res.summary.initial_cost << " -> "
                         << res.summary.final_cost);
  for (const auto& n : res.notes) MESSAGE("note: " << n);
  CHECK(res.summary.termination == iso::solve::Termination::kConvergence);

  // Residuals recomputed from the adjusted block (closed-form collinearity, no distortion).
  const double px_mm = cam->pixel_size_mm();
  const double c = adj.cameras[0].io[0], x0 = adj.cameras[0].io[1], y0 = adj.cameras[0].io[2];
  Stats img;
  for (const auto& m : adj.measurements) {
    const auto& p = adj.points[static_cast<std::size_t>(m.point)];
    if (p.role != iso::method::PointRole::kTie || !p.has_estimate) continue;
    const auto& im = adj.images[static_cast<std::size_t>(m.image)];
    const Eigen::Vector3d q =
        iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c).transpose() * (p.x_in_m - im.x0_in_m);
    const Eigen::Vector2d pred(x0 - c * q.x() / q.z(), y0 - c * q.y() / q.z());
    const Eigen::Vector2d v = pred - m.xy;
    img.add(Eigen::Vector3d(v.x(), v.y(), 0.0));
  }
  img.finish();
  const Eigen::Matrix3d bore = iso::lie::rotation_from_angle_axis<double>(adj.system.boresight_delta);
  Stats pos, att, dx0, dopk;
  for (std::size_t i = 0; i < adj.images.size(); ++i) {
    const auto& a = adj.aerial[i];
    const auto& im = adj.images[i];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    pos.add(im.x0_in_m - a.position_in_m);
    const Eigen::Matrix3d obs = a.m_from_b * adj.system.nominal_c_from_b.transpose();
    att.add(iso::lie::angle_axis_from_rotation<double>(Eigen::Matrix3d(obs.transpose() * R * bore)));
    // EO corrections: adjusted minus the OPK list.
    const auto& rec = opk->records[static_cast<std::size_t>(opk->find(im.id))];
    dx0.add(im.x0_in_m - rec.x0_m);
    double rm[9];
    for (int u = 0; u < 3; ++u)
      for (int w = 0; w < 3; ++w) rm[3 * u + w] = R(u, w);
    iso::lie::Opk<double> o{};
    REQUIRE(iso::lie::to_opk(rm, &o).ok());
    dopk.add(Eigen::Vector3d(o.omega, o.phi, o.kappa) - rec.opk_rad);
  }
  pos.finish();
  att.finish();
  dx0.finish();
  dopk.finish();
  print("image residuals", img, 1.0 / px_mm, "px");
  print("GNSS position residuals", pos, 1.0, "m");
  print("IMU attitude residuals", att, kRadToDeg, "deg");
  print("EO corrections X0", dx0, 1.0, "m");
  print("EO corrections OPK", dopk, kRadToDeg, "deg");
  MESSAGE("boresight delta [deg] " << kRadToDeg * adj.system.boresight_delta.transpose());
  MESSAGE("check point " << iso::method::to_string(res.checkpoints));
  for (const auto& g : res.groups)
    MESSAGE("orient group " << iso::method::to_string(g.type) << " n=" << g.count << " rms " << g.rms.transpose());

  // Golden comparison.
  std::map<std::string, double> got;
  const char* axes[3] = {"x", "y", "z"};
  const char* angles[3] = {"omega", "phi", "kappa"};
  got["sigma0"] = res.sigma0;
  got["redundancy"] = res.redundancy;
  for (int k = 0; k < 2; ++k) got[std::string("image_rms_") + axes[k] + "_px"] = img.rms[k] / px_mm;
  for (int k = 0; k < 3; ++k) {
    got[std::string("gnss_rms_") + axes[k] + "_m"] = pos.rms[k];
    got[std::string("imu_rms_") + angles[k] + "_deg"] = kRadToDeg * att.rms[k];
    got[std::string("eo_mean_d") + axes[k] + "_m"] = dx0.mean[k];
    got[std::string("eo_max_d") + axes[k] + "_m"] = dx0.max_abs[k];
    got[std::string("eo_mean_d") + angles[k] + "_deg"] = kRadToDeg * dopk.mean[k];
    got[std::string("eo_max_d") + angles[k] + "_deg"] = kRadToDeg * dopk.max_abs[k];
    got[std::string("boresight_") + axes[k] + "_deg"] = kRadToDeg * adj.system.boresight_delta[k];
    got[std::string("checkpoint_d") + axes[k] + "_m"] = res.checkpoints.mean_m[k];
  }
  got["checkpoint_count"] = res.checkpoints.count;
  std::string dump;
  for (const auto& [name, v] : got) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s %.6g\n", name.c_str(), v);
    dump += buf;
  }
  MESSAGE("computed summary:\n" << dump);
  const std::string golden_path = (std::filesystem::path(__FILE__).parent_path() / "data" / "ign_golden.txt").string();
  const auto golden = read_golden(golden_path);
  REQUIRE_MESSAGE(!golden.empty(), "golden summary " << golden_path << " missing or empty");
  for (const auto& [name, v] : got) {
    auto it = golden.find(name);
    CHECK_MESSAGE(it != golden.end(), "golden summary lacks '" << name << "'");
    if (it == golden.end()) continue;
    CHECK_MESSAGE(std::abs(v - it->second.first) <= it->second.second,
                  name << " = " << v << ", golden " << it->second.first << " +- " << it->second.second);
  }
}
}  // namespace iso_tests_io_ign_iso_test
