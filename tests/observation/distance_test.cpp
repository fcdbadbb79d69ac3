// observation::Distance (scale bar / measured distance): value against the Euclidean norm, the
// analytic Jacobian against central differences and the templated operator(), the domain.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "iso/observation/distance.hpp"
#include "tests/support/numeric_diff.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_distance_test {

namespace obs = iso::observation;

TEST_CASE("observation: distance residual, analytic Jacobian against central differences") {
  const obs::Distance d{2.5};
  const double a[3] = {1.0, -2.0, 0.5}, b[3] = {2.2, -0.4, 1.9};
  const double truth = std::sqrt(1.2 * 1.2 + 1.6 * 1.6 + 1.4 * 1.4) - 2.5;
  double r = 0, ja[3], jb[3];
  REQUIRE(d.evaluate(a, b, &r, ja, jb));
  CHECK(r == doctest::Approx(truth).epsilon(1e-15));
  double r2 = 0;
  REQUIRE(d(a, b, &r2));
  CHECK(r2 == doctest::Approx(r).epsilon(1e-15));
  auto f = [&](const double* x, double* out) { (void)d(x, x + 3, out); };
  const auto num = iso::test::central_diff(f, {a[0], a[1], a[2], b[0], b[1], b[2]}, 1);
  CHECK(iso::test::max_rel_diff(ja, num.data(), 3) < 1e-8);
  CHECK(iso::test::max_rel_diff(jb, num.data() + 3, 3) < 1e-8);
  // unit vector: |d r / d X_b| = 1, and the two Jacobians are opposite
  CHECK(std::sqrt(jb[0] * jb[0] + jb[1] * jb[1] + jb[2] * jb[2]) == doctest::Approx(1.0).epsilon(1e-14));
  for (int k = 0; k < 3; ++k) CHECK(ja[k] == -jb[k]);
  // coincident points: not evaluable (the direction is undefined)
  CHECK_FALSE(d.evaluate(a, a, &r, ja, jb));
  CHECK_FALSE(d(a, a, &r));
}
}  // namespace iso_tests_observation_distance_test
