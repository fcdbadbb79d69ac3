#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "iso/frames/direct_georeferencing.hpp"
#include "iso/frames/elevation_grid.hpp"
#include "iso/frames/lever_arm.hpp"
#include "iso/lie/opk.hpp"
#ifdef ISO_TEST_HAVE_CERES
#include <ceres/jet.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_direct_georeferencing_test {

namespace fr = iso::frames;
using fr::Body;
using fr::Camera;
using fr::Mapping;

namespace {
constexpr double kC = 15.8777;  // principal distance [mm], CR2 (THESIS-NOTES §9)

// Collinearity (eq 4.2.1, THESIS-NOTES §3) written out independently: N = R^T (X - X0),
// x = x0 - c N_x / N_z, y = y0 - c N_y / N_z (no distortion, principal point at 0).
Eigen::Vector2d collinearity(const Eigen::Matrix3d& R_mc, const Eigen::Vector3d& X0, const Eigen::Vector3d& X) {
  const Eigen::Vector3d n = R_mc.transpose() * (X - X0);
  return {-kC * n.x() / n.z(), -kC * n.y() / n.z()};
}

fr::Transform<Mapping, Camera> make_eo() {
  return fr::Transform<Mapping, Camera>(fr::Rotation<Mapping, Camera>(iso::lie::from_opk(0.03, -0.02, 1.1)),
                                 fr::Point<Mapping>(500.0, 800.0, 650.0));
}

// A hilly synthetic DEM: h = 420 + 25 sin(x/70) cos(y/90), 5 m spacing, north-up.
fr::ElevationGrid hills(double dx = 5.0) {
  const int cols = 241, rows = 241;
  const double x0 = 0.0, y0 = 1200.0, dy = -dx;
  std::vector<double> h;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double x = x0 + j * dx, y = y0 + i * dy;
      h.push_back(420 + 25 * std::sin(x / 70) * std::cos(y / 90));
    }
  return *fr::ElevationGrid::create(x0, y0, dx, dy, cols, rows, h);
}
}  // namespace

TEST_CASE("direct georeferencing: a simulated image point maps back to its ground point at a given height") {
  const auto eo = make_eo();
  const Eigen::Vector3d ground(540.0, 760.0, 412.5);
  const Eigen::Vector2d xy = collinearity(eo.rotation().matrix(), eo.translation(), ground);
  const auto ray = fr::image_ray(eo, fr::image_vector(xy.x(), xy.y(), 0.0, 0.0, kC));
  const auto g = fr::intersect_height(ray, 412.5);
  REQUIRE(g.ok());
  CHECK((g->point.xyz - ground).norm() < 1e-9);
  // scale: distance ratio ground / image vector (image vector in mm, ground in m)
  const double image_len = std::sqrt(xy.squaredNorm() + kC * kC);
  CHECK(g->scale == doctest::Approx((ground - eo.translation()).norm() / image_len).epsilon(1e-12));
}

TEST_CASE("direct georeferencing: the eq 2.6.3 form from navigation quantities equals the EO form") {
  // R_b^m for an ENU-like mapping frame: a NED-like attitude followed by the ENU/NED axis swap
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const fr::Rotation<Mapping, Body> r_mb(enu_from_ned * iso::lie::from_opk(0.01, 0.02, -0.7));
  const auto r_cb = fr::camera_from_body(fr::nadir_mounting(), 0.001, -0.002, 0.003);
  const fr::Point<Mapping> imu(100.0, 200.0, 300.0);
  const fr::Vector<Body> a_b(0.1, -0.2, 0.05);  // IMU -> projection centre
  const auto r_c = fr::image_vector(3.1, -2.2, 0.0, 0.0, kC);
  const auto ray = fr::image_ray(imu, r_mb, r_cb, a_b, r_c);
  // EO form: X0 = r_IMU + R_b^m a^b, R_c^m = R_b^m R_c^b
  const fr::Transform<Mapping, Camera> eo(r_mb * r_cb.inverse(), imu + r_mb * a_b);
  const auto ray2 = fr::image_ray(eo, r_c);
  CHECK((ray.origin.xyz - ray2.origin.xyz).norm() < 1e-12);
  CHECK((ray.direction.xyz - ray2.direction.xyz).norm() < 1e-12);
  // eq 2.6.3 directly: r^m = r_IMU + R_b^m [s R_c^b r^c + a^b]
  const auto g = fr::intersect_height(ray, 120.0);
  REQUIRE(g.ok());
  const Eigen::Vector3d direct = imu.xyz + r_mb.matrix() * (g->scale * (r_cb.matrix().transpose() * r_c.xyz) + a_b.xyz);
  CHECK((direct - g->point.xyz).norm() < 1e-10);
  CHECK(direct.z() == doctest::Approx(120.0));
}

