// Deterministic mutation fuzzing of the fixture project (fixed seed, bounded time): byte flips,
// truncation, deleted / duplicated lines and fields, huge numbers, NaN. Every load either succeeds
// with a valid block or fails with a message naming a file of the project; nothing crashes or throws.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "iso/io/project.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_fuzz_tables_test {

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void put(const fs::path& f, const std::string& text) {
  std::ofstream o(f, std::ios::binary | std::ios::trunc);
  o << text;
}

std::string mutate(std::string s, std::mt19937& rng) {
  if (s.empty()) return s;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  auto line_bounds = [&](std::size_t at, std::size_t* b, std::size_t* e) {
    *b = s.rfind('\n', at == 0 ? 0 : at - 1);
    *b = *b == std::string::npos ? 0 : *b + 1;
    *e = s.find('\n', at);
    *e = *e == std::string::npos ? s.size() : *e + 1;
  };
  static const char* const kTokens[] = {"nan", "-inf", "1e999", "-1e308", "0", "-0.01", "1e-320", "abc", ",", "#",
                                        "\"", "{", "]", "99999999999999999999", "-1", "\xff\xfe", "\t"};
  const int kinds = 8;
  switch (std::uniform_int_distribution<int>(0, kinds - 1)(rng)) {
    case 0: {  // byte flip
      const std::size_t k = pick(s.size());
      s[k] = static_cast<char>(s[k] ^ (1 << pick(8)));
      break;
    }
    case 1:  // truncation
      s.resize(pick(s.size()));
      break;
    case 2: {  // delete a line
      std::size_t b, e;
      line_bounds(pick(s.size()), &b, &e);
      s.erase(b, e - b);
      break;
    }
    case 3: {  // duplicate a line
      std::size_t b, e;
      line_bounds(pick(s.size()), &b, &e);
      s.insert(e, s.substr(b, e - b));
      break;
    }
    case 4: {  // delete a field (a run of non-space characters)
      std::size_t k = pick(s.size());
      while (k < s.size() && (s[k] == ' ' || s[k] == '\n' || s[k] == ',')) ++k;
      std::size_t e = k;
      while (e < s.size() && s[e] != ' ' && s[e] != '\n' && s[e] != ',') ++e;
      s.erase(k, e - k);
      break;
    }
    case 5: {  // replace a number-like run by a special token
      std::size_t k = pick(s.size());
      while (k < s.size() && !(std::isdigit(static_cast<unsigned char>(s[k])))) ++k;
      std::size_t e = k;
      while (e < s.size() && (std::isdigit(static_cast<unsigned char>(s[e])) || s[e] == '.' || s[e] == 'e' || s[e] == '-')) ++e;
      s.replace(k, e - k, kTokens[pick(sizeof kTokens / sizeof kTokens[0])]);
      break;
    }
    case 6:  // insert a token
      s.insert(pick(s.size()), kTokens[pick(sizeof kTokens / sizeof kTokens[0])]);
      break;
    default: {  // swap two lines' halves: move a chunk
      const std::size_t a = pick(s.size()), n = std::min<std::size_t>(pick(40) + 1, s.size() - a);
      const std::string chunk = s.substr(a, n);
      s.erase(a, n);
      s.insert(pick(s.size() + 1 > 1 ? s.size() : 1), chunk);
      break;
    }
  }
  return s;
}
}  // namespace

TEST_CASE("fuzz: mutated fixture projects load to a valid block or fail naming a file") {
  const fs::path src = fs::path(__FILE__).parent_path() / "data" / "demo";
  const fs::path dir = fs::temp_directory_path() / "iso_io_tables_fuzz";
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  const std::vector<std::string> files{"project.json", "cameras.json", "image_observations.txt", "control_points.csv",
                                       "exterior_orientations.txt"};
  std::vector<std::string> original;
  for (const auto& f : files) {
    original.push_back(slurp(src / f));
    put(dir / f, original.back());
  }
  REQUIRE(iso::io::load_project(dir / "project.json").ok());
  std::mt19937 rng(20171214u);  // fixed seed: deterministic
  const auto start = std::chrono::steady_clock::now();
  int runs = 0, loaded = 0, failed = 0, named_mutated = 0;
  for (int it = 0; it < 600; ++it) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(3)) break;  // bounded (ASan)
    const std::size_t which = std::uniform_int_distribution<std::size_t>(0, files.size() - 1)(rng);
    std::string text = original[which];
    const int rounds = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int r = 0; r < rounds; ++r) text = mutate(text, rng);
    put(dir / files[which], text);
    iso::core::Result<iso::io::Project> p = iso::core::Status::parse_error("not run");
    bool threw = false;
    try {
      p = iso::io::load_project(dir / "project.json");
    } catch (...) {
      threw = true;
    }
    CHECK_FALSE(threw);
    ++runs;
    if (p.ok()) {
      ++loaded;
      CHECK(p->block.validate().ok());
    } else {
      ++failed;
      const std::string m = p.status().message();
      bool names_file = false;
      for (const auto& f : files) names_file = names_file || m.find(f) != std::string::npos;
      // a mutated project.json may name a file that does not exist: the message names that path
      names_file = names_file || m.rfind(dir.string() + "/", 0) == 0;
      CHECK_MESSAGE(names_file, "iteration " << it << " (" << files[which] << "): " << m);
      named_mutated += m.find(files[which]) != std::string::npos ? 1 : 0;
    }
    put(dir / files[which], original[which]);
  }
  MESSAGE("fuzz: " << runs << " runs, " << loaded << " loaded, " << failed << " rejected (" << named_mutated
                   << " naming the mutated file)");
  CHECK(runs >= 50);
  CHECK(failed > 0);
  CHECK(loaded > 0);
}
}  // namespace iso_tests_io_fuzz_tables_test
