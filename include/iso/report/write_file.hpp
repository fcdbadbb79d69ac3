#pragma once
/// \file
/// `write_file(path, content)`: the one place where module report touches the file system. Every
/// `write_*` function of the module formats into a string and calls this.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "iso/core/status.hpp"
#include "iso/core/text.hpp"

namespace iso::report {

/// Writes `content` to `path` (created or truncated, binary mode so "\n" stays "\n").
/// Errors: kIoError "cannot open '<path>' for writing: <strerror(errno)>" (or "write"/"close" failure).
inline core::Status write_file(const std::string& path, std::string_view content) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    const int e = errno;
    return core::Status::io_error("cannot open '" + path + "' for writing: " + std::strerror(e));
  }
  const std::size_t written = content.empty() ? 0 : std::fwrite(content.data(), 1, content.size(), f);
  const int write_errno = errno;
  const bool close_failed = std::fclose(f) != 0;
  if (written != content.size())
    return core::Status::io_error("cannot write '" + path + "': " + std::strerror(write_errno) + " (" +
                                  core::to_text(written) + " of " + core::to_text(content.size()) + " bytes)");
  if (close_failed) {
    const int e = errno;
    return core::Status::io_error("cannot close '" + path + "': " + std::strerror(e));
  }
  return {};
}

}  // namespace iso::report
