#pragma once
// Test support for geodesy: readers of /work/shared/data/coord_reference_vectors (PROJ 9.1.1 /
// GeographicLib 2.1.2 outputs) and of PROJ's gie files. Values are parsed from the files at run time.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/data.hpp"

namespace iso::test::geodesy {

/// One "inputs -> outputs" line: name (may be empty), numbers left of "->", numbers right of it
/// (non-numeric tokens such as "PROJ:" or "32n" are dropped; '|' splits alternatives into `alt`).
struct RefLine {
  std::string name;
  std::vector<double> in;
  std::vector<double> out;
  std::vector<double> alt;  // after '|', e.g. the GeographicLib column
};

inline bool parse_number(const std::string& tok, double& v) {
  char* end = nullptr;
  v = std::strtod(tok.c_str(), &end);
  return end != tok.c_str() && *end == '\0';
}

/// Lines of section `letter` ("## A. ...") of reference_vectors_proj911_geographiclib212.txt.
inline std::vector<RefLine> reference_section(char letter) {
  const std::string path = ISO_REQUIRE_DATA("coord_reference_vectors/reference_vectors_proj911_geographiclib212.txt");
  std::ifstream in(path);
  std::vector<RefLine> out;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      inside = line.size() > 3 && line[3] == letter;
      continue;
    }
    if (!inside || line.empty() || line[0] == '#') continue;
    const auto arrow = line.find("->");
    if (arrow == std::string::npos) continue;
    RefLine r;
    std::istringstream left(line.substr(0, arrow));
    std::string tok;
    double v;
    while (left >> tok) {
      if (parse_number(tok, v)) r.in.push_back(v);
      else if (r.in.empty()) r.name = tok;
    }
    std::istringstream right(line.substr(arrow + 2));
    bool after_bar = false;
    while (right >> tok) {
      if (tok == "|") { after_bar = true; continue; }
      if (parse_number(tok, v)) (after_bar ? r.alt : r.out).push_back(v);
    }
    out.push_back(r);
  }
  return out;
}

/// One gie case: operation text, tolerance [m], direction, accepted and expected coordinates.
struct GieCase {
  std::string operation;
  double tolerance_m = 0;
  bool inverse = false;
  std::vector<double> accept;
  std::vector<double> expect;
};

inline double gie_tolerance_m(const std::string& spec) {
  std::istringstream is(spec);
  double v = 0;
  std::string unit;
  is >> v;
  is >> unit;
  if (unit.empty()) {  // "0.001mm" form
    std::string s = spec;
    const auto p = s.find_first_not_of("0123456789.eE+- \t");
    if (p != std::string::npos) unit = s.substr(p);
  }
  if (unit == "mm") return v * 1e-3;
  if (unit == "um") return v * 1e-6;
  if (unit == "nm") return v * 1e-9;
  if (unit == "cm") return v * 1e-2;
  if (unit == "km") return v * 1e3;
  return v;
}

/// All accept/expect pairs of the operations in `file` whose (continued) operation text satisfies
/// `select`. Numeric expectations only ("expect failure" lines are skipped).
template <class Select>
std::vector<GieCase> gie_cases(const std::string& file, Select select) {
  const std::string path = ISO_REQUIRE_DATA("proj_gie_tests/" + file);
  std::ifstream in(path);
  std::vector<GieCase> out;
  std::string line, op;
  bool selected = false, inverse = false, continuing = false;
  double tol = 0;
  std::vector<double> accept;
  auto numbers = [](const std::string& s) {
    std::vector<double> v;
    std::istringstream is(s);
    std::string tok;
    double x;
    while (is >> tok) {
      if (tok[0] == '#') break;
      if (parse_number(tok, x)) v.push_back(x);
      else break;
    }
    return v;
  };
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    std::string body = line.substr(first);
    if (continuing) {
      const bool more = !body.empty() && body.back() == '\\';
      op += " " + (more ? body.substr(0, body.size() - 1) : body);
      continuing = more;
      if (!continuing) selected = select(op);
      continue;
    }
    std::istringstream is(body);
    std::string key;
    is >> key;
    std::string rest;
    std::getline(is, rest);
    const auto b = rest.find_first_not_of(" \t");
    rest = b == std::string::npos ? std::string() : rest.substr(b);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.pop_back();
    if (key == "operation") {
      op = rest;
      inverse = false;
      tol = 0;
      continuing = !op.empty() && op.back() == '\\';
      if (continuing) op.pop_back();
      selected = !continuing && select(op);
    } else if (key == "tolerance") {
      tol = gie_tolerance_m(rest);
    } else if (key == "direction") {
      inverse = rest.find("inverse") != std::string::npos;
    } else if (key == "accept") {
      accept = numbers(rest);
    } else if (key == "expect" && selected) {
      const auto e = numbers(rest);
      if (!e.empty() && !accept.empty()) out.push_back({op, tol, inverse, accept, e});
    }
  }
  return out;
}

}  // namespace iso::test::geodesy
