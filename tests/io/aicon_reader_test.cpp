// AICON flat-file readers (.ior .eor .phc .obc .scale): the shipped network read completely and
// compared with AICON's report (example.htm), the selection of active observations against the
// report's n and u, and error messages (file:line:field, offending text) for malformed input,
// including a deterministic mutation test.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "iso/io/aicon.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_aicon_reader_test {

using namespace iso::io;

namespace {
std::string stem() {
  const std::string ior = ISO_REQUIRE_DATA("jaicov_aicon_closerange/example.ior");
  return ior.substr(0, ior.size() - 4);
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("aicon reader: the shipped network, values as in AICON's report") {
  auto p = read_aicon(stem());
  REQUIRE_MESSAGE(p.ok(), p.status().to_string());
  REQUIRE(p->cameras.size() == 1);
  REQUIRE(p->images.size() == 115);
  REQUIRE(p->image_points.size() == 10366);
  REQUIRE(p->object_points.size() == 157);
  REQUIRE(p->scale_bars.size() == 1);
  const AiconCamera& c = p->cameras[0];
  // Report "Innere Orientierungen": Ck -2.878507e+001, Xh 1.734892e-002, Yh 5.668731e-002,
  // A1 -1.096069e-004, A2 1.495660e-007, A3 0, B1 5.798428e-006, B2 -8.644540e-006,
  // C1 -7.008010e-005, C2 -3.126270e-005, R0 13.488 ("Kamera/R0: 1 1.348800e+001").
  CHECK(c.id == 1);
  CHECK(c.ck_mm == doctest::Approx(-28.78507).epsilon(1e-12));
  CHECK(std::abs(c.xh_mm - 1.734892e-2) < 1e-5);
  CHECK(std::abs(c.yh_mm - 5.668731e-2) < 1e-5);
  CHECK(c.a1 == doctest::Approx(-1.096069e-4).epsilon(1e-5));
  CHECK(c.a2 == doctest::Approx(1.495660e-7).epsilon(1e-5));
  CHECK(c.a3 == 0.0);
  CHECK(c.b1 == doctest::Approx(5.798428e-6).epsilon(1e-5));
  CHECK(c.b2 == doctest::Approx(-8.644540e-6).epsilon(1e-5));
  CHECK(c.c1 == doctest::Approx(-7.008010e-5).epsilon(1e-5));
  CHECK(c.c2 == doctest::Approx(-3.126270e-5).epsilon(1e-5));
  CHECK(c.r0_mm == 13.488);
  CHECK(c.columns_px == 8688);
  CHECK(c.rows_px == 5792);
  CHECK(c.sensor_width_mm == doctest::Approx(35.968));
  const auto mp = c.model_parameters();
  CHECK(mp[0] == doctest::Approx(28.78507));  // iso c = -ck
  CHECK(mp[8] == 13.488);
  CHECK(mp[9] == c.xh_mm);
  // Report, image 1: 1606.2912 -869.4681 244.4480, omega phi kappa 1.38765400 0.65197607 -2.97428824
  const AiconImage& im = p->images[0];
  CHECK(im.id == 1);
  CHECK(im.camera_id == 1);
  CHECK(std::abs(im.x_mm - 1606.2912) < 1e-4);
  CHECK(std::abs(im.z_mm - 244.4480) < 1e-4);
  CHECK(im.omega_rad == 1.38765400);
  CHECK(im.kappa_rad == -2.97428824);
  CHECK(im.active());
  // Report "Bildkoordinaten", point 6 image 1: x 7.110611 y 3.555003 vx -0.000100 vy 0.000326
  const AiconImagePoint& m = p->image_points[0];
  CHECK(m.image_id == 1);
  CHECK(m.point_id == "6");
  CHECK(std::abs(m.x_mm - 7.110611) < 1e-6);
  CHECK(std::abs(m.y_mm - 3.555003) < 1e-6);
  CHECK(std::abs(m.residual_x_mm - -0.000100) < 1e-6);
  CHECK(std::abs(m.residual_y_mm - 0.000326) < 1e-6);
  // Report, object point 14: 973.4068 -14.7037 456.1994, sigmas 0.0055 0.0052 0.0046, 18 rays
  bool found = false;
  for (const auto& o : p->object_points)
    if (o.id == "14") {
      found = true;
      CHECK(o.x_mm == 973.4068);
      CHECK(o.sigma_x_mm == 0.0055);
      CHECK(o.num_rays == 18);
      CHECK(o.active());
    }
  CHECK(found);
  // Report "Strecken": 506 507 1389.6880, s a priori 0.0100
  const AiconScaleBar& b = p->scale_bars[0];
  CHECK(b.name == "Scalebar");
  CHECK(b.from == "506");
  CHECK(b.to == "507");
  CHECK(b.length_mm == 1389.6880);
  CHECK(b.sigma_mm == 0.0100);
  CHECK(b.active());
}

TEST_CASE("aicon reader: active observations give the report's n = 19945 and u = 1147") {
  auto p = read_aicon(stem());
  REQUIRE(p.ok());
  auto net = select_aicon_network(*p);
  REQUIRE_MESSAGE(net.ok(), net.status().to_string());
  // Report: 9972 image coordinates (IOR statistics), 150 estimated object points, 115 images, 1 distance.
  CHECK(net->image_points.size() == 9972);
  CHECK(net->object_points.size() == 150);
  CHECK(net->images.size() == 115);
  CHECK(net->scale_bars.size() == 1);
  CHECK(net->unmatched_image_points == 4);  // AICON warning 102 "Fehlende Daten" (points not in the .obc)
  CHECK(net->num_observations() == 19945);
  // 7 free camera parameters (Ck Xh Yh A1 A2 B1 B2; A3 C1 C2 "fest")
  CHECK(net->num_unknowns(7) == 1147);
  CHECK(net->num_observations() - net->num_unknowns(7) + 6 == 18804);  // "Gesamtredundanz"
}

TEST_CASE("aicon reader: errors name file, line, field and the offending text") {
  const std::string ior_ok =
      "1 -999 -28.78 0.017 0.056 -1.1e-4 1.5e-7 13.488\n0\n5.8e-6 -8.6e-6\n-7e-5 -3.1e-5\n35.968 23.979 8688 5792\n";
  REQUIRE(parse_aicon_ior(ior_ok, "a.ior").ok());
  {
    auto r = parse_aicon_ior("# c\n1 -999 -28.78 0.017 x0 -1.1e-4 1.5e-7 13.488\n", "a.ior");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "a.ior:2:5: field 'yh': not a number (value 'x0')");
  }
  {
    auto r = parse_aicon_ior("1 -999 28.78 0.017 0.056 -1.1e-4 1.5e-7 13.488\n", "a.ior");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == iso::core::StatusCode::kOutOfDomain);
    CHECK(contains(r.status().message(), "a.ior:1:3: field 'ck'"));
  }
  {
    auto r = parse_aicon_ior("1 -999 -28.78 0.017 0.056 -1.1e-4 1.5e-7 13.488\n0\n", "a.ior");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "ends inside a camera block"));
  }
  {
    auto r = parse_aicon_ior(ior_ok + ior_ok, "a.ior");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "a.ior:6:1: field 'camera': duplicate camera id"));
  }
  {
    auto r = parse_aicon_eor("1 1 1606.2 -869.4 244.4 1.38 0.65 -2.97 0 307\n", "a.eor");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() ==
          "a.eor:1:11: field 'missing': image (image camera X0 Y0 Z0 omega phi kappa order status oriented): "
          "expected 11 fields, found 10 (value '')");
  }
  {
    auto r = parse_aicon_eor("1 1 1606.2 -869.4 244.4 1.38 nan -2.97 0 307 3\n", "a.eor");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "a.eor:1:7: field 'phi': not a finite number (NaN and infinity are not accepted) (value 'nan')"));
  }
  {
    auto r = parse_aicon_phc("1 6 7.11 3.55 -0.0001 0.0001 0.0 0.0 1 1 1\n", "a.phc");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "a.phc:1:5: field 'sigma_x': must be >= 0 (value '-0.0001')");
  }
  {
    auto r = parse_aicon_phc("1 6 7.11 3.55 0.0001 0.0001 0.0 0.0 1 1 1 9\n", "a.phc");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "a.phc:1:12: field 'extra'"));
    CHECK(contains(r.status().message(), "(value '9')"));
  }
  {
    auto r = parse_aicon_phc("1.5 6 7.11 3.55 0.0001 0.0001 0.0 0.0 1 1 1\n", "a.phc");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "a.phc:1:1: field 'image': not an integer (unexpected '.5' after '1') (value '1.5')");
  }
  {
    auto r = parse_aicon_obc("6 573.0 -49.4 -121.7\n6 1 2 3\n", "a.obc");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "a.obc:2:1: field 'point': duplicate point id (first on line 1) (value '6')");
  }
  {
    auto r = parse_aicon_obc("6 573.0 -49.4 -121.7 0.1 0.1\n", "a.obc");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "expected 11 fields, found 6"));
  }
  {
    auto r = parse_aicon_scale("0 Scalebar 506 507 1389.688 0.01 1\n", "a.scale");
    REQUIRE_FALSE(r.ok());
    CHECK(contains(r.status().message(), "a.scale:1:2: field 'name': expected a quoted name"));
  }
  {
    auto r = parse_aicon_scale("0 \"Scale bar\" 506 507 1389.688 -0.01 1\n", "a.scale");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message() == "a.scale:1:6: field 'sigma': must be > 0 (value '-0.01')");
  }
  {
    auto r = parse_aicon_scale("0 \"Scale bar\" 506 507 1389.688 0.01 1\n", "a.scale");
    REQUIRE(r.ok());
    CHECK(r->at(0).name == "Scale bar");
  }
}

