// The AICON close-range network (../shared/data/jaicov_aicon_closerange) adjusted with iso and
// compared with AICON 3D Studio's report (example.htm, "Protokoll Bündelblockausgleichung"):
//   n = 19945 (9972 image points x 2 + 1 scale bar), u = 1147 (7 IO + 115 x 6 EO + 150 x 3),
//   6 datum conditions, redundancy 18804, s0 = 0.000405 mm (a priori 0.0005 mm), adjusted IO with
//   sigmas and correlations.
// Estimated: c, x0, y0, A1, A2, B1, B2 (one camera), 115 EO, 150 object points. Fixed: A3, C1, C2
// (AICON "fest") and R0. Observations: image points (sigma 0.0005 mm; 0.005 mm for the four that
// the report lists with that a-priori sigma), the scale bar 506-507 = 1389.6880 +- 0.0100 mm.
// Datum: AICON uses a free network with 6 inner conditions (translation, rotation; the scale comes
// from the scale bar). iso adjusts in a minimal datum: X Y Z of 501, Y Z of 504, Y of 505 are held (the 3-2-1 frame of
// these targets: 501 ~ origin, 504 on the X axis, 505 in the XZ plane), the scale is free and set
// by the scale bar. s0, the redundancy, the residuals and the IO with its covariance are invariant
// under the choice of a minimal datum (the IO is invariant under similarity transformations of the
// object frame), so they are comparable with AICON's free network directly; the object-point sigmas
// are taken to AICON's datum by the S-transformation (solve/datum.hpp).
// Backend: LevenbergMarquardt<linear::SchurDense>, object points eliminated (but the two scale-bar points).
// The adjustment starts from the .eor/.obc values with the IO moved away from AICON's estimate
// (c 28.70 mm, x0 = y0 = A1 = A2 = B1 = B2 = 0), so the IO is recovered, not copied.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "iso/io/aicon.hpp"
#include "iso/lie/so3.hpp"
#include "iso/observation/distance.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/solve/covariance.hpp"
#include "iso/solve/datum.hpp"
#include "iso/solve/levenberg_marquardt.hpp"
#include "iso/solve/problem.hpp"
#include "iso/solve/solve.hpp"
#include "iso/solve/statistics.hpp"
#include "iso/solve/whitened.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_aicon_network_test {

using namespace iso;

namespace {

/// Distance between two object points [m] (the scale bar); residual = |B - A| - length.
using Obs = observation::ImagePoint<io::AiconCameraModel>;

// AICON's report values (example.htm, "Innere Orientierungen"): value, sigma.
struct Reported {
  const char* name;
  int index;  // in AiconCameraModel's parameters
  double value, sigma;
};
const Reported kIo[] = {{"c", 0, 2.878507e+001, 2.513178e-004},  {"x0", 9, 1.734892e-002, 3.441658e-004},
                        {"y0", 10, 5.668731e-002, 3.262600e-004}, {"A1", 1, -1.096069e-004, 2.978787e-008},
                        {"A2", 2, 1.495660e-007, 7.655524e-011},  {"B1", 4, 5.798428e-006, 1.190972e-007},
                        {"B2", 5, -8.644540e-006, 1.043919e-007}};

// The four image points the report lists with a-priori sigma 0.005 mm (image, point).
bool down_weighted(long long image, const std::string& point) {
  return (image == 48 && (point == "27" || point == "49" || point == "60")) || (image == 54 && point == "49");
}

struct Network {
  io::AiconProject project;
  io::AiconNetwork net;
  std::vector<std::array<double, 3>> x0_m, w;  // per selected image
  std::vector<std::array<double, 3>> point_m;  // per selected object point
  std::array<double, 11> camera{};
  std::map<long long, std::size_t> image_slot;
  std::map<std::string, std::size_t> point_slot;
};

Network load() {
  const std::string ior = ISO_REQUIRE_DATA("jaicov_aicon_closerange/example.ior");
  auto p = io::read_aicon(ior.substr(0, ior.size() - 4));
  REQUIRE_MESSAGE(p.ok(), p.status().to_string());
  auto net = io::select_aicon_network(*p);
  REQUIRE_MESSAGE(net.ok(), net.status().to_string());
  Network n;
  n.project = std::move(*p);
  n.net = std::move(*net);
  REQUIRE(n.project.cameras.size() == 1);
  n.camera = n.project.cameras[0].model_parameters();
  for (std::size_t i : n.net.images) {
    const auto& im = n.project.images[i];
    n.image_slot[im.id] = n.x0_m.size();
    n.x0_m.push_back({im.x_mm * 1e-3, im.y_mm * 1e-3, im.z_mm * 1e-3});
    double r[9];
    im.m_from_c(r);
    std::array<double, 3> w{};
    lie::so3_log(r, w.data());
    n.w.push_back(w);
  }
  for (std::size_t i : n.net.object_points) {
    const auto& o = n.project.object_points[i];
    n.point_slot[o.id] = n.point_m.size();
    n.point_m.push_back({o.x_mm * 1e-3, o.y_mm * 1e-3, o.z_mm * 1e-3});
  }
  return n;
}

}  // namespace

