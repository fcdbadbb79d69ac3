// Why a residual is not evaluable: Problem::explain, the failing residual id of the linearisation
// (the smallest, whatever the thread count), Summary::failed_residual and the messages of solve,
// covariance, statistics and the datum check naming the residual, its type, the cause and the value;
// sigmas whose whitening factor would overflow or whose weight would underflow rejected when the
// observation is made; a huge but finite residual (a GCP at Z = 1e20).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "iso/camera/models.hpp"
#include "iso/observation/distance.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/observation/prior.hpp"
#include "iso/solve.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_explain_test {

using namespace iso::solve;
namespace obs = iso::observation;
namespace cam = iso::camera;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

SolverOptions quiet(int threads = 1) {
  SolverOptions o;
  o.num_threads = threads;
  o.max_iterations = 20;
  return o;
}

using Pinhole = obs::ImagePoint<cam::PinholeCamera>;

// A nadir camera (R = I: c looks along -z) 100 m above ground points, fixed pose and intrinsics;
// free points with an image observation each (sigma 1 px) and a GCP each (sigma 0.05 m), in that
// order: point i has the GCP residual 2 i and the image residual 2 i + 1.
struct Block {
  std::array<double, 3> x0{0.0, 0.0, 100.0}, w{0.0, 0.0, 0.0};
  std::array<double, 4> k{1000.0, 1000.0, 500.0, 400.0};  // fx fy cx cy
  std::vector<std::array<double, 3>> points;
  Problem problem;
  std::vector<ResidualId> image_ids, gcp_ids;

  explicit Block(int n) {
    for (int i = 0; i < n; ++i) points.push_back({-20.0 + 8.0 * (i % 6), -15.0 + 7.0 * (i / 6), 0.5 * (i % 3)});
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto& p = points[i];
      obs::GroundControlPoint gcp;
      gcp.observed = {p[0] + 0.01, p[1] - 0.02, p[2] + 0.03};
      auto g = Whitened<obs::GroundControlPoint>::from_sigma(gcp, 0.05);
      REQUIRE(g.ok());
      auto gid = problem.add_residual_block(*g, p.data());
      REQUIRE(gid.ok());
      gcp_ids.push_back(*gid);
      Pinhole ip;
      // perspective of the CV frame (x right, y down, +z forward) = c flipped about x
      const double depth = x0[2] - p[2];
      ip.measured = {k[2] + k[0] * (p[0] - x0[0]) / depth + 0.3, k[3] - k[1] * (p[1] - x0[1]) / depth - 0.2};
      auto wi = Whitened<Pinhole>::from_sigma(ip, 1.0);
      REQUIRE(wi.ok());
      auto iid = problem.add_residual_block(*wi, x0.data(), w.data(), p.data(), k.data());
      REQUIRE(iid.ok());
      image_ids.push_back(*iid);
    }
    REQUIRE(problem.set_constant(x0.data()).ok());
    REQUIRE(problem.set_constant(w.data()).ok());
    REQUIRE(problem.set_constant(k.data()).ok());
  }
};

// A chain of n + 1 points with a distance between neighbours (residual i: points i and i + 1);
// point i + 1 moved onto point i for every i in `coincident`.
struct Chain {
  std::vector<std::array<double, 3>> points;
  Problem problem;
  Chain(int n, const std::vector<int>& coincident) {
    for (int i = 0; i <= n; ++i) points.push_back({1.0 * i, 0.5 * (i % 2), 0.0});
    for (int i : coincident) points[static_cast<std::size_t>(i) + 1] = points[static_cast<std::size_t>(i)];
    for (int i = 0; i < n; ++i) {
      const double d = i % 2 ? 1.1 : 1.2;
      auto o = Whitened<obs::Distance>::from_sigma(obs::Distance{d}, 0.001);
      REQUIRE(o.ok());
      REQUIRE(problem.add_residual_block(*o, points[static_cast<std::size_t>(i)].data(),
                                         points[static_cast<std::size_t>(i) + 1].data())
                  .ok());
    }
    REQUIRE(problem.set_constant(points[0].data()).ok());
  }
};

