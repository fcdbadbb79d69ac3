// The iso tables (control points, exterior orientations, trajectories) and the camera file:
// write -> read round trips and the error paths with their exact messages.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "iso/core/units.hpp"
#include "iso/io/camera_file.hpp"
#include "iso/io/control_points.hpp"
#include "iso/io/exterior_orientations.hpp"
#include "iso/io/trajectory_table.hpp"
#include "iso/lie/opk.hpp"
#include "iso/lie/rpy.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_tables_test {

namespace io = iso::io;
using iso::core::AngleUnit;

namespace {
bool rel_eq(double a, double b, double tol = 1e-12) { return std::abs(a - b) <= tol * std::max(1.0, std::abs(b)); }
bool rel_eq(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  for (int k = 0; k < 3; ++k)
    if (!rel_eq(a[k], b[k], tol)) return false;
  return true;
}
}  // namespace

TEST_CASE("tables: control points round trip and roles") {
  std::vector<io::ControlPointRecord> recs;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const iso::method::PointRole roles[3] = {iso::method::PointRole::kControl, iso::method::PointRole::kCheck,
                                           iso::method::PointRole::kTie};
  for (int k = 0; k < 30; ++k) {
    io::ControlPointRecord r;
    r.id = "P" + std::to_string(k);
    r.xyz = Eigen::Vector3d(2.6e6 + 1e4 * u(rng), 1.2e6 + 1e4 * u(rng), 400 + 50 * u(rng));
    r.sigma = Eigen::Vector3d(0.01, 0.01, 0.02) * (1.5 + u(rng));
    r.role = roles[k % 3];
    recs.push_back(r);
  }
  auto back = io::parse_control_points(io::format_control_points(recs, "EPSG:2056"), "gcp.txt");
  REQUIRE(back.ok());
  REQUIRE(back->size() == recs.size());
  for (std::size_t k = 0; k < recs.size(); ++k) {
    CHECK((*back)[k].id == recs[k].id);
    CHECK((*back)[k].xyz == recs[k].xyz);
    CHECK((*back)[k].sigma == recs[k].sigma);
    CHECK((*back)[k].role == recs[k].role);
  }
  auto aliases = io::parse_control_points("id,x,y,z,role\nA,1,2,3,GCP\nB,1,2,3,chp\nC,1,2,3,\n", "g.csv");
  REQUIRE(aliases.ok());
  CHECK((*aliases)[0].role == iso::method::PointRole::kControl);
  CHECK((*aliases)[1].role == iso::method::PointRole::kCheck);
  CHECK((*aliases)[2].role == iso::method::PointRole::kControl);  // empty: default
  CHECK_FALSE((*aliases)[0].has_sigma());
}

