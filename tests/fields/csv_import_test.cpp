// CSV import: row and column order, units in brackets and comments don't change the field; every
// malformed input is refused naming the file and the line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fields/formats/csv_import.h"
#include "host/base/errors.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

using testing::TempDir;

double analytic(int component, double x, double y, double z) {
  static const double k[4][4] = {{0.7, 0.11, -0.23, 0.05},
                                 {-1.3, 0.02, 0.31, -0.17},
                                 {2.1, -0.09, 0.13, 0.29},
                                 {5.0, -0.4, 0.25, 0.6}};
  return k[component][0] + k[component][1] * x + k[component][2] * y + k[component][3] * z;
}

using Row = std::array<double, 7>;  // x, y, z, Ex, Ey, Ez, phi

// 4 x 3 x 3 nodes from (-1.5, 0, 2) m, spacing (0.5, 0.25, 1) m, x fastest.
std::vector<Row> grid_rows() {
  std::vector<Row> rows;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const double x = -1.5 + 0.5 * i, y = 0.25 * j, z = 2.0 + k;
        rows.push_back({x, y, z, analytic(0, x, y, z), analytic(1, x, y, z), analytic(2, x, y, z),
                        analytic(3, x, y, z)});
      }
  return rows;
}

// `columns` gives the row value written in each CSV column.
std::string csv_text(const std::string& header, const std::vector<Row>& rows,
                     const std::array<int, 7>& columns = {0, 1, 2, 3, 4, 5, 6},
                     const char* newline = "\n") {
  std::ostringstream out;
  out.precision(17);
  out << header << newline;
  for (const Row& row : rows) {
    for (int c = 0; c < 7; ++c)
      out << (c > 0 ? "," : "") << row[columns[c]];
    out << newline;
  }
  return out.str();
}

constexpr const char* kHeader = "x,y,z,Ex,Ey,Ez,phi";

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void require_refusal(const std::string& path, const std::vector<std::string>& phrases) {
  try {
    (void)import_csv_field(path);
    FAIL("import of " << path << " succeeded");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK_THAT(message, Contains(path));
    CHECK(message.find('\n') == std::string::npos);
    for (const std::string& phrase : phrases)
      CHECK_THAT(message, Contains(phrase));
  }
}

TEST_CASE("CSV: shuffled rows and reordered columns import like the ordered file", "[import]") {
  TempDir dir("eglider-csv");
  const std::vector<Row> rows = grid_rows();
  const std::string ordered = write(dir, "ordered.csv", csv_text(kHeader, rows));

  std::vector<Row> shuffled_rows = rows;
  std::shuffle(shuffled_rows.begin(), shuffled_rows.end(), std::mt19937(20240601));
  const std::string shuffled = write(dir, "shuffled.csv",
                                     "# exported for eglider\r\n\r\n" +
                                         csv_text("phi [V], Ez ,x [m],EY,z,Ex [V/m],y",
                                                  shuffled_rows, {6, 5, 0, 4, 2, 3, 1}, "\r\n") +
                                         "# trailing comment\r\n");

  const FieldData a = import_csv_field(ordered);
  const FieldData b = import_csv_field(shuffled);
  for (const FieldData* f : {&a, &b}) {
    const GridGeometry& g = f->geometry;
    CHECK(g.nodes[0] == 4);
    CHECK(g.nodes[1] == 3);
    CHECK(g.nodes[2] == 3);
    CHECK(g.spacing_m.x == Approx(0.5));
    CHECK(g.spacing_m.y == Approx(0.25));
    CHECK(g.spacing_m.z == Approx(1.0));
    CHECK(g.grid_origin_m.x == -1.5);
    CHECK(g.grid_origin_m.y == 0.0);
    CHECK(g.grid_origin_m.z == 2.0);
    CHECK(g.body_center_grid_m.x == 0.0);
    CHECK(g.symmetry == FieldSymmetry::kNone);
    CHECK(f->metadata.source == "csv");
    CHECK_FALSE(f->metadata.synthetic);
    // Node (3, 1, 2) sits at (0, 0.25, 4) m.
    const double* n = &f->nodes[4 * (3 + 4 * (1 + 3 * 2))];
    CHECK(n[0] == Approx(0.7 - 0.23 * 0.25 + 0.05 * 4));
    CHECK(n[1] == Approx(-1.3 + 0.31 * 0.25 - 0.17 * 4));
    CHECK(n[2] == Approx(2.1 + 0.13 * 0.25 + 0.29 * 4));
    CHECK(n[3] == Approx(5.0 + 0.25 * 0.25 + 0.6 * 4));
  }
  CHECK(a.nodes == b.nodes);
  CHECK_THAT(b.metadata.provenance, Contains("imported from " + shuffled));
  CHECK_THAT(b.metadata.provenance, Contains("36 points on a 4 x 3 x 3 grid"));
}

