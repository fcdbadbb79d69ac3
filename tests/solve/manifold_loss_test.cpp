// Manifolds, robust losses, the dual number and the whitening decorator against independent truths
// (central differences, closed forms).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "iso/lie/so3.hpp"
#include "iso/solve/loss.hpp"
#include "iso/solve/manifold.hpp"
#include "iso/solve/observation.hpp"
#include "iso/solve/whitened.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_manifold_loss_test {

using iso::core::BlockInfo;
using iso::core::ManifoldKind;

namespace {
void check_plus_jacobian(const BlockInfo& info, std::vector<double> x) {
  std::vector<double> J(static_cast<std::size_t>(info.size * info.tangent_size));
  iso::solve::manifold_plus_jacobian(info, x.data(), J.data());
  auto f = [&](const double* d, double* out) { iso::solve::manifold_plus(info, x.data(), d, out); };
  const auto num = iso::test::central_diff(f, std::vector<double>(static_cast<std::size_t>(info.tangent_size), 0.0), info.size);
  CHECK(iso::test::max_rel_diff(J.data(), num.data(), static_cast<int>(J.size())) < 1e-8);
  // minus inverts plus
  std::vector<double> d(static_cast<std::size_t>(info.tangent_size)), y(static_cast<std::size_t>(info.size)), back(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = 0.1 * static_cast<double>(i + 1) - 0.2;
  iso::solve::manifold_plus(info, x.data(), d.data(), y.data());
  iso::solve::manifold_minus(info, y.data(), x.data(), back.data());
  for (std::size_t i = 0; i < d.size(); ++i) CHECK(back[i] == doctest::Approx(d[i]).epsilon(1e-12));
}
}  // namespace

TEST_CASE("manifold plus Jacobians match central differences and minus inverts plus") {
  check_plus_jacobian(BlockInfo::of<iso::core::Block<4>>(), {1, 2, 3, 4});
  check_plus_jacobian(BlockInfo::of<iso::core::RotationBlock>(), {0.3, -1.1, 0.7});
  check_plus_jacobian(BlockInfo::of<iso::core::PoseBlock>(), {0.3, -1.1, 0.7, 10, 20, 30});
  const double n = std::sqrt(0.9 * 0.9 + 0.1 * 0.1 + 0.3 * 0.3 + 0.2 * 0.2);
  check_plus_jacobian(BlockInfo::of<iso::core::QuaternionBlock>(), {0.9 / n, 0.1 / n, -0.3 / n, 0.2 / n});
}

TEST_CASE("SO3 plus is the right perturbation R(w) exp(delta)") {
  const double w[3] = {0.4, -0.2, 1.3}, d[3] = {0.01, 0.02, -0.03};
  double out[3], R[9], E[9], Ro[9];
  iso::solve::manifold_plus(BlockInfo::of<iso::core::RotationBlock>(), w, d, out);
  iso::lie::so3_exp(w, R);
  iso::lie::so3_exp(d, E);
  iso::lie::so3_exp(out, Ro);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += R[3 * i + k] * E[3 * k + j];
      CHECK(Ro[3 * i + j] == doctest::Approx(s).epsilon(1e-14));
    }
}

TEST_CASE("robust losses: closed forms and derivatives") {
  using iso::solve::Loss;
  const Loss losses[] = {Loss::none(), Loss::huber(1.5), Loss::cauchy(2.0), Loss::soft_l1(0.7), Loss::tukey(3.0)};
  for (const Loss& l : losses) {
    for (double s : {0.3, 1.0, 4.0, 20.0}) {
      double r[3], rp[3], rm[3];
      const double h = 1e-6 * s;
      l.evaluate(s, r);
      l.evaluate(s + h, rp);
      l.evaluate(s - h, rm);
      CHECK(r[1] == doctest::Approx((rp[0] - rm[0]) / (2 * h)).epsilon(1e-6));
      CHECK(r[2] == doctest::Approx((rp[1] - rm[1]) / (2 * h)).epsilon(1e-5));
    }
  }
  double r[3];
  Loss::huber(2.0).evaluate(9.0, r);  // 2 a sqrt(s) - a² = 12 - 4
  CHECK(r[0] == doctest::Approx(8.0));
  Loss::cauchy(1.0).evaluate(std::exp(1.0) - 1.0, r);  // log(e) = 1
  CHECK(r[0] == doctest::Approx(1.0));
  Loss::tukey(2.0).evaluate(5.0, r);  // beyond a²: a²/3
  CHECK(r[0] == doctest::Approx(4.0 / 3.0));
  CHECK(r[1] == 0.0);
}

