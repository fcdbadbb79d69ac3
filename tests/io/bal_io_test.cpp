// BAL reader/writer: round trip of a generated problem, the real ladybug-49 file (counts and
// literal values of the file), one test per error class, and a deterministic mutation test.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "iso/io/bal.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_bal_io_test {

using iso::io::BalProblem;
using iso::io::parse_bal;

namespace {
BalProblem small_problem() {
  BalProblem d;
  d.num_cameras = 2;
  d.num_points = 3;
  for (int c = 0; c < 2; ++c)
    for (int p = 0; p < 3; ++p) {
      d.camera_index.push_back(c);
      d.point_index.push_back(p);
      d.observations.push_back(0.1 + 1.0 / (3.0 + c + 7 * p));
      d.observations.push_back(-12.25 * p + 1e-7 * c);
    }
  for (int k = 0; k < 18; ++k) d.cameras.push_back(std::ldexp(1.0, -k) / 3.0 - 0.01 * k);
  for (int k = 0; k < 9; ++k) d.points.push_back(std::sqrt(2.0 + k) * (k % 2 ? -1 : 1));
  return d;
}
std::string message_of(const std::string& text) {
  auto r = parse_bal(text, "t.bal");
  REQUIRE_FALSE(r.ok());
  return r.status().message();
}
}  // namespace

TEST_CASE("BAL text round trip is exact") {
  const BalProblem d = small_problem();
  auto text = iso::io::to_bal_text(d);
  REQUIRE(text.ok());
  auto r = parse_bal(*text, "mem");
  REQUIRE(r.ok());
  CHECK(r->num_cameras == 2);
  CHECK(r->num_points == 3);
  CHECK(r->camera_index == d.camera_index);
  CHECK(r->point_index == d.point_index);
  CHECK(r->observations == d.observations);  // bitwise: %.17g
  CHECK(r->cameras == d.cameras);
  CHECK(r->points == d.points);
}

TEST_CASE("BAL ladybug-49 file: counts and literal values") {
  auto r = iso::io::read_bal(ISO_REQUIRE_DATA("bal/problem-49-7776-pre.txt"));
  REQUIRE(r.ok());
  CHECK(r->num_cameras == 49);
  CHECK(r->num_points == 7776);
  CHECK(r->num_observations() == 31843);
  CHECK(r->cameras.size() == 49 * 9);
  CHECK(r->points.size() == 7776 * 3);
  // First observation line of the file: "0 0     -3.326500e+02 2.620900e+02".
  CHECK(r->camera_index[0] == 0);
  CHECK(r->point_index[0] == 0);
  CHECK(r->observations[0] == -3.326500e+02);
  CHECK(r->observations[1] == 2.620900e+02);
  // Camera 0 focal length (7th value) of the file: "3.9975152639358436e+02".
  CHECK(r->cameras[6] == 3.9975152639358436e+02);
  CHECK(r->cameras[0] == 1.5741515942940262e-02);
}

TEST_CASE("BAL errors: non-number names file, line, column, field and text") {
  const std::string m = message_of("1 1 1\n0 0 1.5 abc\n0.1\n0.2\n0.3\n0.4\n0.5\n-6\n500\n0\n0\n1\n2\n3\n");
  CHECK(m.find("t.bal:2:9") != std::string::npos);
  CHECK(m.find("'v of observation 0'") != std::string::npos);
  CHECK(m.find("'abc'") != std::string::npos);
}

TEST_CASE("BAL errors: index out of range") {
  const std::string m = message_of("2 1 1\n5 0 1 2\n0.1\n0.2\n0.3\n0.4\n0.5\n-6\n500\n0\n0\n1\n2\n3\n0.1\n0.2\n0.3\n0.4\n0.5\n-6\n500\n0\n0\n1\n2\n3\n");
  CHECK(m.find("t.bal:2:1") != std::string::npos);
  CHECK(m.find("camera_index of observation 0") != std::string::npos);
  CHECK(m.find("[0, 1]") != std::string::npos);
}

TEST_CASE("BAL errors: truncated file names the missing value") {
  std::string text = *iso::io::to_bal_text(small_problem());
  text.resize(text.size() - 20);  // cut inside the last point coordinates
  text = text.substr(0, text.rfind('\n') + 1);
  const std::string m = message_of(text);
  CHECK(m.find("truncated") != std::string::npos);
  CHECK(m.find("of point 2") != std::string::npos);
}

TEST_CASE("BAL errors: header counts that the data cannot hold, and trailing values") {
  CHECK(message_of("100000 100000 100000\n0 0 1 2\n").find("header counts need") != std::string::npos);
  CHECK(message_of("0 1 1\n").find("'num_cameras'") != std::string::npos);
  const std::string text = *iso::io::to_bal_text(small_problem()) + "7.5\n";
  CHECK(message_of(text).find("counts do not match the data") != std::string::npos);
  CHECK(message_of("1 1 1\n0 0 1 nan\n0.1\n0.2\n0.3\n0.4\n0.5\n-6\n500\n0\n0\n1\n2\n3\n").find("finite") != std::string::npos);
}

TEST_CASE("BAL reader: deterministic mutations never crash and name the file") {
  const std::string good = *iso::io::to_bal_text(small_problem());
  std::mt19937 rng(20261214);
  const std::string alphabet = "0123456789 .-+eE\nx";
  int failures = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string t = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % t.size();
      switch (rng() % 3) {
        case 0: t[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: t.erase(pos, 1 + rng() % 8); break;
        default: t.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
      }
      if (t.empty()) t = "x";
    }
    auto r = parse_bal(t, "mut.bal");
    if (!r.ok()) {
      ++failures;
      CHECK(r.status().message().rfind("mut.bal", 0) == 0);
    } else {
      CHECK(r->cameras.size() == 9 * static_cast<std::size_t>(r->num_cameras));
    }
  }
  CHECK(failures > 100);
}
}  // namespace iso_tests_io_bal_io_test
