// Residual groups are keyed by the observation type itself (std::type_index), not by its name: this
// file and type_key_b_test.cpp each define an observation type `SameName` in an anonymous namespace
// (same mangled name, different types, different residual sizes). Both files are kept out of the
// unity batches (tests/CMakeLists.txt), so they are two translation units as in an integrator's
// program. Before, the second type was static_cast to the first one's group (undefined behaviour).
#include <doctest/doctest.h>

#include <array>
#include <tuple>
#include <typeinfo>
#include <vector>

#include "iso/core/parameter_block.hpp"
#include "iso/solve/problem.hpp"

namespace iso_tests_solve_type_key {
iso::core::Result<iso::solve::ResidualId> add_same_name_b(iso::solve::Problem& problem, double* x);
const std::type_info& same_name_b_type();
}  // namespace iso_tests_solve_type_key

namespace {
struct SameName {  // 1 residual: x0 - 1
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<iso::core::Block<2>>;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(1);
    return true;
  }
};
}  // namespace

TEST_CASE("two same-named observation types of two translation units get two residual groups") {
  using namespace iso_tests_solve_type_key;
  // the premise of the test: the two types share their name but are different types
  REQUIRE(std::string(typeid(SameName).name()) == std::string(same_name_b_type().name()));
  REQUIRE(typeid(SameName) != same_name_b_type());
  std::array<double, 2> x{3.0, 5.0};
  iso::solve::Problem problem;
  auto a = problem.add_residual_block(SameName{}, x.data());
  REQUIRE(a.ok());
  auto b = add_same_name_b(problem, x.data());
  REQUIRE(b.ok());
  auto a2 = problem.add_residual_block(SameName{}, x.data());
  REQUIRE(a2.ok());
  CHECK(problem.num_groups() == 2);
  CHECK(problem.residual_block(*a).group == problem.residual_block(*a2).group);
  CHECK(problem.residual_block(*a).group != problem.residual_block(*b).group);
  // each block evaluates its own type: 3 - 1 = 2; (5 - 2, 3 + 5) = (3, 8)
  std::vector<double> r(2, 0.0);
  REQUIRE(problem.evaluate_residual_block(*a, r.data()));
  CHECK(r[0] == 2.0);
  REQUIRE(problem.evaluate_residual_block(*b, r.data()));
  CHECK(r[0] == 3.0);
  CHECK(r[1] == 8.0);
  CHECK(problem.num_residuals() == 4);
}
