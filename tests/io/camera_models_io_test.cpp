// Files with cameras of any block model: camera files with "model": "opencv" (parameters by the
// model's names, free lists, errors listing the names), projects whose image tables are in px for a
// px camera (round trip and an adjustment), the errors for a unit mismatch without a sensor, and
// COLMAP cameras with distortion read exactly in pixels (ColmapUnits::kPixel).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "iso/io/colmap.hpp"
#include "iso/io/project.hpp"
#include "iso/simulation/block_simulator.hpp"
#include "tests/support/orient.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_camera_models_io_test {

namespace io = iso::io;
namespace m = iso::method;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("iso_io_camera_models_" + name);
  std::error_code ec;
  fs::remove_all(d, ec);
  fs::create_directories(d);
  return d;
}
void write_text(const fs::path& f, const std::string& text) {
  std::ofstream o(f, std::ios::binary);
  o << text;
}
const char* kOpenCvCamera = R"({"cameras": [{"id": "drone", "model": "opencv",
  "parameters": {"fx": 3313.0, "fy": 3314.2, "cx": 2469.5, "cy": 1619.4, "k1": -0.072, "k2": 0.081, "p1": 3.1e-4, "p2": -2.4e-4},
  "sensor": {"width_px": 4912, "height_px": 3264},
  "free": ["fx", "fy", "cx", "cy", "k1", "k2"], "prior_sigma": {"k1": 0.05}}]})";
}  // namespace

TEST_CASE("camera file: an opencv camera in px becomes a block camera with its names, free list and priors") {
  auto recs = io::parse_cameras(kOpenCvCamera, "cameras.json");
  REQUIRE_MESSAGE(recs.ok(), recs.status().to_string());
  auto cam = io::to_camera_io((*recs)[0], "cameras.json");
  REQUIRE_MESSAGE(cam.ok(), cam.status().to_string());
  CHECK(cam->model == m::CameraModel::kOpenCv);
  CHECK(cam->image_unit() == "px");
  REQUIRE(cam->io.size() == 16);
  CHECK(cam->io[static_cast<std::size_t>(*cam->index_of("fx"))] == 3313.0);
  CHECK(cam->io[static_cast<std::size_t>(*cam->index_of("k1"))] == -0.072);
  CHECK(cam->io[static_cast<std::size_t>(*cam->index_of("k3"))] == 0.0);  // absent: 0
  CHECK(cam->free[static_cast<std::size_t>(*cam->index_of("k2"))]);
  CHECK_FALSE(cam->free[static_cast<std::size_t>(*cam->index_of("p1"))]);
  CHECK(cam->prior_sigma[static_cast<std::size_t>(*cam->index_of("k1"))] == 0.05);
  CHECK(cam->width_px == 4912);
  // written back under its own model name and parameter names
  const auto back = io::camera_record_from_io(*cam);
  CHECK(back.model == "opencv");
  auto again = io::to_camera_io(back);
  REQUIRE(again.ok());
  CHECK(again->io == cam->io);
  CHECK(again->free == cam->free);
}

TEST_CASE("camera file: bad opencv cameras are errors naming the camera and the model's names") {
  // an unknown parameter name lists the model's names (the reader checks against the registry)
  auto bad = io::parse_cameras(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"f": 3000}}]})", "c.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("k1, k2, p1, p2") != std::string::npos);
  CHECK(bad.status().message().find("c.json") != std::string::npos);
  // fx is required
  auto recs = io::parse_cameras(R"({"cameras": [{"id": "d", "model": "pinhole", "parameters": {"fy": 3000, "cx": 1, "cy": 2}}]})",
                                "c.json");
  REQUIRE(recs.ok());
  auto cam = io::to_camera_io((*recs)[0], "c.json");
  REQUIRE_FALSE(cam.ok());
  CHECK(cam.status().message().find("parameter fx is required") != std::string::npos);
  CHECK(cam.status().message().find("camera 'd'") != std::string::npos);
  // a registry model the block cannot adjust is named with the ones it can
  recs = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "fov", "parameters": {"omega": 0.9, "fx": 15, "fy": 15}}]})", "c.json");
  REQUIRE(recs.ok());
  cam = io::to_camera_io((*recs)[0], "c.json");
  REQUIRE_FALSE(cam.ok());
  CHECK(cam.status().code() == iso::core::StatusCode::kUnsupported);
  CHECK(cam.status().message().find("kannala_brandt") != std::string::npos);
  CHECK(cam.status().message().find("photogrammetric_australis") != std::string::npos);
}

