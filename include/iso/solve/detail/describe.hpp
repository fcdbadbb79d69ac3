#pragma once
// Text for the diagnostics of a residual block (Problem::explain): the observation type's readable
// name and brief parameter value lists. Cold code: only failure messages use it.
#include <cctype>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <string>
#include <typeinfo>

#if defined(__has_include)
#if __has_include(<cxxabi.h>)
#include <cxxabi.h>
#define ISO_SOLVE_HAVE_CXXABI 1
#endif
#endif

#include "iso/core/text.hpp"

namespace iso::solve::detail {

/// The C++ name of a type without the `iso::<module>::` qualifications, demangled where the ABI
/// offers it, cut to `max_chars` ("..." at the cut), e.g. "Whitened<ImagePoint<Chain<...>>>".
inline std::string readable_type_name(const std::type_info& type, std::size_t max_chars = 100) {
  std::string name = type.name();
#ifdef ISO_SOLVE_HAVE_CXXABI
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  if (status == 0 && d) name = d.get();
#endif
  // drop "iso::<module>::" and "iso::" qualifications
  std::string out;
  out.reserve(name.size());
  for (std::size_t i = 0; i < name.size();) {
    const bool boundary = i == 0 || !(std::isalnum(static_cast<unsigned char>(name[i - 1])) || name[i - 1] == '_' || name[i - 1] == ':');
    if (boundary && name.compare(i, 5, "iso::") == 0) {
      i += 5;
      std::size_t j = i;
      while (j < name.size() && (std::isalnum(static_cast<unsigned char>(name[j])) || name[j] == '_')) ++j;
      if (name.compare(j, 2, "::") == 0) i = j + 2;  // iso::<module>::
      continue;
    }
    if (name[i] == ' ' && i + 1 < name.size() && name[i + 1] == '>') {  // "> >" of older demanglers
      ++i;
      continue;
    }
    out += name[i++];
  }
  if (out.size() > max_chars) out = out.substr(0, max_chars - 3) + "...";
  return out;
}

/// "(v0, v1, ...)" with 6 significant digits, cut to about `max_chars` ("...)" at the cut).
inline std::string brief_values(const double* v, int n, std::size_t max_chars = 80) {
  std::string s = "(";
  for (int i = 0; i < n; ++i) {
    std::string item = core::format("%.6g", v[i]);
    if (s.size() + item.size() + 2 > max_chars) {
      s += "...";
      break;
    }
    if (i > 0) s += ", ";
    s += item;
  }
  return s + ")";
}

}  // namespace iso::solve::detail
