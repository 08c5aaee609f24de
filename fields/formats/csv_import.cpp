#include "fields/formats/csv_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "host/base/did_you_mean.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

constexpr int kColumns = 7;
constexpr std::array<std::string_view, kColumns> kColumnNames = {"x",  "y",  "z",  "Ex",
                                                                 "Ey", "Ez", "phi"};
constexpr std::array<std::string_view, kColumns> kColumnUnits = {"m",   "m",   "m", "V/m",
                                                                 "V/m", "V/m", "V"};
constexpr const char* kColumnList = "x, y, z, Ex, Ey, Ez, phi";
// Coordinates within this fraction of the spacing of a uniform grid position are that node:
// room for values printed with 6 significant digits, far below anything interpolation notices.
constexpr double kGridTolerance = 1e-4;

struct CsvError {
  const std::string& path;
  [[noreturn]] void operator()(const std::string& message) const {
    throw InputError(path + ": " + message);
  }
};

std::string_view trim(std::string_view s) {
  const std::size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos)
    return {};
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char p, char q) {
           return std::tolower(static_cast<unsigned char>(p)) ==
                  std::tolower(static_cast<unsigned char>(q));
         });
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos)
      return fields;
    start = comma + 1;
  }
}

// Strict and locale-independent, unlike strtod; a leading '+' is accepted because many writers
// emit one.
bool parse_number(std::string_view text, double& value) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-')
    text.remove_prefix(1);
  if (text.empty())
    return false;
  const char* end = text.data() + text.size();
  const auto parsed = std::from_chars(text.data(), end, value);
  return parsed.ec == std::errc() && parsed.ptr == end;
}

struct Header {
  long long line = 0;
  std::size_t field_count = 0;
  std::array<std::size_t, kColumns> field_of_column{};
};

Header parse_header(const CsvError& fail, std::string_view text, long long line) {
  Header header;
  header.line = line;
  const std::vector<std::string_view> fields = split_fields(text);
  header.field_count = fields.size();
  std::array<bool, kColumns> present{};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    std::string_view name = fields[f];
    std::string_view unit;
    const std::size_t bracket = name.find('[');
    if (bracket != std::string_view::npos && name.back() == ']') {
      unit = trim(name.substr(bracket + 1, name.size() - bracket - 2));
      name = trim(name.substr(0, bracket));
    }
    double number = 0.0;
    if (parse_number(name, number)) {
      fail(fmt::format("line {}: expected a header line naming the columns ({}), got '{}'", line,
                       kColumnList, text));
    }
    if (name.empty()) {
      fail(fmt::format("line {}: field {} of the header names no column (columns: {})", line, f + 1,
                       kColumnList));
    }
    const auto known =
        std::find_if(kColumnNames.begin(), kColumnNames.end(),
                     [&](std::string_view c) { return equal_ignoring_case(c, name); });
    if (known == kColumnNames.end()) {
      const std::vector<std::string_view> valid(kColumnNames.begin(), kColumnNames.end());
      fail(fmt::format("line {}: unknown column '{}'; {}", line, name,
                       suggest_name(name, valid, "columns")));
    }
    const std::size_t c = static_cast<std::size_t>(known - kColumnNames.begin());
    if (present[c])
      fail(fmt::format("line {}: column '{}' appears twice", line, kColumnNames[c]));
    if (!unit.empty() && unit != kColumnUnits[c]) {
      fail(
          fmt::format("line {}: column '{}' is in '{}', but {} must be in {} (write '{} [{}]' or "
                      "give no unit)",
                      line, fields[f], unit, kColumnNames[c], kColumnUnits[c], kColumnNames[c],
                      kColumnUnits[c]));
    }
    present[c] = true;
    header.field_of_column[c] = f;
  }
  for (int c = 0; c < kColumns; ++c) {
    if (!present[c]) {
      fail(fmt::format("line {}: no column '{}' (the header needs {}, in any order)", line,
                       kColumnNames[c], kColumnList));
    }
  }
  return header;
}

