#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/core/jacobian.hpp"
#include "iso/core/parameter_block.hpp"
#include "iso/core/scalar_traits.hpp"
#include "iso/core/units.hpp"

#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_core_scalar_jacobian_block_test {

namespace core = iso::core;

namespace {
// A toy kernel written in the iso idiom: y = x^2 with an optional Jacobian.
template <class T, class J = core::NoJac>
T square(const T& x, J d_y_d_x = {}) {
  if constexpr (core::kWantsJacobian<J>) {
    if (core::wants(d_y_d_x)) d_y_d_x[0] = T(2) * x;
  }
  return x * x;
}
struct FakeJet {  // structurally a Jet: members a and v
  double a;
  double v[2];
};
}  // namespace

TEST_CASE("scalar traits: float, double and structural Jet detection") {
  static_assert(!core::kIsJet<double>);
  static_assert(!core::kIsJet<float>);
  static_assert(core::kIsJet<FakeJet>);
  static_assert(std::is_same_v<core::RealOf<float>, float>);
  static_assert(std::is_same_v<core::RealOf<FakeJet>, double>);
  CHECK(core::value_of(2.5) == 2.5);
  CHECK(core::value_of(FakeJet{1.5, {0, 0}}) == 1.5);
  CHECK(core::epsilon<float>() == std::numeric_limits<float>::epsilon());
  CHECK(core::is_finite(1.0));
  CHECK_FALSE(core::is_finite(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(core::is_finite(std::numeric_limits<float>::infinity()));
}

TEST_CASE("jacobian: NoJac costs nothing, pointers are filled, nullptr is skipped") {
  static_assert(!core::kWantsJacobian<core::NoJac>);
  static_assert(core::kWantsJacobian<double*>);
  static_assert(!core::kWantsJacobian<std::nullptr_t>);
  CHECK(square(3.0) == 9.0);
  double j = 0;
  CHECK(square(3.0, &j) == 9.0);
  CHECK(j == 6.0);
  double* none = nullptr;
  CHECK(square(3.0, none) == 9.0);
  double m[6] = {1, 2, 3, 4, 5, 6};
  CHECK(core::at<3>(m, 1, 2) == 6);
  core::set_zero<2, 3>(m);
  for (double v : m) CHECK(v == 0.0);
}

TEST_CASE("parameter blocks: sizes, tangent sizes, manifold names") {
  static_assert(core::PoseBlock::kTangentSize == 6);
  static_assert(core::QuaternionBlock::kTangentSize == 3);
  static_assert(core::Block<5>::kTangentSize == 5);
  static_assert(core::Block<3, core::ManifoldKind::kSphere>::kTangentSize == 2);
  constexpr auto info = core::BlockInfo::of<core::RotationBlock>();
  CHECK(info.size == 3);
  CHECK(info.tangent_size == 3);
  CHECK(info.kind == core::ManifoldKind::kSO3);
  CHECK(info != core::BlockInfo::of<core::Block<3>>());
  CHECK(core::to_string(core::ManifoldKind::kSE3AngleAxis) == "se3_angle_axis");
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("scalar traits: ceres::Jet instantiation of core kernels") {
  using Jet = ceres::Jet<double, 2>;
  static_assert(core::kIsJet<Jet>);
  static_assert(std::is_same_v<core::RealOf<Jet>, double>);
  Jet x(3.0, 0);
  Jet y = square(x);
  CHECK(y.a == 9.0);
  CHECK(y.v[0] == 6.0);  // autodiff agrees with the analytic derivative
  Jet r = core::deg_to_rad(Jet(180.0, 1));
  CHECK(r.a == doctest::Approx(core::kPi<double>));
  CHECK(r.v[1] == doctest::Approx(core::kPi<double> / 180.0));
  Jet w = core::wrap_pi(Jet(3 * core::kPi<double> / 2, 0));
  CHECK(w.a == doctest::Approx(-core::kPi<double> / 2));
  CHECK(w.v[0] == doctest::Approx(1.0));
  CHECK(core::is_finite(x));
}
#endif
}  // namespace iso_tests_core_scalar_jacobian_block_test