TEST_CASE("tables: control point errors") {
  auto msg = [](const std::string& t) {
    auto r = io::parse_control_points(t, "gcp.txt");
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  const std::string h = "# id X Y Z sigma_X sigma_Y sigma_Z role\n";
  CHECK(msg(h + "A 1 2 3 0.01 0.01 -0.02 control\n") ==
        "gcp.txt:2:19: field 'sigma_Z': must be > 0 (a standard deviation or size) (value '-0.02')");
  CHECK(msg(h + "A 1 2 3 0.01 0.01 0.02 contrl\n") ==
        "gcp.txt:2:24: field 'role': unknown role (valid: control, check, tie; aliases gcp, chp) (value 'contrl')");
  CHECK(msg(h + "A 1 2 3 0.01 0.01 0.02 control\nA 4 5 6 0.01 0.01 0.02 check\n") ==
        "gcp.txt:3:1: field 'id': duplicate point id (first on line 2) (value 'A')");
  CHECK(msg("# id X Y Z sigma_X sigma_Y\n") == "gcp.txt:1: columns sigma_X, sigma_Y, sigma_Z must all be present or all absent");
}

TEST_CASE("tables: exterior orientations round trip in deg, gon and rad, opk and rpy") {
  for (AngleUnit unit : {AngleUnit::kDeg, AngleUnit::kGon, AngleUnit::kRad}) {
    for (auto conv : {io::AttitudeConvention::kOpk, io::AttitudeConvention::kRpyNed}) {
      std::vector<io::ExteriorOrientationRecord> recs;
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int k = 0; k < 20; ++k) {
        io::ExteriorOrientationRecord r;
        r.image = "IMG_" + std::to_string(k);
        r.has_time = true;
        r.time_s = 345600.0 + 2.7 * k + 1e-3 * u(rng);
        r.nav.position = Eigen::Vector3d(6.5e5 + 100 * u(rng), 6.86e6 + 100 * u(rng), 1200 + u(rng));
        r.nav.sigma_position = Eigen::Vector3d(0.02, 0.02, 0.05);
        r.nav.attitude = conv;
        r.nav.angles_rad = Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 3.0 * u(rng));
        r.nav.sigma_angles_rad = Eigen::Vector3d::Constant(2.5e-4);
        r.nav.has_velocity = true;
        r.nav.velocity_mps = Eigen::Vector3d(60 * u(rng), 60 * u(rng), u(rng));
        r.nav.sigma_velocity_mps = Eigen::Vector3d::Constant(0.02);
        r.nav.has_angular_rate = true;
        r.nav.angular_rate_radps = Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.01 * u(rng));
        r.nav.sigma_angular_rate_radps = Eigen::Vector3d::Constant(5e-4);
        r.strip = k / 5;
        r.camera = "cam" + std::to_string(k % 2);
        r.set = k % 2;
        recs.push_back(r);
      }
      const std::string text = io::format_exterior_orientations(recs, unit);
      auto back = io::parse_exterior_orientations(text, "eo.txt", unit);
      REQUIRE(back.ok());
      REQUIRE(back->size() == recs.size());
      for (std::size_t k = 0; k < recs.size(); ++k) {
        const auto& a = (*back)[k];
        const auto& b = recs[k];
        CHECK(a.image == b.image);
        CHECK(a.time_s == b.time_s);
        CHECK(a.nav.position == b.nav.position);
        CHECK(a.nav.sigma_position == b.nav.sigma_position);
        CHECK(a.nav.attitude == conv);
        CHECK(rel_eq(a.nav.angles_rad, b.nav.angles_rad));
        CHECK(rel_eq(a.nav.sigma_angles_rad, b.nav.sigma_angles_rad));
        CHECK(a.nav.velocity_mps == b.nav.velocity_mps);
        CHECK(rel_eq(a.nav.angular_rate_radps, b.nav.angular_rate_radps));
        CHECK(rel_eq(a.nav.sigma_angular_rate_radps, b.nav.sigma_angular_rate_radps));
        CHECK(a.strip == b.strip);
        CHECK(a.camera == b.camera);
        CHECK(a.set == b.set);
      }
    }
  }
}

TEST_CASE("tables: angle units deg, gon and rad read to the same radians") {
  const double deg = 33.75, gon = 37.5, rad = 0.5890486225480862;  // the same angle
  auto read = [](const std::string& v, AngleUnit u) {
    auto r = io::parse_exterior_orientations("# image X Y Z omega phi kappa\ni 0 0 0 0 0 " + v + "\n", "eo.txt", u);
    REQUIRE(r.ok());
    return (*r)[0].nav.angles_rad[2];
  };
  CHECK(read(iso::io::detail::format_double(deg), AngleUnit::kDeg) == doctest::Approx(rad).epsilon(1e-15));
  CHECK(read(iso::io::detail::format_double(gon), AngleUnit::kGon) == doctest::Approx(rad).epsilon(1e-15));
  CHECK(read(iso::io::detail::format_double(rad), AngleUnit::kRad) == rad);
  CHECK(std::abs(read("400", AngleUnit::kGon) - 2 * M_PI) < 1e-15);
}

