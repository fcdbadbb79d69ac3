#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include "iso/core/text.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_core_text_test {

namespace core = iso::core;

namespace {
std::string why_double(std::string_view t) {
  auto r = core::parse_double(t);
  REQUIRE_FALSE(r.ok());
  return r.status().message();
}
std::string why_int64(std::string_view t) {
  auto r = core::parse_int64(t);
  REQUIRE_FALSE(r.ok());
  return r.status().message();
}
}  // namespace

TEST_CASE("text: format_double and parse_double round trip extreme doubles bitwise") {
  const double values[] = {5e-324,                                   // smallest subnormal
                           2.2250738585072014e-308,                  // smallest normal
                           1.7976931348623157e308,                   // largest
                           -1.7976931348623157e308, 0.1, 1.0 / 3.0, -0.0, 0.0, 123456789012345678.0,
                           std::nextafter(1.0, 2.0)};
  for (double v : values) {
    const std::string s = core::format_double(v);
    auto r = core::parse_double(s);
    REQUIRE_MESSAGE(r.ok(), s);
    CHECK_MESSAGE(std::memcmp(&*r, &v, sizeof v) == 0, s);  // bitwise, keeps the sign of -0
  }
  CHECK(core::format_double(5e-324) == "5e-324");
  CHECK(core::format_double(0.1) == "0.1");
  CHECK(core::format_double(-0.0) == "-0");
  CHECK(core::format_double(1.7976931348623157e308) == "1.7976931348623157e+308");
  CHECK(std::signbit(*core::parse_double("-0.0")));
  std::string out = "x=";
  core::append_double(2.5, &out);
  CHECK(out == "x=2.5");
}

TEST_CASE("text: to_text keeps small values in messages, integers as std::to_string") {
  // std::to_string(double) is "%f": 1e-05 would read "0.000010" and 2.5e-8 "0.000000"
  CHECK(core::to_text(1e-5) == "1e-05");
  CHECK(core::to_text(2.5e-8) == "2.5e-08");
  CHECK(core::to_text(0.25) == "0.25");
  CHECK(core::to_text(18000.0) == "18000");
  CHECK(core::to_text(-0.001f) == "-0.001");  // shortest for a float, not its double value
  CHECK(core::to_text(0.1L) == "0.1");
  CHECK(core::to_text(42) == "42");
  CHECK(core::to_text(std::size_t{7}) == "7");
  CHECK(core::to_text(-3LL) == "-3");
}

TEST_CASE("text: parse_double accepts sign, decimal and scientific forms") {
  CHECK(*core::parse_double("+7") == 7.0);
  CHECK(*core::parse_double("-1.5e-3") == -1.5e-3);
  CHECK(*core::parse_double("+2E+3") == 2000.0);
  CHECK(*core::parse_double(".5") == 0.5);
  CHECK(*core::parse_double("5.") == 5.0);
  CHECK(*core::parse_double("-.25") == -0.25);
  CHECK(*core::parse_double("007") == 7.0);
  CHECK(*core::parse_double("0e-999") == 0.0);  // an exact zero is not an underflow
}

TEST_CASE("text: parse_double rejections name the reason") {
  CHECK(why_double("") == "empty field, expected a number");
  CHECK(why_double("abc") == "not a number");
  CHECK(why_double("+-1") == "not a number");
  CHECK(why_double("-") == "not a number");
  CHECK(why_double(" 1") == "not a number");
  CHECK(why_double("1,5") == "not a number (unexpected ',5' after '1')");
  CHECK(why_double("1.5x") == "not a number (unexpected 'x' after '1.5')");
  CHECK(why_double("1e") == "not a number (unexpected 'e' after '1')");
  CHECK(why_double("0x10") == "not a number (unexpected 'x10' after '0')");
  CHECK(why_double("1 ") == "not a number (unexpected ' ' after '1')");
  for (const char* t : {"nan", "NaN", "-nan", "inf", "+inf", "-Infinity"})
    CHECK_MESSAGE(why_double(t) == "not a finite number (NaN and infinity are not accepted)", t);
  CHECK(why_double("1e999") == "number out of the range of double (|x| < 1.8e308)");
  CHECK(why_double("-1.7976931348623159e308") == "number out of the range of double (|x| < 1.8e308)");
  CHECK(why_double("1e-400") == "number below the smallest double (|x| >= 4.9e-324, or write 0)");
  CHECK(why_double("0.000002e-319") == "number below the smallest double (|x| >= 4.9e-324, or write 0)");
  CHECK(core::parse_double("1e999").status().code() == core::StatusCode::kOutOfDomain);
  CHECK(core::parse_double("1,5").status().code() == core::StatusCode::kParseError);
}