// Returns false without saying why (no why_not_evaluable): the generic cause.
struct Mute {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<2>>;
  template <class T>
  bool operator()(const T* x, T* r) const {
    if (iso::core::value_of(x[0]) > 5.0) return false;
    r[0] = x[0];
    r[1] = x[1];
    return true;
  }
};
// Evaluable, but its second component is not finite for x[1] < 0.
struct NanTail {
  static constexpr int kNumResiduals = 2;
  using Blocks = std::tuple<iso::core::Block<2>>;
  template <class T>
  bool operator()(const T* x, T* r) const {
    using std::sqrt;
    r[0] = x[0];
    r[1] = sqrt(x[1]);
    return true;
  }
};
static_assert(kHasWhyNotEvaluable<obs::Distance>);
static_assert(kHasWhyNotEvaluable<Pinhole>);
static_assert(kHasWhyNotEvaluable<obs::ImagePointBrown>);
static_assert(kHasWhyNotEvaluable<obs::ComponentPrior<3>>);
static_assert(kHasWhyNotEvaluable<Whitened<Mute>>);
static_assert(!kHasWhyNotEvaluable<Mute>);
static_assert(!kHasWhyNotEvaluable<obs::GroundControlPoint>);

}  // namespace

TEST_CASE("explain: a point behind the camera at the initial values names residual, type, cause and depth") {
  Block b(12);
  b.points[7][2] = 103.2;  // 3.2 m above the camera: depth -3.2 m
  const ResidualId bad = b.image_ids[7];
  const iso::core::Status why = b.problem.explain(bad);
  CHECK(why.code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(contains(why.message(), "residual " + std::to_string(bad) + " ("));
  CHECK(contains(why.message(), "ImagePoint<"));
  CHECK(contains(why.message(), "point behind the camera"));
  CHECK(contains(why.message(), "depth of the point in front of the camera -3.2"));
  CHECK(contains(why.message(), "; blocks #"));
  CHECK(b.problem.explain(b.image_ids[3]).ok());
  CHECK(b.problem.explain(b.gcp_ids[7]).ok());
  CHECK(b.problem.explain(-1).code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(b.problem.explain(b.problem.num_residual_blocks()).code() == iso::core::StatusCode::kInvalidArgument);

  for (bool gn : {true, false}) {
    CAPTURE(gn);
    const Summary s = gn ? solve(b.problem, GaussNewton<linear::SchurDense>{quiet()})
                         : solve(b.problem, LevenbergMarquardt<linear::SchurSparse>{quiet()});
    CHECK(s.termination == Termination::kFailure);
    CHECK(s.failed_residual == bad);
    CHECK(s.status.code() == iso::core::StatusCode::kNumericalFailure);
    CHECK(contains(s.message, "the residuals are not evaluable at the initial values: residual " + std::to_string(bad) +
                                  " (Whitened<ImagePoint<"));
    CHECK(contains(s.message, "point behind the camera"));
    CHECK(contains(s.message, "-3.2"));
  }
  // the stochastic output and the datum check say the same
  auto st = statistics(b.problem);
  REQUIRE_FALSE(st.ok());
  CHECK(contains(st.status().message(), "statistics: the residuals are not evaluable at the current values: residual " +
                                            std::to_string(bad)));
  CHECK(contains(st.status().message(), "point behind the camera"));
  auto cv = covariance(b.problem, {b.points[0].data()});
  REQUIRE_FALSE(cv.ok());
  CHECK(contains(cv.status().message(), "residual " + std::to_string(bad) + " ("));
  const DatumReport dr = datum_report(b.problem);
  CHECK(dr.failed_residual == bad);
  CHECK(contains(dr.status.message(), "datum check: the residuals are not evaluable at the current values: residual " +
                                          std::to_string(bad)));
}

TEST_CASE("explain: the smallest failing residual id, the same with 1 and 2 threads") {
  // 3000 distances = three chunks of the linearisation (1024 residual blocks each); coincident
  // points in the last two chunks, the first failure of chunk 2 (2100) before that of chunk 1 (1500)
  // in no order a thread could see first
  const std::vector<int> coincident{2500, 2100, 1500, 1700};
  for (bool gn : {true, false})
    for (int threads : {1, 2}) {
      CAPTURE(gn);
      CAPTURE(threads);
      Chain c(3000, coincident);
      const Summary s = gn ? solve(c.problem, GaussNewton<linear::SparseCholesky>{quiet(threads)})
                           : solve(c.problem, LevenbergMarquardt<linear::SparseCholesky>{quiet(threads)});
      CHECK(s.failed_residual == 1500);
      CHECK(contains(s.message, "residual 1500 (Whitened<Distance>): Distance: coincident points"));
      CHECK(contains(s.message, "|X_b - X_a|^2 = 0"));
      CHECK(contains(s.message, "X_a = (1500, 0, 0) m"));
      auto cov = covariance(c.problem, {c.points[5].data()}, CovarianceOptions{threads});
      REQUIRE_FALSE(cov.ok());
      CHECK(contains(cov.status().message(), "residual 1500 ("));
      CHECK(datum_report(c.problem, threads).failed_residual == 1500);
    }
}

TEST_CASE("explain: ComponentPrior index out of range, and the generic causes without why_not_evaluable") {
  std::array<double, 3> x{1.0, 2.0, 3.0};
  std::array<double, 2> y{6.0, 1.0}, z{1.0, -4.0};
  Problem p;
  obs::ComponentPrior<3> cp;
  cp.index = 5;
  cp.observed = 1.0;
  REQUIRE(p.add_residual_block(*Whitened<obs::ComponentPrior<3>>::from_sigma(cp, 0.1), x.data()).ok());
  REQUIRE(p.add_residual_block(*Whitened<Mute>::from_sigma(Mute{}, 1.0), y.data()).ok());
  REQUIRE(p.add_residual_block(*Whitened<NanTail>::from_sigma(NanTail{}, 0.5), z.data()).ok());

  const auto e0 = p.explain(0);
  CHECK(e0.code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(contains(e0.message(), "residual 0 (Whitened<ComponentPrior<3>>): ComponentPrior: component index 5 outside [0, 3)"));
  CHECK(contains(e0.message(), "blocks #0 (1, 2, 3)"));
  const auto e1 = p.explain(1);
  CHECK(contains(e1.message(), "residual 1 ("));
  CHECK(contains(e1.message(), "Mute"));
  CHECK(contains(e1.message(), "returned false"));
  CHECK(contains(e1.message(), "no why_not_evaluable"));
  const auto e2 = p.explain(2);
  CHECK(contains(e2.message(), "residual 2 ("));
  CHECK(contains(e2.message(), "residual component 1 is not finite ("));
  CHECK(contains(e2.message(), "nan)"));
  CHECK(contains(e2.message(), "blocks #2 (1, -4)"));

  const Summary s = solve(p, LevenbergMarquardt<linear::DenseLdlt>{quiet()});
  CHECK(s.failed_residual == 0);
  CHECK(contains(s.message, "component index 5"));
}

TEST_CASE("explain: f = 1e300 and a huge GCP: non-finite whitened values are named, finite huge ones are solved or named") {
  {  // f = 1e300: every pixel ~1e299, the squared norm overflows
    Block b(6);
    b.k = {1e300, 1e300, 500.0, 400.0};
    const Summary s = solve(b.problem, GaussNewton<linear::SchurDense>{quiet()});
    CHECK(s.termination == Termination::kFailure);
    CHECK(s.failed_residual == b.image_ids[0]);
    CHECK(contains(s.message, "residual " + std::to_string(b.image_ids[0]) + " (Whitened<ImagePoint<"));
    CHECK(contains(s.message, "squared norm of the whitened residual overflows"));
    CHECK(contains(s.message, "#3 (1e+300, 1e+300, 500, 400)"));
  }
  {  // a sigma that is fine, a value whose whitening overflows: 1e300 m / 1e-10 m
    std::array<double, 3> x{0.0, 0.0, 0.0};
    Problem p;
    obs::GroundControlPoint gcp;
    gcp.observed = {0.0, 0.0, 1e300};
    REQUIRE(p.add_residual_block(*Whitened<obs::GroundControlPoint>::from_sigma(gcp, 1e-10), x.data()).ok());
    const auto e = p.explain(0);
    CHECK(e.code() == iso::core::StatusCode::kNumericalFailure);
    CHECK(contains(e.message(), "residual 0 (Whitened<EuclideanPrior<3>>): whitened residual component 2 is not finite"));
    CHECK(contains(e.message(), "-1e+300"));
    const Summary s = solve(p, GaussNewton<linear::DenseLdlt>{quiet()});
    CHECK(s.failed_residual == 0);
    CHECK(contains(s.message, "whitened residual component 2 is not finite"));
  }
  {  // GCP Z = 1e20 with 5 cm: finite (|W r| ~ 2e21), evaluable; the adjustment must not end in silence
    Block b(12);
    obs::GroundControlPoint gcp;
    gcp.observed = {b.points[4][0], b.points[4][1], 1e20};
    REQUIRE(b.problem.add_residual_block(*Whitened<obs::GroundControlPoint>::from_sigma(gcp, 0.05), b.points[4].data()).ok());
    CHECK(b.problem.explain(b.problem.num_residual_blocks() - 1).ok());
    for (bool gn : {true, false}) {
      CAPTURE(gn);
      Block c(12);
      REQUIRE(c.problem.add_residual_block(*Whitened<obs::GroundControlPoint>::from_sigma(gcp, 0.05), c.points[4].data()).ok());
      const Summary s = gn ? solve(c.problem, GaussNewton<linear::SchurDense>{quiet()})
                           : solve(c.problem, LevenbergMarquardt<linear::SchurDense>{quiet()});
      // GN: every halving of the first step puts point 4 behind the camera: fails naming the image
      // residual. LM: every step short enough to be evaluable changes the cost 2e42 below its
      // rounding, the steps shrink to the tolerance: fails naming the GCP, 4e21 sigma.
      CHECK(s.termination == Termination::kFailure);
      CHECK(s.status.code() == iso::core::StatusCode::kNumericalFailure);
      const ResidualId gcp_id = c.problem.num_residual_blocks() - 1;
      if (gn) {
        CHECK(s.failed_residual == c.image_ids[4]);
        CHECK(contains(s.message, "no Gauss-Newton step is evaluable"));
        CHECK(contains(s.message, "residual " + std::to_string(c.image_ids[4]) + " (Whitened<ImagePoint<"));
        CHECK(contains(s.message, "point behind the camera"));
      } else {
        CHECK(s.failed_residual == gcp_id);
        CHECK(contains(s.message, "residual " + std::to_string(gcp_id) + " (Whitened<EuclideanPrior<3>>) is |W r| = 2e+21"));
        CHECK(contains(s.message, "a gross error or a unit mistake"));
      }
      CHECK(c.points[4][2] == doctest::Approx(0.5).epsilon(1e-6));  // about the initial values
    }
  }
}

TEST_CASE("Whitened: a sigma whose whitening factor overflows or whose weight underflows is rejected") {
  obs::GroundControlPoint gcp;
  auto tiny = Whitened<obs::GroundControlPoint>::from_sigmas(gcp, Eigen::Vector3d(0.01, 4e-324, 0.01));
  REQUIRE_FALSE(tiny.ok());
  CHECK(tiny.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(contains(tiny.status().message(), "sigma[1] = 5e-324"));
  CHECK(contains(tiny.status().message(), "1/sigma = inf of component 1 overflows"));
  auto small = Whitened<obs::GroundControlPoint>::from_sigma(gcp, 1e-160);  // 1/sigma fine, weight 1e320 inf
  REQUIRE_FALSE(small.ok());
  CHECK(contains(small.status().message(), "sigma[0] = 1e-160"));
  CHECK(contains(small.status().message(), "overflows"));
  auto huge = Whitened<obs::GroundControlPoint>::from_sigmas(gcp, Eigen::Vector3d(0.01, 0.01, 1e200));
  REQUIRE_FALSE(huge.ok());
  CHECK(contains(huge.status().message(), "sigma[2] = 1e+200"));
  CHECK(contains(huge.status().message(), "the weight 1/sigma^2 = 0 of component 2 underflows"));
  auto denormal_weight = Whitened<obs::GroundControlPoint>::from_sigma(gcp, 1e155);  // weight 1e-310: denormal
  REQUIRE_FALSE(denormal_weight.ok());
  CHECK(contains(denormal_weight.status().message(), "underflows"));
  // the bounds themselves are usable
  CHECK(Whitened<obs::GroundControlPoint>::from_sigma(gcp, 1e-150).ok());
  CHECK(Whitened<obs::GroundControlPoint>::from_sigma(gcp, 1e150).ok());
  CHECK(Whitened<obs::GroundControlPoint>::from_sigma(gcp, -1.0).status().code() == iso::core::StatusCode::kInvalidArgument);
  // a full covariance with a denormal variance
  Eigen::Matrix3d q = Eigen::Matrix3d::Identity() * 1e-4;
  q(1, 1) = 1e-320;
  auto cov = Whitened<obs::GroundControlPoint>::from_covariance(gcp, q);
  REQUIRE_FALSE(cov.ok());
  CHECK(contains(cov.status().message(), "covariance[1][1] = 1e-320"));
  CHECK(contains(cov.status().message(), "overflows"));
}

}  // namespace iso_tests_solve_explain_test