TEST_CASE("direct georeferencing: tilted plane, parallel ray and ground behind the camera") {
  const auto eo = make_eo();
  const fr::Point<Mapping> on_plane(500.0, 800.0, 400.0);
  const fr::Vector<Mapping> normal(0.2, -0.1, 1.0);
  const auto ray = fr::image_ray(eo, fr::image_vector(-5.0, 4.0, 0.0, 0.0, kC));
  const auto g = fr::intersect_plane(ray, on_plane, normal);
  REQUIRE(g.ok());
  CHECK(std::abs(normal.xyz.dot(g->point.xyz - on_plane.xyz)) < 1e-9);
  CHECK(((g->point - ray.origin).xyz.normalized() - ray.direction.xyz.normalized()).norm() < 1e-12);
  // horizontal ray: parallel to the horizontal plane
  const fr::Ray<double> flat{fr::Point<Mapping>(0, 0, 100), fr::Vector<Mapping>(1, 0, 0)};
  CHECK(fr::intersect_height(flat, 0.0).status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(fr::intersect_height(flat, 0.0).status().message().find("parallel") != std::string::npos);
  // ground above the camera for a downward ray: behind it
  const auto behind = fr::intersect_height(ray, 900.0);
  CHECK(behind.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(behind.status().message().find("behind") != std::string::npos);
}

TEST_CASE("direct georeferencing: DEM intersection recovers a simulated ground point (both methods)") {
  const fr::ElevationGrid dem = hills();
  const auto eo = make_eo();
  for (const Eigen::Vector2d& xy_ground : {Eigen::Vector2d(540.0, 760.0), Eigen::Vector2d(402.3, 911.7),
                                          Eigen::Vector2d(611.0, 655.5)}) {
    const Eigen::Vector3d ground(xy_ground.x(), xy_ground.y(), *dem.height_at(xy_ground.x(), xy_ground.y()));
    const Eigen::Vector2d xy = collinearity(eo.rotation().matrix(), eo.translation(), ground);
    const auto ray = fr::image_ray(eo, fr::image_vector(xy.x(), xy.y(), 0.0, 0.0, kC));
    const auto first = fr::intersect_dem(ray, dem);
    REQUIRE(first.ok());
    CHECK((first->point.xyz - ground).norm() < 1e-8);
    fr::DemIntersectionOptions opt;
    opt.method = fr::DemIntersection::kIterativeScale;
    const auto iter = fr::intersect_dem(ray, dem, opt);
    REQUIRE(iter.ok());
    CHECK((iter->point.xyz - ground).norm() < 1e-8);
    CHECK(iter->iterations > 1);
  }
}

TEST_CASE("direct georeferencing: DEM failures give statuses, the marching method handles steep terrain") {
  const fr::ElevationGrid dem = hills();
  const auto eo = make_eo();
  // upward ray
  const fr::Ray<double> up{eo.origin_of_from(), fr::Vector<Mapping>(0.1, 0.0, 1.0)};
  CHECK(fr::intersect_dem(up, dem).status().code() == iso::core::StatusCode::kOutOfDomain);
  // ray pointing away from the DEM area
  const fr::Ray<double> away{fr::Point<Mapping>(-100.0, 500.0, 600.0), fr::Vector<Mapping>(-1.0, 0.0, -0.1)};
  const auto miss = fr::intersect_dem(away, dem);
  CHECK(miss.status().code() == iso::core::StatusCode::kOutOfDomain);
  CHECK(miss.status().message().find("misses") != std::string::npos);
  // shallow ray that leaves the DEM above the terrain
  // at y = 45 pi the hills vanish (cos = 0): flat terrain at 420 m, the ray stays above it
  const fr::Ray<double> shallow{fr::Point<Mapping>(600.0, 45 * 3.141592653589793, 425.0),
                                fr::Vector<Mapping>(1.0, 0.0, -0.001)};
  const auto leaves = fr::intersect_dem(shallow, dem);
  CHECK(leaves.status().message().find("leaves the DEM") != std::string::npos);
  // a steep ramp (slope 2) seen under 45 deg: the fixed-point scale iteration diverges
  std::vector<double> ramp;
  for (int i = 0; i < 101; ++i)
    for (int j = 0; j < 101; ++j) ramp.push_back(2.0 * j);
  const auto steep = fr::ElevationGrid::create(0, 0, 1, 1, 101, 101, ramp);
  REQUIRE(steep.ok());
  const fr::Ray<double> oblique{fr::Point<Mapping>(0.0, 50.0, 250.0), fr::Vector<Mapping>(1.0, 0.0, -1.0)};
  fr::DemIntersectionOptions opt;
  opt.method = fr::DemIntersection::kIterativeScale;
  const auto diverged = fr::intersect_dem(oblique, *steep, opt);
  CHECK_FALSE(diverged.ok());
  // first-surface marching: 250 - s = 2 s  ->  s = 250/3
  const auto hit = fr::intersect_dem(oblique, *steep);
  REQUIRE(hit.ok());
  CHECK(hit->point.xyz.x() == doctest::Approx(250.0 / 3).epsilon(1e-12));
  CHECK(hit->point.xyz.z() == doctest::Approx(500.0 / 3).epsilon(1e-12));
}

TEST_CASE("direct georeferencing: first surface hit is the visible one on a ridge") {
  // a ridge of height 100 at x in [40, 60] on flat ground at 0: the ray hits the near flank; the
  // fixed-point iteration (started at the ground height below the camera) jumps beyond the ridge.
  std::vector<double> h;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 101; ++j) h.push_back((j >= 40 && j <= 60) ? 100.0 : 0.0);
  const auto dem = fr::ElevationGrid::create(0, 0, 1, 10, 101, 11, h);
  REQUIRE(dem.ok());
  const fr::Ray<double> ray{fr::Point<Mapping>(0.0, 50.0, 140.0), fr::Vector<Mapping>(1.0, 0.0, -1.1)};
  const auto g = fr::intersect_dem(ray, *dem);
  REQUIRE(g.ok());
  // the ray is at z = 140 - 1.1 x; the flank rises from 0 at x = 39 to 100 at x = 40:
  // 140 - 1.1 x = 100 (x - 39)  ->  x = 4040 / 101.1
  CHECK(g->point.xyz.x() == doctest::Approx(4040.0 / 101.1).epsilon(1e-12));
  fr::DemIntersectionOptions opt;
  opt.method = fr::DemIntersection::kIterativeScale;
  CHECK(fr::intersect_dem(ray, *dem, opt).status().code() == iso::core::StatusCode::kOutOfDomain);
}

#ifdef ISO_TEST_HAVE_CERES
TEST_CASE("direct georeferencing: plane intersection runs with ceres Jet") {
  using J = ceres::Jet<double, 1>;
  const fr::Ray<J> ray{fr::Point<Mapping, J>(J(0), J(0), J(100.0, 0)), fr::Vector<Mapping, J>(J(0.1), J(0), J(-1))};
  const auto g = fr::intersect_height(ray, J(0.0));
  REQUIRE(g.ok());
  CHECK(g->point.xyz.x().a == doctest::Approx(10.0));
  CHECK(g->point.xyz.x().v[0] == doctest::Approx(0.1));  // d x / d z0
}
#endif
}  // namespace iso_tests_frames_direct_georeferencing_test
