// Project files: the fixture project loads into a valid block, px -> mm against a hand computation,
// frame conversions against GeographicLib, roll/pitch/yaw into the mapping frame, write_project of
// a simulated block round-trips, and the key-path error messages.
#include <doctest/doctest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "iso/io/project.hpp"
#include "iso/lie/rpy.hpp"
#include "iso/lie/so3.hpp"
#include "iso/simulation/block_simulator.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_project_test {

namespace io = iso::io;
namespace fs = std::filesystem;

namespace {
const fs::path kFixture = fs::path(__FILE__).parent_path() / "data" / "demo";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("iso_io_tables_" + name);
  std::error_code ec;
  fs::remove_all(d, ec);
  fs::create_directories(d);
  return d;
}
void put(const fs::path& f, const std::string& text) {
  std::ofstream o(f, std::ios::binary);
  o << text;
}
const char* kCamera = R"({"cameras": [{"id": "cam0", "model": "brown", "parameters": {"c_mm": 15.0},
  "sensor": {"width_px": 1000, "height_px": 800, "pixel_size_mm": 0.005}}]})";
}  // namespace

TEST_CASE("project: the fixture project loads into a block that validates") {
  auto p = io::load_project(kFixture / "project.json");
  REQUIRE_MESSAGE(p.ok(), p.status().to_string());
  const auto& B = p->block;
  CHECK(B.validate().ok());
  CHECK(B.cameras.size() == 1);
  CHECK(B.images.size() == 12);
  CHECK(B.points.size() == 36);
  CHECK(B.measurements.size() == 224);
  CHECK(B.aerial.size() == 12);
  int control = 0, check = 0;
  for (const auto& pt : B.points) {
    control += pt.role == iso::method::PointRole::kControl;
    check += pt.role == iso::method::PointRole::kCheck;
  }
  CHECK(control == 4);
  CHECK(check == 2);
  CHECK(B.points[0].sigma_m == Eigen::Vector3d(0.01, 0.01, 0.02));
  CHECK(B.cameras[0].free == std::vector<bool>{true, true, true, false, false, false, false, false});
  CHECK(B.cameras[0].io[0] == 15.8352);
  CHECK(B.cameras[0].width_mm == doctest::Approx(4912 * 0.00478));
  CHECK(p->config.name == "iso_full_aerial_control");
  CHECK(p->config.attitude == iso::method::ControlMode::kAbsolute);
  CHECK(p->config.free_lever_arm);
  CHECK(p->config.lever_arm_prior_sigma_m == 0.5);
  CHECK(p->config.free_boresight);
  CHECK_FALSE(p->config.estimate_delay);
  CHECK(p->config.max_pair_separation_s == 5.0);
  CHECK(p->config.data_snooping);
  CHECK(p->config.snooping_critical_value == 3.29);
  CHECK(p->backend == "lm-schur-dense");
  CHECK(p->frame.crs == "local:47,8,500");
  CHECK(p->frame.description.find("local Cartesian") != std::string::npos);
  CHECK(p->outputs.svg_dir == "out/svg");
  CHECK(p->resolve(p->outputs.ply) == (kFixture / "out" / "block.ply").lexically_normal());
  CHECK(p->image_unit == "px");
  // imu sigma default 0.015 deg -> rad; GNSS sigmas per row.
  CHECK(B.aerial[0].sigma_attitude_rad.x() == doctest::Approx(0.015 * M_PI / 180).epsilon(1e-14));
  CHECK(B.aerial[0].sigma_position_m == Eigen::Vector3d(0.02, 0.02, 0.04));
  CHECK(B.images[0].has_eo);
  CHECK(B.images[0].strip == 0);
  CHECK(B.images[1].time_s == 1003.1018);
}