TEST_CASE("camera file: a photogrammetric_australis camera is a block camera in mm with the thesis names") {
  // the short names of the registry (c, x0, y0) and the block names (c_mm, ...) are both accepted
  auto recs = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "photogrammetric_australis",
      "parameters": {"c": 15.8352, "x0_mm": -0.0645, "y0": 0.0609, "K1": 2.62e-4, "K2": -1.42e-6, "P2": 2.3e-5},
      "sensor": {"width_mm": 23.5, "height_mm": 15.6}, "free": ["c_mm", "K1"], "prior_sigma": {"x0": 0.01}}]})",
                                "c.json");
  REQUIRE_MESSAGE(recs.ok(), recs.status().to_string());
  auto cam = io::to_camera_io((*recs)[0], "c.json");
  REQUIRE_MESSAGE(cam.ok(), cam.status().to_string());
  CHECK(cam->model == m::CameraModel::kAustralis);
  CHECK(cam->image_unit() == "mm");
  CHECK(cam->io == std::vector<double>{15.8352, -0.0645, 0.0609, 2.62e-4, -1.42e-6, 0.0, 0.0, 2.3e-5});
  CHECK(cam->free == std::vector<bool>{true, false, false, true, false, false, false, false});
  CHECK(cam->prior_sigma[1] == 0.01);
  CHECK(cam->param_unit(3) == m::ParameterUnit::kPerMm2);
  CHECK(cam->principal_point() == Eigen::Vector2d(-0.0645, 0.0609));
  // written back under its model name with the block names, and read again identical
  const auto rec = io::camera_record_from_io(*cam);
  CHECK(rec.model == "photogrammetric_australis");
  CHECK(rec.parameters[0].first == "c_mm");
  auto again = io::parse_cameras(io::format_cameras({rec}), "again.json");
  REQUIRE_MESSAGE(again.ok(), again.status().to_string());
  auto cam2 = io::to_camera_io((*again)[0]);
  REQUIRE(cam2.ok());
  CHECK(cam2->model == m::CameraModel::kAustralis);
  CHECK(cam2->io == cam->io);
  CHECK(cam2->free == cam->free);
  // the principal distance is required and positive, pixel names are not its names
  recs = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "photogrammetric_australis", "parameters": {"x0": 0.1}}]})", "c.json");
  REQUIRE(recs.ok());
  cam = io::to_camera_io((*recs)[0], "c.json");
  REQUIRE_FALSE(cam.ok());
  CHECK(cam.status().message() == "c.json: camera 'a': parameter c_mm (principal distance) is required");
  auto bad = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "photogrammetric_australis", "parameters": {"c_mm": -15}}]})", "c.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message() == "c.json: field 'cameras[0].parameters.c_mm': must be > 0 (value '-15')");
  bad = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "photogrammetric_australis", "parameters": {"fx": 3313}}]})", "c.json");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message() ==
        "c.json: field 'cameras[0].parameters.fx': unknown parameter of model 'photogrammetric_australis' (valid: c_mm, "
        "x0_mm, y0_mm, K1, K2, K3, P1, P2) (value 'fx')");
}

