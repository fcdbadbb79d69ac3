// Dense or block-sparse reduced system decided inside build_structure (DenseChoice, one build):
// the fill computed from the pattern (bit matrix, or sorted pair keys) equals s_size of the
// block-sparse layout built with its std::map, the decision is the rule covariance() applied to
// that build (dense up to `limit`, up to 2 limit when 2 s_size >= fill nf²), and the structure is
// the same as the one built with the layout fixed (dense or sparse) from the start.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "iso/solve.hpp"
#include "iso/solve/detail/normal_equations.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_structure_choice_test {

using namespace iso::solve;

namespace {
// station (3) + a shared offset (3) -> point (3): 2 residuals
struct RayObs {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<3>, iso::core::Block<3>, iso::core::Block<3>>;
  template <class T>
  bool operator()(const T* s, const T* g, const T* p, T* r) const {
    const T dz = p[2] - s[2] - g[2];
    r[0] = (p[0] - s[0] - g[0]) / dz;
    r[1] = (p[1] - s[1] - g[1]) / dz;
    return true;
  }
};
// two neighbouring stations (a baseline): f-f pairs outside the e blocks
struct Baseline {
  static constexpr int kNumResiduals = 1;
  using Blocks = std::tuple<iso::core::Block<3>, iso::core::Block<3>>;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) - T(400.0);
    return true;
  }
};

struct Net {
  std::vector<std::array<double, 3>> stations, points;
  std::array<double, 3> g{0, 0, 0};
  Problem p;
};

// 2 strips x 6 stations; points seen within `reach` m (the fill of S grows with it)
void make(Net& n, double reach) {
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 6; ++i) n.stations.push_back({20.0 * i, 40.0 * s, 100.0});
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 12; ++x) n.points.push_back({9.0 * x, 9.0 * y, 0.0});
  std::vector<char> seen(n.points.size(), 0);
  for (auto& s : n.stations)
    for (std::size_t i = 0; i < n.points.size(); ++i)
      if (std::hypot(n.points[i][0] - s[0], n.points[i][1] - s[1]) <= reach) {
        REQUIRE(n.p.add_residual_block(RayObs{}, s.data(), n.g.data(), n.points[i].data()).ok());
        seen[i] = 1;
      }
  for (std::size_t i = 0; i + 1 < 6; ++i) REQUIRE(n.p.add_residual_block(Baseline{}, n.stations[i].data(), n.stations[i + 1].data()).ok());
  for (std::size_t i = 0; i < n.points.size(); ++i)
    if (seen[i]) REQUIRE(n.p.set_elimination(n.points[i].data(), Elimination::kEliminate).ok());
}

void same(const detail::Structure& a, const detail::Structure& b) {
  CHECK(a.dense == b.dense);
  CHECK(a.s_size == b.s_size);
  CHECK(a.nf_dim == b.nf_dim);
  CHECK(a.diag_off == b.diag_off);
  CHECK(a.e_nb_begin == b.e_nb_begin);
  CHECK(a.e_res_begin == b.e_res_begin);
  CHECK(a.e_pair_begin == b.e_pair_begin);
  CHECK(a.e_nb == b.e_nb);
  CHECK(a.e_res == b.e_res);
  CHECK(a.e_slot_pos == b.e_slot_pos);
  CHECK(a.w_offset == b.w_offset);
  CHECK(a.w_size == b.w_size);
  CHECK(a.e_pair_off == b.e_pair_off);
  CHECK(a.ff_begin == b.ff_begin);
  CHECK(a.ff_off == b.ff_off);
  CHECK(a.ff_transposed == b.ff_transposed);
  REQUIRE(a.pairs.size() == b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    CHECK(a.pairs[i].a == b.pairs[i].a);
    CHECK(a.pairs[i].b == b.pairs[i].b);
    CHECK(a.pairs[i].off == b.pairs[i].off);
  }
}
}  // namespace

TEST_CASE("the dense / sparse choice of build_structure from the pattern alone matches the sparse build") {
  for (double reach : {30.0, 70.0, 200.0}) {
    CAPTURE(reach);
    Net n;
    make(n, reach);
    detail::Structure sp, de;
    REQUIRE(detail::build_structure(n.p, true, false, sp).ok());
    REQUIRE(detail::build_structure(n.p, true, true, de).ok());
    REQUIRE(!sp.dense);
    REQUIRE(de.dense);
    REQUIRE(sp.nf_dim == 39);  // 12 stations + g
    // the pattern's fill, both ways, against the std::map build
    CHECK(detail::structure_detail::sparse_s_size(sp) == sp.s_size);
    CHECK(detail::structure_detail::sparse_s_size(de) == sp.s_size);
    CHECK(detail::structure_detail::sparse_s_size(de, 0) == sp.s_size);  // sorted keys
    const double nf = sp.nf_dim, fill = 2.0 * static_cast<double>(sp.s_size) / (nf * nf);
    CAPTURE(fill);
    CHECK(fill > 0.1);
    if (reach < 50) CHECK(fill < 1.0);  // from 70 m on every station sees every point: S full
    for (int limit : {-1, 10, 19, 20, 30, 38, 39, 100})
      for (double want : {0.0, fill - 1e-9, fill + 1e-9, 0.25, 2.0}) {
        CAPTURE(limit);
        CAPTURE(want);
        // covariance()'s rule, on the sparse build
        const bool dense = sp.nf_dim <= limit || (sp.nf_dim <= 2.0 * limit && 2.0 * static_cast<double>(sp.s_size) >= want * nf * nf);
        detail::Structure st;
        REQUIRE(detail::build_structure(n.p, true, detail::DenseChoice{limit, want}, st).ok());
        CHECK(st.dense == dense);
        same(st, dense ? de : sp);
      }
  }
}

}  // namespace iso_tests_solve_structure_choice_test
