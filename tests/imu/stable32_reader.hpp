#pragma once
// Test helper: reads Stable32 result tables (columns AF Tau # Alpha MinSigma Sigma MaxSigma) and
// plain one-column data files (lines starting with '#' skipped).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace iso::test {

struct Stable32Row {
  int m = 0;
  double tau = 0.0;
  long n = 0;
  int alpha = 0;
  double min = 0.0, dev = 0.0, max = 0.0;
  std::string text;  // the printed line
};

inline std::vector<Stable32Row> read_stable32(const std::string& path) {
  std::vector<Stable32Row> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    Stable32Row r;
    double n = 0;
    if (is >> r.m >> r.tau >> n >> r.alpha >> r.min >> r.dev >> r.max) {
      r.n = static_cast<long>(n + 0.5);
      r.text = line;
      rows.push_back(r);
    }
  }
  return rows;
}

inline std::vector<double> read_column(const std::string& path) {
  std::vector<double> v;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    v.push_back(std::stod(line));
  }
  return v;
}

/// Read a gzip file through `gzip -dc` (test-only helper; the library never spawns processes).
inline std::string gunzip_to_string(const std::string& path) {
  std::string cmd = "gzip -dc '" + path + "'";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[1 << 16];
    std::size_t k;
    while ((k = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    pclose(p);
  }
  return out;
}

/// Round to `digits` significant digits (as Stable32 prints with %.4e: 5 digits).
inline double round_sig(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
  return std::stod(buf);
}

/// |a - b| <= tol |b| (doctest's Approx adds an absolute scale of 1, useless for 1e-12 values).
inline bool rel_near(double a, double b, double tol) { return std::abs(a - b) <= tol * std::abs(b); }

}  // namespace iso::test