TEST_CASE("camera file: malformed opencv and kannala_brandt cameras are errors naming the file, the key and the value") {
  auto parse_error = [](const char* text) {
    auto r = io::parse_cameras(text, "cams.json");
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  const std::string kOpenCvNames = "k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, fx, fy, cx, cy";
  // an unknown name (the thesis' K1 on an opencv camera) lists the model's names
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": 3000, "K1": 0.1}}]})") ==
        "cams.json: field 'cameras[0].parameters.K1': unknown parameter of model 'opencv' (valid: " + kOpenCvNames +
            ") (value 'K1')");
  CHECK(parse_error(R"({"cameras": [{"id": "f", "model": "kannala_brandt", "parameters": {"p1": 0.1}}]})") ==
        "cams.json: field 'cameras[0].parameters.p1': unknown parameter of model 'kannala_brandt' (valid: k1, k2, k3, k4, "
        "fx, fy, cx, cy) (value 'p1')");
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": 3000}, "free": ["fx", "K1"]}]})") ==
        "cams.json: field 'cameras[0].free[1]': unknown parameter of model 'opencv' (valid: " + kOpenCvNames +
            ") (value 'K1')");
  CHECK(parse_error(R"({"cameras": [{"id": "f", "model": "kannala_brandt", "parameters": {"fx": 3000}, "prior_sigma": {"k5": 0.1}}]})") ==
        "cams.json: field 'cameras[0].prior_sigma.k5': unknown parameter of model 'kannala_brandt' (valid: k1, k2, k3, "
        "k4, fx, fy, cx, cy) (value 'k5')");
  // wrong types
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": "3313"}}]})") ==
        "cams.json: field 'cameras[0].parameters.fx': expected a number, got a string (value '3313')");
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": null}}]})") ==
        "cams.json: field 'cameras[0].parameters.fx': expected a number, got null (value 'null')");
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": [3313, 3314]}]})") ==
        "cams.json: field 'cameras[0].parameters': expected an object {name: value} (value '[3313,3314]')");
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": 3000}, "free": [12]}]})") ==
        "cams.json: field 'cameras[0].free[0]': expected a parameter name (value '12')");
  CHECK(parse_error(R"({"cameras": [{"id": "f", "model": "kannala_brandt", "parameters": {"fx": 3000}, "prior_sigma": {"k1": "x"}}]})") ==
        "cams.json: field 'cameras[0].prior_sigma.k1': expected a number, got a string (value 'x')");
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": 7}]})") ==
        "cams.json: field 'cameras[0].model': expected a string, got a number (value '7')");
  // NaN is no JSON number: located by line and column; a number beyond a double names its literal
  CHECK(parse_error("{\"cameras\": [{\"id\": \"d\", \"model\": \"opencv\",\n  \"parameters\": {\"fx\": NaN}}]}")
            .find("cams.json:2:24: invalid JSON") == 0);
  CHECK(parse_error("{\"cameras\": [{\"id\": \"d\", \"model\": \"opencv\",\n  \"parameters\": {\"fx\": 1e999}}]}") ==
        "cams.json:2:24: invalid JSON: number out of the range of a double (value '1e999')");
  // values out of their domain
  CHECK(parse_error(R"({"cameras": [{"id": "d", "model": "opencv", "parameters": {"fx": -3313}}]})") ==
        "cams.json: field 'cameras[0].parameters.fx': must be > 0 (value '-3313')");
  CHECK(parse_error(R"({"cameras": [{"id": "f", "model": "kannala_brandt", "parameters": {"fy": 0}}]})") ==
        "cams.json: field 'cameras[0].parameters.fy': must be > 0 (value '0')");
  CHECK(parse_error(R"({"cameras": [{"id": "f", "model": "kannala_brandt", "parameters": {"fx": 1}, "prior_sigma": {"k1": -1}}]})") ==
        "cams.json: field 'cameras[0].prior_sigma.k1': must be > 0 (value '-1')");
  // a missing fx: the file, the camera, the model and the parameter
  for (const char* model : {"opencv", "kannala_brandt"}) {
    const std::string text = std::string(R"({"cameras": [{"id": "d", "model": ")") + model +
                             R"(", "parameters": {"fy": 3000, "cx": 1, "cy": 2}}]})";
    auto recs = io::parse_cameras(text, "cams.json");
    REQUIRE(recs.ok());
    auto cam = io::to_camera_io((*recs)[0], "cams.json");
    REQUIRE_FALSE(cam.ok());
    CHECK(cam.status().message() == "cams.json: camera 'd' (model " + std::string(model) + "): parameter fx is required");
  }
  // a record built in code (not parsed) with a bad focal length: named once, with the value
  io::CameraRecord rec;
  rec.id = "d";
  rec.model = "opencv";
  rec.parameters = {{"fx", -3.0}, {"fy", 3000.0}, {"cx", 1.0}, {"cy", 2.0}};
  auto cam = io::to_camera_io(rec, "cams.json");
  REQUIRE_FALSE(cam.ok());
  CHECK(cam.status().message() == "cams.json: camera 'd' (model opencv): focal lengths fx = -3, fy = 3000 px must be > 0");
}