TEST_CASE("aicon network: iso's AICON camera model reproduces AICON's residuals at its adjusted values") {
  Network n = load();
  Obs obs;
  double sum2 = 0, max_dev = 0;
  int count = 0, behind = 0;
  for (std::size_t k : n.net.image_points) {
    const auto& m = n.project.image_points[k];
    const std::size_t ii = n.image_slot.at(m.image_id), pi = n.point_slot.at(m.point_id);
    obs.measured = {m.x_mm, m.y_mm};
    double r[2];
    if (!obs(n.x0_m[ii].data(), n.w[ii].data(), n.point_m[pi].data(), n.camera.data(), r)) {
      ++behind;
      continue;
    }
    // AICON: v = adjusted - measured, i.e. exactly iso's residual model(N) - measured
    for (int c = 0; c < 2; ++c) {
      const double dev = r[c] - (c == 0 ? m.residual_x_mm : m.residual_y_mm);
      sum2 += dev * dev;
      max_dev = std::max(max_dev, std::abs(dev));
      ++count;
    }
  }
  CHECK(behind == 0);
  REQUIRE(count == 2 * 9972);
  const double rms = std::sqrt(sum2 / count);
  MESSAGE("model(N) - measured vs AICON's v: rms " << rms << " mm, max " << max_dev << " mm");
  // File values are rounded (object points 1e-4 mm, angles 1e-8 rad, IO 5-6 digits): 2e-6 mm rms,
  // against residuals of 4e-4 mm rms; correcting the measurement instead would leave 3e-4 mm rms.
  CHECK(rms < 5e-6);
  CHECK(max_dev < 5e-5);
}

