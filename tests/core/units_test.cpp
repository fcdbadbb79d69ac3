#include <doctest/doctest.h>

#include <cmath>

#include "iso/core/units.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_core_units_test {

namespace core = iso::core;

TEST_CASE("units: right angles in every unit") {
  const double half_pi = core::kPi<double> / 2;
  CHECK(core::deg_to_rad(90.0) == doctest::Approx(half_pi).epsilon(1e-16));
  CHECK(core::gon_to_rad(100.0) == doctest::Approx(half_pi).epsilon(1e-16));
  CHECK(core::rad_to_deg(half_pi) == doctest::Approx(90.0).epsilon(1e-16));
  CHECK(core::rad_to_gon(half_pi) == doctest::Approx(100.0).epsilon(1e-16));
  CHECK(core::arcsec_to_rad(3600.0) == doctest::Approx(core::deg_to_rad(1.0)).epsilon(1e-16));
  CHECK(core::mm_to_m(15.8777) == doctest::Approx(0.0158777).epsilon(1e-16));
  CHECK(core::m_to_mm(0.0158777) == doctest::Approx(15.8777).epsilon(1e-16));
}

TEST_CASE("units: round trips deg and gon to 1e-15 relative over a grid") {
  for (double a = -720.0; a <= 720.0; a += 7.3) {
    CHECK(core::rad_to_deg(core::deg_to_rad(a)) == doctest::Approx(a).epsilon(1e-15));
    CHECK(core::rad_to_gon(core::gon_to_rad(a)) == doctest::Approx(a).epsilon(1e-15));
    for (auto u : {core::AngleUnit::kRad, core::AngleUnit::kDeg, core::AngleUnit::kGon})
      CHECK(core::from_rad(core::to_rad(a, u), u) == doctest::Approx(a).epsilon(1e-15));
  }
  // 1 gon = 0.9 deg exactly
  CHECK(core::rad_to_deg(core::gon_to_rad(1.0)) == doctest::Approx(0.9).epsilon(1e-15));
}

TEST_CASE("units: float instantiation") {
  const float r = core::deg_to_rad(180.0f);
  CHECK(r == doctest::Approx(3.14159265f).epsilon(1e-7));
}

TEST_CASE("units: parse angle and length units, reject unknown ones with the value") {
  CHECK(*core::parse_angle_unit("deg") == core::AngleUnit::kDeg);
  CHECK(*core::parse_angle_unit("gon") == core::AngleUnit::kGon);
  CHECK(*core::parse_angle_unit("radians") == core::AngleUnit::kRad);
  auto bad = core::parse_angle_unit("grads");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("'grads'") != std::string::npos);
  CHECK(*core::parse_length_unit("px") == core::LengthUnit::kPx);
  CHECK_FALSE(core::parse_length_unit("inch").ok());
  CHECK(std::string(core::to_string(core::AngleUnit::kGon)) == "gon");
}

TEST_CASE("units: wrap_pi maps into the half-open interval from -pi to pi") {
  const double pi = core::kPi<double>;
  CHECK(core::wrap_pi(pi) == doctest::Approx(pi));
  CHECK(core::wrap_pi(-pi) == doctest::Approx(pi));
  CHECK(core::wrap_pi(3 * pi / 2) == doctest::Approx(-pi / 2));
  CHECK(core::wrap_pi(-5 * pi / 2) == doctest::Approx(-pi / 2));
  CHECK(core::wrap_pi(0.25) == doctest::Approx(0.25));
}
}  // namespace iso_tests_core_units_test
