#include <doctest/doctest.h>

#include <cmath>

#include "iso/lie/so3.hpp"
#include "lie_test_util.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_lie_so3_jacobian_test {

namespace lie = iso::lie;
using iso::test::max_abs_diff;

namespace {
constexpr double kPi = 3.141592653589793238462643;

std::vector<std::array<double, 3>> jac_points() {
  std::vector<std::array<double, 3>> pts;
  for (const auto& n : iso::test::test_axes(5))
    for (double theta : {0.0, 1e-8, 5e-4, 2e-3, 0.4, 1.7, 3.0, kPi - 1e-3})
      pts.push_back({theta * n[0], theta * n[1], theta * n[2]});
  return pts;
}
}  // namespace

TEST_CASE("so3: rotate Jacobians match central differences") {
  const double p[3] = {12.0, -3.5, 40.0};
  for (const auto& wa : jac_points()) {
    const double* w = wa.data();
    double q[3], Jw[9], Jp[9];
    lie::so3_rotate(w, p, q, Jw, Jp);
    const auto num_w = iso::test::central_diff(
        [&](const double* x, double* out) { lie::so3_rotate(x, p, out); }, {w[0], w[1], w[2]}, 3);
    const auto num_p = iso::test::central_diff(
        [&](const double* x, double* out) { lie::so3_rotate(w, x, out); }, {p[0], p[1], p[2]}, 3);
    CHECK(iso::test::max_rel_diff(Jw, num_w.data(), 9) < 1e-7);
    CHECK(iso::test::max_rel_diff(Jp, num_p.data(), 9) < 1e-8);
    double q2[3];
    lie::so3_rotate(w, p, q2);
    CHECK(max_abs_diff(q, q2, 3) < 1e-13);
  }
}

TEST_CASE("so3: right Jacobian and its inverse match central differences of minus and plus") {
  for (const auto& wa : jac_points()) {
    const double* w = wa.data();
    if (std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) > 3.0) continue;  // plus wraps at pi
    double Jr[9], Ji[9], Jp[9], Jm[9];
    lie::so3_right_jacobian(w, Jr);
    lie::so3_right_jacobian_inverse(w, Ji);
    lie::so3_plus_jacobian(w, Jp);
    lie::so3_minus_jacobian(w, Jm);
    // Jr = d minus(w + d, w) / d d at d = 0
    const auto num_r = iso::test::central_diff(
        [&](const double* x, double* out) {
          const double y[3] = {w[0] + x[0], w[1] + x[1], w[2] + x[2]};
          lie::so3_minus(y, w, out);
        },
        {0, 0, 0}, 3);
    CHECK(iso::test::max_rel_diff(Jr, num_r.data(), 9) < 1e-8);
    CHECK(max_abs_diff(Jm, Jr, 9) == 0.0);
    // Jr^-1 = d plus(w, d) / d d at d = 0
    const auto num_p = iso::test::central_diff(
        [&](const double* x, double* out) { lie::so3_plus(w, x, out); }, {0, 0, 0}, 3);
    CHECK(iso::test::max_rel_diff(Jp, num_p.data(), 9) < 1e-7);
    CHECK(max_abs_diff(Jp, Ji, 9) == 0.0);
    // Jr Jr^-1 = I
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k) s += Jr[3 * i + k] * Ji[3 * k + j];
        CHECK(std::abs(s - (i == j ? 1.0 : 0.0)) < 1e-13);
      }
  }
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("so3: analytic rotate Jacobians match ceres Jet, including at zero") {
  const double p[3] = {0.5, 1.5, -2.5};
  for (const auto& wa : jac_points()) {
    const double* w = wa.data();
    double q[3], Jw[9];
    lie::so3_rotate(w, p, q, Jw);
    const auto jet = iso::test::jet_jacobian<3>(
        [&](const auto* x, auto* out) {
          using J = std::decay_t<decltype(x[0])>;
          const J pj[3] = {J(p[0]), J(p[1]), J(p[2])};
          lie::so3_rotate(x, pj, out);
        },
        w, 3);
    CHECK(max_abs_diff(Jw, jet.data(), 9) < 1e-13);
  }
}

TEST_CASE("so3: Jet through exp and log gives the identity derivative at zero and matches plus Jacobian") {
  // d log(exp(w)) / dw = I everywhere in the principal range
  for (const auto& wa : jac_points()) {
    const double n = std::sqrt(wa[0] * wa[0] + wa[1] * wa[1] + wa[2] * wa[2]);
    if (n > 3.0) continue;
    const auto jet = iso::test::jet_jacobian<3>(
        [&](const auto* x, auto* out) {
          using J = std::decay_t<decltype(x[0])>;
          J R[9];
          lie::so3_exp(x, R);
          lie::so3_log(R, out);
        },
        wa.data(), 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) CHECK(std::abs(jet[3 * i + j] - (i == j ? 1.0 : 0.0)) < 1e-12);
    double Jp[9];
    lie::so3_plus_jacobian(wa.data(), Jp);
    const auto jet_plus = iso::test::jet_jacobian<3>(
        [&](const auto* x, auto* out) {
          using J = std::decay_t<decltype(x[0])>;
          const J w[3] = {J(wa[0]), J(wa[1]), J(wa[2])};
          lie::so3_plus(w, x, out);
        },
        std::array<double, 3>{0, 0, 0}.data(), 3);
    CHECK(max_abs_diff(Jp, jet_plus.data(), 9) < 1e-12);
  }
  // d exp(w)/dw_k at 0 = [e_k]x
  const double zero[3] = {0, 0, 0};
  const auto jet = iso::test::jet_jacobian<3>([](const auto* x, auto* out) { lie::so3_exp(x, out); }, zero, 9);
  for (int k = 0; k < 3; ++k) {
    double e[3] = {0, 0, 0}, S[9];
    e[k] = 1;
    lie::skew(e, S);
    for (int r = 0; r < 9; ++r) CHECK(jet[3 * r + k] == doctest::Approx(S[r]));
  }
}
#endif
}  // namespace iso_tests_lie_so3_jacobian_test
