// OpenSfM gcp_list.txt: the berlin sample (26 observations of 10 GCPs, values checked literally
// against the file), error classes and a deterministic mutation test.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "iso/io/opensfm_gcp.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_opensfm_gcp_test {

using iso::io::parse_opensfm_gcp_list;

TEST_CASE("OpenSfM berlin gcp_list: 26 observations of 10 GCPs") {
  auto r = iso::io::read_opensfm_gcp_list(ISO_REQUIRE_DATA("opensfm_berlin/gcp_list.txt"));
  REQUIRE(r.ok());
  CHECK(r->projection == "WGS84");
  CHECK(r->kind == iso::io::GcpProjection::kWgs84);
  REQUIRE(r->observations.size() == 26);
  REQUIRE(r->points.size() == 10);
  // Line 2: "13.4007407457 52.519134104 12.0792090446 2639.18148357 938.06742366 02.jpg"
  const auto& o0 = r->observations[0];
  CHECK(o0.x == 13.4007407457);
  CHECK(o0.y == 52.519134104);
  CHECK(o0.z == 12.0792090446);
  CHECK(o0.pixel_x == 2639.18148357);
  CHECK(o0.pixel_y == 938.06742366);
  CHECK(o0.image == "02.jpg");
  CHECK(o0.line == 2);
  // Last line: "13.4004244224 52.5192315619 15.7178857876 396.58816002 1077.81481889 01.jpg"
  const auto& ol = r->observations.back();
  CHECK(ol.pixel_x == 396.58816002);
  CHECK(ol.pixel_y == 1077.81481889);
  CHECK(ol.image == "01.jpg");
  CHECK(ol.point == 9);
  // Rays per GCP in file order: 3 3 2 3 3 2 3 3 2 2.
  const int rays[10] = {3, 3, 2, 3, 3, 2, 3, 3, 2, 2};
  for (int k = 0; k < 10; ++k) CHECK(r->points[static_cast<std::size_t>(k)].observations.size() == static_cast<std::size_t>(rays[k]));
  CHECK(r->points[3].id == "gcp3");
  CHECK(r->points[3].z == 6.01987954788);
  CHECK(r->observations[r->points[3].observations[2]].image == "03.jpg");
}

TEST_CASE("OpenSfM gcp errors: header, field count, number, range, duplicate") {
  auto msg = [](const std::string& t) {
    auto r = parse_opensfm_gcp_list(t, "g.txt");
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  CHECK(msg("13.4 52.5 12 1 2 a.jpg\n").find("g.txt:1:1: field 'projection'") != std::string::npos);
  CHECK(msg("WGS84\n13.4 52.5 12 1 2\n").find("g.txt:2:") != std::string::npos);
  CHECK(msg("WGS84\n13.4 52.5 1x2 1 2 a.jpg\n").find("g.txt:2:11: field 'z'") != std::string::npos);
  CHECK(msg("WGS84\n13.4 95.5 12 1 2 a.jpg\n").find("field 'lat_deg'") != std::string::npos);
  CHECK(msg("WGS84\n13.4 52.5 12 -1 2 a.jpg\n").find("field 'pixel_x'") != std::string::npos);
  CHECK(msg("WGS84\n1 2 3 4 5 a.jpg\n1 2 3 6 7 a.jpg\n").find("already measured in this image on line 2") !=
        std::string::npos);
  CHECK(msg("WGS84 UTM 99N\n").find("field 'utm_zone'") != std::string::npos);
  CHECK(msg("").find("empty file") != std::string::npos);
  auto utm = parse_opensfm_gcp_list("WGS84 UTM 32N\n500000 5200000 100 10 20 a.jpg\n", "u.txt");
  REQUIRE(utm.ok());
  CHECK(utm->kind == iso::io::GcpProjection::kUtm);
  CHECK(utm->utm_zone == 32);
  CHECK(utm->utm_north);
}

TEST_CASE("OpenSfM gcp reader: deterministic mutations never crash and name the file") {
  const std::string good =
      "WGS84\n13.4007407457 52.519134104 12.0792090446 2639.18148357 938.06742366 02.jpg\n"
      "13.400502446 52.5192511585 16.7021233002 711.233808747 616.364646064 02.jpg\n"
      "13.400502446 52.5192511585 16.7021233002 766.061642057 1133.00703178 01.jpg\n";
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789 .-e\n\tWjpg#";
  int failures = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string t = good;
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t pos = rng() % t.size();
      if (rng() % 2) t[pos] = alphabet[rng() % alphabet.size()];
      else t.erase(pos, 1 + rng() % 6);
      if (t.empty()) t = "#";
    }
    auto r = parse_opensfm_gcp_list(t, "mut.txt");
    if (!r.ok()) {
      ++failures;
      CHECK(r.status().message().rfind("mut.txt", 0) == 0);
    } else {
      for (const auto& o : r->observations) CHECK(o.point >= 0);
    }
  }
  CHECK(failures > 50);
}
}  // namespace iso_tests_io_opensfm_gcp_test