TEST_CASE("project: pixel coordinates and sigmas to mm against a hand computation") {
  auto p = io::load_project(kFixture / "project.json");
  REQUIRE(p.ok());
  // First line: img0 t0 1983.332 1817.434; sensor 4912 x 3264 px of 0.00478 mm, integer centres:
  // col_c = 2455.5, row_c = 1631.5; x = (1983.332 - 2455.5) 0.00478 = -2.25696304,
  // y = -(1817.434 - 1631.5) 0.00478 = -0.88876452; sigma 1 px = 0.00478 mm.
  const auto& m = p->block.measurements[0];
  CHECK(p->block.images[static_cast<std::size_t>(m.image)].id == "img0");
  CHECK(p->block.points[static_cast<std::size_t>(m.point)].id == "t0");
  CHECK(m.xy.x() == doctest::Approx(-2.25696304).epsilon(1e-13));
  CHECK(m.xy.y() == doctest::Approx(-0.88876452).epsilon(1e-13));
  CHECK(m.sigma == doctest::Approx(0.00478).epsilon(1e-15));
  // Half-integer centres move the centre by half a pixel: col_c = 2456, row_c = 1632.
  const fs::path d = temp_dir("half_integer");
  for (const char* f : {"cameras.json", "image_observations.txt", "control_points.csv", "exterior_orientations.txt"})
    fs::copy_file(kFixture / f, d / f);
  std::ifstream in(kFixture / "project.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "\"integer_centres\"";
  text.replace(text.find(key), key.size(), "\"half_integer_centres\"");
  put(d / "project.json", text);
  auto q = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(q.ok(), q.status().to_string());
  CHECK(q->block.measurements[0].xy.x() == doctest::Approx((1983.332 - 2456.0) * 0.00478).epsilon(1e-13));
  CHECK(q->block.measurements[0].xy.y() == doctest::Approx(-(1817.434 - 1632.0) * 0.00478).epsilon(1e-13));
}

TEST_CASE("project: WGS 84 control points into UTM and local Cartesian frames, checked with GeographicLib") {
  const double ll[3][3] = {{47.3768870, 8.5476700, 450.0}, {47.3801234, 8.5512345, 470.5}, {47.3702468, 8.5398765, 430.25}};
  std::string gcp = "# id X Y Z role\n";
  for (int k = 0; k < 3; ++k)
    gcp += "G" + std::to_string(k) + " " + io::detail::format_double(ll[k][0]) + " " + io::detail::format_double(ll[k][1]) +
           " " + io::detail::format_double(ll[k][2]) + " control\n";
  const fs::path d = temp_dir("frames");
  put(d / "gcp.txt", gcp);
  put(d / "obs.txt", "# image point x y\na G0 1 2\nb G0 1.5 2\na G1 3 4\nb G1 3 4.5\n");
  put(d / "cameras.json", kCamera);
  auto project = [&](const std::string& frame) {
    return std::string("{\"frame\": ") + frame + R"(, "cameras": "cameras.json",
      "observations": {"image": {"file": "obs.txt", "sigma_mm": 0.003},
                       "control_points": {"file": "gcp.txt", "crs": "EPSG:4326", "sigma_m": [0.01, 0.01, 0.02]}}})";
  };
  SUBCASE("UTM zone 32 north") {
    put(d / "project.json", project(R"({"type": "utm", "zone": 32, "hemisphere": "north"})"));
    auto p = io::load_project(d / "project.json");
    REQUIRE_MESSAGE(p.ok(), p.status().to_string());
    CHECK(p->frame.crs == "EPSG:32632");
    for (int k = 0; k < 3; ++k) {
      int zone = 0;
      bool north = false;
      double x = 0, y = 0;
      GeographicLib::UTMUPS::Forward(ll[k][0], ll[k][1], zone, north, x, y, 32);
      const auto& r = p->block.points[static_cast<std::size_t>(k)].reference_in_m;
      CHECK(std::abs(r.x() - x) < 1e-6);
      CHECK(std::abs(r.y() - y) < 1e-6);
      CHECK(r.z() == ll[k][2]);
      CHECK(p->block.points[static_cast<std::size_t>(k)].sigma_m == Eigen::Vector3d(0.01, 0.01, 0.02));
    }
    CHECK(p->notes.size() == 1);  // G2 is not observed
  }
  SUBCASE("local Cartesian at an origin") {
    put(d / "project.json", project(R"("local:47.375,8.545,440")"));
    auto p = io::load_project(d / "project.json");
    REQUIRE_MESSAGE(p.ok(), p.status().to_string());
    GeographicLib::LocalCartesian lc(47.375, 8.545, 440.0);
    for (int k = 0; k < 3; ++k) {
      double x = 0, y = 0, z = 0;
      lc.Forward(ll[k][0], ll[k][1], ll[k][2], x, y, z);
      const auto& r = p->block.points[static_cast<std::size_t>(k)].reference_in_m;
      CHECK(std::abs(r.x() - x) < 1e-6);
      CHECK(std::abs(r.y() - y) < 1e-6);
      CHECK(std::abs(r.z() - z) < 1e-6);
    }
  }
}

