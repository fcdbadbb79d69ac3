// Plain-text table reader: header detection, delimiters, comments, typed access, and the exact
// error messages (file:line:column, field, offending text, what is valid).
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "iso/io/image_observations.hpp"
#include "iso/io/table.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_table_test {

namespace io = iso::io;

namespace {
std::string message_of(const std::string& text) {
  auto r = io::parse_image_observations(text, "obs.txt");
  REQUIRE_FALSE(r.ok());
  return r.status().message();
}
}  // namespace

TEST_CASE("table: whitespace table with a comment header, inline comments and columns in any order") {
  const std::string text =
      "# exported by a test\n"
      "\n"
      "# y x point image\n"
      "2.5 -1.25 p1 img0   # first\n"
      "\t3e-1  +4  p2  img0\r\n";
  auto t = io::parse_table(text, "obs.txt", io::image_observations_schema());
  REQUIRE(t.ok());
  CHECK(t->delimiter() == io::Delimiter::kWhitespace);
  CHECK(t->header_line() == 3);
  REQUIRE(t->num_rows() == 2);
  CHECK(t->line(0) == 4);
  CHECK(t->line(1) == 5);
  CHECK(*t->number(0, "x") == -1.25);
  CHECK(*t->number(0, "y") == 2.5);
  CHECK(*t->number(1, "x") == 4.0);
  CHECK(*t->number(1, "y") == 0.3);
  CHECK(*t->text(1, "image") == "img0");
  CHECK_FALSE(t->has("sigma_x"));
}

TEST_CASE("table: CSV detected from the header, plain header line, empty optional fields") {
  const std::string text = "image, point, x, y, sigma_x, sigma_y\nimg0, p1 , 1.5,2,,\nimg1,p1,3,4,0.5,0.5\n";
  auto t = io::parse_table(text, "obs.csv", io::image_observations_schema());
  REQUIRE(t.ok());
  CHECK(t->delimiter() == io::Delimiter::kComma);
  CHECK(t->header_line() == 1);
  CHECK(*t->text(0, "point") == "p1");
  CHECK_FALSE(t->has_value(0, "sigma_x"));
  CHECK(t->has_value(1, "sigma_x"));
  auto recs = io::image_observations_from_table(*t);
  REQUIRE(recs.ok());
  CHECK_FALSE((*recs)[0].has_sigma());
  CHECK((*recs)[1].sigma_y == 0.5);
}

TEST_CASE("table: header errors name the line, the column and the valid names") {
  CHECK(message_of("# image point x yy\nimg0 p1 1 2\n") ==
        "obs.txt:1:17: unknown column 'yy' in the image observations header (valid: image, point, x, y, sigma_x "
        "(optional), sigma_y (optional)) (value 'yy')");
  CHECK(message_of("# image point x\nimg0 p1 1\n") ==
        "obs.txt:1: missing required column 'y' in the image observations header (valid: image, point, x, y, "
        "sigma_x (optional), sigma_y (optional))");
  CHECK(message_of("# image point x y X\n") == "obs.txt:1:19: column 'X' appears twice (value 'X')");
  CHECK(message_of("img0 p1 1 2\n") ==
        "obs.txt:1: no header line naming the columns of the image observations table (expected e.g. '# image, "
        "point, x, y, sigma_x (optional), sigma_y (optional)')");
  CHECK(message_of("# image point x y sigma_x\nimg0 p1 1 2 3\n") ==
        "obs.txt:1: columns sigma_x, sigma_y must all be present or all absent");
}