struct Row {
  std::array<double, kColumns> values;
  long long line;
};

// Distinct coordinates along one axis, which must be uniformly spaced.
struct AxisNodes {
  double origin = 0.0;
  double spacing = 0.0;
  long long count = 0;
  long long index_of(double coordinate) const {
    return std::llround((coordinate - origin) / spacing);
  }
};

AxisNodes find_axis_nodes(const CsvError& fail, const std::vector<Row>& rows, int axis) {
  const char name = "xyz"[axis];
  std::vector<double> values(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    values[r] = rows[r].values[axis];
  std::sort(values.begin(), values.end());
  if (values.front() == values.back()) {
    fail(fmt::format("every point has {} = {} m; a grid needs at least 2 nodes along {}", name,
                     values.front(), name));
  }
  // On a regular grid the largest gap between sorted coordinates is the spacing.
  double largest_gap = 0.0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    largest_gap = std::max(largest_gap, values[i] - values[i - 1]);
  }
  std::vector<double> distinct{values.front()};
  for (double v : values) {
    if (v - distinct.back() > kGridTolerance * largest_gap)
      distinct.push_back(v);
  }
  AxisNodes nodes;
  nodes.origin = distinct.front();
  nodes.count = static_cast<long long>(distinct.size());
  nodes.spacing = (distinct.back() - distinct.front()) / static_cast<double>(nodes.count - 1);
  for (long long i = 0; i < nodes.count; ++i) {
    if (std::fabs(distinct[i] - (nodes.origin + i * nodes.spacing)) <=
        kGridTolerance * nodes.spacing)
      continue;
    std::size_t narrow = 1, wide = 1;
    for (std::size_t g = 1; g < distinct.size(); ++g) {
      const double gap = distinct[g] - distinct[g - 1];
      if (gap < distinct[narrow] - distinct[narrow - 1])
        narrow = g;
      if (gap > distinct[wide] - distinct[wide - 1])
        wide = g;
    }
    fail(fmt::format(
        "non-uniform spacing along {0}: gaps between the {1} distinct {0} values range from {2} m "
        "({0} = {3} .. {4} m) to {5} m ({0} = {6} .. {7} m); the points must form a regular grid",
        name, distinct.size(), distinct[narrow] - distinct[narrow - 1], distinct[narrow - 1],
        distinct[narrow], distinct[wide] - distinct[wide - 1], distinct[wide - 1], distinct[wide]));
  }
  return nodes;
}

std::vector<Row> read_rows(const CsvError& fail, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail("cannot open (no such file, or not readable)");
  std::vector<Row> rows;
  Header header;
  bool have_header = false;
  std::string text;
  for (long long line = 1; std::getline(in, text); ++line) {
    if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0)
      text.erase(0, 3);  // spreadsheet BOM
    if (!text.empty() && text.back() == '\r')
      text.pop_back();
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#')
      continue;
    if (!have_header) {
      header = parse_header(fail, content, line);
      have_header = true;
      continue;
    }
    if (static_cast<long long>(rows.size()) >= kMaxFieldNodes) {
      fail(fmt::format("line {}: more than {} data rows, the node limit; refusing to read on", line,
                       kMaxFieldNodes));
    }
    const std::vector<std::string_view> fields = split_fields(content);
    if (fields.size() != header.field_count) {
      fail(fmt::format("line {}: {} fields, but the header (line {}) names {} columns", line,
                       fields.size(), header.line, header.field_count));
    }
    Row row{{}, line};
    for (int c = 0; c < kColumns; ++c) {
      const std::string_view field = fields[header.field_of_column[c]];
      double& value = row.values[c];
      if (!parse_number(field, value) || !std::isfinite(value)) {
        fail(fmt::format("line {}, column '{}' (field {}): '{}' is not a finite number", line,
                         kColumnNames[c], header.field_of_column[c] + 1, field));
      }
    }
    rows.push_back(row);
  }
  if (in.bad())
    fail("read error");
  if (!have_header) {
    fail(
        fmt::format("empty file: expected a header line naming the columns ({}), then one line "
                    "per grid point",
                    kColumnList));
  }
  if (rows.empty()) {
    fail(fmt::format("no data rows after the header (line {}); expected one line per grid point",
                     header.line));
  }
  return rows;
}

}  // namespace