TEST_CASE("project: roll pitch yaw (NED) into the local Cartesian mapping frame, checked with GeographicLib") {
  const fs::path d = temp_dir("rpy");
  put(d / "cameras.json", kCamera);
  // Event 1.2 km east and 0.8 km north of the origin: the local level there is tilted w.r.t. the
  // origin's (about 2e-4 rad), which the conversion must include.
  put(d / "eo.txt",
      "# image time X Y Z roll pitch yaw sigma_X sigma_Y sigma_Z sigma_roll sigma_pitch sigma_yaw\n"
      "a 1 1200 800 150 2.5 -3.0 75.0 0.02 0.02 0.04 0.01 0.01 0.02\n"
      "b 2 0 0 0 0 0 90 0.02 0.02 0.04 0.01 0.01 0.02\n");
  put(d / "obs.txt", "# image point x y\na t 1 2\nb t 1 2\n");
  put(d / "project.json", R"({"frame": "local:46.5,7.25,600", "cameras": "cameras.json", "units": {"angles": "deg"},
    "observations": {"image": {"file": "obs.txt", "sigma_mm": 0.003},
                     "exterior_orientations": {"file": "eo.txt"}}})");
  auto p = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(p.ok(), p.status().to_string());
  REQUIRE(p->block.aerial.size() == 2);
  GeographicLib::LocalCartesian lc(46.5, 7.25, 600.0);
  double lat = 0, lon = 0, h = 0;
  std::vector<double> Mv(9);
  lc.Reverse(1200, 800, 150, lat, lon, h, Mv);  // Mv: ENU at the point -> local frame at the origin
  Eigen::Matrix3d M_enu;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M_enu(i, j) = Mv[static_cast<std::size_t>(3 * i + j)];
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const double r = 2.5 * M_PI / 180, pi = -3.0 * M_PI / 180, y = 75.0 * M_PI / 180;
  const Eigen::Matrix3d expected = M_enu * enu_from_ned * iso::lie::from_rpy_ned(r, pi, y);
  CHECK((p->block.aerial[0].m_from_b - expected).norm() < 1e-9);
  CHECK((M_enu - Eigen::Matrix3d::Identity()).norm() > 1e-4);  // the tilt is really there
  // At the origin, yaw 90 deg (heading east): body x (forward) is the mapping x axis (east).
  const Eigen::Vector3d fwd = p->block.aerial[1].m_from_b * Eigen::Vector3d::UnitX();
  CHECK((fwd - Eigen::Vector3d::UnitX()).norm() < 1e-9);
  CHECK(p->block.aerial[0].sigma_attitude_rad.z() == doctest::Approx(0.02 * M_PI / 180).epsilon(1e-14));
  // approximate EO: R_c^m = R_b^m M^T
  const Eigen::Matrix3d m_from_c = iso::lie::rotation_from_angle_axis<double>(p->block.images[0].w_m_from_c);
  CHECK((m_from_c - expected * p->block.system.nominal_c_from_b.transpose()).norm() < 1e-9);
}