TEST_CASE("EO table: bad position_control / attitude_control values name the file, the line, the column and the value") {
  auto eo_error = [](const char* text) {
    auto r = io::parse_exterior_orientations(text, "eo.txt", iso::core::AngleUnit::kDeg);
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  CHECK(eo_error("# image time X Y Z attitude_control\na 0 1 2 3 ABSOLUTE\n") ==
        "eo.txt:2:11: field 'attitude_control': expected config, absolute, relative or none (value 'ABSOLUTE')");
  CHECK(eo_error("# image time X Y Z position_control attitude_control\na 0 1 2 3 absolute 1\n") ==
        "eo.txt:2:20: field 'attitude_control': expected config, absolute, relative or none (value '1')");
  CHECK(eo_error("# image time X Y Z position_control\na 0 1 2 3 relative\nb 1 1 2 3 nan\n") ==
        "eo.txt:3:11: field 'position_control': expected config, absolute, relative or none (value 'nan')");
  CHECK(eo_error("# image time X Y Z position_control attitude_control\na 0 1 2 3 none absolute\nb 1 1 2 3 -1 none\n") ==
        "eo.txt:3:11: field 'position_control': expected config, absolute, relative or none (value '-1')");
  // the good values are read
  auto ok = io::parse_exterior_orientations("# image time X Y Z position_control attitude_control\na 0 1 2 3 none absolute\n"
                                            "b 1 1 2 3 relative config\n", "eo.txt", iso::core::AngleUnit::kDeg);
  REQUIRE_MESSAGE(ok.ok(), ok.status().to_string());
  REQUIRE(ok->size() == 2);
  CHECK((*ok)[0].position_control == m::EventControl::kNone);
  CHECK((*ok)[0].attitude_control == m::EventControl::kAbsolute);
  CHECK((*ok)[1].position_control == m::EventControl::kRelative);
  CHECK((*ok)[1].attitude_control == m::EventControl::kFromConfig);
}

TEST_CASE("project: an opencv block in px writes, loads back identical and adjusts") {
  auto o = *iso::simulation::preset("cr1");
  o.area_length_m = 80;
  o.area_width_m = 60;
  o.seed = 3;
  auto recs = io::parse_cameras(kOpenCvCamera, "cameras.json");
  REQUIRE(recs.ok());
  auto cam = io::to_camera_io((*recs)[0]);
  REQUIRE(cam.ok());
  cam->free.assign(cam->io.size(), false);
  cam->prior_sigma.assign(cam->io.size(), 0.0);
  o.camera = *cam;
  auto sim = iso::simulation::simulate(o);
  REQUIRE_MESSAGE(sim.ok(), sim.status().to_string());
  io::Project p;
  p.block = sim->block;
  p.block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  p.config = m::OrientationConfig::iso_absolute_position();
  const fs::path d = fresh_dir("opencv_project");
  REQUIRE(io::write_project(d, p).ok());
  auto q = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(q.ok(), q.status().to_string());
  CHECK(q->image_unit == "px");
  REQUIRE(q->block.cameras.size() == 1);
  CHECK(q->block.cameras[0].model == m::CameraModel::kOpenCv);
  CHECK(q->block.cameras[0].io == p.block.cameras[0].io);
  REQUIRE(q->block.measurements.size() == p.block.measurements.size());
  for (std::size_t k = 0; k < p.block.measurements.size(); ++k) {
    CHECK(q->block.measurements[k].xy == p.block.measurements[k].xy);  // px unchanged
    CHECK(q->block.measurements[k].sigma == p.block.measurements[k].sigma);
  }
  auto r = iso::test::orient_lm(q->block, q->config);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  CHECK(r->sigma0 == doctest::Approx(1.0).epsilon(0.15));
  CHECK(r->checkpoints.rms_m.maxCoeff() < 0.05);
}

TEST_CASE("project: mm image coordinates for a px camera without a sensor are an error naming the file") {
  const fs::path d = fresh_dir("unit_mismatch");
  write_text(d / "cameras.json", R"({"cameras": [{"id": "cam0", "model": "pinhole",
    "parameters": {"fx": 3000, "fy": 3000, "cx": 2000, "cy": 1500}}]})");
  write_text(d / "obs.txt", "# image point x y\na p 1 2\nb p 3 4\n");
  write_text(d / "project.json", R"({"frame": "none", "cameras": "cameras.json", "units": {"image": "mm"},
    "observations": {"image": {"file": "obs.txt", "sigma_mm": 0.003}}})");
  auto p = io::load_project(d / "project.json");
  REQUIRE_FALSE(p.ok());
  const std::string msg = p.status().message();
  CHECK(msg.find((d / "obs.txt").string()) != std::string::npos);
  CHECK(msg.find("camera 'cam0' (model pinhole, measured in px) need its sensor") != std::string::npos);
  CHECK(msg.find("nothing is converted") != std::string::npos);
  // with a sensor, mm coordinates are converted to the camera's px: x = 1 mm -> col = 1/0.005 + 1999.5
  write_text(d / "cameras.json", R"({"cameras": [{"id": "cam0", "model": "pinhole",
    "parameters": {"fx": 3000, "fy": 3000, "cx": 2000, "cy": 1500},
    "sensor": {"width_px": 4000, "height_px": 3000, "pixel_size_mm": 0.005}}]})");
  p = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(p.ok(), p.status().to_string());
  CHECK(p->block.measurements[0].xy.x() == doctest::Approx(1.0 / 0.005 + 1999.5).epsilon(1e-14));
  CHECK(p->block.measurements[0].xy.y() == doctest::Approx(-2.0 / 0.005 + 1499.5).epsilon(1e-14));
  CHECK(p->block.measurements[0].sigma == doctest::Approx(0.003 / 0.005).epsilon(1e-14));
}

