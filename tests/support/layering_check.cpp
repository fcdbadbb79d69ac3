// Layering check: every header under <include-root>/iso may include only
//  - headers of its own module (including its own detail/),
//  - facades and headers of the modules its declaration lists in DEPENDS (never their detail/),
//  - the C++ standard library, Eigen, and the third-party prefixes its declaration lists (a header
//    without folder, such as the compiler intrinsics <immintrin.h>, by its full name).
// The module table (name|dep,dep|prefix,prefix per line) is written by CMake (iso_add_module).
// Usage: layering_check <modules.txt> <include-root>. Prints each violation and a summary line
// "layering: N violations"; exits 1 when N > 0.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Module {
  std::set<std::string> deps;
  std::set<std::string> third_party;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

const std::set<std::string>& standard_headers() {
  static const std::set<std::string> k = {
      "algorithm", "any", "array", "atomic", "bit", "bitset", "cassert", "cctype", "cerrno", "cfenv",
      "cfloat", "charconv", "chrono", "cinttypes", "climits", "clocale", "cmath", "codecvt", "compare",
      "complex", "concepts", "condition_variable", "csetjmp", "csignal", "cstdarg", "cstddef",
      "cstdint", "cstdio", "cstdlib", "cstring", "ctime", "cuchar", "cwchar", "cwctype", "deque",
      "exception", "execution", "filesystem", "forward_list", "fstream", "functional", "future",
      "initializer_list", "iomanip", "ios", "iosfwd", "iostream", "istream", "iterator", "limits",
      "list", "locale", "map", "memory", "memory_resource", "mutex", "new", "numbers", "numeric",
      "optional", "ostream", "queue", "random", "ratio", "regex", "scoped_allocator", "set",
      "shared_mutex", "span", "sstream", "stack", "stdexcept", "streambuf", "string", "string_view",
      "system_error", "thread", "tuple", "type_traits", "typeindex", "typeinfo", "unordered_map",
      "unordered_set", "utility", "valarray", "variant", "vector", "version",
      // the Itanium C++ ABI header of GCC and Clang (type-name demangling in solve's messages,
      // behind __has_include)
      "cxxabi.h"};
  return k;
}

// Parses `#  include <x>` / `#include "x"` (leading blanks allowed). std::regex is avoided: GCC 12
// warns inside it at -O1 with sanitizers (-Wmaybe-uninitialized), and warnings are errors here.
bool parse_include(const std::string& line, bool& quoted, std::string& target) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return false;
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return false;
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || (line[i] != '<' && line[i] != '"')) return false;
  quoted = line[i] == '"';
  const char close = quoted ? '"' : '>';
  const std::size_t end = line.find(close, i + 1);
  if (end == std::string::npos) return false;
  target = line.substr(i + 1, end - i - 1);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: layering_check <modules.txt> <include-root>\n";
    return 2;
  }
  std::map<std::string, Module> modules;
  {
    std::ifstream in(argv[1]);
    if (!in) {
      std::cerr << "layering_check: cannot open module table '" << argv[1] << "'\n";
      return 2;
    }
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      auto first = line.find('|');
      auto second = line.find('|', first + 1);
      if (first == std::string::npos || second == std::string::npos) {
        std::cerr << "layering_check: malformed module table line '" << line << "'\n";
        return 2;
      }
      Module m;
      for (auto& d : split(line.substr(first + 1, second - first - 1), ',')) m.deps.insert(d);
      for (auto& t : split(line.substr(second + 1), ',')) m.third_party.insert(t);
      modules[line.substr(0, first)] = m;
    }
  }
  const fs::path root = fs::path(argv[2]);
  const fs::path iso_root = root / "iso";
  if (!fs::is_directory(iso_root)) {
    std::cerr << "layering_check: no folder '" << iso_root.string() << "'\n";
    return 2;
  }
  int violations = 0;
  int files = 0;
  auto report = [&](const fs::path& file, int line, const std::string& what) {
    ++violations;
    std::cout << fs::relative(file, root).generic_string() << ":" << line << ": " << what << "\n";
  };

  std::vector<fs::path> headers;
  for (const auto& entry : fs::recursive_directory_iterator(iso_root))
    if (entry.is_regular_file()) headers.push_back(entry.path());
  std::sort(headers.begin(), headers.end());

  for (const auto& file : headers) {
    ++files;
    const auto rel = fs::relative(file, iso_root).generic_string();  // e.g. camera/chain.hpp
    std::string owner;
    auto slash = rel.find('/');
    if (slash == std::string::npos) {
      owner = rel.substr(0, rel.rfind('.'));
    } else {
      owner = rel.substr(0, slash);
    }
    const bool umbrella = owner == "iso";
    if (!umbrella && modules.count(owner) == 0) {
      report(file, 0, "file belongs to undeclared module '" + owner + "' (declare it with iso_add_module)");
      continue;
    }
    std::ifstream in(file);
    std::string text;
    int lineno = 0;
    while (std::getline(in, text)) {
      ++lineno;
      bool quoted = false;
      std::string inc;
      if (!parse_include(text, quoted, inc)) continue;
      if (inc.rfind("iso/", 0) == 0) {
        std::string rest = inc.substr(4);
        auto s2 = rest.find('/');
        std::string target = s2 == std::string::npos ? rest.substr(0, rest.rfind('.')) : rest.substr(0, s2);
        const bool detail = inc.find("/detail/") != std::string::npos;
        if (modules.count(target) == 0 && target != "iso") {
          report(file, lineno, "includes '" + inc + "' of undeclared module '" + target + "'");
          continue;
        }
        if (target == owner) continue;
        if (detail) {
          report(file, lineno, "includes '" + inc + "': the detail/ folder of module '" + target +
                                   "' is private to it (module '" + owner + "')");
          continue;
        }
        if (umbrella) {
          if (target == "ceres") report(file, lineno, "the umbrella iso/iso.hpp must not include the optional ceres module");
          continue;
        }
        if (modules[owner].deps.count(target) == 0)
          report(file, lineno, "module '" + owner + "' may not include module '" + target + "' ('" + inc +
                                   "'); allowed: its DEPENDS in CMakeLists.txt");
        continue;
      }
      if (quoted) {
        report(file, lineno, "quoted include '" + inc + "' must be spelled from the include root (\"iso/...\")");
        continue;
      }
      auto s = inc.find('/');
      if (s == std::string::npos) {
        // a platform header without folder (compiler intrinsics: <immintrin.h>) is declared by its
        // full name in THIRD_PARTY
        if (standard_headers().count(inc) == 0 && (umbrella || modules[owner].third_party.count(inc) == 0))
          report(file, lineno, "include <" + inc + "> is neither a standard header nor a declared third-party header");
        continue;
      }
      const std::string prefix = inc.substr(0, s);
      if (prefix == "Eigen" || prefix == "unsupported") continue;  // Eigen: allowed everywhere
      if (umbrella || modules[owner].third_party.count(prefix) == 0)
        report(file, lineno, "module '" + owner + "' includes third-party header <" + inc +
                                 "> without declaring THIRD_PARTY " + prefix);
    }
  }
  std::cout << "layering: " << files << " headers checked, " << violations << " violations\n";
  return violations == 0 ? 0 : 1;
}
