// The second translation unit of type_key_a_test.cpp: its own anonymous `SameName`, 2 residuals.
#include <array>
#include <tuple>
#include <typeinfo>

#include "iso/core/parameter_block.hpp"
#include "iso/solve/problem.hpp"

namespace {
struct SameName {  // 2 residuals: (x1 - 2, x0 + x1)
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<2>>;
  template <class T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[1] - T(2);
    r[1] = x[0] + x[1];
    return true;
  }
};
}  // namespace

namespace iso_tests_solve_type_key {
iso::core::Result<iso::solve::ResidualId> add_same_name_b(iso::solve::Problem& problem, double* x) {
  return problem.add_residual_block(SameName{}, x);
}
const std::type_info& same_name_b_type() { return typeid(SameName); }
}  // namespace iso_tests_solve_type_key