TEST_CASE("COLMAP: SIMPLE_RADIAL and OPENCV_FISHEYE cameras are read exactly in pixels and written back") {
  io::ColmapModel model;
  io::ColmapCamera c1;
  c1.id = 1;
  c1.model = "SIMPLE_RADIAL";
  c1.width = 4000;
  c1.height = 3000;
  c1.params = {3000.0, 2001.5, 1498.25, -0.031};
  io::ColmapCamera c2;
  c2.id = 2;
  c2.model = "OPENCV_FISHEYE";
  c2.width = 1920;
  c2.height = 1080;
  c2.params = {900.0, 901.0, 960.5, 540.5, 0.02, -0.01, 0.003, -0.001};
  model.cameras = {c1, c2};
  io::ColmapImage im;
  im.id = 1;
  im.camera_id = 1;
  im.name = "a.jpg";
  im.qvec = {0, 1, 0, 0};
  im.tvec = {-1, 2, 100};
  im.points2d.push_back({2101.25, 1399.5, 7});
  model.images = {im};
  io::ColmapPoint3D pt;
  pt.id = 7;
  pt.xyz = {11, 2, 0};
  pt.track = {{1, 0}};
  model.points = {pt};
  // the thesis (mm) conversion refuses the distortion and names the way out
  auto mm = io::from_colmap(model, {0.005, 0.5});
  REQUIRE_FALSE(mm.ok());
  CHECK(mm.status().message().find("ColmapUnits::kPixel") != std::string::npos);
  io::ColmapBlockOptions o;
  o.units = io::ColmapUnits::kPixel;
  o.sigma_px = 0.7;
  auto b = io::from_colmap(model, o);
  REQUIRE_MESSAGE(b.ok(), b.status().to_string());
  REQUIRE(b->cameras.size() == 2);
  const m::CameraIo& a = b->cameras[0];
  CHECK(a.model == m::CameraModel::kOpenCv);
  CHECK(a.io[static_cast<std::size_t>(*a.index_of("k1"))] == -0.031);
  CHECK(a.io[static_cast<std::size_t>(*a.index_of("fx"))] == 3000.0);
  CHECK(a.io[static_cast<std::size_t>(*a.index_of("fy"))] == 3000.0);
  CHECK(a.io[static_cast<std::size_t>(*a.index_of("cy"))] == 1498.25);
  const m::CameraIo& f = b->cameras[1];
  CHECK(f.model == m::CameraModel::kKannalaBrandt);
  CHECK(f.io == std::vector<double>{0.02, -0.01, 0.003, -0.001, 900.0, 901.0, 960.5, 540.5});
  REQUIRE(b->measurements.size() == 1);
  CHECK(b->measurements[0].xy == Eigen::Vector2d(2101.25, 1399.5));
  CHECK(b->measurements[0].sigma == 0.7);
  CHECK(b->validate().ok());
  // back to COLMAP: the opencv camera as OPENCV (k2 p1 p2 = 0), the fisheye as OPENCV_FISHEYE
  auto back = io::to_colmap(*b, o);
  REQUIRE_MESSAGE(back.ok(), back.status().to_string());
  CHECK(back->cameras[0].model == "OPENCV");
  CHECK(back->cameras[0].params == std::vector<double>{3000.0, 3000.0, 2001.5, 1498.25, -0.031, 0, 0, 0});
  CHECK(back->cameras[1].model == "OPENCV_FISHEYE");
  CHECK(back->cameras[1].params == c2.params);
  CHECK(back->images[0].points2d[0].x == 2101.25);
  CHECK((back->images[0].tvec - im.tvec).norm() < 1e-12);
}

}  // namespace iso_tests_io_camera_models_io_test

