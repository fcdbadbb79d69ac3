#pragma once
// Test helper: an ESRI ASCII grid (.asc) as a frames::ElevationGrid with nodes at the cell centres
// (first row = northern edge, dy < 0), NODATA -> NaN. Reading DEM files is the io module's job; the
// planning tests only need this small reader for /work/shared/data/dem_small.
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "iso/frames/elevation_grid.hpp"

namespace iso::test {

inline core::Result<frames::ElevationGrid> read_asc_grid(const std::string& path) {
  std::ifstream in(path);
  if (!in) return core::Status::io_error("cannot open " + path);
  int cols = 0, rows = 0;
  double xll = 0, yll = 0, cell = 0, nodata = -9999;
  bool centre = false;
  std::string line;
  std::vector<double> h;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key)) continue;
    if (!std::isalpha(static_cast<unsigned char>(key[0]))) {
      std::istringstream data(line);
      double v;
      while (data >> v) h.push_back(v == nodata ? std::numeric_limits<double>::quiet_NaN() : v);
      continue;
    }
    for (auto& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (key == "ncols") ls >> cols;
    else if (key == "nrows") ls >> rows;
    else if (key == "xllcorner") ls >> xll;
    else if (key == "xllcenter") ls >> xll, centre = true;
    else if (key == "yllcorner") ls >> yll;
    else if (key == "yllcenter") ls >> yll;
    else if (key == "cellsize") ls >> cell;
    else if (key == "nodata_value") ls >> nodata;
    else return core::Status::parse_error(path + ": unexpected header key " + key);
  }
  const double x0 = centre ? xll : xll + 0.5 * cell;
  const double y_south = centre ? yll : yll + 0.5 * cell;
  return frames::ElevationGrid::create(x0, y_south + (rows - 1) * cell, cell, -cell, cols, rows, std::move(h));
}

}  // namespace iso::test
