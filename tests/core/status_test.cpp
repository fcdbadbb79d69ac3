#include <doctest/doctest.h>

#include <string>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_core_status_test {

using iso::core::InputError;
using iso::core::Result;
using iso::core::Status;
using iso::core::StatusCode;

TEST_CASE("status: default is ok and prints ok") {
  Status s;
  CHECK(s.ok());
  CHECK(static_cast<bool>(s));
  CHECK(s.code() == StatusCode::kOk);
  CHECK(s.to_string() == "ok");
}

TEST_CASE("status: factories carry code and message, context is prefixed") {
  Status s = Status::rank_deficient("normal matrix singular: no datum (add GCPs or absolute aerial control)");
  CHECK_FALSE(s.ok());
  CHECK(s.code() == StatusCode::kRankDeficient);
  CHECK(s.to_string() == "rank_deficient: normal matrix singular: no datum (add GCPs or absolute aerial control)");
  s.with_context("block 'fw1'");
  CHECK(s.message().rfind("block 'fw1': ", 0) == 0);
  Status ok;
  ok.with_context("ignored");
  CHECK(ok.message().empty());
  CHECK(std::string(iso::core::to_string(StatusCode::kOutOfDomain)) == "out_of_domain");
  CHECK(std::string(iso::core::to_string(StatusCode::kParseError)) == "parse_error");
}

TEST_CASE("status: Result holds a value or an error, never an ok error") {
  Result<int> good = 42;
  REQUIRE(good.ok());
  CHECK(*good == 42);
  CHECK(good.status().ok());
  Result<int> bad = Status::not_found("camera model 'foo'");
  CHECK_FALSE(bad.ok());
  CHECK(bad.status().code() == StatusCode::kNotFound);
  CHECK(bad.value_or(-1) == -1);
  Result<int> misuse = Status();  // an ok status without a value is itself an error
  CHECK_FALSE(misuse.ok());
  CHECK(misuse.status().code() == StatusCode::kInvalidArgument);
  Result<std::string> moved = std::string("abc");
  std::string taken = std::move(moved).value();
  CHECK(taken == "abc");
}

TEST_CASE("input error: message names source, line, column, field and value") {
  InputError e = iso::core::input_error("gcp.txt", 12, 3, "sigma_z", "-0.01", "must be positive",
                                        StatusCode::kInvalidArgument);
  CHECK(e.what() == "gcp.txt:12:3: field 'sigma_z': must be positive (value '-0.01')");
  Status s = e.to_status();
  CHECK(s.code() == StatusCode::kInvalidArgument);
  CHECK(s.message() == e.what());
  InputError only_line{"", 7, 0, "", "", "unexpected end of file"};
  CHECK(only_line.what() == "line 7: unexpected end of file");
  InputError cli{"<command line>", 0, 0, "--threads", "zero", "expected a positive integer"};
  CHECK(cli.what() == "<command line>: field '--threads': expected a positive integer (value 'zero')");
  CHECK(cli.to_status().code() == StatusCode::kParseError);
}
}  // namespace iso_tests_core_status_test
