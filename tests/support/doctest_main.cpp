// The one doctest main shared by all iso test executables. It fails a run whose test-case filter
// (CTest runs every case as `--test-case=<name>`) matched no test case: a name that the discovery
// cut or escaped differently (a ';' is CMake's list separator) would otherwise "pass" without
// running anything.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>

namespace {
int g_cases_passing_filters = -1;

// Records how many test cases passed the filters (doctest's own count at the end of the run).
struct FilterCount : doctest::IReporter {
  explicit FilterCount(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& s) override {
    g_cases_passing_filters = static_cast<int>(s.numTestCasesPassingFilters);
  }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
REGISTER_LISTENER("iso_filter_count", 1, FilterCount);

bool has_test_case_filter(int argc, char** argv) {
  for (int k = 1; k < argc; ++k)
    if (std::strncmp(argv[k], "--test-case=", 12) == 0 || std::strncmp(argv[k], "-tc=", 4) == 0) return true;
  return false;
}
}  // namespace

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int res = context.run();
  if (context.shouldExit()) return res;
  if (res == 0 && has_test_case_filter(argc, argv) && g_cases_passing_filters == 0) {
    std::fprintf(stderr, "iso tests: the test-case filter matched no test case (a name with ';' or a changed name?)\n");
    return 1;
  }
  return res;
}
