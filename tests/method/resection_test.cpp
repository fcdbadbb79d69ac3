#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "iso/lie/so3.hpp"
#include "iso/method/resection.hpp"
#include "iso/simulation/block_simulator.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_resection_test {

namespace m = iso::method;
namespace sim = iso::simulation;

namespace {
/// cr1 with true object coordinates for every point and no EO at all (has_eo false, zero EO).
m::ImageBlock without_eo(const sim::SimulatedBlock& s, bool noisy) {
  m::ImageBlock b = s.truth;
  if (noisy) b.measurements = s.block.measurements;
  for (auto& im : b.images) {
    im.has_eo = false;
    im.x0_in_m.setZero();
    im.w_m_from_c.setZero();
  }
  return b;
}
sim::SimulatedBlock make(const char* name, unsigned seed) {
  auto o = *sim::preset(name);
  o.seed = seed;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  return *s;
}
/// Rotation error as the right perturbation e: R_true = R_est exp([e]x).
Eigen::Vector3d rotation_error(const Eigen::Vector3d& w_est, const Eigen::Vector3d& w_true) {
  Eigen::Vector3d e;
  iso::lie::so3_minus(w_true.data(), w_est.data(), e.data());
  return e;
}
}  // namespace

TEST_CASE("resection: noise-free cr1 images recover the true EO without approximate values") {
  const auto s = make("cr1", 5);
  const auto b = without_eo(s, false);
  int dlt = 0, planar = 0;
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    auto r = m::resect_image(b, static_cast<int>(i));
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    CHECK((r->x0_in_m - s.truth.images[i].x0_in_m).norm() < 1e-6);
    CHECK(rotation_error(r->w_m_from_c, s.truth.images[i].w_m_from_c).norm() < 1e-8);
    CHECK(r->rms < 1e-7);
    (r->used_dlt ? dlt : planar)++;
  }
  CHECK(b.images.size() > 20);
  // both starts alone also reach the truth (the hills are mildly non-planar)
  for (auto start : {m::ResectionStart::kDlt, m::ResectionStart::kPlanar}) {
    m::ResectionOptions o;
    o.start = start;
    o.planarity_threshold = 0.0;
    auto r = m::resect_image(b, 3, o);
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    CHECK(r->used_dlt == (start == m::ResectionStart::kDlt));
    CHECK((r->x0_in_m - s.truth.images[3].x0_in_m).norm() < 1e-6);
  }
  MESSAGE("starts: ", dlt, " DLT, ", planar, " planar");
}

TEST_CASE("resection: on a flat terrain the planar start recovers the EO") {
  auto o = *sim::preset("cr1");
  o.terrain = sim::Terrain::kPlane;
  auto s = sim::simulate(o);
  REQUIRE(s.ok());
  const auto b = without_eo(*s, false);
  for (std::size_t i = 0; i < b.images.size(); i += 3) {
    auto r = m::resect_image(b, static_cast<int>(i));
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    CHECK_FALSE(r->used_dlt);
    CHECK((r->x0_in_m - s->truth.images[i].x0_in_m).norm() < 1e-6);
    CHECK(rotation_error(r->w_m_from_c, s->truth.images[i].w_m_from_c).norm() < 1e-8);
  }
  m::ResectionOptions dlt;
  dlt.start = m::ResectionStart::kDlt;
  auto r = m::resect_image(b, 0, dlt);
  REQUIRE_FALSE(r.ok());
  CHECK(r.status().code() == iso::core::StatusCode::kRankDeficient);
  CHECK(r.status().message().rfind("resection of image 'img0': degenerate DLT start: the ", 0) == 0);
  CHECK(r.status().message().find("coplanar") != std::string::npos);
}

TEST_CASE("resection: with 1 px noise the EO errors agree with the reported covariance") {
  const auto s = make("cr1", 9);
  const auto b = without_eo(s, true);
  int n = 0, within3 = 0;
  double sum_z2 = 0, sum_s0 = 0;
  for (std::size_t i = 0; i < b.images.size(); ++i) {
    auto r = m::resect_image(b, static_cast<int>(i));
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    Eigen::Matrix<double, 6, 1> e;
    e << r->x0_in_m - s.truth.images[i].x0_in_m, rotation_error(r->w_m_from_c, s.truth.images[i].w_m_from_c);
    for (int k = 0; k < 6; ++k) {
      const double sd = std::sqrt(r->covariance(k, k));
      REQUIRE(sd > 0);
      const double z = e(k) / sd;
      CHECK(std::abs(z) < 4.5);
      within3 += std::abs(z) < 3 ? 1 : 0;
      sum_z2 += z * z;
      ++n;
    }
    CHECK(r->redundancy == 2 * r->points - 6);
    sum_s0 += r->sigma0;
  }
  const double images = static_cast<double>(b.images.size());
  // s0 is estimated from a small redundancy per image: Student-t tails (r = 10: 1.3 % beyond 3 sigma)
  CHECK(static_cast<double>(within3) >= 0.97 * n);
  CHECK(sum_z2 / n == doctest::Approx(1.0).epsilon(0.35));
  CHECK(sum_s0 / images == doctest::Approx(1.0).epsilon(0.15));  // 1 px noise, sigma = 1 px
}

TEST_CASE("resection: too few and collinear points give errors naming the image") {
  const auto s = make("cr1", 5);
  m::ImageBlock b = without_eo(s, false);
  SUBCASE("three points") {
    std::vector<m::ImageMeasurement> keep;
    for (const auto& mm : b.measurements)
      if (mm.image != 2 || std::count_if(keep.begin(), keep.end(), [](const m::ImageMeasurement& k) { return k.image == 2; }) < 3)
        keep.push_back(mm);
    b.measurements = keep;
    auto r = m::resect_image(b, 2);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "resection of image 'img2': 3 known object points measured (control or estimated), needs >= 4");
  }
  SUBCASE("collinear points") {
    // move every point seen in image 2 onto one line through the footprint (image coordinates are
    // re-projected so the data are consistent)
    const auto& im = s.truth.images[2];
    const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(im.w_m_from_c);
    const double c = b.cameras[0].io[0];
    int k = 0;
    for (auto& mm : b.measurements) {
      if (mm.image != 2) continue;
      auto& p = b.points[static_cast<std::size_t>(mm.point)];
      p.role = m::PointRole::kTie;
      p.has_estimate = true;
      p.x_in_m = im.x0_in_m + Eigen::Vector3d(-20.0 + 3.0 * k++, 5.0, -60.0);
      const Eigen::Vector3d nn = R.transpose() * (p.x_in_m - im.x0_in_m);
      mm.xy = Eigen::Vector2d(-c * nn.x() / nn.z(), -c * nn.y() / nn.z());
    }
    REQUIRE(k >= 4);
    auto r = m::resect_image(b, 2);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == iso::core::StatusCode::kRankDeficient);
    CHECK(r.status().message().rfind("resection of image 'img2': the " + std::to_string(k) +
                                     " known points are (nearly) collinear (spread ratio ", 0) == 0);
    CHECK(r.status().message().find(" < 0.001): the pose is undetermined") != std::string::npos);
  }
  SUBCASE("image index out of range") {
    auto r = m::resect_image(b, 100000);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message().rfind("resection: image index 100000 out of range", 0) == 0);
  }
}
}  // namespace iso_tests_method_resection_test