namespace iso_tests_io_camera_models_io_test {

TEST_CASE("project: per-event control (absolute on some events, relative on the others) round-trips and adjusts") {
  auto o = *iso::simulation::preset("cr1");
  o.num_control = 0;
  o.seed = 4;
  auto sim = iso::simulation::simulate(o);
  REQUIRE(sim.ok());
  io::Project p;
  p.block = sim->block;
  p.block.system.lever_arm_in_c = sim->truth.system.lever_arm_in_c;
  p.config = m::OrientationConfig::iso_relative_position();
  const std::size_t n = p.block.aerial.size();
  for (int k = 0; k < 6; ++k) p.block.aerial[k * (n - 1) / 5].position_control = m::EventControl::kAbsolute;
  p.block.aerial[1].attitude_control = m::EventControl::kNone;
  const fs::path d = fresh_dir("event_control");
  REQUIRE(io::write_project(d, p).ok());
  auto q = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(q.ok(), q.status().to_string());
  REQUIRE(q->block.aerial.size() == n);
  int absolute = 0;
  for (std::size_t k = 0; k < n; ++k) {
    CHECK(q->block.aerial[k].position_control == p.block.aerial[k].position_control);
    CHECK(q->block.aerial[k].attitude_control == p.block.aerial[k].attitude_control);
    absolute += q->block.aerial[k].position_control == m::EventControl::kAbsolute;
  }
  CHECK(absolute == 6);
  auto r = iso::test::orient_lm(q->block, q->config);
  REQUIRE_MESSAGE(r.ok(), r.status().to_string());
  int abs_group = 0;
  for (const auto& g : r->groups)
    if (g.type == m::ObservationType::kAbsolutePosition) abs_group = g.count;
  CHECK(abs_group == 6);
  CHECK(r->checkpoints.rms_m.maxCoeff() < 0.08);
  // a bad value names the file, the line, the column and the value
  write_text(d / "eo_bad.txt", "# image time X Y Z position_control\na 0 1 2 3 absolut\n");
  auto bad = io::read_exterior_orientations(d / "eo_bad.txt", iso::core::AngleUnit::kDeg);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("eo_bad.txt:2") != std::string::npos);
  CHECK(bad.status().message().find("position_control") != std::string::npos);
  CHECK(bad.status().message().find("absolut") != std::string::npos);
}

}  // namespace iso_tests_io_camera_models_io_test