TEST_CASE("project: write_project of a simulated block loads back identical") {
  auto o = *iso::simulation::preset("cr1");
  o.area_length_m = 60;
  o.area_width_m = 30;
  o.tie_spacing_m = 15;
  o.num_control = 4;
  o.num_check = 2;
  o.delay_s = 0.01;
  auto sim = iso::simulation::simulate(o);
  REQUIRE(sim.ok());
  io::Project p;
  p.block = sim->block;
  p.block.system.lever_arm_in_c = Eigen::Vector3d(0.1, -0.2, 0.3);
  p.block.system.boresight_delta = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
  p.block.system.boresight_delta_per_set = {Eigen::Vector3d(4e-3, 5e-3, -6e-3), Eigen::Vector3d(-1e-4, 2e-4, 7e-3)};
  p.block.system.delay_s = 0.01;
  p.block.cameras[0].free[0] = true;
  p.block.cameras[0].prior_sigma[0] = 0.1;
  p.config = iso::method::OrientationConfig::spatio_temporal();
  p.config.max_pair_separation_s = 7.5;
  p.config.data_snooping = true;
  p.config.shared_boresight = true;
  p.config.position = iso::method::ControlMode::kRelative;
  p.config.gyro.angle_random_walk_rad_per_sqrt_s = 1e-5;
  p.backend = "lm-schur-sparse";
  p.outputs.json = "r.json";
  p.angle_unit = iso::core::AngleUnit::kGon;
  const fs::path d = temp_dir("write_project");
  REQUIRE(io::write_project(d, p).ok());
  auto q = io::load_project(d / "project.json");
  REQUIRE_MESSAGE(q.ok(), q.status().to_string());
  const auto& A = p.block;
  const auto& B = q->block;
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
  auto near3 = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return near(a.x(), b.x()) && near(a.y(), b.y()) && near(a.z(), b.z());
  };
  REQUIRE(B.images.size() == A.images.size());
  for (std::size_t i = 0; i < A.images.size(); ++i) {
    CHECK(B.images[i].id == A.images[i].id);
    CHECK(B.images[i].time_s == A.images[i].time_s);
    CHECK(B.images[i].strip == A.images[i].strip);
    CHECK(B.images[i].camera == A.images[i].camera);
    CHECK(near3(B.images[i].x0_in_m, A.images[i].x0_in_m));
    CHECK((B.images[i].w_m_from_c - A.images[i].w_m_from_c).norm() < 1e-12);
  }
  std::map<std::string, std::size_t> pid;
  for (std::size_t k = 0; k < B.points.size(); ++k) pid[B.points[k].id] = k;
  REQUIRE(B.points.size() == A.points.size());
  for (const auto& a : A.points) {
    REQUIRE(pid.count(a.id) == 1);
    const auto& b = B.points[pid[a.id]];
    CHECK(b.role == a.role);
    if (a.role != iso::method::PointRole::kTie) {
      CHECK(b.reference_in_m == a.reference_in_m);
      CHECK(b.sigma_m == a.sigma_m);
    }
  }
  REQUIRE(B.measurements.size() == A.measurements.size());
  for (std::size_t k = 0; k < A.measurements.size(); ++k) {
    const auto& a = A.measurements[k];
    const auto& b = B.measurements[k];
    CHECK(B.images[static_cast<std::size_t>(b.image)].id == A.images[static_cast<std::size_t>(a.image)].id);
    CHECK(B.points[static_cast<std::size_t>(b.point)].id == A.points[static_cast<std::size_t>(a.point)].id);
    CHECK(b.xy == a.xy);
    CHECK(b.sigma == a.sigma);
  }
  REQUIRE(B.aerial.size() == A.aerial.size());
  for (std::size_t k = 0; k < A.aerial.size(); ++k) {
    const auto& a = A.aerial[k];
    const auto& b = B.aerial[k];
    CHECK(b.image == a.image);
    CHECK(b.has_position == a.has_position);
    CHECK(b.has_attitude == a.has_attitude);
    CHECK(b.has_velocity == a.has_velocity);
    CHECK(b.has_angular_rate == a.has_angular_rate);
    CHECK(b.position_in_m == a.position_in_m);
    CHECK(b.sigma_position_m == a.sigma_position_m);
    CHECK((b.m_from_b - a.m_from_b).norm() < 1e-13);
    CHECK(near3(b.sigma_attitude_rad, a.sigma_attitude_rad));
    CHECK(b.velocity_in_m == a.velocity_in_m);
    CHECK(near3(b.angular_rate_in_b, a.angular_rate_in_b));
    CHECK(near3(b.sigma_angular_rate_radps, a.sigma_angular_rate_radps));
  }
  CHECK(B.cameras[0].io == A.cameras[0].io);
  CHECK(B.cameras[0].free == A.cameras[0].free);
  CHECK(B.cameras[0].prior_sigma == A.cameras[0].prior_sigma);
  CHECK(B.system.lever_arm_in_c == A.system.lever_arm_in_c);
  CHECK(near3(B.system.boresight_delta, A.system.boresight_delta));
  REQUIRE(B.system.boresight_delta_per_set.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) CHECK(near3(B.system.boresight_delta_per_set[k], A.system.boresight_delta_per_set[k]));
  CHECK(B.system.delay_s == A.system.delay_s);
  const auto& c = q->config;
  CHECK(c.name == "spatio_temporal");
  CHECK(c.position == iso::method::ControlMode::kRelative);
  CHECK(c.attitude == iso::method::ControlMode::kAbsolute);
  CHECK(c.estimate_delay);
  CHECK(c.max_pair_separation_s == 7.5);
  CHECK(c.data_snooping);
  CHECK(c.shared_boresight);
  CHECK(c.gyro.angle_random_walk_rad_per_sqrt_s == 1e-5);
  CHECK(q->backend == "lm-schur-sparse");
  CHECK(q->outputs.json == "r.json");
  CHECK(q->angle_unit == iso::core::AngleUnit::kGon);
}

