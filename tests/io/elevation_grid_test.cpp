// ESRI ASCII grid reader (io/elevation_grid.hpp): the two DEMs of ../shared/data/dem_small against
// their .asc text read independently here (std::istringstream), the raster corner that gdalinfo
// gives (README.txt of dem_small), hand-computed bilinear samples, NODATA -> NaN; error messages.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "iso/io/elevation_grid.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_io_elevation_grid_test {

namespace io = iso::io;

namespace {
// The .asc read without the library: 5 or 6 header lines `key value`, then the rows.
struct RawGrid {
  int ncols = 0, nrows = 0;
  double xll = 0, yll = 0, cell = 0, nodata = NAN;
  std::vector<std::vector<double>> rows;
};
RawGrid read_raw(const std::string& path) {
  std::ifstream in(path);
  RawGrid g;
  std::string key;
  double v = 0;
  for (int k = 0; k < 6; ++k) {
    const auto at = in.tellg();
    in >> key;
    if (key[0] == '-' || std::isdigit(static_cast<unsigned char>(key[0]))) {
      in.seekg(at);
      break;
    }
    in >> v;
    if (key == "ncols") g.ncols = static_cast<int>(v);
    if (key == "nrows") g.nrows = static_cast<int>(v);
    if (key == "xllcorner") g.xll = v;
    if (key == "yllcorner") g.yll = v;
    if (key == "cellsize") g.cell = v;
    if (key == "NODATA_value") g.nodata = v;
  }
  g.rows.assign(static_cast<std::size_t>(g.nrows), std::vector<double>(static_cast<std::size_t>(g.ncols)));
  for (auto& r : g.rows)
    for (auto& x : r) in >> x;
  return g;
}

std::string error_of(const std::string& text) {
  auto g = io::parse_esri_ascii_grid(text, "t.asc");
  REQUIRE_FALSE(g.ok());
  return g.status().message();
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("io elevation grid: the olinda DEM node by node, its corner and bilinear samples") {
  const std::string path = ISO_REQUIRE_DATA("dem_small/olinda_dem_utm25s.asc");
  auto g = io::read_esri_ascii_grid(path);
  REQUIRE_MESSAGE(g.ok(), g.status().to_string());
  const RawGrid raw = read_raw(path);
  REQUIRE(raw.ncols == 111);
  REQUIRE(raw.nrows == 111);
  CHECK(g->cols() == 111);
  CHECK(g->rows() == 111);
  CHECK(g->dx() == raw.cell);
  CHECK(g->dy() == -raw.cell);  // row 0 is the northern row
  // README (gdalinfo): upper-left raster corner (288776.25, 9120760.75), cells 89.994 m
  CHECK(std::abs(g->x_min() - 0.5 * g->dx() - 288776.25) < 0.005);  // README rounds to cm
  CHECK(std::abs(g->y_max() + 0.5 * raw.cell - 9120760.75) < 0.005);
  CHECK(raw.cell == doctest::Approx(89.994).epsilon(1e-5));
  CHECK(g->min_height() == -1.0);  // README: heights -1 .. 88 m
  CHECK(g->max_height() == 88.0);
  // every node equals the text, row 0 = first data line
  int mismatches = 0;
  for (int i = 0; i < raw.nrows; ++i)
    for (int j = 0; j < raw.ncols; ++j)
      if (g->node(j, i) != raw.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]) ++mismatches;
  CHECK(mismatches == 0);
  CHECK(g->node(0, 0) == 38.0);  // first value of the first data line
  CHECK(g->node(1, 0) == 49.0);
  CHECK(g->node(0, 1) == 46.0);  // second line
  CHECK(g->node(1, 1) == 44.0);
  // the README's gdallocationinfo point (292000, 9117000) lies in the cell of column
  // floor((292000 - 288776.25) / cell) and row floor((9120760.75 - 9117000) / cell): its centre has
  // the cell value (what gdallocationinfo prints, nearest cell)
  const double cell = raw.cell;
  const int col = static_cast<int>(std::floor((292000 - raw.xll) / cell));
  const int row = static_cast<int>(std::floor((raw.yll + raw.nrows * cell - 9117000) / cell));
  CHECK(col == 35);
  CHECK(row == 41);
  const double xc = raw.xll + (col + 0.5) * cell, yc = raw.yll + (raw.nrows - row - 0.5) * cell;
  auto at_node = g->height_at(xc, yc);
  REQUIRE(at_node.ok());
  CHECK(*at_node == doctest::Approx(raw.rows[41][35]).epsilon(1e-12));
  // bilinear at the corner shared by the cells (0,0), (1,0), (0,1), (1,1): the mean of the four
  // nodes (38 + 49 + 46 + 44) / 4; at a quarter along x between (0,0) and (1,0): 38 + 11 / 4
  auto mid = g->sample(raw.xll + cell, raw.yll + (raw.nrows - 1) * cell);
  REQUIRE(mid.ok());
  CHECK(mid->height == doctest::Approx(44.25).epsilon(1e-12));
  CHECK(mid->dh_dx == doctest::Approx(((49 - 38) + (44 - 46)) / 2.0 / cell).epsilon(1e-12));
  CHECK(mid->dh_dy == doctest::Approx(-((46 - 38) + (44 - 49)) / 2.0 / cell).epsilon(1e-12));  // north is +y
  auto quarter = g->height_at(raw.xll + 0.75 * cell, g->y_max());  // the northern row
  REQUIRE(quarter.ok());
  CHECK(*quarter == doctest::Approx(38 + 11 / 4.0).epsilon(1e-12));
  // outside the node extent (the outer half cell): out_of_domain
  CHECK_FALSE(g->height_at(raw.xll + 0.25 * cell, yc).ok());
}

TEST_CASE("io elevation grid: the Luxembourg DEM in degrees, NODATA cells become NaN") {
  const std::string path = ISO_REQUIRE_DATA("dem_small/elev_luxembourg_wgs84.asc");
  auto g = io::read_esri_ascii_grid(path);
  REQUIRE_MESSAGE(g.ok(), g.status().to_string());
  const RawGrid raw = read_raw(path);
  REQUIRE(raw.nodata == -32768);
  CHECK(g->cols() == 95);
  CHECK(g->rows() == 90);
  int nan_nodes = 0, nodata_text = 0, mismatches = 0;
  for (int i = 0; i < raw.nrows; ++i)
    for (int j = 0; j < raw.ncols; ++j) {
      const double t = raw.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      if (t == raw.nodata) ++nodata_text;
      if (std::isnan(g->node(j, i))) ++nan_nodes;
      else if (g->node(j, i) != t) ++mismatches;
    }
  CHECK(nodata_text > 100);
  CHECK(nan_nodes == nodata_text);
  CHECK(mismatches == 0);
  CHECK(g->min_height() == 141.0);  // README: 141 .. 547 m
  CHECK(g->max_height() == 547.0);
  CHECK(g->x_min() == doctest::Approx(5.741666666667 + 0.5 * 0.008333333333).epsilon(1e-12));
  // a cell touching no data cannot be sampled: top-left node is NODATA
  REQUIRE(std::isnan(g->node(0, 0)));
  auto s = g->height_at(g->x_min() + 0.5 * g->dx(), g->y_max() - 0.5 * raw.cell);
  REQUIRE_FALSE(s.ok());
  CHECK(has(s.status().message(), "no data"));
}

TEST_CASE("io elevation grid: header variants (case, centre registration, dx dy, CRLF, blank lines)") {
  // 3 x 2 nodes, centre-registered, lower-case / mixed-case keys, CRLF
  auto g = io::parse_esri_ascii_grid(
      "NCOLS 3\r\nnRows 2\r\nXLLCENTER 100\r\nyllcenter 200\r\ndx 10\r\ndy 5\r\nnodata_value -9999\r\n\r\n"
      "1 2 3\r\n4 -9999 6.5e0\r\n\r\n",
      "t.asc");
  REQUIRE_MESSAGE(g.ok(), g.status().to_string());
  CHECK(g->x_min() == 100);
  CHECK(g->dx() == 10);
  CHECK(g->dy() == -5);
  CHECK(g->y_max() == 205);  // northern row centre = yllcenter + (nrows - 1) dy
  CHECK(g->y_min() == 200);
  CHECK(g->node(2, 0) == 3);
  CHECK(g->node(0, 1) == 4);
  CHECK(std::isnan(g->node(1, 1)));
  CHECK(g->node(2, 1) == 6.5);
  // corner registration: first node half a cell inside
  auto c = io::parse_esri_ascii_grid("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 2\n1 2\n3 4", "t.asc");
  REQUIRE(c.ok());
  CHECK(c->x_min() == 1);
  CHECK(c->y_max() == 3);
  CHECK(*c->height_at(1, 3) == 1);  // north-west node = first value
  CHECK(*c->height_at(3, 1) == 4);  // south-east node = last value
}

TEST_CASE("io elevation grid: errors name the file, line, field and value") {
  const std::string head = "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  {
    const auto m = error_of("ncols 3\nnrows 2\nxllcorner 0\ncellsize 1\n1 2 3\n4 5 6\n");  // no yllcorner
    CHECK(has(m, "t.asc: field 'yllcorner': missing header key"));
    CHECK(has(m, "before the data on line 5"));
  }
  {
    const auto m = error_of(head + "1 2 3\n4 5\n");  // short row
    CHECK(has(m, "t.asc:7:3: field 'height': grid row 2 has 2 values, expected ncols = 3 (short row) (value '5')"));
  }
  {
    const auto m = error_of(head + "1 2 3\n4 x5 6\n");  // non-numeric cell
    CHECK(has(m, "t.asc:7:3: field 'height': grid row 2, column 2: not a number"));
    CHECK(has(m, "(value 'x5')"));
  }
  {
    const auto m = error_of(head + "1 2 3 9\n4 5 6\n");  // too many values in a row
    CHECK(has(m, "t.asc:6:7: field 'height': grid row 1 has 4 values, expected ncols = 3 (too many values) (value '9')"));
  }
  {
    const auto m = error_of(head + "1 2 3\n4 5 6\n7 8 9\n");  // too many rows
    CHECK(has(m, "t.asc:8:1: field 'height': too many rows: the header declares nrows = 2 (line 2) (value '7')"));
  }
  {
    const auto m = error_of(head + "1 2 3\n");  // missing row
    CHECK(has(m, "file ends after 1 grid rows, the header (line 2) declares 2"));
  }
  {
    auto g = io::parse_esri_ascii_grid("ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize -1\n1 2 3\n4 5 6\n", "t.asc");
    REQUIRE_FALSE(g.ok());
    CHECK(g.status().code() == iso::core::StatusCode::kInvalidArgument);
    CHECK(has(g.status().message(), "t.asc:5:10: field 'cellsize': cell size must be > 0 (value '-1')"));
  }
  CHECK(has(error_of("ncols 3,5\nnrows 2\n"), "t.asc:1:7: field 'ncols': not an integer"));
  CHECK(has(error_of("ncols 3,5\nnrows 2\n"), "(value '3,5')"));
  CHECK(has(error_of("ncols 1\n"), "field 'ncols': must be >= 2"));
  CHECK(has(error_of("ncols 3\nnrows 2\nxllcorner 0,5\n"), "t.asc:3:11: field 'xllcorner': not a number"));
  CHECK(has(error_of("ncols 3\nNCOLS 3\n"), "t.asc:2:1: field 'ncols': header key given twice (first on line 1)"));
  CHECK(has(error_of("ncols 3\ncelsize 1\n"), "t.asc:2:1: field 'header': unknown header key"));
  CHECK(has(error_of("ncols\n"), "t.asc:1:1: field 'ncols': header key without a value"));
  CHECK(has(error_of("ncols 3 4\n"), "t.asc:1:9: field 'ncols': expected one value after the key (value '4')"));
  CHECK(has(error_of(head + "1 2 nan\n4 5 6\n"), "not a finite number"));
  CHECK(has(error_of("ncols 3\nnrows 2\nxllcorner 0\nxllcenter 0\n"), "both xllcorner (line 3) and xllcenter given"));
  CHECK(has(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ndx 1\n1 2\n3 4\n"), "field 'dy': missing header key"));
  CHECK(has(error_of("ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\nNODATA_value 7\n7 7\n7 7\n"),
            "t.asc: elevation grid: no finite height"));
  CHECK(has(error_of(""), "field 'ncols': missing header key"));
  auto missing = io::read_esri_ascii_grid("/nonexistent/dem.asc");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.status().code() == iso::core::StatusCode::kIoError);
  CHECK(has(missing.status().message(), "/nonexistent/dem.asc: cannot open file"));
}
}  // namespace iso_tests_io_elevation_grid_test
