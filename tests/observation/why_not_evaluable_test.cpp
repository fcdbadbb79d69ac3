// why_not_evaluable of the observations that can return false (solve/observation.hpp, "Why not
// evaluable"): each names its cause and the offending value where operator() / evaluate say false,
// and is ok where they succeed; explain_observation adds the generic causes.
#include <doctest/doctest.h>

#include <array>
#include <string>

#include "iso/camera/models.hpp"
#include "iso/observation/distance.hpp"
#include "iso/observation/image_point.hpp"
#include "iso/observation/prior.hpp"
#include "iso/solve/observation.hpp"
#include "iso/solve/whitened.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_observation_why_not_evaluable_test {

namespace obs = iso::observation;
namespace cam = iso::camera;
using iso::core::StatusCode;

namespace {
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// camera 100 m above the origin, R = I (c looks along -z)
const double kX0[3] = {0.0, 0.0, 100.0};
const double kW[3] = {0.0, 0.0, 0.0};

template <class O>
iso::core::Status why(const O& o, const double* point, const double* params) {
  const double* p[4] = {kX0, kW, point, params};
  return o.why_not_evaluable(p);
}
template <class O>
bool evaluable(const O& o, const double* point, const double* params) {
  const double* p[4] = {kX0, kW, point, params};
  double r[2];
  return iso::solve::evaluate_observation(o, p, r, nullptr);
}
}  // namespace

TEST_CASE("why_not_evaluable: image points behind the camera give the camera's cause and the depth") {
  const double in_front[3] = {3.0, -2.0, 0.0}, behind[3] = {3.0, -2.0, 103.5};
  {
    obs::ImagePointBrown o;
    o.measured_mm = {1.0, -0.5};
    const double io[8] = {50.0, 0.01, -0.02, 0, 0, 0, 0, 0};
    CHECK(why(o, in_front, io).ok());
    REQUIRE_FALSE(evaluable(o, behind, io));
    const auto s = why(o, behind, io);
    CHECK(s.code() == StatusCode::kOutOfDomain);
    CHECK(contains(s.message(), "collinearity_brown: point behind the camera, N_z (value 3.5"));
    CHECK(contains(s.message(), "depth of the point in front of the camera -3.5 m"));
  }
  {
    obs::ImagePoint<cam::OpenCvCamera> o;
    o.measured = {2400.0, 1600.0};
    std::array<double, 16> k{};
    k[12] = 3300.0;
    k[13] = 3300.0;
    k[14] = 2400.0;
    k[15] = 1600.0;
    CHECK(why(o, in_front, k.data()).ok());
    REQUIRE_FALSE(evaluable(o, behind, k.data()));
    const auto s = why(o, behind, k.data());
    CHECK(s.code() == StatusCode::kOutOfDomain);
    CHECK(contains(s.message(), "point behind the camera, z (value -3.5"));
    CHECK(contains(s.message(), "depth of the point in front of the camera -3.5 m"));
    CHECK(contains(s.message(), "N in the camera frame c (3, -2, 3.5) m"));
    // through the whitening decorator
    auto w = iso::solve::Whitened<obs::ImagePoint<cam::OpenCvCamera>>::from_sigma(o, 0.5);
    REQUIRE(w.ok());
    const double* p[4] = {kX0, kW, behind, k.data()};
    CHECK(iso::solve::explain_observation(*w, p).message() == s.message());
  }
}

TEST_CASE("why_not_evaluable: outside a camera model's domain (fisheye angle, distortion parameter)") {
  {  // Kannala-Brandt: a point on the optical axis behind the camera is theta = pi
    obs::ImagePoint<cam::KannalaBrandtCamera> o;
    const double k[8] = {0.02, -0.01, 0.0, 0.0, 3300.0, 3300.0, 2400.0, 1600.0};
    const double on_axis_behind[3] = {0.0, 0.0, 150.0};
    const double beside[3] = {40.0, 0.0, 110.0};  // theta > 90 deg: still in the fisheye's domain
    CHECK(why(o, beside, k).ok());
    REQUIRE_FALSE(evaluable(o, on_axis_behind, k));
    const auto s = why(o, on_axis_behind, k);
    CHECK(s.code() == StatusCode::kOutOfDomain);
    CHECK(contains(s.message(), "equidistant: point on the -z axis (theta = pi)"));
    CHECK(contains(s.message(), "depth of the point in front of the camera -50 m"));
  }
  {  // FOV distortion with omega beyond pi
    obs::ImagePoint<cam::FovCamera> o;
    const double k[5] = {3.5, 3300.0, 3300.0, 2400.0, 1600.0};
    const double pt[3] = {3.0, -2.0, 0.0};
    REQUIRE_FALSE(evaluable(o, pt, k));
    const auto s = why(o, pt, k);
    CHECK(s.code() == StatusCode::kOutOfDomain);
    CHECK(contains(s.message(), "fov: field of view omega (value 3.5; valid: |omega| < pi)"));
  }
}

TEST_CASE("why_not_evaluable: ComponentPrior index and Distance coincident points") {
  obs::ComponentPrior<4> cp;
  cp.index = -1;
  const double x[4] = {1, 2, 3, 4};
  const double* px[1] = {x};
  double r[1];
  REQUIRE_FALSE(cp.evaluate(x, r, nullptr));
  CHECK(cp.why_not_evaluable(px).code() == StatusCode::kInvalidArgument);
  CHECK(contains(cp.why_not_evaluable(px).message(), "component index -1 outside [0, 4)"));
  cp.index = 2;
  CHECK(cp.why_not_evaluable(px).ok());
  CHECK(iso::solve::explain_observation(cp, px).ok());

  const obs::Distance d{2.0};
  const double a[3] = {1.0, 2.0, 3.0}, b[3] = {1.0, 2.0, 3.0}, c[3] = {1.0, 2.0, 5.0};
  const double* pab[2] = {a, b};
  const double* pac[2] = {a, c};
  const auto s = d.why_not_evaluable(pab);
  CHECK(s.code() == StatusCode::kOutOfDomain);
  CHECK(contains(s.message(), "coincident points, |X_b - X_a|^2 = 0"));
  CHECK(contains(s.message(), "X_a = (1, 2, 3) m"));
  CHECK(d.why_not_evaluable(pac).ok());
  // differences whose square underflows are coincident too
  const double e[3] = {1.0 + 2.220446049250313e-16, 2.0, 3.0};
  const double tiny_a[3] = {0.0, 0.0, 0.0}, tiny_b[3] = {1e-170, 0.0, 0.0};
  const double* pt[2] = {tiny_a, tiny_b};
  const double* pe[2] = {a, e};
  CHECK(d.why_not_evaluable(pe).ok());
  CHECK_FALSE(d.why_not_evaluable(pt).ok());
  CHECK(contains(d.why_not_evaluable(pt).message(), "difference (1e-170, 0, 0) m"));
}

}  // namespace iso_tests_observation_why_not_evaluable_test