TEST_CASE("project: errors name the project file and the key path") {
  const fs::path d = temp_dir("errors");
  put(d / "cameras.json", kCamera);
  put(d / "obs.txt", "# image point x y\na p 1 2\nb p 3 4\nc p 5 6\n");
  put(d / "eo.txt", "# image X Y Z omega phi kappa\na 0 0 100 0 0 0\nb 10 0 100 0 0 0\n");
  const std::string pj = (d / "project.json").string();
  auto load = [&](const std::string& text) {
    put(d / "project.json", text);
    auto p = io::load_project(d / "project.json");
    REQUIRE_FALSE(p.ok());
    return p.status().message();
  };
  const std::string base = R"("frame": "none", "cameras": "cameras.json")";
  const std::string obs = R"("observations": {"image": {"file": "obs.txt", "sigma_px": 1}})";
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "obs.txt", "sigma_px": -1}}})") ==
        pj + ": field 'observations.image.sigma_px': must be > 0 (value '-1')");
  CHECK(load("{" + base + R"(, "observation": {}})") ==
        pj + ": field 'observation': unknown key (valid here: format, version, name, frame, units, cameras, observations, "
             "system, parameters, method, backend, data_snooping, correlation_threshold, outputs) (value '')");
  CHECK(load("{" + base + ", " + obs + R"(, "method": {"preset": "iso_abs"}})") ==
        pj + ": field 'method.preset': unknown method preset 'iso_abs' (valid: indirect_so, iso_absolute_position, "
             "iso_relative_position, iso_full_aerial_control, iso_relative_attitude, fast_at, spatio_temporal) (value 'iso_abs')");
  CHECK(load("{" + base + ", " + obs + R"(, "method": {"preset": "fast_at", "overrides": {"positon": "absolute"}}})")
            .rfind(pj + ": field 'method.overrides.positon': unknown key (valid here: attitude, correlation_threshold, ", 0) == 0);
  CHECK(load("{" + base + ", " + obs + R"(, "method": {"overrides": {"position": "abs"}}})") ==
        pj + ": field 'method.overrides.position': expected none, absolute or relative (value 'abs')");
  CHECK(load("{" + base + ", " + obs + R"(, "backend": "lm-schur"})") ==
        pj + ": field 'backend': unknown backend 'lm-schur' (valid: auto, lm-schur-dense, lm-schur-sparse, lm-schur-pcg, "
             "gn-schur-dense, lm-sparse-cholesky, lm-dense) (value 'lm-schur')");
  CHECK(load("{" + base + ", " + obs + R"(, "system": {"boresight_per_set": [[0, 0, 0], [1, 2]]}})") ==
        pj + ": field 'system.boresight_per_set[1]': expected an array of three numbers (navigation set 2) (value '[1,2]')");
  CHECK(load(R"({"frame": {"type": "utm", "zone": 61}, "cameras": "cameras.json"})") ==
        pj + ": field 'frame.zone': must be in [1, 60] (value '61')");
  CHECK(load(R"({"frame": "EPSG:4326", "cameras": "cameras.json"})") ==
        pj + ": field 'frame': a mapping frame must be metric and local-level: local, UTM, LV95 or Lambert-93 (not "
             "EPSG:4326) (value 'EPSG:4326')");
  CHECK(load(R"({"cameras": "cameras.json"})") ==
        pj + ": field 'frame': required key is missing (use \"none\" for data in a local metric frame) (value '')");
  CHECK(load("{" + base + R"(, "units": {"angles": "grad", "image": "pixel"}, )" + obs + "}") ==
        pj + ": field 'units.image': expected mm or px (value 'pixel')");
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "missing.txt", "sigma_px": 1}}})") ==
        (d / "missing.txt").string() + ": cannot open file for reading (no such file)");
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "obs.txt"}}})") ==
        (d / "obs.txt").string() + ":2: no image sigma: add columns sigma_x sigma_y or set observations.image.sigma_px / "
                                   "sigma_mm in " + pj);
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "obs.txt", "sigma_px": 1},
      "exterior_orientations": {"file": "eo.txt", "use_as": "approximate"}}})") ==
        (d / "obs.txt").string() + ":4: field 'image': image id not in the exterior orientation table " +
            (d / "eo.txt").string() + " (value 'c')");
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "obs.txt", "sigma_px": 1},
      "exterior_orientations": {"file": "eo.txt"}}})") ==
        (d / "eo.txt").string() + ":2: no position sigmas: add columns sigma_X sigma_Y sigma_Z or set "
                                  "observations.gnss.sigma_m in " + pj);
  CHECK(load("{" + base + R"(, "observations": {"image": {"file": "obs.txt", "sigma_px": 1},
      "control_points": {"file": "obs.txt", "crs": "EPSG:4326"}}})") ==
        pj + ": field 'observations.control_points.crs': the mapping frame is \"none\": coordinates cannot be converted; "
             "set \"frame\" (value 'EPSG:4326')");
  CHECK(load("{\n  \"frame\": \"none\",\n  \"cameras\": [}\n") .rfind(pj + ":3:15: invalid JSON: syntax error", 0) == 0);
  put(d / "cam2.json", R"({"cameras": [{"id": "cam0", "model": "brown", "parameters": {"c_mm": 15.0}}]})");
  CHECK(load(R"({"frame": "none", "cameras": "cam2.json", "units": {"image": "px"}, )" + obs + "}") ==
        (d / "obs.txt").string() + ":2: image coordinates in px for camera 'cam0' (model photogrammetric_brown, measured "
                                   "in mm) need its sensor to convert (sensor.width_px, height_px and a pixel size in " +
            (d / "cam2.json").string() + "); nothing is converted without it");
  put(d / "cam3.json", R"({"cameras": [{"id": "k", "model": "kannala_brandt", "parameters": {"fx": 100}}]})");
  CHECK(load(R"({"frame": "none", "cameras": "cam3.json", )" + obs + "}") ==
        (d / "cam3.json").string() + ": camera 'k' (model kannala_brandt): parameter fy is required");
}

TEST_CASE("project: backend names") {
  for (const char* n : {"auto", "lm-schur-dense", "lm-schur-sparse", "lm-schur-pcg", "gn-schur-dense", "lm-sparse-cholesky", "lm-dense"}) {
    auto b = io::backend_name_check(n);
    REQUIRE(b.ok());
    CHECK(*b == n);
    CHECK(io::to_string(*io::parse_backend(n)) == std::string(n));
  }
  CHECK(io::parse_backend("lm-schur-pcg").value() == io::BackendKind::kLmSchurPcg);
  auto bad = io::backend_name_check("ceres");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().code() == iso::core::StatusCode::kNotFound);
  for (const char* n : io::kPresetNames) CHECK(io::preset_config(n)->name == n);
}
}  // namespace iso_tests_io_project_test