FieldData import_csv_field(const std::string& path) {
  const CsvError fail{path};
  const std::vector<Row> rows = read_rows(fail, path);
  const long long row_count = static_cast<long long>(rows.size());
  std::array<AxisNodes, 3> axes;
  for (int a = 0; a < 3; ++a)
    axes[a] = find_axis_nodes(fail, rows, a);
  const long long nx = axes[0].count, ny = axes[1].count, nz = axes[2].count;
  if (nx > kMaxFieldNodes / ny || nx * ny > kMaxFieldNodes / nz) {
    fail(
        fmt::format("the {} points do not form a complete grid: their distinct x, y, z values "
                    "({} x {} x {}) span more than {} grid nodes",
                    row_count, nx, ny, nz, kMaxFieldNodes));
  }
  const long long node_count = nx * ny * nz;
  auto node_of = [&](const Row& row) {
    return axes[0].index_of(row.values[0]) +
           nx * (axes[1].index_of(row.values[1]) + ny * axes[2].index_of(row.values[2]));
  };

  // Every grid point exactly once: mark them, then look for a gap.
  std::vector<bool> seen(static_cast<std::size_t>(node_count), false);
  for (const Row& row : rows) {
    const long long node = node_of(row);
    if (seen[node]) {
      const auto first =
          std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return node_of(r) == node; });
      fail(fmt::format("lines {} and {} both give the point (x, y, z) = ({}, {}, {}) m",
                       first->line, row.line, row.values[0], row.values[1], row.values[2]));
    }
    seen[node] = true;
  }
  const auto gap = std::find(seen.begin(), seen.end(), false);
  if (gap != seen.end()) {
    const long long node = gap - seen.begin();
    const long long i = node % nx, j = (node / nx) % ny, k = node / (nx * ny);
    fail(fmt::format(
        "grid point (x, y, z) = ({}, {}, {}) m, node ({}, {}, {}) of the {} x {} x {} "
        "grid spanned by the distinct coordinates, is missing ({} of {} points "
        "given); every point must appear exactly once",
        axes[0].origin + i * axes[0].spacing, axes[1].origin + j * axes[1].spacing,
        axes[2].origin + k * axes[2].spacing, i, j, k, nx, ny, nz, row_count, node_count));
  }

  FieldData field;
  GridGeometry& g = field.geometry;
  g.nodes[0] = static_cast<int>(nx);
  g.nodes[1] = static_cast<int>(ny);
  g.nodes[2] = static_cast<int>(nz);
  g.spacing_m = {axes[0].spacing, axes[1].spacing, axes[2].spacing};
  g.grid_origin_m = {axes[0].origin, axes[1].origin, axes[2].origin};
  g.body_center_grid_m = {0.0, 0.0, 0.0};
  g.symmetry = FieldSymmetry::kNone;
  field.nodes.resize(static_cast<std::size_t>(4 * node_count));
  for (const Row& row : rows) {
    double* n = &field.nodes[static_cast<std::size_t>(4 * node_of(row))];
    for (int c = 0; c < 4; ++c)
      n[c] = row.values[3 + c];
  }
  field.metadata.source = "csv";
  field.metadata.synthetic = false;
  field.metadata.provenance = fmt::format(
      "imported from {} (CSV, {} points on a {} x {} x {} grid)", path, row_count, nx, ny, nz);
  validate_field_data(field, path);
  return field;
}

}  // namespace eglider
