// Camera<Model, T>: parameter names, fixed/free masks (Tab. 7.6 subset), projection through the
// model; the runtime registry.
#include <doctest/doctest.h>

#include "iso/camera/camera.hpp"
#include "iso/camera/models.hpp"
#include "iso/camera/registry.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_camera_camera_test {

using namespace iso::camera;
using iso::core::StatusCode;

TEST_CASE("camera: names, values and the self-calibration mask of Tab. 7.6") {
  Camera<PhotogrammetricBrown> cam(make_photogrammetric_brown(Sensor::square(4912, 3264, 4.78e-3)),
                                   {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190});
  CHECK(cam.kNumParams == 8);
  CHECK(*cam.index_of("x0") == 6);
  CHECK(*cam.get("K2") == doctest::Approx(1.47e-6));
  REQUIRE(cam.set("c", 15.8352).ok());
  CHECK(cam.params()[0] == doctest::Approx(15.8352));
  auto missing = cam.get("k1");
  CHECK(missing.status().code() == StatusCode::kNotFound);
  CHECK(missing.status().message().find("valid: c, K1") != std::string::npos);
  CHECK(cam.num_free() == 8);
  REQUIRE(cam.free_only({"c", "x0", "y0", "K1", "K2"}).ok());
  CHECK(cam.free_indices() == std::vector<int>{0, 1, 2, 6, 7});
  CHECK_FALSE(cam.is_free(3));
  CHECK(cam.free_only({"c", "B1"}).code() == StatusCode::kNotFound);
  CHECK(cam.num_free() == 5);  // unchanged after the failed call
  REQUIRE(cam.set_fixed("K2").ok());
  CHECK(cam.num_free() == 4);
  cam.fix_all();
  CHECK(cam.num_free() == 0);
  const double n[3] = {1.0, -0.5, -10.0};
  double px[2]{}, ray[3]{}, back[2]{};
  REQUIRE(cam.project(n, px).ok());
  CHECK(cam.model().stage<3>().contains(px));
  REQUIRE(cam.unproject(px, ray).ok());
  const double s = n[2] / ray[2];
  CHECK(ray[0] * s == doctest::Approx(n[0]).epsilon(1e-10));
  const double on_ray[3] = {ray[0] * 3, ray[1] * 3, ray[2] * 3};
  REQUIRE(cam.project(on_ray, back).ok());
  CHECK(back[0] == doctest::Approx(px[0]).epsilon(1e-12));
  // float instantiation of the whole camera.
  Camera<PhotogrammetricBrown, float> camf(make_photogrammetric_brown(Sensor::square(4912, 3264, 4.78e-3)),
                                           {15.8352f, -2.72e-4f, 1.47e-6f, 3.46e-11f, 3.02e-5f, -3.22e-5f, -0.1694f, 0.1190f});
  const float nf[3] = {1.0f, -0.5f, -10.0f};
  float pxf[2]{};
  REQUIRE(camf.project(nf, pxf).ok());
  CHECK(pxf[0] == doctest::Approx(px[0]).epsilon(1e-5));
}

TEST_CASE("registry: lookup by name, parameter names, evaluation") {
  auto bal = find_model("bal");
  REQUIRE(bal.ok());
  CHECK((*bal)->num_params == 3);
  CHECK((*bal)->param_names[0] == "f");
  const double params[3] = {500.0, 0.0, 0.0};
  const double p[3] = {1.0, 2.0, -4.0};
  double px[2]{};
  REQUIRE((*bal)->project(params, nullptr, p, px).ok());
  CHECK(px[0] == doctest::Approx(125.0));
  auto pb = find_model("photogrammetric_brown");
  REQUIRE(pb.ok());
  CHECK((*pb)->needs_sensor);
  CHECK((*pb)->direction == Direction::kCorrectsMeasurement);
  CHECK((*pb)->project(params, nullptr, p, px).code() == StatusCode::kInvalidArgument);
  const Sensor s = Sensor::square(4912, 3264, 4.78e-3);
  const double io[8] = {15.8777, -2.72e-4, 1.47e-6, 3.46e-11, 3.02e-5, -3.22e-5, -0.1694, 0.1190};
  REQUIRE((*pb)->project(io, &s, p, px).ok());
  double ref[2]{};
  REQUIRE(make_photogrammetric_brown(s).project(p, io, ref).ok());
  CHECK(px[0] == ref[0]);
  auto unknown = find_model("fisheye624");
  CHECK(unknown.status().code() == StatusCode::kNotFound);
  CHECK(unknown.status().message().find("opencv") != std::string::npos);
  CHECK(registered_models().size() == 9);
  for (const auto& m : registered_models()) CHECK((m.project != nullptr && m.unproject != nullptr));
}
}  // namespace iso_tests_camera_camera_test
