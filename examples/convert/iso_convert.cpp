// iso_convert: convert points between coordinate reference systems, one point per line, like PROJ's
// cs2cs. Nothing is estimated: a pure coordinate conversion through WGS 84 geodetic coordinates
// (iso::geodesy::Crs; datum shift for LV95 = EPSG:1676; RGF93 taken equal to WGS 84). No solver
// backend. Heights are ellipsoidal (no geoid model is applied).
//
// Usage: iso_convert --from CRS --to CRS [file ...]      (reads stdin when no file is given)
//   CRS: EPSG:4326 (lat lon h, deg), EPSG:4978 (ECEF X Y Z), EPSG:2056 (LV95 E N h), EPSG:2154
//        (Lambert-93 E N h), EPSG:326zz / EPSG:327zz (UTM zone zz N/S), local:LAT,LON,H (ENU).
// Each input line: two or three numbers (a missing third one is 0), separated by blanks, tabs or
// commas; text after them is copied to the output. Empty lines and lines starting with '#' are
// copied unchanged. Output: "x<TAB>y z" (angles with 9 decimals, metres with 4), like cs2cs.
// A line that cannot be converted prints "*<TAB>* *" on stdout and an error naming the line, the
// field and the value on stderr; the other lines are still converted; the exit status is then 1.
// Usage errors (unknown CRS, missing option, unreadable file) exit with 2.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <iso/core.hpp>
#include <iso/geodesy.hpp>

namespace {

namespace core = iso::core;
namespace geo = iso::geodesy;

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: iso_convert --from CRS --to CRS [file ...]\n"
               "  reads points (one per line: x y [z] [comment]) from the files or stdin and writes\n"
               "  the converted points to stdout.\n"
               "  CRS: %s\n"
               "  Heights are ellipsoidal; EPSG:2056 heights are CH1903+ (Bessel) ellipsoidal heights.\n",
               geo::Crs::kSupported);
}

std::string format(const geo::Crs& crs, const Eigen::Vector3d& c) {
  char buf[128];
  if (crs.is_geographic())
    std::snprintf(buf, sizeof buf, "%.9f\t%.9f %.4f", c[0], c[1], c[2]);
  else
    std::snprintf(buf, sizeof buf, "%.4f\t%.4f %.4f", c[0], c[1], c[2]);
  return buf;
}

// Converts one stream; returns the number of bad lines.
int convert_stream(std::istream& in, const std::string& source, const geo::Crs& from, const geo::Crs& to) {
  int bad = 0;
  int line_no = 0;
  std::string line;
  const char* field_names[3] = {"x", "y", "z"};
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') {
      std::cout << line << '\n';
      continue;
    }
    std::vector<std::string> tokens;
    std::string rest;
    {
      // Split the first three fields on blanks/tabs/commas; keep the remainder verbatim.
      std::size_t pos = first;
      for (int k = 0; k < 3 && pos < line.size(); ++k) {
        const auto end = line.find_first_of(" \t,", pos);
        tokens.push_back(line.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
        if (end == std::string::npos) { pos = line.size(); break; }
        pos = line.find_first_not_of(" \t,", end);
        if (pos == std::string::npos) pos = line.size();
      }
      rest = pos < line.size() ? line.substr(pos) : std::string();
    }
    Eigen::Vector3d c(0.0, 0.0, 0.0);
    bool ok = true;
    std::string error;
    std::size_t n_numbers = 0;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
      const auto parsed = core::parse_double(tokens[k]);  // locale independent, the whole token
      if (!parsed) {
        if (k == 2) {  // a non-numeric third field is a comment: z = 0
          rest = tokens[k] + (rest.empty() ? "" : " " + rest);
          break;
        }
        error = core::InputError{source, line_no, static_cast<int>(k + 1), field_names[k], tokens[k],
                                 parsed.status().message()}.what();
        ok = false;
        break;
      }
      c[static_cast<int>(k)] = *parsed;
      ++n_numbers;
    }
    if (ok && n_numbers < 2) {
      error = core::InputError{source, line_no, 0, "", line, "expected at least two numbers (x y [z])"}.what();
      ok = false;
    }
    if (ok) {
      auto r = geo::convert(from, to, c);
      if (r.ok()) {
        std::cout << format(to, *r);
        if (!rest.empty()) std::cout << ' ' << rest;
        std::cout << '\n';
        continue;
      }
      std::ostringstream value;
      value.precision(12);
      value << tokens[0] << ' ' << tokens[1] << (n_numbers > 2 ? " " + tokens[2] : std::string());
      core::InputError e{source, line_no, 0, "", value.str(), r.status().to_string(), r.status().code()};
      error = e.what();
    }
    std::cout << "*\t* *\n";
    std::cerr << "iso_convert: " << error << '\n';
    ++bad;
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  std::string from_text, to_text;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--from" || a == "--to") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "iso_convert: option %s needs a CRS\n", a.c_str());
        usage(stderr);
        return 2;
      }
      (a == "--from" ? from_text : to_text) = argv[++i];
    } else if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      std::fprintf(stderr, "iso_convert: unknown option '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (from_text.empty() || to_text.empty()) {
    std::fprintf(stderr, "iso_convert: both --from and --to are required\n");
    usage(stderr);
    return 2;
  }
  auto from = geo::Crs::parse(from_text);
  if (!from.ok()) {
    std::fprintf(stderr, "iso_convert: --from: %s\n", from.status().to_string().c_str());
    return 2;
  }
  auto to = geo::Crs::parse(to_text);
  if (!to.ok()) {
    std::fprintf(stderr, "iso_convert: --to: %s\n", to.status().to_string().c_str());
    return 2;
  }
  int bad = 0;
  if (files.empty()) files.push_back("-");
  for (const auto& f : files) {
    if (f == "-") {
      bad += convert_stream(std::cin, "stdin", *from, *to);
      continue;
    }
    std::ifstream in(f);
    if (!in) {
      std::fprintf(stderr, "iso_convert: cannot open '%s'\n", f.c_str());
      return 2;
    }
    bad += convert_stream(in, f, *from, *to);
  }
  std::cout.flush();
  return bad == 0 ? 0 : 1;
}