TEST_CASE("aicon network: free-network adjustment reproduces AICON's s0, redundancy and IO") {
  Network n = load();
  // start away from AICON's IO
  n.camera[0] = 28.70;
  for (int i : {1, 2, 4, 5, 9, 10}) n.camera[static_cast<std::size_t>(i)] = 0.0;

  solve::Problem problem;
  int down = 0;
  for (std::size_t k : n.net.image_points) {
    const auto& m = n.project.image_points[k];
    const std::size_t ii = n.image_slot.at(m.image_id), pi = n.point_slot.at(m.point_id);
    Obs o;
    o.measured = {m.x_mm, m.y_mm};
    const bool low = down_weighted(m.image_id, m.point_id);
    down += low ? 1 : 0;
    auto wo = solve::Whitened<Obs>::from_sigma(o, low ? 0.005 : 0.0005);
    REQUIRE(wo.ok());
    auto id = problem.add_residual_block(std::move(*wo), n.x0_m[ii].data(), n.w[ii].data(), n.point_m[pi].data(),
                                         n.camera.data());
    REQUIRE_MESSAGE(id.ok(), id.status().to_string());
  }
  CHECK(down == 4);
  REQUIRE(n.net.scale_bars.size() == 1);
  const auto& bar = n.project.scale_bars[n.net.scale_bars[0]];
  auto wb = solve::Whitened<observation::Distance>::from_sigma(observation::Distance{bar.length_mm * 1e-3}, bar.sigma_mm * 1e-3);
  REQUIRE(wb.ok());
  REQUIRE(problem.add_residual_block(std::move(*wb), n.point_m[n.point_slot.at(bar.from)].data(),
                                     n.point_m[n.point_slot.at(bar.to)].data())
              .ok());
  for (auto& p : n.point_m) REQUIRE(problem.set_elimination(p.data(), solve::Elimination::kEliminate).ok());
  // the two scale-bar points share a residual: they stay in the reduced system
  REQUIRE(problem.set_elimination(n.point_m[n.point_slot.at(bar.from)].data(), solve::Elimination::kKeep).ok());
  REQUIRE(problem.set_elimination(n.point_m[n.point_slot.at(bar.to)].data(), solve::Elimination::kKeep).ok());
  for (std::size_t i = 0; i < n.x0_m.size(); ++i) {
    REQUIRE(problem.set_elimination(n.x0_m[i].data(), solve::Elimination::kKeep).ok());
    REQUIRE(problem.set_elimination(n.w[i].data(), solve::Elimination::kKeep).ok());
  }
  REQUIRE(problem.set_elimination(n.camera.data(), solve::Elimination::kKeep).ok());
  // A3, C1, C2 fixed as in AICON; R0 is a constant of the model
  REQUIRE(problem.set_fixed_subset(n.camera.data(), {3, 6, 7, 8}).ok());
  // minimal datum (see the file comment): 6 coordinates
  REQUIRE(problem.set_fixed_subset(n.point_m[n.point_slot.at("501")].data(), {0, 1, 2}).ok());
  REQUIRE(problem.set_fixed_subset(n.point_m[n.point_slot.at("504")].data(), {1, 2}).ok());
  REQUIRE(problem.set_fixed_subset(n.point_m[n.point_slot.at("505")].data(), {1}).ok());

  solve::SolverOptions opt;
  opt.max_iterations = 60;
  opt.function_tolerance = 1e-14;
  opt.parameter_tolerance = 1e-12;
  opt.gradient_tolerance = 1e-14;
  const solve::Summary sum = solve::solve(problem, solve::LevenbergMarquardt<solve::linear::SchurDense>{opt});
  MESSAGE("LM: " << sum.message << ", " << sum.iterations << " iterations, cost " << sum.initial_cost << " -> "
                 << sum.final_cost);
  REQUIRE_MESSAGE(sum.usable(), sum.status.to_string());

  auto st = solve::statistics(problem);
  REQUIRE_MESSAGE(st.ok(), st.status().to_string());
  const double s0_mm = st->sigma0 * 0.0005;  // whitened with the a-priori s0 = 0.0005 mm
  MESSAGE("n " << st->num_observations << ", u " << st->num_unknowns << " (+6 datum), r " << st->redundancy
               << ", s0 " << s0_mm << " mm, sum r_i " << st->sum_redundancy_numbers);
  CHECK(st->num_observations == 19945);
  CHECK(st->num_unknowns + 6 == 1147);
  CHECK(st->redundancy == 18804);
  CHECK(st->sum_redundancy_numbers == doctest::Approx(18804).epsilon(1e-6));
  CHECK(std::abs(s0_mm / 0.000405 - 1) < 0.02);  // the criterion
  CHECK(std::abs(s0_mm - 0.000405) < 0.5e-6);     // equal at the report's precision

  auto cov = solve::covariance(problem, {n.camera.data()});
  REQUIRE_MESSAGE(cov.ok(), cov.status().to_string());
  const Eigen::VectorXd sig = cov->sigmas(st->sigma0);  // mm units of the camera parameters
  const Eigen::MatrixXd rho = cov->correlation();
  for (const Reported& r : kIo) {
    const double v = n.camera[static_cast<std::size_t>(r.index)], s = sig[r.index];
    MESSAGE(std::string(r.name) << ": iso " << v << " +- " << s << ", AICON " << r.value << " +- " << r.sigma << ", diff/sigma "
                   << (v - r.value) / r.sigma << ", sigma ratio " << s / r.sigma);
    CHECK(std::abs(v - r.value) < 0.1 * r.sigma);  // adjusted IO within a tenth of AICON's sigma
    CHECK(std::abs(s / r.sigma - 1) < 0.01);       // and the same precision (1 %)
  }
  // report "Korrelation" of the IO (Ck Xh Yh A1 A2 B1 B2); AICON's Ck = -c flips the sign of
  // every correlation with c
  struct Corr {
    int a, b;
    double value;
  };
  const Corr kCorr[] = {{0, 10, -0.555}, {9, 4, 0.939}, {10, 5, 0.800}, {1, 2, -0.909}, {0, 5, -0.376}, {0, 1, -0.304}};
  for (const Corr& c : kCorr) {
    const double ours = (c.a == 0 || c.b == 0 ? -1.0 : 1.0) * rho(c.a, c.b);
    MESSAGE("rho(" << c.a << "," << c.b << ") iso " << ours << ", AICON " << c.value);
    CHECK(std::abs(ours - c.value) < 0.002);
  }

  // Object-point precision in AICON's datum: the free network's 6 conditions (translation, rotation;
  // the report's "Bedingung Translation / Rotation", scale inactive) on all object points, reached
  // from the minimal datum by the S-transformation Q_E = S Q Sᵀ. Reference: the sigmas of
  // example.obc (the report's "Objektpunkte", 4 decimals of a mm: +-0.00005 mm rounding).
  std::vector<const double*> pts;
  std::vector<Eigen::Vector3d> xyz;
  for (auto& p : n.point_m) {
    pts.push_back(p.data());
    xyz.emplace_back(p[0], p[1], p[2]);
  }
  auto qp = solve::covariance(problem, pts);
  REQUIRE_MESSAGE(qp.ok(), qp.status().to_string());
  auto g = solve::similarity_null_space(xyz, solve::DatumDefect{true, true, false});
  REQUIRE(g.ok());
  auto qe = solve::s_transform(qp->q, *g, Eigen::VectorXd::Ones(qp->q.rows()));
  REQUIRE_MESSAGE(qe.ok(), qe.status().to_string());
  // the inner conditions hold for Q_E: Gᵀ Q_E = 0
  CHECK((g->transpose() * *qe).cwiseAbs().maxCoeff() < 1e-9 * qe->diagonal().maxCoeff());
  std::map<std::string, const io::AiconObjectPoint*> ref;
  for (const auto& o : n.project.object_points) ref[o.id] = &o;
  double worst = 0, sum_ratio = 0, worst_minimal = 0;
  int count = 0;
  for (const auto& [id, slot] : n.point_slot) {
    const io::AiconObjectPoint& o = *ref.at(id);
    const double aicon[3] = {o.sigma_x_mm, o.sigma_y_mm, o.sigma_z_mm};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Index r = static_cast<Eigen::Index>(3 * slot) + k;
      const double ours = 1e3 * st->sigma0 * std::sqrt((*qe)(r, r));
      const double minimal = 1e3 * st->sigma0 * std::sqrt(std::max(0.0, qp->q(r, r)));
      // 0.00005 mm rounding of the reference: compare within rounding + 2 % of the value
      const double dev = std::abs(ours - aicon[k]) / (0.00005 + 0.02 * aicon[k]);
      worst = std::max(worst, dev);
      worst_minimal = std::max(worst_minimal, std::abs(minimal - aicon[k]) / (0.00005 + 0.02 * aicon[k]));
      sum_ratio += ours / aicon[k];
      ++count;
    }
  }
  MESSAGE("object-point sigmas, inner datum vs AICON: mean ratio " << sum_ratio / count << ", worst deviation "
                                                                    << worst << " (1 = rounding + 2 %); minimal datum: "
                                                                    << worst_minimal);
  CHECK(count == 3 * 150);
  CHECK(std::abs(sum_ratio / count - 1) < 0.01);
  CHECK(worst < 1.0);
  CHECK(worst_minimal > 3.0);  // the minimal datum's sigmas are not AICON's (the test can tell them apart)
}
}  // namespace iso_tests_io_aicon_network_test