TEST_CASE("text: int64 and int range edges") {
  CHECK(*core::parse_int64("9223372036854775807") == std::numeric_limits<std::int64_t>::max());
  CHECK(*core::parse_int64("-9223372036854775808") == std::numeric_limits<std::int64_t>::min());
  CHECK(why_int64("9223372036854775808") == "integer out of range [-9223372036854775808, 9223372036854775807]");
  CHECK(why_int64("-9223372036854775809") == "integer out of range [-9223372036854775808, 9223372036854775807]");
  CHECK(*core::parse_int("+2147483647") == 2147483647);
  CHECK(*core::parse_int("-2147483648") == std::numeric_limits<int>::min());
  CHECK(core::parse_int("2147483648").status().message() == "integer out of range [-2147483648, 2147483647]");
  CHECK(core::parse_int("2147483648").status().code() == core::StatusCode::kOutOfDomain);
  CHECK(*core::parse_int64("5", 0, 5) == 5);
  CHECK(core::parse_int64("6", 0, 5).status().message() == "integer out of range [0, 5]");
  CHECK(why_int64("") == "empty field, expected an integer");
  CHECK(why_int64("x") == "not an integer");
  CHECK(why_int64("1.0") == "not an integer (unexpected '.0' after '1')");
  CHECK(why_int64("1e3") == "not an integer (unexpected 'e3' after '1')");
  CHECK(why_int64("++1") == "not an integer");
}

namespace {
/// Switches the C locale (LC_ALL) to one with a decimal comma and returns its name: an installed one,
/// or one generated with localedef into a temporary LOCPATH (glibc; the "locales" sources are part
/// of Debian's libc-bin/locales). Empty when neither works (the caller restores `saved`).
std::string activate_comma_locale() {
  const char* candidates[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "fr_FR.utf8", "de_CH.UTF-8",
                              "nl_NL.UTF-8", "ru_RU.UTF-8", "es_ES.UTF-8", "it_IT.UTF-8"};
  const std::string saved = std::setlocale(LC_ALL, nullptr);
  auto comma = [&](const char* name) {
    if (std::setlocale(LC_ALL, name) == nullptr) return false;
    if (std::strcmp(std::localeconv()->decimal_point, ",") == 0) return true;
    std::setlocale(LC_ALL, saved.c_str());
    return false;
  };
  for (const char* name : candidates)
    if (comma(name)) return name;
  static const std::filesystem::path dir = std::filesystem::temp_directory_path() / "iso_text_test_locales";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string cmd = "localedef -i de_DE -f UTF-8 '" + (dir / "de_DE.UTF-8").string() + "' >/dev/null 2>&1";
  if (!std::filesystem::exists(dir / "de_DE.UTF-8" / "LC_NUMERIC") && std::system(cmd.c_str()) != 0) return {};
  ::setenv("LOCPATH", dir.string().c_str(), 1);
  return comma("de_DE.UTF-8") ? "de_DE.UTF-8 (generated by localedef)" : std::string();
}
}  // namespace

TEST_CASE("text: numbers do not depend on the C locale") {
  // A comma-decimal locale makes strtod read "1,5" as 1.5 and stop at the '.' of "1.5".
  const std::string saved = std::setlocale(LC_ALL, nullptr);
  const std::string used = activate_comma_locale();
  if (used.empty()) {
    MESSAGE("no comma-decimal C locale on this machine (`locale -a`): checked under the \"C\" C locale and a "
            "comma-decimal global C++ locale");
  } else {
    MESSAGE("checked under the comma-decimal locale " << used);
    CHECK(std::strtod("1,5", nullptr) == 1.5);  // the locale is really active (what iso must not depend on)
  }
  // Independently of the machine's locales: a global C++ locale with a decimal comma (what
  // iostream-based parsing and formatting would follow).
  struct CommaDecimal : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
  };
  const std::locale saved_cpp = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  {
    std::ostringstream os;
    os << 1.5;
    CHECK(os.str() == "1,5");  // the C++ locale is really active
  }
  CHECK(*core::parse_double("1.5") == 1.5);
  CHECK(why_double("1,5") == "not a number (unexpected ',5' after '1')");
  CHECK(core::format_double(1.5) == "1.5");
  CHECK(core::to_text(1.5) == "1.5");
  CHECK(*core::parse_int("-12") == -12);
  std::locale::global(saved_cpp);
  std::setlocale(LC_ALL, saved.c_str());
}

