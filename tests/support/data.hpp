#pragma once
// Test support: access to ../shared/data through the CMake cache variable ISO_DATA_DIR.
// A test that needs a file calls ISO_REQUIRE_DATA("bal/problem-49-7776-pre.txt"): without the data
// it prints "SKIPPED: ..." with the reason and ends the process with code 77, which CTest reports as
// skipped (SKIP_RETURN_CODE). It never passes silently.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#ifndef ISO_DATA_DIR
#define ISO_DATA_DIR ""
#endif

namespace iso::test {

inline constexpr int kSkipReturnCode = 77;

/// Absolute path of a file under ISO_DATA_DIR (empty string when ISO_DATA_DIR is unset).
inline std::string data_path(const std::string& relative) {
  const std::string root = ISO_DATA_DIR;
  if (root.empty()) return {};
  return (std::filesystem::path(root) / relative).string();
}

/// The path, or skip the whole test process when the data is not there.
inline std::string require_data(const std::string& relative) {
  const std::string root = ISO_DATA_DIR;
  if (root.empty()) {
    std::printf("SKIPPED: ISO_DATA_DIR is not set (configure with -DISO_DATA_DIR=.../shared/data); needs %s\n",
                relative.c_str());
    std::fflush(stdout);
    std::_Exit(kSkipReturnCode);
  }
  const std::string p = data_path(relative);
  if (!std::filesystem::exists(p)) {
    std::printf("SKIPPED: %s not found under ISO_DATA_DIR=%s\n", relative.c_str(), root.c_str());
    std::fflush(stdout);
    std::_Exit(kSkipReturnCode);
  }
  return p;
}

}  // namespace iso::test

#define ISO_REQUIRE_DATA(relative) ::iso::test::require_data(relative)
