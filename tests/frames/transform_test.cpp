#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "iso/frames/frame.hpp"
#include "iso/frames/rotation.hpp"
#include "iso/frames/transform.hpp"
#include "iso/frames/vector.hpp"
#include "iso/lie/so3.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_frames_transform_test {

namespace fr = iso::frames;
using fr::Body;
using fr::Camera;
using fr::Ecef;
using fr::Mapping;

namespace {
Eigen::Matrix4d homogeneous(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  H.topLeftCorner<3, 3>() = R;
  H.topRightCorner<3, 1>() = t;
  return H;
}
struct Antenna {  // a user-defined frame tag
  static constexpr std::string_view kName = "ARP";
  static constexpr int kDimension = 3;
};
}  // namespace

TEST_CASE("frames: composing matching frames compiles, mismatched frames are detected at compile time") {
  using MC = fr::Transform<Mapping, Camera>;
  using CB = fr::Transform<Camera, Body>;
  using BC = fr::Transform<Body, Camera>;
  static_assert(fr::kComposable<MC, CB>);
  static_assert(std::is_same_v<decltype(MC() * CB()), fr::Transform<Mapping, Body>>);
  static_assert(!fr::kComposable<MC, BC>);
  static_assert(!fr::kComposable<CB, MC>);
  static_assert(fr::kComposable<MC, fr::Point<Camera>>);
  static_assert(!fr::kComposable<MC, fr::Point<Mapping>>);
  static_assert(fr::kComposable<MC, fr::Vector<Camera>>);
  static_assert(!fr::kComposable<fr::Rotation<Mapping, Camera>, fr::Vector<Body>>);
  static_assert(fr::kComposable<fr::Rotation<Mapping, Camera>, fr::Rotation<Camera, Body>>);
  static_assert(!fr::kComposable<fr::Rotation<Mapping, Camera>, fr::Rotation<Mapping, Camera>>);
  // a rotation cannot be composed with a transform implicitly (translation would be lost)
  static_assert(!fr::kComposable<fr::Rotation<Mapping, Camera>, CB>);
  // vector algebra stays within one frame
  static_assert(fr::kComposable<fr::Point<Camera>, fr::Point<Camera>> == false);  // no Point * Point
  static_assert(fr::kIsFrame3<Antenna> && fr::kIsFrame3<Camera> && !fr::kIsFrame3<fr::Image> && !fr::kIsFrame3<int>);
  static_assert(fr::kComposable<fr::Transform<Antenna, Camera>, MC::FromFrame> == false);
  CHECK(fr::Image::kName == "c'");
}

TEST_CASE("frames: transform composition, inverse and action agree with homogeneous matrices") {
  const fr::Rotation<Mapping, Camera> r_mc = fr::Rotation<Mapping, Camera>::from_angle_axis(Eigen::Vector3d(0.1, -0.2, 2.0));
  const fr::Rotation<Camera, Body> r_cb = fr::Rotation<Camera, Body>::from_angle_axis(Eigen::Vector3d(3.0, 0.01, -0.02));
  const fr::Transform<Mapping, Camera> m_from_c(r_mc, fr::Point<Mapping>(2600000.0, 1200000.0, 650.0));
  const fr::Transform<Camera, Body> c_from_b(r_cb, fr::Point<Camera>(0.1, -0.05, 0.02));
  const fr::Transform<Mapping, Body> m_from_b = m_from_c * c_from_b;
  const Eigen::Matrix4d H = homogeneous(r_mc.matrix(), m_from_c.translation()) *
                            homogeneous(r_cb.matrix(), c_from_b.translation());
  CHECK((homogeneous(m_from_b.rotation().matrix(), m_from_b.translation()) - H).norm() < 1e-9);
  const fr::Transform<Body, Mapping> b_from_m = m_from_b.inverse();
  CHECK((homogeneous(b_from_m.rotation().matrix(), b_from_m.translation()) - H.inverse()).norm() < 1e-9);
  // identity both ways
  const fr::Transform<Mapping, Mapping> id = m_from_b * b_from_m;
  CHECK((id.rotation().matrix() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(id.translation().norm() < 1e-9);
  // points get the translation, vectors do not
  const fr::Point<Body> p(1.0, 2.0, 3.0);
  const fr::Vector<Body> v(1.0, 2.0, 3.0);
  const Eigen::Vector4d hp = H * Eigen::Vector4d(1, 2, 3, 1);
  CHECK(((m_from_b * p).xyz - hp.head<3>()).norm() < 1e-9);
  CHECK(((m_from_b * v).xyz - H.topLeftCorner<3, 3>() * v.xyz).norm() < 1e-12);
  // point/vector algebra
  const fr::Vector<Body> d = p - fr::Point<Body>(0.5, 0.5, 0.5);
  CHECK(d.xyz.isApprox(Eigen::Vector3d(0.5, 1.5, 2.5)));
  CHECK((p + d).xyz.isApprox(Eigen::Vector3d(1.5, 3.5, 5.5)));
  CHECK((2.0 * d - d).xyz.isApprox(d.xyz));
  CHECK(r_mc.angle_axis().isApprox(Eigen::Vector3d(0.1, -0.2, 2.0), 1e-14));
}

TEST_CASE("frames: float transforms") {
  const fr::Transform<Mapping, Camera, float> t(fr::Rotation<Mapping, Camera, float>::from_angle_axis(Eigen::Vector3f(0, 0, 1.5707964f)),
                                                fr::Point<Mapping, float>(1.f, 2.f, 3.f));
  const fr::Point<Mapping, float> q = t * fr::Point<Camera, float>(1.f, 0.f, 0.f);
  CHECK(q.xyz.x() == doctest::Approx(1.f).epsilon(1e-6));
  CHECK(q.xyz.y() == doctest::Approx(3.f).epsilon(1e-6));
}
}  // namespace iso_tests_frames_transform_test