TEST_CASE("text: format equals snprintf in the C locale, conversion by conversion") {
  char buf[256];
  auto same = [&](const std::string& got, int n) {
    REQUIRE(n >= 0);
    CHECK(got == std::string(buf, static_cast<std::size_t>(n)));
  };
  same(core::format("%.3f m", 1.5), std::snprintf(buf, sizeof buf, "%.3f m", 1.5));
  same(core::format("%-8.2e|%+g|% .0f|%#g", -12345.678, 1e-7, 2.5, 3.0),
       std::snprintf(buf, sizeof buf, "%-8.2e|%+g|% .0f|%#g", -12345.678, 1e-7, 2.5, 3.0));
  same(core::format("%*.*f|%-*d|%05d", 10, 3, 3.14159, 6, 42, -7),
       std::snprintf(buf, sizeof buf, "%*.*f|%-*d|%05d", 10, 3, 3.14159, 6, 42, -7));
  same(core::format("%ld %lld %zu %x %X %o %c %s %%", 1234567890L, -9000000000LL, std::size_t{77}, 255u, 3054u, 8u,
                    'q', "text"),
       std::snprintf(buf, sizeof buf, "%ld %lld %zu %x %X %o %c %s %%", 1234567890L, -9000000000LL, std::size_t{77}, 255u,
                     3054u, 8u, 'q', "text"));
  same(core::format("%hhd %hd %jd %td %Lg %a", 300, 70000, std::intmax_t{-5}, std::ptrdiff_t{9}, 1.25L, 0.5),
       std::snprintf(buf, sizeof buf, "%hhd %hd %jd %td %Lg %a", 300, 70000, std::intmax_t{-5}, std::ptrdiff_t{9}, 1.25L,
                     0.5));
  // longer than the internal buffer of one conversion
  const std::string longtext(1000, 'x');
  CHECK(core::format("<%s>", longtext.c_str()) == "<" + longtext + ">");
  CHECK(core::format("%400.1f", 1.0).size() == 400);
  CHECK(core::format("no conversions") == "no conversions");
}

TEST_CASE("text: format keeps the decimal point under a comma-decimal C locale") {
  const std::string saved = std::setlocale(LC_ALL, nullptr);
  const std::string used = activate_comma_locale();
  if (used.empty()) {
    std::printf("SKIPPED: no comma-decimal C locale is installed and localedef could not generate de_DE.UTF-8\n");
    std::fflush(stdout);
    std::_Exit(77);
  }
  MESSAGE("checked under the comma-decimal locale " << used);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", 1.5);
  CHECK(std::string(buf) == "1,50");  // the locale is really active: snprintf alone would write this
  CHECK(core::format("%.2f", 1.5) == "1.50");
  CHECK(core::format("%10.3e|%g|%-6.1f|", -1234.5, 0.25, 2.0) == "-1.234e+03|0.25|2.0   |");
  CHECK(core::format("%d items, %s, %.1f%%", 3, "1,5 stays as given", 99.5) == "3 items, 1,5 stays as given, 99.5%");
  std::setlocale(LC_ALL, saved.c_str());
}

TEST_CASE("text: trim, iequals, istarts_with, to_lower, is_space") {
  CHECK(core::trim(" \t a b \r\n") == "a b");
  CHECK(core::trim(" \t\r\n").empty());
  CHECK(core::iequals("Sigma_X", "sigma_x"));
  CHECK_FALSE(core::iequals("sigma", "sigma_x"));
  CHECK(core::istarts_with("EPSG:4326", "epsg:"));
  CHECK_FALSE(core::istarts_with("EPS", "epsg:"));
  CHECK(core::to_lower("AbC-1") == "abc-1");
  CHECK(core::is_space('\v'));
  CHECK_FALSE(core::is_space('\0'));
  CHECK_FALSE(core::is_space(static_cast<char>(0xA0)));  // no-break space of Latin-1 is not ASCII whitespace
}

