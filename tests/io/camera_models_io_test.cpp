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
  recs = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "photogrammetric_australis", "parameters": {"c": 15}}]})", "c.json");
  REQUIRE(recs.ok());
  cam = io::to_camera_io((*recs)[0], "c.json");
  REQUIRE_FALSE(cam.ok());
  CHECK(cam.status().code() == iso::core::StatusCode::kUnsupported);
  CHECK(cam.status().message().find("kannala_brandt") != std::string::npos);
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