TEST_CASE("aicon reader: cross-file checks and the one-ray point") {
  AiconProject p;
  p.cameras = *parse_aicon_ior(
      "1 -999 -28.78 0.017 0.056 -1.1e-4 1.5e-7 13.488\n0\n5.8e-6 -8.6e-6\n-7e-5 -3.1e-5\n35.968 23.979 8688 5792\n",
      "a.ior");
  p.images = *parse_aicon_eor("1 2 0 0 0 0 0 0 0 1 3\n", "a.eor");
  auto s = check_aicon_project(p, "a.eor", "a.phc", "a.scale");
  REQUIRE_FALSE(s.ok());
  CHECK(s.message() == "a.eor:1:2: field 'camera': camera not defined in the .ior file (value '2')");
  p.images = *parse_aicon_eor("1 1 0 0 0 0 0 0 0 1 3\n2 1 1 0 0 0 0 0 0 1 3\n", "a.eor");
  p.image_points = *parse_aicon_phc("1 7 0 0 0 0 0 0 1 1 1\n2 7 0 0 0 0 0 0 1 1 1\n1 8 0 0 0 0 0 0 1 1 1\n", "a.phc");
  p.object_points = *parse_aicon_obc("7 0 0 -10\n8 1 0 -10\n", "a.obc");
  CHECK(check_aicon_project(p).ok());
  auto net = select_aicon_network(p);
  REQUIRE_FALSE(net.ok());
  CHECK(contains(net.status().message(), "field 'point': active object point with 1 active ray(s)"));
  CHECK(contains(net.status().message(), "(value '8')"));
  p.object_points[1].status = 0;  // deactivate point 8: its measurement drops out
  net = select_aicon_network(p);
  REQUIRE(net.ok());
  CHECK(net->image_points.size() == 2);
  CHECK(net->num_observations() == 4);
}