TEST_CASE("text: split_fields gives 1-based columns and field numbers") {
  const auto f = core::split_fields("  ab\tc  d\r");
  REQUIRE(f.size() == 3);
  CHECK(f[0].text == "ab");
  CHECK(f[0].column == 3);
  CHECK(f[0].index == 1);
  CHECK(f[1].text == "c");
  CHECK(f[1].column == 6);
  CHECK(f[2].text == "d");
  CHECK(f[2].column == 9);
  CHECK(f[2].index == 3);
  std::vector<core::Field> reuse;
  core::split_fields("x", &reuse);
  core::split_fields("", &reuse);
  CHECK(reuse.empty());
}

TEST_CASE("text: tokens carry line and column across CRLF line ends") {
  core::Tokens t("3 4\r\n  5\r\n\r\n6\t7\n");
  std::string_view tok;
  struct Expect {
    const char* text;
    int line, column;
  };
  const Expect expected[] = {{"3", 1, 1}, {"4", 1, 3}, {"5", 2, 3}, {"6", 4, 1}, {"7", 4, 3}};
  for (const auto& e : expected) {
    REQUIRE(t.next(&tok));
    CHECK(tok == e.text);
    CHECK(t.line() == e.line);
    CHECK(t.column() == e.column);
  }
  CHECK_FALSE(t.next(&tok));
  CHECK(t.end_line() == 5);  // after the final '\n'
  core::Tokens empty("");
  CHECK_FALSE(empty.next(&tok));
  CHECK(empty.line() == 0);
  CHECK(empty.end_line() == 1);
}

TEST_CASE("text: lines strip LF and CRLF, number from 1, and an empty text has none") {
  core::Lines l("a\r\n\nb");
  std::string_view line;
  REQUIRE(l.next(&line));
  CHECK(line == "a");
  CHECK(l.number() == 1);
  REQUIRE(l.next(&line));
  CHECK(line.empty());
  REQUIRE(l.next(&line));
  CHECK(line == "b");
  CHECK(l.number() == 3);
  CHECK_FALSE(l.next(&line));
  core::Lines none("");
  CHECK_FALSE(none.next(&line));
  int count = 0;
  const core::Status s = core::for_each_line("x\ny\nstop\nz\n", [&](int n, std::string_view v) -> core::Status {
    ++count;
    if (v == "stop") return core::Status::parse_error("stopped at " + std::to_string(n));
    return {};
  });
  CHECK(count == 3);
  CHECK(s.message() == "stopped at 3");
}

TEST_CASE("text: read_file and write_file round trip, empty file, errors name the path") {
  const auto dir = std::filesystem::temp_directory_path() / "iso_core_text_test";
  std::filesystem::create_directories(dir);
  const auto f = dir / "a.txt";
  const std::string content = std::string("line 1\r\nline\0 2\n", 16) + std::string(100000, 'x');
  REQUIRE(core::write_file(f, content).ok());
  auto back = core::read_file(f);
  REQUIRE(back.ok());
  CHECK(*back == content);
  REQUIRE(core::write_file(dir / "empty.txt", "").ok());
  auto e = core::read_file(dir / "empty.txt");
  REQUIRE(e.ok());
  CHECK(e->empty());
  core::Tokens none(*e);
  std::string_view tok;
  CHECK_FALSE(none.next(&tok));
  auto missing = core::read_file(dir / "missing.bal", "BAL file");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.status().code() == core::StatusCode::kIoError);
  CHECK(missing.status().message() == (dir / "missing.bal").string() + ": cannot open BAL file for reading (no such file)");
  auto d = core::read_file(dir, "BAL file");
  REQUIRE_FALSE(d.ok());
  CHECK(d.status().message() == dir.string() + ": is a directory, expected a BAL file");
  const core::Status w = core::write_file(dir / "no_such_dir" / "x.txt", "x", "COLMAP cameras file");
  CHECK(w.code() == core::StatusCode::kIoError);
  CHECK(w.message() == (dir / "no_such_dir" / "x.txt").string() + ": cannot open COLMAP cameras file for writing");
  std::filesystem::remove_all(dir);
}
}  // namespace iso_tests_core_text_test
