#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "iso/report/ply_export.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_ply_export_test {

namespace rep = iso::report;
namespace m = iso::method;

namespace {
constexpr double kPi = 3.14159265358979323846;

// R = rotation about z by 30 deg then about x by 20 deg; C = R diag(9, 4, 1) 1e-4 R^T (sigmas 3, 2, 1 cm).
Eigen::Matrix3d rot() {
  return (Eigen::AngleAxisd(20 * kPi / 180, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(30 * kPi / 180, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}
Eigen::Matrix3d cov() { return rot() * Eigen::Vector3d(9e-4, 4e-4, 1e-4).asDiagonal() * rot().transpose(); }

m::OrientationResult small_block() {
  m::OrientationResult r;
  m::Image im;
  im.id = "img0";
  im.x0_in_m = Eigen::Vector3d(1, 2, 3);
  im.strip = 2;
  r.adjusted.images.push_back(im);
  r.eo_precision.resize(1);
  r.eo_precision[0].sigma_x0_m = Eigen::Vector3d(0.01, 0.02, 0.03);
  auto add = [&](const char* id, m::PointRole role, Eigen::Vector3d x, bool est) {
    m::ObjectPoint p;
    p.id = id;
    p.role = role;
    p.x_in_m = x;
    p.reference_in_m = x;
    p.has_estimate = est;
    r.adjusted.points.push_back(p);
  };
  add("t0", m::PointRole::kTie, {10, 20, 30}, true);
  add("gcp", m::PointRole::kControl, {0, 0, 0}, true);
  add("chp", m::PointRole::kCheck, {5, 5, 5}, false);
  add("t_lost", m::PointRole::kTie, {0, 0, 0}, false);  // not estimated: not exported
  r.point_precision.resize(4);
  r.point_precision[0].covariance_m2 = cov();
  return r;
}

struct Ply {
  std::vector<std::string> header;
  std::vector<std::vector<double>> vertices;
  std::vector<std::vector<int>> faces;
  int nv = -1, nf = 0;
};
Ply parse(const std::string& s) {
  Ply p;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line) && line != "end_header") {
    p.header.push_back(line);
    if (line.rfind("element vertex ", 0) == 0) p.nv = std::stoi(line.substr(15));
    if (line.rfind("element face ", 0) == 0) p.nf = std::stoi(line.substr(13));
  }
  for (int k = 0; k < p.nv && std::getline(in, line); ++k) {
    std::istringstream l(line);
    std::vector<double> v;
    double x;
    while (l >> x) v.push_back(x);
    p.vertices.push_back(v);
  }
  for (int k = 0; k < p.nf && std::getline(in, line); ++k) {
    std::istringstream l(line);
    std::vector<int> f;
    int x;
    while (l >> x) f.push_back(x);
    p.faces.push_back(f);
  }
  return p;
}
Eigen::Vector3d xyz(const std::vector<double>& v, int off = 0) { return {v[off], v[off + 1], v[off + 2]}; }
}  // namespace

TEST_CASE("ply export: error ellipsoid of a known covariance has the closed-form axes") {
  auto e = rep::error_ellipsoid(cov(), 10.0);
  REQUIRE(e.ok());
  CHECK(e->semi_axes_m.x() == doctest::Approx(0.3));
  CHECK(e->semi_axes_m.y() == doctest::Approx(0.2));
  CHECK(e->semi_axes_m.z() == doctest::Approx(0.1));
  for (int k = 0; k < 3; ++k) CHECK(std::abs(e->axes.col(k).dot(rot().col(k))) == doctest::Approx(1.0));
  CHECK(e->axes.determinant() == doctest::Approx(1.0));
  // 2 x 2 block [[a, b], [b, a]]: eigenvalues a +- b along (1, +-1) / sqrt 2
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  c << 5e-4, 3e-4, 0, 3e-4, 5e-4, 0, 0, 0, 1e-4;
  e = rep::error_ellipsoid(c);
  REQUIRE(e.ok());
  CHECK(e->semi_axes_m.x() == doctest::Approx(std::sqrt(8e-4)));
  CHECK(e->semi_axes_m.y() == doctest::Approx(std::sqrt(2e-4)));
  CHECK(e->semi_axes_m.z() == doctest::Approx(1e-2));
  CHECK(std::abs(e->axes(0, 0)) == doctest::Approx(std::sqrt(0.5)));
  CHECK(e->axes(0, 0) * e->axes(1, 0) > 0);  // (1, 1) direction
  // domain errors
  CHECK_FALSE(rep::error_ellipsoid(cov(), 0.0).ok());
  Eigen::Matrix3d bad = cov();
  bad(0, 1) += 1e-5;
  CHECK_FALSE(rep::error_ellipsoid(bad).ok());
  CHECK_FALSE(rep::error_ellipsoid(Eigen::Matrix3d(Eigen::Vector3d(1e-4, -1e-4, 1e-4).asDiagonal())).ok());
  // a rank-deficient PSD covariance is fine (zero axis)
  e = rep::error_ellipsoid(Eigen::Matrix3d(Eigen::Vector3d(1e-4, 0, 4e-4).asDiagonal()));
  REQUIRE(e.ok());
  CHECK(e->semi_axes_m.z() == 0.0);
}

TEST_CASE("ply export: octahedron corners of the mesh are the centre +- the scaled semi-axes") {
  const auto r = small_block();
  rep::PlyOptions o;
  o.ellipsoid_scale = 10;
  o.subdivisions = 0;
  auto s = rep::ply_export(r, o);
  REQUIRE_MESSAGE(s.ok(), s.status().message());
  const Ply p = parse(*s);
  CHECK(p.header[0] == "ply");
  CHECK(p.header[1] == "format ascii 1.0");
  // 1 camera + 3 points (tie, control, check) + 2 ellipsoids x 6 corners; 2 x 8 faces
  REQUIRE(p.nv == 16);
  REQUIRE(p.nf == 16);
  REQUIRE(p.vertices.size() == 16);
  REQUIRE(p.faces.size() == 16);
  for (const auto& v : p.vertices) REQUIRE(v.size() == 6);
  CHECK(xyz(p.vertices[0]) == Eigen::Vector3d(1, 2, 3));
  CHECK(p.vertices[3][3] == 31);  // check point blue
  // camera ellipsoid (vertices 4..9): axis-aligned, largest axis along Z = 10 * 0.03
  CHECK((xyz(p.vertices[4]) - Eigen::Vector3d(1, 2, 3)).norm() == doctest::Approx(0.3));
  CHECK(std::abs(xyz(p.vertices[4]).z() - 3) == doctest::Approx(0.3));
  // point ellipsoid (vertices 10..15): +-a_i v_i around (10, 20, 30)
  const Eigen::Vector3d c(10, 20, 30);
  const double expect[3] = {0.3, 0.2, 0.1};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d plus = xyz(p.vertices[static_cast<std::size_t>(10 + 2 * k)]) - c;
    const Eigen::Vector3d minus = xyz(p.vertices[static_cast<std::size_t>(11 + 2 * k)]) - c;
    CHECK(plus.norm() == doctest::Approx(expect[k]).epsilon(1e-4));
    CHECK((plus + minus).norm() < 1e-5);
    CHECK(std::abs(plus.normalized().dot(rot().col(k))) == doctest::Approx(1.0).epsilon(1e-4));
  }
  for (const auto& f : p.faces) {
    REQUIRE(f.size() == 4);
    CHECK(f[0] == 3);
    for (int k = 1; k < 4; ++k) CHECK((f[static_cast<std::size_t>(k)] >= 4 && f[static_cast<std::size_t>(k)] < 16));
  }
}