TEST_CASE("aicon reader: mutated files are rejected with a located message or read, never crash") {
  const std::string base = stem();
  struct File {
    const char* ext;
    int kind;
  };
  const File files[] = {{".ior", 0}, {".eor", 1}, {".phc", 2}, {".obc", 3}, {".scale", 4}};
  std::mt19937 rng(20261214u);
  const char alphabet[] = "0123456789.-+eE \t\n#\"xnaN";
  int rejected = 0, accepted = 0;
  for (const File& f : files) {
    std::string text = slurp(base + f.ext);
    if (text.size() > 6000) text.resize(6000);
    const std::string source = std::string("m") + f.ext;
    for (int trial = 0; trial < 150; ++trial) {
      std::string t = text;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) {
        const std::size_t pos = rng() % t.size();
        switch (rng() % 3) {
          case 0: t[pos] = alphabet[rng() % (sizeof(alphabet) - 1)]; break;
          case 1: t.erase(pos, 1 + rng() % 8); break;
          default: t.insert(pos, 1, alphabet[rng() % (sizeof(alphabet) - 1)]); break;
        }
        if (t.empty()) t = "x";
      }
      iso::core::Status s;
      switch (f.kind) {
        case 0: s = parse_aicon_ior(t, source).status(); break;
        case 1: s = parse_aicon_eor(t, source).status(); break;
        case 2: s = parse_aicon_phc(t, source).status(); break;
        case 3: s = parse_aicon_obc(t, source).status(); break;
        default: s = parse_aicon_scale(t, source).status(); break;
      }
      if (s.ok()) {
        ++accepted;
      } else {
        ++rejected;
        CHECK_MESSAGE(s.message().rfind(source + ":", 0) == 0, s.message());
      }
    }
  }
  CHECK(rejected > 300);  // most random edits break a field
  CHECK(accepted > 0);    // edits inside numbers or comments may leave a valid file
}
}  // namespace iso_tests_io_aicon_reader_test
