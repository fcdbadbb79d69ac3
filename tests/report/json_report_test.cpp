#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fixture.hpp"
#include "iso/report/json_report.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_report_json_report_test {

namespace rep = iso::report;
using nlohmann::json;

TEST_CASE("json report: the stable keys parse back with the values of the hand-built result") {
  const auto r = iso::test::hand_result();
  const json j = json::parse(rep::json_report(r));
  CHECK(j.at("method") == "iso_full_aerial_control");
  CHECK(j.at("sigma0").get<double>() == doctest::Approx(1.05));
  CHECK(j.at("redundancy") == 600);
  CHECK(j.at("num_observations") == 1000);
  CHECK(j.at("num_unknowns") == 400);
  CHECK(j.at("iterations") == 7);
  CHECK(j.at("converged") == true);
  CHECK(j.at("termination") == "convergence");
  CHECK(j.at("seconds").get<double>() == doctest::Approx(1.25));
  const json& cp = j.at("checkpoints");
  CHECK(cp.at("count") == 2);
  REQUIRE(cp.at("mean_m").size() == 3);
  CHECK(cp.at("mean_m")[0].get<double>() == doctest::Approx(-0.010));
  CHECK(cp.at("rms_m")[1].get<double>() == doctest::Approx(std::sqrt(2e-4)));
  CHECK(cp.at("max_m")[2].get<double>() == doctest::Approx(0.030));
  CHECK(cp.at("residuals")[1].at("point") == "chp3");
  CHECK(cp.at("residuals")[1].at("d_m")[0].get<double>() == doctest::Approx(-0.030));
  const json& p = j.at("parameters");
  CHECK(p.size() == 5);
  CHECK(p.at("delay_s").at("value").get<double>() == doctest::Approx(-0.0092));
  CHECK(p.at("delay_s").at("sigma").get<double>() == doctest::Approx(0.0002));
  CHECK(p.at("c_mm").at("value").get<double>() == doctest::Approx(15.8352));
  CHECK(p.at("lever_arm_x_m").at("free") == false);
  // SI: the boresight stays in radians in JSON
  CHECK(p.at("boresight_dx_rad").at("value").get<double>() == doctest::Approx(-0.021 * 3.14159265358979323846 / 180));
  CHECK(p.at("boresight_dx_rad").at("unit").get<std::string>() == "rad");  // SI, the unit said
  CHECK(p.at("c_mm").at("unit").get<std::string>() == "mm");
  REQUIRE(j.at("rejected").size() == 1);
  CHECK(j.at("rejected")[0].at("w").get<double>() == doctest::Approx(4.2));
  CHECK(j.at("rejected")[0].at("image") == "img1");
  CHECK(j.at("rejected")[0].at("point") == "t7");
  CHECK(j.at("rejected")[0].at("type") == "image_point");
  REQUIRE(j.at("groups").size() == 2);
  CHECK(j.at("groups")[0].at("unit") == "mm");
  CHECK(j.at("groups")[0].at("rms")[0].get<double>() == doctest::Approx(0.00478));
  CHECK(j.at("correlations")[0].at("rho").get<double>() == doctest::Approx(0.91));
  CHECK(j.at("point_precision").at("count") == 2);
  CHECK(j.at("point_precision").at("mean_sigma_m")[1].get<double>() == doctest::Approx(0.015));
  CHECK(j.at("point_precision").at("max_sigma_m")[0].get<double>() == doctest::Approx(0.030));
  CHECK(j.at("control_point_precision").at("max_sigma_m")[2].get<double>() == doctest::Approx(0.004));
  CHECK(j.at("position_residuals").at("rms_m")[0].get<double>() == doctest::Approx(0.138));
  CHECK(j.at("notes").size() == 1);
}

TEST_CASE("json report: non-finite numbers become null and invalid UTF-8 never breaks the output") {
  auto r = iso::test::hand_result();
  r.sigma0 = std::numeric_limits<double>::quiet_NaN();
  r.parameters[0].sigma = std::numeric_limits<double>::infinity();
  r.checkpoints.rms_m.x() = -std::numeric_limits<double>::infinity();
  r.notes.push_back(std::string("bad \xff\xfe id"));
  const std::string text = rep::json_report(r, -1);
  CHECK(text.find("NaN") == std::string::npos);
  CHECK(text.find("Infinity") == std::string::npos);
  const json j = json::parse(text);  // throws (fails the test) on invalid JSON
  CHECK(j.at("sigma0").is_null());
  CHECK(j.at("parameters").at("c_mm").at("sigma").is_null());
  CHECK(j.at("checkpoints").at("rms_m")[0].is_null());
  CHECK(j.at("checkpoints").at("rms_m")[1].is_number());
  CHECK(j.at("notes").size() == 2);
  // one line with indent < 0
  CHECK(text.find('\n') == text.size() - 1);
}

TEST_CASE("json report: written file equals the string, bad path gives an io error") {
  const auto r = iso::test::hand_result();
  const auto path = (std::filesystem::temp_directory_path() / "iso_report_json_test.json").string();
  REQUIRE(rep::write_json_report(r, path).ok());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(ss.str() == rep::json_report(r));
  std::filesystem::remove(path);
  auto s = rep::write_json_report(r, "/nonexistent-dir-of-iso-tests/r.json");
  CHECK(s.code() == iso::core::StatusCode::kIoError);
  CHECK(s.message().find("/nonexistent-dir-of-iso-tests/r.json") != std::string::npos);
}
}  // namespace iso_tests_report_json_report_test