TEST_CASE("table: field errors name file, line, character column, field and value") {
  const std::string h = "# image point x y sigma_x sigma_y\n";
  CHECK(message_of(h + "img0 p1 nan 2 1 1\n") ==
        "obs.txt:2:9: field 'x': not a finite number (NaN and infinity are not accepted) (value 'nan')");
  CHECK(message_of(h + "img0 p1 1 -inf 1 1\n") ==
        "obs.txt:2:11: field 'y': not a finite number (NaN and infinity are not accepted) (value '-inf')");
  CHECK(message_of(h + "img0 p1 1e999 2 1 1\n") ==
        "obs.txt:2:9: field 'x': number out of the range of double (|x| < 1.8e308) (value '1e999')");
  CHECK(message_of(h + "img0 p1 1.5x 2 1 1\n") ==
        "obs.txt:2:9: field 'x': not a number (unexpected 'x' after '1.5') (value '1.5x')");
  CHECK(message_of(h + "img0 p1 1,5 2 1 1\n") ==
        "obs.txt:2:9: field 'x': not a number (unexpected ',5' after '1') (value '1,5')");
  CHECK(message_of(h + "img0 p1 0x10 2 1 1\n") ==
        "obs.txt:2:9: field 'x': not a number (unexpected 'x10' after '0') (value '0x10')");
  CHECK(message_of(h + "img0 p1 1 2 -0.5 1\n") ==
        "obs.txt:2:13: field 'sigma_x': must be > 0 (a standard deviation or size) (value '-0.5')");
  CHECK(message_of(h + "img0 p1 1 2 1 0\n") ==
        "obs.txt:2:15: field 'sigma_y': must be > 0 (a standard deviation or size) (value '0')");
  CHECK(message_of(h + "img0 p1 1 2 1\n") ==
        "obs.txt:2: 5 fields, expected 6 (whitespace-separated, as the header on line 1)");
  CHECK(message_of(h + "img0 p1 1 2 1 1\n# c\nimg0 p1 3 4 1 1\n") ==
        "obs.txt:4: duplicate observation of point 'p1' in image 'img0' (first on line 2)");
  CHECK(message_of("image,point,x,y\nimg0,,1,2\n") ==
        "obs.txt:2:6: field 'point': empty field in a required column (value '')");
  const char raw[] = "# image point x y\nimg0 p1 1 2\nimg\0 p2 1 2\n";
  const std::string nul(raw, sizeof raw - 1);
  CHECK(message_of(nul) == "obs.txt:3:4: NUL byte: not a text table");
}

TEST_CASE("table: numbers are parsed without locale, whole field, finite only") {
  double v = 0;
  CHECK(io::detail::parse_double("-1.5e-3", &v).empty());
  CHECK(v == -1.5e-3);
  CHECK(io::detail::parse_double("+7", &v).empty());
  CHECK(v == 7.0);
  CHECK(io::detail::parse_double(".5", &v).empty());
  CHECK(v == 0.5);
  CHECK_FALSE(io::detail::parse_double("", &v).empty());
  CHECK_FALSE(io::detail::parse_double("+-1", &v).empty());
  CHECK_FALSE(io::detail::parse_double("1e", &v).empty());
  CHECK_FALSE(io::detail::parse_double("NaN", &v).empty());
  CHECK_FALSE(io::detail::parse_double("Infinity", &v).empty());
  CHECK_FALSE(io::detail::parse_double(" 1", &v).empty());
  int i = 0;
  CHECK(io::detail::parse_int("-1", &i).empty());
  CHECK(i == -1);
  CHECK_FALSE(io::detail::parse_int("1.0", &i).empty());
  CHECK_FALSE(io::detail::parse_int("99999999999", &i).empty());
}

TEST_CASE("table: image observations write then read back bit-identical") {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<io::ImageObservationRecord> recs;
  for (int k = 0; k < 200; ++k) {
    io::ImageObservationRecord r;
    r.image = "img" + std::to_string(k % 7);
    r.point = "p" + std::to_string(k);
    r.x = u(rng) * std::pow(10.0, k % 9 - 4);
    r.y = u(rng);
    r.sigma_x = std::abs(u(rng)) + 1e-9;
    r.sigma_y = r.sigma_x * 1.5;
    recs.push_back(r);
  }
  const std::string text = io::format_image_observations(recs, "mm");
  auto back = io::parse_image_observations(text, "roundtrip.txt");
  REQUIRE(back.ok());
  REQUIRE(back->size() == recs.size());
  for (std::size_t k = 0; k < recs.size(); ++k) {
    CHECK((*back)[k].image == recs[k].image);
    CHECK((*back)[k].point == recs[k].point);
    CHECK((*back)[k].x == recs[k].x);  // shortest round-trip text: exact
    CHECK((*back)[k].y == recs[k].y);
    CHECK((*back)[k].sigma_x == recs[k].sigma_x);
    CHECK((*back)[k].sigma_y == recs[k].sigma_y);
    CHECK((*back)[k].line == static_cast<int>(k) + 3);
  }
}
}  // namespace iso_tests_io_table_test
