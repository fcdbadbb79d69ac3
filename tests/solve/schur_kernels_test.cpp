// The Schur elimination kernels and the sparse factorisation against independent paths of the same
// linear algebra. Truth: one LM step of a simulated BAL block computed
//  - with one 9-parameter camera block per image (single-slot kernel: S_ab += F_aᵀ (δ - E_a V⁻¹ E_bᵀ) F_b)
//    and with the camera split into a pose block (6) and an intrinsics block (3) (two f blocks per
//    residual: the general kernel with W = Fᵀ E and T = W V⁻¹), and
//  - with the reduced system factorised dense (LLT) and sparse (CHOLMOD supernodal when
//    ISO_HAVE_CHOLMOD, else SimplicialLDLT).
// Both pairs solve the same normal equations, so the stepped parameters agree to rounding.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"
#include "iso/solve/detail/dense_kernel.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_schur_kernels_test {

using namespace iso::solve;

namespace {

// BAL reprojection with the camera as pose [w, t] (6) and intrinsics [f, k1, k2] (3).
struct SplitBal {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<6>, iso::core::Block<3>, iso::core::Block<3>>;
  double u = 0, v = 0;
  template <class T>
  bool operator()(const T* pose, const T* intrinsics, const T* point, T* residuals) const {
    T camera[9];
    for (int i = 0; i < 6; ++i) camera[i] = pose[i];
    for (int i = 0; i < 3; ++i) camera[6 + i] = intrinsics[i];
    return iso_examples::BalReprojection{u, v}(camera, point, residuals);
  }
};

SolverOptions one_step() {
  SolverOptions o;
  o.max_iterations = 1;
  o.num_threads = 1;
  return o;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return m;
}

}  // namespace

TEST_CASE("single-slot and general Schur kernels give the same LM step") {
  auto d9 = iso_examples::simulate_bal(6, 40, 11);
  auto start = d9;
  Problem p9;
  REQUIRE(iso_examples::build_bal_problem(d9, p9).ok());
  const Summary s9 = solve(p9, LevenbergMarquardt<linear::SchurDense>{one_step()});
  REQUIRE(s9.usable());
  REQUIRE(s9.successful_iterations == 1);

  const int nc = start.num_cameras;
  std::vector<double> pose(6 * static_cast<std::size_t>(nc)), intr(3 * static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    std::copy(start.cameras.begin() + 9 * c, start.cameras.begin() + 9 * c + 6, pose.begin() + 6 * c);
    std::copy(start.cameras.begin() + 9 * c + 6, start.cameras.begin() + 9 * c + 9, intr.begin() + 3 * c);
  }
  Problem p6;
  for (std::size_t i = 0; i < start.camera_index.size(); ++i) {
    const int c = start.camera_index[i];
    REQUIRE(p6.add_residual_block(SplitBal{start.observations[2 * i], start.observations[2 * i + 1]}, pose.data() + 6 * c,
                                  intr.data() + 3 * c, start.points.data() + 3 * start.point_index[i])
                .ok());
  }
  const Summary s6 = solve(p6, LevenbergMarquardt<linear::SchurDense>{one_step()});
  REQUIRE(s6.usable());
  REQUIRE(s6.successful_iterations == 1);
  CHECK(s6.initial_cost == doctest::Approx(s9.initial_cost).epsilon(1e-12));
  CHECK(s6.final_cost == doctest::Approx(s9.final_cost).epsilon(1e-9));
  CHECK(s9.final_cost < 0.5 * s9.initial_cost);  // a real step was taken
  std::vector<double> cams6(d9.cameras.size());
  for (int c = 0; c < nc; ++c) {
    std::copy(pose.begin() + 6 * c, pose.begin() + 6 * c + 6, cams6.begin() + 9 * c);
    std::copy(intr.begin() + 3 * c, intr.begin() + 3 * c + 3, cams6.begin() + 9 * c + 6);
  }
  CHECK(max_rel_diff(cams6, d9.cameras) < 1e-9);
  CHECK(max_rel_diff(start.points, d9.points) < 1e-9);
  CHECK(max_rel_diff(start.points, iso_examples::simulate_bal(6, 40, 11).points) > 1e-6);  // the points moved
}

TEST_CASE("the single-slot Schur kernel gives the same LM step with the AVX-512, AVX2 pair kernels and Eigen's products") {
  // (the AVX-512F and AVX2+FMA camera-pair kernels of dense_kernel.hpp run where the CPU has them;
  // elsewhere the runs take the narrower or Eigen's path and agree trivially)
  std::vector<std::vector<double>> cams, pts;
  std::vector<double> cost;
  for (auto kern : {iso::solve::detail::DenseKernel::kEigen, iso::solve::detail::DenseKernel::kAuto,
                    iso::solve::detail::DenseKernel::kAvx2}) {
    iso::solve::detail::set_dense_kernel(kern);
    auto d = iso_examples::simulate_bal(7, 50, 23);
    Problem p;
    REQUIRE(iso_examples::build_bal_problem(d, p).ok());
    const Summary s = solve(p, LevenbergMarquardt<linear::SchurDense>{one_step()});
    iso::solve::detail::set_dense_kernel(iso::solve::detail::DenseKernel::kAuto);
    REQUIRE(s.usable());
    REQUIRE(s.successful_iterations == 1);
    cams.push_back(d.cameras);
    pts.push_back(d.points);
    cost.push_back(s.final_cost);
  }
  for (std::size_t k = 1; k < cost.size(); ++k) {
    CAPTURE(k);
    CHECK(cost[k] == doctest::Approx(cost[0]).epsilon(1e-12));
    CHECK(max_rel_diff(cams[k], cams[0]) < 1e-11);
    CHECK(max_rel_diff(pts[k], pts[0]) < 1e-11);
  }
  CHECK(max_rel_diff(pts[0], iso_examples::simulate_bal(7, 50, 23).points) > 1e-6);  // the points moved
}

TEST_CASE("sparse and dense factorisation of the reduced system give the same LM step") {
  auto dd = iso_examples::simulate_bal(8, 60, 5);
  auto ds = dd;
  Problem pd, ps;
  REQUIRE(iso_examples::build_bal_problem(dd, pd).ok());
  REQUIRE(iso_examples::build_bal_problem(ds, ps).ok());
  SolverOptions o = one_step();
  o.max_iterations = 2;
  const Summary sd = solve(pd, LevenbergMarquardt<linear::SchurDense>{o});
  const Summary ss = solve(ps, LevenbergMarquardt<linear::SchurSparse>{o});
  REQUIRE(sd.usable());
  REQUIRE(ss.usable());
  REQUIRE(sd.successful_iterations == 2);
  CHECK(ss.final_cost == doctest::Approx(sd.final_cost).epsilon(1e-9));
  CHECK(max_rel_diff(ds.cameras, dd.cameras) < 1e-9);
  CHECK(max_rel_diff(ds.points, dd.points) < 1e-9);
  // plain sparse Cholesky of the full normal equations (no Schur) through the same factorisation
  auto dc = iso_examples::simulate_bal(8, 60, 5);
  Problem pc;
  REQUIRE(iso_examples::build_bal_problem(dc, pc).ok());
  const Summary sc = solve(pc, LevenbergMarquardt<linear::SparseCholesky>{o});
  REQUIRE(sc.usable());
  CHECK(sc.final_cost == doctest::Approx(sd.final_cost).epsilon(1e-9));
  CHECK(max_rel_diff(dc.points, dd.points) < 1e-9);
}
}  // namespace iso_tests_solve_schur_kernels_test
