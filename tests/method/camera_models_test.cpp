// The block over every camera model (method/camera_model.hpp): simulated blocks measured with the
// model's own projection (truth known) are adjusted through the model's observation; intersection,
// resection and self-calibration work for each model; one frame convention for all.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "iso/method/camera_model.hpp"
#include "iso/method/intersection.hpp"
#include "iso/method/linear_intersection.hpp"
#include "iso/method/orientation.hpp"
#include "iso/method/resection.hpp"
#include "iso/method/self_calibration.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_method_camera_models_test {

namespace m = iso::method;
namespace sim = iso::simulation;
using m::CameraModel;

namespace {
// A 4912 x 3264 px camera with a 16 mm lens (pixel 4.78 um: f = 3313 px), the thesis' Sony NEX-5R,
// in each model's own terms.
m::CameraIo camera_of(CameraModel model) {
  m::CameraIo c = m::CameraIo::of_model(model, "cam0");
  c.width_px = 4912;
  c.height_px = 3264;
  auto set = [&](const char* n, double v) { c.io[static_cast<std::size_t>(*c.index_of(n))] = v; };
  switch (model) {
    case CameraModel::kThesisBrown:
      c.io = {15.8352, -0.0645, 0.0609, -2.62e-4, 1.42e-6, 0.0, 0.0, 0.0};
      c.width_mm = 23.5;
      c.height_mm = 15.6;
      break;
    case CameraModel::kOpenCv:
      set("fx", 3313.0), set("fy", 3314.2), set("cx", 2469.5), set("cy", 1619.4);
      set("k1", -0.072), set("k2", 0.081), set("p1", 3.1e-4), set("p2", -2.4e-4);
      break;
    case CameraModel::kPinhole:
      set("fx", 3313.0), set("fy", 3314.2), set("cx", 2469.5), set("cy", 1619.4);
      break;
    case CameraModel::kKannalaBrandt:
      set("fx", 3313.0), set("fy", 3314.2), set("cx", 2469.5), set("cy", 1619.4);
      set("k1", 0.021), set("k2", -0.013), set("k3", 0.004), set("k4", -0.0011);
      break;
    case CameraModel::kBal:
      set("f", 3313.0), set("k1", -0.07), set("k2", 0.05);
      break;
    case CameraModel::kAustralis:  // the thesis lens in Fraser's terms: (K, P1, P2) = -(thesis K, P2, P1)
      c.io = {15.8352, -0.0645, 0.0609, 2.62e-4, -1.42e-6, 0.0, -1.1e-5, 2.3e-5};
      c.width_mm = 23.5;
      c.height_mm = 15.6;
      break;
  }
  return c;
}

sim::SimulatedBlock simulate(CameraModel model, const char* preset = "cr1", unsigned seed = 11) {
  auto o = *sim::preset(preset);
  o.seed = seed;
  if (model != CameraModel::kThesisBrown) o.camera = camera_of(model);
  auto s = sim::simulate(o);
  REQUIRE_MESSAGE(s.ok(), s.status().to_string());
  return *s;
}

const m::ParameterEstimate* param(const m::OrientationResult& r, const std::string& name) {
  for (const auto& p : r.parameters)
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("camera models: each model's simulated block with absolute GNSS recovers a free lever-arm within 3 sigma") {
  for (CameraModel model : {CameraModel::kThesisBrown, CameraModel::kOpenCv, CameraModel::kPinhole,
                            CameraModel::kKannalaBrandt, CameraModel::kBal, CameraModel::kAustralis}) {
    const auto& info = m::camera_model_info(model);
    INFO("model ", std::string(info.name));
    auto s = simulate(model);
    REQUIRE(s.block.cameras[0].model == model);
    REQUIRE(s.block.measurements.size() > 500);
    // measurements are in the model's unit: inside the 4912 x 3264 px image, or the 23.5 mm sensor
    for (const auto& mm : s.truth.measurements) {
      if (m::is_photogrammetric(model)) {
        REQUIRE(std::abs(mm.xy.x()) < 11.75);
      } else if (model == CameraModel::kBal) {
        REQUIRE(std::abs(mm.xy.x()) < 2456.0);
      } else {
        REQUIRE(mm.xy.x() > 0.0);
        REQUIRE(mm.xy.x() < 4912.0);
      }
    }
    auto cfg = m::OrientationConfig::iso_absolute_position();
    cfg.free_lever_arm = true;
    auto r = iso::test::orient_lm(s.block, cfg);
    REQUIRE_MESSAGE(r.ok(), r.status().to_string());
    CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
    const Eigen::Vector3d truth = s.truth.system.lever_arm_in_c;
    const char* xyz[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const auto* p = param(*r, std::string("lever_arm_") + xyz[k] + "_m");
      REQUIRE(p != nullptr);
      REQUIRE(p->sigma > 0);
      INFO("lever-arm ", xyz[k], ": ", p->value, " +- ", p->sigma, " truth ", truth[k]);
      CHECK(std::abs(p->value - truth[k]) < 3 * p->sigma);
      CHECK(p->sigma < 0.05);  // determined, not a free float
    }
    // the image-point group is reported in the model's unit, with a plausible RMS (sigma 1 px)
    bool found = false;
    for (const auto& g : r->groups)
      if (g.type == m::ObservationType::kImagePoint) {
        found = true;
        CHECK(g.unit == std::string(info.image_unit));
        CHECK(g.rms_normalised == doctest::Approx(1.0).epsilon(0.15));
      }
    CHECK(found);
    // check points are intersected with the model (unproject + its Gauss-Newton)
    CHECK(r->checkpoints.count >= 8);
    CHECK(r->checkpoints.rms_m.maxCoeff() < 0.05);
  }
}

TEST_CASE("camera models: an OpenCV camera self-calibrated with aerial control recovers fx fy cx cy k1 k2 p1 p2") {
  const m::CameraIo truth = camera_of(CameraModel::kOpenCv);
  auto s = simulate(CameraModel::kOpenCv, "cr1", 5);
  m::CameraIo& cam = s.block.cameras[0];
  // start values a calibration sheet would give: nominal focal length, centre of the image, no distortion
  for (const char* n : {"k1", "k2", "p1", "p2"}) cam.io[static_cast<std::size_t>(*cam.index_of(n))] = 0.0;
  cam.io[static_cast<std::size_t>(*cam.index_of("fx"))] = 3300.0;
  cam.io[static_cast<std::size_t>(*cam.index_of("fy"))] = 3300.0;
  cam.io[static_cast<std::size_t>(*cam.index_of("cx"))] = 2455.5;
  cam.io[static_cast<std::size_t>(*cam.index_of("cy"))] = 1631.5;
  REQUIRE(cam.free_only({"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"}).ok());
  auto cfg = m::OrientationConfig::iso_full_aerial_control();
  s.block.system.lever_arm_in_c = s.truth.system.lever_arm_in_c;
  auto r = iso::test::orient_lm(s.block, cfg);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.1));
  for (const char* n : {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2"}) {
    const auto* p = param(*r, n);
    REQUIRE_MESSAGE(p != nullptr, n);
    REQUIRE(p->free);
    REQUIRE(p->sigma > 0);
    const double t = truth.io[static_cast<std::size_t>(*truth.index_of(n))];
    INFO(n, " = ", p->value, " +- ", p->sigma, " truth ", t);
    CHECK(std::abs(p->value - t) < 3 * p->sigma);
  }
  // the unit of a pixel parameter is the pixel, the coefficients are dimensionless
  CHECK(r->adjusted.cameras[0].param_unit(*truth.index_of("fx")) == m::ParameterUnit::kPixel);
  CHECK(r->adjusted.cameras[0].param_unit(*truth.index_of("k1")) == m::ParameterUnit::kNone);
}

TEST_CASE("camera models: a Kannala-Brandt camera self-calibrated with aerial control recovers k1..k4") {
  const m::CameraIo truth = camera_of(CameraModel::kKannalaBrandt);
  auto s = simulate(CameraModel::kKannalaBrandt, "cr1", 6);
  m::CameraIo& cam = s.block.cameras[0];
  for (const char* n : {"k1", "k2", "k3", "k4"}) cam.io[static_cast<std::size_t>(*cam.index_of(n))] = 0.0;
  REQUIRE(cam.free_only({"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"}).ok());
  s.block.system.lever_arm_in_c = s.truth.system.lever_arm_in_c;
  auto r = iso::test::orient_lm(s.block, m::OrientationConfig::iso_full_aerial_control());
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  for (const char* n : {"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"}) {
    const auto* p = param(*r, n);
    REQUIRE_MESSAGE(p != nullptr, n);
    REQUIRE(p->sigma > 0);
    const double t = truth.io[static_cast<std::size_t>(*truth.index_of(n))];
    INFO(n, " = ", p->value, " +- ", p->sigma, " truth ", t);
    CHECK(std::abs(p->value - t) < 3 * p->sigma);
  }
}

TEST_CASE("camera models: intersection, linear intersection and resection of an OpenCV camera in px") {
  auto s = simulate(CameraModel::kOpenCv);
  const m::ImageBlock& t = s.truth;  // exact measurements, true EO
  // a tie point seen in several images
  std::vector<std::vector<int>> rays(t.points.size());
  for (std::size_t k = 0; k < t.measurements.size(); ++k) rays[static_cast<std::size_t>(t.measurements[k].point)].push_back(static_cast<int>(k));
  std::size_t p = 0;
  while (p < rays.size() && rays[p].size() < 4) ++p;
  REQUIRE(p < rays.size());
  auto a = m::intersect_point(t, rays[p]);
  REQUIRE_MESSAGE(a.ok(), a.status().to_string());
  CHECK((a->x_in_m - t.points[p].x_in_m).norm() < 1e-6);
  CHECK(a->rms < 1e-6);  // px
  auto l = m::intersect_point_linear(t, rays[p]);
  REQUIRE_MESSAGE(l.ok(), l.status().to_string());
  CHECK((l->x_in_m - t.points[p].x_in_m).norm() < 1e-5);
  // resection of image 3 from the true points (as control / estimated points)
  m::ImageBlock b = t;
  for (auto& q : b.points) {
    q.has_estimate = true;
    q.x_in_m = q.role == m::PointRole::kTie ? q.x_in_m : q.reference_in_m;
  }
  auto rs = m::resect_image(b, 3);
  REQUIRE_MESSAGE(rs.ok(), rs.status().to_string());
  CHECK((rs->x0_in_m - t.images[3].x0_in_m).norm() < 1e-6);
  CHECK((rs->w_m_from_c - t.images[3].w_m_from_c).norm() < 1e-8);
}

TEST_CASE("camera models: one frame convention, the same EO predicts the same ray in every model") {
  // one exact image point of the thesis camera and of the pinhole camera with the same geometry
  // (f = c / pixel, principal point at the sensor centre, y flipped): their rays in c coincide
  const double pix = 0.00478;
  m::CameraIo thesis;
  thesis.io = {15.8352, 0.0, 0.0, 0, 0, 0, 0, 0};
  m::CameraIo pin = m::CameraIo::of_model(CameraModel::kPinhole);
  pin.io = {15.8352 / pix, 15.8352 / pix, 2456.0, 1632.0};
  const Eigen::Vector2d xy_mm(3.1, -2.2);
  const Eigen::Vector2d uv(2456.0 + 3.1 / pix, 1632.0 + 2.2 / pix);  // column right, row down
  Eigen::Vector3d q_mm, q_px;
  REQUIRE(m::ideal_ray_in_c(thesis.model, thesis.io.data(), xy_mm, &q_mm).ok());
  REQUIRE(m::ideal_ray_in_c(pin.model, pin.io.data(), uv, &q_px).ok());
  CHECK((q_mm - q_px).norm() < 1e-12);
  CHECK(q_mm.z() == -1.0);
  // and the residuals of a point on that ray vanish in both models at the same EO
  const double x0[3] = {1, 2, 100}, w[3] = {0.01, -0.02, 0.3};
  const Eigen::Matrix3d R = iso::lie::rotation_from_angle_axis<double>(Eigen::Vector3d(w[0], w[1], w[2]));
  const Eigen::Vector3d X = Eigen::Vector3d(x0[0], x0[1], x0[2]) + R * (80.0 * q_mm);
  double r[2];
  REQUIRE(m::image_residual(thesis.model, thesis.io.data(), xy_mm, x0, w, X.data(), r, nullptr, nullptr, nullptr));
  CHECK(std::abs(r[0]) < 1e-10);
  CHECK(std::abs(r[1]) < 1e-10);
  REQUIRE(m::image_residual(pin.model, pin.io.data(), uv, x0, w, X.data(), r, nullptr, nullptr, nullptr));
  CHECK(std::abs(r[0]) < 1e-7);
  CHECK(std::abs(r[1]) < 1e-7);
}

TEST_CASE("camera models: bad cameras are named errors") {
  m::ImageBlock b;
  m::CameraIo c = m::CameraIo::of_model(CameraModel::kOpenCv, "drone");
  b.cameras.push_back(c);  // fx = fy = 0
  auto s = b.validate();
  REQUIRE_FALSE(s.ok());
  CHECK(s.message().find("'drone'") != std::string::npos);
  CHECK(s.message().find("fx = 0") != std::string::npos);
  // a parameter vector of the wrong size (e.g. 8 thesis values on an opencv camera)
  b.cameras[0].io = std::vector<double>(8, 1.0);
  s = b.validate();
  REQUIRE_FALSE(s.ok());
  CHECK(s.message().find("the model has 16 parameters") != std::string::npos);
  // unknown parameter names list the model's names
  auto k = c.index_of("K1");
  REQUIRE_FALSE(k.ok());
  CHECK(k.status().message().find("k1, k2, p1, p2") != std::string::npos);
  CHECK(m::camera_model_from_name("fisheye624").status().message().find("opencv") != std::string::npos);
  // a stepwise self-calibration of an opencv camera takes the model's own default groups
  const auto groups = m::default_self_calibration_groups(CameraModel::kOpenCv);
  CHECK(groups.first == std::vector<int>{12, 13, 14, 15});
  CHECK(groups.second.front() == std::vector<int>{0});
}

}  // namespace iso_tests_method_camera_models_test