TEST_CASE("tables: exterior orientation errors") {
  auto msg = [](const std::string& t) {
    auto r = io::parse_exterior_orientations(t, "eo.txt", AngleUnit::kDeg);
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  CHECK(msg("# image X Y Z omega phi kappa roll pitch yaw\n") ==
        "eo.txt:1: give the attitude either as omega phi kappa or as roll pitch yaw, not both");
  CHECK(msg("# image X Y Z omega phi\n") == "eo.txt:1: columns omega, phi, kappa must all be present or all absent");
  CHECK(msg("# image X Y Z sigma_roll sigma_pitch sigma_yaw\n") ==
        "eo.txt:1: columns sigma_roll, sigma_pitch, sigma_yaw need roll pitch yaw");
  CHECK(msg("# image X Y Z strip\na 1 2 3 0\na 1 2 3 0\n") ==
        "eo.txt:3:1: field 'image': duplicate image id in navigation set 0 (first on line 2) (value 'a')");
  CHECK(msg("# image X Y Z strip\na 1 2 3 x\n") == "eo.txt:2:9: field 'strip': not an integer (value 'x')");
  CHECK(msg("# image X Y Z strip\na 1 2 3 -2\n") == "eo.txt:2:9: field 'strip': must be >= 0 (or -1: no strip) (value '-2')");
  CHECK(msg("# image X Y Z roll pitch yaw sigma_roll sigma_pitch sigma_yaw\na 1 2 3 0 0 0 0.1 0 0.1\n") ==
        "eo.txt:2:19: field 'sigma_pitch': must be > 0 (a standard deviation or size) (value '0')");
}

TEST_CASE("tables: trajectory into NavSample and back") {
  std::vector<iso::trajectory::NavSample> s(5);
  for (int k = 0; k < 5; ++k) {
    s[k].time_s = 100.0 + 0.01 * k;
    s[k].position_in_n = Eigen::Vector3d(1.0 + k, 2.0, 3.0 - 0.1 * k);
    s[k].has_velocity = true;
    s[k].velocity_in_n = Eigen::Vector3d(100.0, 0.5, -0.25);
    s[k].has_attitude = true;
    s[k].n_from_b = iso::lie::from_rpy_ned(0.01 * k, -0.02, 1.0 + 0.1 * k);
    s[k].has_angular_rate = true;
    s[k].angular_rate_in_b = Eigen::Vector3d(0.01, 0.02, -0.03 * k);
    s[k].sigma_position_m = Eigen::Vector3d(0.02, 0.02, 0.04);
  }
  auto text = io::format_trajectory(s, io::AttitudeConvention::kRpyNed, AngleUnit::kDeg);
  REQUIRE(text.ok());
  CHECK(text->find("sigma_vx") == std::string::npos);  // not given -> not written
  auto back = io::parse_trajectory(*text, "traj.txt", AngleUnit::kDeg);
  REQUIRE(back.ok());
  REQUIRE(back->size() == 5);
  for (int k = 0; k < 5; ++k) {
    CHECK((*back)[k].time_s == s[k].time_s);
    CHECK((*back)[k].position_in_n == s[k].position_in_n);
    CHECK((*back)[k].velocity_in_n == s[k].velocity_in_n);
    CHECK(((*back)[k].n_from_b - s[k].n_from_b).norm() < 1e-14);
    CHECK(rel_eq((*back)[k].angular_rate_in_b, s[k].angular_rate_in_b));
    CHECK((*back)[k].sigma_position_m == s[k].sigma_position_m);
    CHECK(std::isnan((*back)[k].sigma_velocity_mps.x()));
    CHECK((*back)[k].has_attitude);
  }
  auto bad = io::parse_trajectory("# time X Y Z\n1 0 0 0\n1 0 0 0\n", "traj.txt", AngleUnit::kDeg);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message() == "traj.txt:3:1: field 'time': times must be strictly increasing (previous 1) (value '1')");
}