TEST_CASE("CSV: malformed files are refused with the file and line named", "[import]") {
  TempDir dir("eglider-csv");
  const std::vector<Row> rows = grid_rows();

  require_refusal(write(dir, "missing_column.csv", csv_text("x,y,z,Ex,Ey,Ez", rows)),
                  {"line 1", "no column 'phi'"});
  require_refusal(write(dir, "unknown_column.csv", csv_text("x,y,z,Exx,Ey,Ez,phi", rows)),
                  {"line 1", "unknown column 'Exx'; did you mean 'Ex'?"});
  require_refusal(write(dir, "twice.csv", csv_text("x,y,z,Ex,Ey,x,phi", rows)),
                  {"column 'x' appears twice"});
  require_refusal(write(dir, "unit.csv", csv_text("x [km],y,z,Ex,Ey,Ez,phi", rows)),
                  {"column 'x [km]' is in 'km'", "x must be in m"});
  require_refusal(write(dir, "headless.csv", csv_text("0,0,0,1,2,3,4", rows)),
                  {"line 1: expected a header line"});

  std::vector<Row> duplicated = rows;
  duplicated.push_back(rows[13]);  // line 15 of the file, repeated on line 38
  require_refusal(write(dir, "duplicate.csv", csv_text(kHeader, duplicated)),
                  {"lines 15 and 38 both give the point (x, y, z) = (-1, 0, 3) m"});

  std::vector<Row> incomplete = rows;
  incomplete.erase(incomplete.begin() + 17);  // node (1, 1, 1)
  require_refusal(write(dir, "missing_point.csv", csv_text(kHeader, incomplete)),
                  {"grid point (x, y, z) = (-1, 0.25, 3) m", "node (1, 1, 1)", "is missing"});

  std::vector<Row> uneven = rows;
  for (Row& row : uneven) {
    if (row[0] == 0.0)
      row[0] = 0.25;  // x nodes -1.5, -1, -0.5, 0.25
  }
  require_refusal(write(dir, "uneven.csv", csv_text(kHeader, uneven)),
                  {"non-uniform spacing along x", "from 0.5 m", "to 0.75 m (x = -0.5 .. 0.25 m)"});

  std::vector<Row> flat = rows;
  for (Row& row : flat)
    row[2] = 0.0;
  require_refusal(write(dir, "flat.csv", csv_text(kHeader, flat)),
                  {"every point has z = 0 m", "at least 2 nodes along z"});

  std::string text = csv_text(kHeader, rows);
  const std::size_t line_7 = [&] {
    std::size_t at = 0;
    for (int n = 1; n < 7; ++n)
      at = text.find('\n', at) + 1;
    return at;
  }();
  std::string bad_number = text;
  const std::size_t ey = [&] {  // the fifth field of line 7
    std::size_t at = line_7;
    for (int comma = 0; comma < 4; ++comma)
      at = bad_number.find(',', at) + 1;
    return at;
  }();
  bad_number.replace(ey, bad_number.find(',', ey) - ey, "1.2.3");
  require_refusal(write(dir, "bad_number.csv", bad_number),
                  {"line 7, column 'Ey' (field 5): '1.2.3' is not a finite number"});

  std::string not_finite = text;
  not_finite.replace(ey, not_finite.find(',', ey) - ey, "nan");
  require_refusal(write(dir, "nan.csv", not_finite), {"line 7, column 'Ey'", "'nan'"});

  std::string short_row = text;
  short_row.insert(line_7, "1,2,3\n");
  require_refusal(write(dir, "short_row.csv", short_row),
                  {"line 7: 3 fields, but the header (line 1) names 7 columns"});

  require_refusal(write(dir, "empty.csv", ""), {"empty file", "header line"});
  require_refusal(write(dir, "comments.csv", "# nothing here\n\n"), {"empty file"});
  require_refusal(write(dir, "header_only.csv", std::string(kHeader) + "\n"),
                  {"no data rows after the header (line 1)"});
  require_refusal(dir.file("absent.csv"), {"cannot open"});
}

}  // namespace
}  // namespace eglider