TEST_CASE("ply export: subdivided mesh vertices lie on the scaled 1-sigma ellipsoid") {
  auto r = small_block();
  r.adjusted.images.clear();
  r.eo_precision.clear();
  rep::PlyOptions o;
  o.ellipsoid_scale = 30;
  o.subdivisions = 2;  // 66 vertices, 128 faces
  o.check_points = false;
  auto s = rep::ply_export(r, o);
  REQUIRE(s.ok());
  const Ply p = parse(*s);
  REQUIRE(p.nv == 2 + 66);
  REQUIRE(p.nf == 128);
  const Eigen::Matrix3d inv = (900.0 * cov()).inverse();
  const Eigen::Vector3d c(10, 20, 30);
  for (std::size_t k = 2; k < p.vertices.size(); ++k) {
    const Eigen::Vector3d d = xyz(p.vertices[k]) - c;
    CHECK(d.dot(inv * d) == doctest::Approx(1.0).epsilon(1e-4));
  }
  o.subdivisions = 4;
  CHECK_FALSE(rep::ply_export(r, o).ok());
}

TEST_CASE("ply export: semi-axes mode carries a_i v_i as vertex properties") {
  const auto r = small_block();
  rep::PlyOptions o;
  o.mode = rep::EllipsoidMode::kSemiAxes;
  o.ellipsoid_scale = 10;
  auto s = rep::ply_export(r, o);
  REQUIRE(s.ok());
  const Ply p = parse(*s);
  CHECK(p.nf == 0);
  CHECK(s->find("element face") == std::string::npos);
  CHECK(std::find(p.header.begin(), p.header.end(), "property float a3z") != p.header.end());
  REQUIRE(p.nv == 4);
  for (const auto& v : p.vertices) REQUIRE(v.size() == 15);
  // camera: a1 along Z (sigma 3 cm x 10)
  CHECK(std::abs(xyz(p.vertices[0], 6).z()) == doctest::Approx(0.3));
  // tie point: a_k = semi_k v_k
  const double expect[3] = {0.3, 0.2, 0.1};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = xyz(p.vertices[1], 6 + 3 * k);
    CHECK(a.norm() == doctest::Approx(expect[k]).epsilon(1e-5));
    CHECK(std::abs(a.normalized().dot(rot().col(k))) == doctest::Approx(1.0).epsilon(1e-5));
  }
  // control point without covariance: zero axes
  CHECK(xyz(p.vertices[2], 6).norm() == 0.0);
  // non-PSD covariance: error naming the point
  auto bad = r;
  bad.point_precision[0].covariance_m2 = Eigen::Vector3d(1e-4, -1e-3, 1e-4).asDiagonal();
  auto e = rep::ply_export(bad, o);
  REQUIRE_FALSE(e.ok());
  CHECK(e.status().message().find("'t0'") != std::string::npos);
  CHECK(rep::write_ply(r, "/nonexistent-dir-of-iso-tests/a.ply").code() == iso::core::StatusCode::kIoError);
}
}  // namespace iso_tests_report_ply_export_test