TEST_CASE("tables: camera file round trip and mapping to the thesis Brown CameraIo") {
  iso::method::CameraIo cam;
  cam.id = "nex5r";
  cam.io = {15.8352, -0.0645, 0.0609, -2.62e-4, 1.42e-6, 1e-9, 3e-6, -2e-6};
  cam.free = {true, true, true, true, true, false, false, false};
  cam.prior_sigma[0] = 0.05;
  io::SensorGeometry g;
  g.width_px = 4912;
  g.height_px = 3264;
  g.width_mm = 4912 * 0.00478;
  g.height_mm = 3264 * 0.00478;
  auto rec = io::camera_record_from_io(cam, g);
  auto back = io::parse_cameras(io::format_cameras({rec}), "cameras.json");
  REQUIRE(back.ok());
  REQUIRE(back->size() == 1);
  auto io2 = io::to_camera_io((*back)[0]);
  REQUIRE(io2.ok());
  CHECK(io2->id == cam.id);
  CHECK(io2->io == cam.io);
  CHECK(io2->free == cam.free);
  CHECK(io2->prior_sigma == cam.prior_sigma);
  CHECK((*back)[0].sensor.pixel_width_mm == doctest::Approx(0.00478).epsilon(1e-14));
  auto sensor = io::to_sensor((*back)[0]);
  REQUIRE(sensor.ok());
  CHECK(sensor->width_px_ == 4912);
  // short names and comments
  auto shortnames = io::parse_cameras(
      "// c only\n{\"cameras\": [{\"id\": \"a\", \"model\": \"photogrammetric_brown\", \"parameters\": {\"c\": 35, \"x0\": 0.1}}]}",
      "c.json");
  REQUIRE(shortnames.ok());
  auto a = io::to_camera_io((*shortnames)[0]);
  REQUIRE(a.ok());
  CHECK(a->io[0] == 35.0);
  CHECK(a->io[1] == 0.1);
}

TEST_CASE("tables: camera file errors name the key path") {
  auto msg = [](const std::string& t) {
    auto r = io::parse_cameras(t, "cameras.json");
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  CHECK(msg(R"({"cameras": [{"id": "a", "model": "browm", "parameters": {"c_mm": 35}}]})") ==
        "cameras.json: field 'cameras[0].model': camera model 'browm' is not registered (valid: photogrammetric_brown, "
        "photogrammetric_australis, photogrammetric_pinhole, opencv, pinhole, kannala_brandt, bal, fov, "
        "thin_prism_fisheye); 'brown' is an alias "
        "of photogrammetric_brown (value 'browm')");
  CHECK(msg(R"({"cameras": [{"id": "a", "model": "brown", "parameters": {"c_mm": 35, "k1": 0}}]})") ==
        "cameras.json: field 'cameras[0].parameters.k1': unknown parameter of model 'brown' (valid: c_mm, x0_mm, y0_mm, "
        "K1, K2, K3, P1, P2) (value 'k1')");
  CHECK(msg(R"({"cameras": [{"id": "a", "model": "brown", "parameters": {"c_mm": "35"}}]})") ==
        "cameras.json: field 'cameras[0].parameters.c_mm': expected a number, got a string (value '35')");
  CHECK(msg(R"({"cameras": [{"id": "a", "model": "brown", "sensor": {"width_px": 100, "width_mm": 1.0, "pixel_size_mm": 0.02}}]})") ==
        "cameras.json: field 'cameras[0].sensor.width_mm': sensor size 1 mm contradicts 100 px * 0.02 mm (value '')");
  CHECK(msg(R"({"cameras": [{"id": "a", "model": "brown", "lens": 1}]})") ==
        "cameras.json: field 'cameras[0].lens': unknown key (valid here: id, model, parameters, sensor, free, prior_sigma) (value '')");
  CHECK(msg("{\"cameras\": [\n  {\"id\": \"a\",, }]}") ==
        "cameras.json:2:14: invalid JSON: syntax error while parsing object key - unexpected ','; expected string literal");
  auto cv = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "opencv", "parameters": {"fx": 1000, "k1": 0.1}}]})", "c.json");
  REQUIRE(cv.ok());
  auto io2 = io::to_camera_io((*cv)[0], "c.json");
  REQUIRE_FALSE(io2.ok());
  CHECK(io2.status().code() == iso::core::StatusCode::kInvalidArgument);
  CHECK(io2.status().message() == "c.json: camera 'a' (model opencv): parameter fy is required");
  auto noc = io::parse_cameras(R"({"cameras": [{"id": "a", "model": "brown"}]})", "c.json");
  REQUIRE(noc.ok());
  CHECK(io::to_camera_io((*noc)[0]).status().message() == "camera 'a': parameter c_mm (principal distance) is required");
}
}  // namespace iso_tests_io_tables_test