namespace {
struct Range {  // |a - b| in 3D, no analytic Jacobian: differentiated by solve's dual number
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<iso::core::Block<3>, iso::core::Block<3>>;
  double d = 0;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::sqrt;
    const T dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    r[0] = sqrt(dx * dx + dy * dy + dz * dz) - T(d);
    return true;
  }
};
struct Affine2 {  // r = M x - l with analytic Jacobian
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<2>>;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(2.0) * x[0] + x[1] - T(1.0);
    r[1] = x[0] - T(3.0) * x[1];
    return true;
  }
  bool evaluate(const double* x, double* r, double* J) const {
    (*this)(x, r);
    if (J) {
      J[0] = 2;
      J[1] = 1;
      J[2] = 1;
      J[3] = -3;
    }
    return true;
  }
};
}  // namespace

TEST_CASE("forward-mode dual differentiation of a functor matches the closed form") {
  static_assert(!iso::solve::kHasAnalyticJacobian<Range>);
  static_assert(iso::solve::kHasAnalyticJacobian<Affine2>);
  Range o{2.0};
  const double a[3] = {1, 2, 3}, b[3] = {4, 6, 3};
  const double* p[2] = {a, b};
  double r, Ja[3], Jb[3];
  double* J[2] = {Ja, Jb};
  REQUIRE(iso::solve::evaluate_observation(o, p, &r, J));
  CHECK(r == doctest::Approx(3.0));  // 5 - 2
  CHECK(Ja[0] == doctest::Approx(-0.6));
  CHECK(Ja[1] == doctest::Approx(-0.8));
  CHECK(Jb[1] == doctest::Approx(0.8));
}

TEST_CASE("Whitened applies W = L^-1 of the covariance to residuals and Jacobians") {
  Eigen::Matrix2d C;
  C << 4.0, 1.2, 1.2, 1.0;
  auto w = iso::solve::Whitened<Affine2>::from_covariance(Affine2{}, C);
  REQUIRE(w.ok());
  const double x[2] = {0.3, -0.4};
  const double* p[1] = {x};
  double r[2], J[4], r0[2], J0[4];
  double* jj[1] = {J};
  double* jj0[1] = {J0};
  REQUIRE(iso::solve::evaluate_observation(*w, p, r, jj));
  REQUIRE(iso::solve::evaluate_observation(Affine2{}, p, r0, jj0));
  // rᵀ r = r0ᵀ C⁻¹ r0
  const Eigen::Vector2d v0(r0[0], r0[1]);
  CHECK(r[0] * r[0] + r[1] * r[1] == doctest::Approx(v0.dot(C.inverse() * v0)).epsilon(1e-13));
  const Eigen::Matrix2d A = Eigen::Map<Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(J0);
  const Eigen::Matrix2d Aw = Eigen::Map<Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(J);
  CHECK((Aw.transpose() * Aw - A.transpose() * C.inverse() * A).norm() < 1e-13);
  // the functor path of the decorator agrees with its analytic path
  double rf[2];
  REQUIRE((*w)(x, rf));
  CHECK(rf[0] == doctest::Approx(r[0]));
  CHECK(rf[1] == doctest::Approx(r[1]));
  CHECK_FALSE(iso::solve::Whitened<Affine2>::from_sigma(Affine2{}, -1.0).ok());
  Eigen::Matrix2d bad;
  bad << 1, 2, 2, 1;
  CHECK(iso::solve::Whitened<Affine2>::from_covariance(Affine2{}, bad).status().code() ==
        iso::core::StatusCode::kInvalidArgument);
}
}  // namespace iso_tests_solve_manifold_loss_test
