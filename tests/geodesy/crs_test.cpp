#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "iso/geodesy/crs.hpp"
#include "tests/geodesy/reference_data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_geodesy_crs_test {

namespace geo = iso::geodesy;
namespace core = iso::core;
namespace ref = iso::test::geodesy;

TEST_CASE("crs: parse the supported codes and reject unknown ones clearly") {
  for (const char* t : {"EPSG:4326", "epsg:4979", "EPSG:4978", "EPSG:2056", "EPSG:2154", "EPSG:32632", "EPSG:32701",
                        "EPSG:32760", " local:47.3,8.5,400 "}) {
    auto c = geo::Crs::parse(t);
    CHECK_MESSAGE(c.ok(), t);
  }
  CHECK(geo::Crs::parse("EPSG:32632")->kind() == geo::CrsKind::kUtm);
  CHECK(geo::Crs::parse("local:47.3, 8.5, 400")->name() == "local:47.3,8.5,400");
  auto unknown = geo::Crs::parse("EPSG:31467");
  CHECK(unknown.status().code() == core::StatusCode::kNotFound);
  CHECK(unknown.status().message().find("EPSG:31467") != std::string::npos);
  CHECK(unknown.status().message().find("EPSG:2056") != std::string::npos);  // lists the supported ones
  CHECK(geo::Crs::parse("EPSG:32600").status().code() == core::StatusCode::kNotFound);  // zone 0
  CHECK(geo::Crs::parse("EPSG:32661").status().code() == core::StatusCode::kNotFound);
  CHECK(geo::Crs::parse("EPSG:abc").status().code() == core::StatusCode::kParseError);
  CHECK(geo::Crs::parse("WGS84").status().code() == core::StatusCode::kNotFound);
  auto bad_local = geo::Crs::parse("local:47.3,x,400");
  CHECK(bad_local.status().code() == core::StatusCode::kParseError);
  CHECK(bad_local.status().message().find("'x'") != std::string::npos);
  CHECK_FALSE(geo::Crs::parse("local:47.3,8.5").ok());
  // Locale-independent, whole-field numbers (core::parse_double): NaN and a decimal comma are named.
  CHECK(geo::Crs::parse("local:47.3,nan,400").status().message() ==
        "CRS 'local:47.3,nan,400': origin value 2 'nan': not a finite number (NaN and infinity are not accepted) "
        "(expected local:LAT,LON,H in deg, deg, m)");
  CHECK(geo::Crs::parse("local:47.3,8.5,4e2")->name() == "local:47.3,8.5,400");
  CHECK(geo::Crs::parse("EPSG:4326x").status().code() == core::StatusCode::kParseError);
  CHECK(geo::Crs::parse("EPSG:-4326").status().code() == core::StatusCode::kParseError);
  CHECK_FALSE(geo::Crs::parse("local:47.3,8.5,1,2").ok());
  auto lat_out = geo::Crs::parse("local:97,8,0");
  CHECK(lat_out.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(lat_out.status().message().find("97 deg") != std::string::npos);
}

TEST_CASE("crs: conversions reproduce the reference vectors (sections A, D, E, G)") {
  const auto wgs = *geo::Crs::parse("EPSG:4326");
  const auto lv95 = *geo::Crs::parse("EPSG:2056");
  const auto utm = *geo::Crs::parse("EPSG:32632");
  const auto ecef = *geo::Crs::parse("EPSG:4978");
  const auto local = *geo::Crs::parse("local:47.376887,8.547670,450.0");
  for (const auto& l : ref::reference_section('A')) {
    auto p = geo::convert(wgs, lv95, Eigen::Vector3d(l.in[0], l.in[1], l.in[2]));
    REQUIRE(p.ok());
    CHECK(std::abs((*p)[0] - l.out[0]) < 1e-3);
    CHECK(std::abs((*p)[1] - l.out[1]) < 1e-3);
    auto back = geo::convert(lv95, wgs, *p);
    REQUIRE(back.ok());
    CHECK(std::abs((*back)[0] - l.in[0]) < 1e-12);
    CHECK(std::abs((*back)[2] - l.in[2]) < 1e-8);
  }
  for (const auto& l : ref::reference_section('D')) {
    auto p = geo::convert(wgs, utm, Eigen::Vector3d(l.in[0], l.in[1], 0.0));
    REQUIRE(p.ok());
    CHECK(std::abs((*p)[0] - l.out[0]) < 1e-3);
    CHECK(std::abs((*p)[1] - l.out[1]) < 1e-3);
  }
  for (const auto& l : ref::reference_section('E')) {
    auto p = geo::convert(wgs, ecef, Eigen::Vector3d(l.in[0], l.in[1], l.in[2]));
    REQUIRE(p.ok());
    for (int i = 0; i < 3; ++i) CHECK(std::abs((*p)[i] - l.out[i]) < 1e-4);
  }
  for (const auto& l : ref::reference_section('G')) {
    auto p = geo::convert(wgs, local, Eigen::Vector3d(l.in[0], l.in[1], l.in[2]));
    REQUIRE(p.ok());
    for (int i = 0; i < 3; ++i) CHECK(std::abs((*p)[i] - l.out[i]) < 1e-4);
  }
  // LV95 -> UTM without going through text: both in WGS 84 terms.
  auto u = geo::convert(lv95, utm, Eigen::Vector3d(2600000.0, 1200000.0, 0.0));
  CHECK(u.ok());
}

TEST_CASE("crs: out-of-domain coordinates and NaN name the value") {
  const auto wgs = *geo::Crs::parse("EPSG:4326");
  const auto l93 = *geo::Crs::parse("EPSG:2154");
  auto r = geo::convert(wgs, l93, Eigen::Vector3d(91.0, 2.0, 0.0));
  CHECK(r.status().code() == core::StatusCode::kOutOfDomain);
  CHECK(r.status().message().find("latitude 91 deg") != std::string::npos);
  auto tokyo = geo::convert(wgs, l93, Eigen::Vector3d(35.7, 139.7, 0.0));
  CHECK(tokyo.status().message().find("Lambert-93") != std::string::npos);
  auto n = geo::convert(wgs, l93, Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 2.0, 0.0));
  CHECK(n.status().message().find("nan") != std::string::npos);
  // Paris in Lambert-93 and back.
  auto paris = geo::convert(wgs, l93, Eigen::Vector3d(48.8566, 2.3522, 35.0));
  REQUIRE(paris.ok());
  CHECK((*paris)[0] == doctest::Approx(652000).epsilon(0.002));
  CHECK((*paris)[1] == doctest::Approx(6862000).epsilon(0.0005));
}
}  // namespace iso_tests_geodesy_crs_test
