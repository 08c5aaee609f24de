#include "host/model/shape_reader.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider {

namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
      ++j;
    if (j > i)
      words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

class ShapeParser {
 public:
  ShapeParser(std::string path, double scale_m) : mesh_{std::move(path), {}, {}, {}} {
    scale_m_ = scale_m;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", mesh_.source, line_, what));
  }

  void set_line(long long line) { line_ = line; }

  double number(std::string_view word) const {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
      fail(fmt::format("'{}' is not a finite number", word));
    return value;
  }

  long long integer(std::string_view word) const {
    long long value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size())
      fail(fmt::format("'{}' is not a whole number", word));
    return value;
  }

  void add_vertex(std::string_view x, std::string_view y, std::string_view z) {
    if (static_cast<long long>(mesh_.vertices_m.size()) >= kMaxShapeElements)
      fail(fmt::format("more than {} vertices", kMaxShapeElements));
    mesh_.vertices_m.push_back({scale_m_ * number(x), scale_m_ * number(y), scale_m_ * number(z)});
  }

  // A 1-based index, or negative relative to the vertices read so far (OBJ); -> 0-based.
  int vertex_index(long long i, bool relative_allowed) const {
    const long long n = static_cast<long long>(mesh_.vertices_m.size());
    const long long zero_based = (i < 0 && relative_allowed) ? n + i : i - 1;
    if (i == 0 || zero_based < 0 || zero_based >= n)
      fail(fmt::format("facet vertex index {} out of range ({} vertices read so far)", i, n));
    return static_cast<int>(zero_based);
  }

  void add_facet(const std::array<int, 3>& v) {
    if (static_cast<long long>(mesh_.facets.size()) >= kMaxShapeElements)
      fail(fmt::format("more than {} facets", kMaxShapeElements));
    mesh_.facets.push_back(v);
    mesh_.facet_lines.push_back(line_);
  }

  void reserve(long long vertices, long long facets) {
    mesh_.vertices_m.reserve(static_cast<size_t>(vertices));
    mesh_.facets.reserve(static_cast<size_t>(facets));
    mesh_.facet_lines.reserve(static_cast<size_t>(facets));
  }

  long long vertex_count() const { return static_cast<long long>(mesh_.vertices_m.size()); }
  long long facet_count() const { return static_cast<long long>(mesh_.facets.size()); }
  ShapeMesh take() { return std::move(mesh_); }

 private:
  ShapeMesh mesh_;
  double scale_m_ = 1.0;
  long long line_ = 0;
};

// The vertex of an OBJ facet corner: i, i/j, i/j/k or i//k.
long long obj_corner_vertex(const ShapeParser& p, std::string_view corner) {
  return p.integer(corner.substr(0, corner.find('/')));
}

void parse_keyword_line(ShapeParser& p, const std::vector<std::string_view>& w, bool obj) {
  if (w[0] == "v") {
    // OBJ allows an optional weight w after x y z.
    if (w.size() != 4 && !(obj && w.size() == 5))
      p.fail(fmt::format("a vertex line needs 'v x y z' (got {} values)", w.size() - 1));
    p.add_vertex(w[1], w[2], w[3]);
  } else if (w[0] == "f") {
    if (w.size() != 4)
      p.fail(
          fmt::format("facet with {} vertices: only triangles are accepted (triangulate the "
                      "mesh first)",
                      w.size() - 1));
    std::array<int, 3> v{};
    for (int k = 0; k < 3; ++k)
      v[k] = p.vertex_index(obj ? obj_corner_vertex(p, w[k + 1]) : p.integer(w[k + 1]), obj);
    p.add_facet(v);
  } else if (obj && (w[0] == "vt" || w[0] == "vn" || w[0] == "vp" || w[0] == "o" || w[0] == "g" ||
                     w[0] == "s" || w[0] == "usemtl" || w[0] == "mtllib")) {
    return;  // texture, normals, groups and materials do not change the solid
  } else {
    p.fail(fmt::format("unknown element '{}' (expected v or f)", w[0]));
  }
}

// The two-block .tab variant: "NV NF", NV lines "index x y z", NF lines "index i j k".
void parse_tab_blocks(ShapeParser& p, const std::vector<std::string_view>& lines, size_t first_line,
                      long long file_bytes) {
  const auto header = split_words(lines[first_line]);
  p.set_line(static_cast<long long>(first_line) + 1);
  const long long nv = p.integer(header[0]), nf = p.integer(header[1]);
  // Each entry takes at least 8 bytes ("1 0 0 0\n"), so the counts are bounded by the file size
  // before anything is allocated for them.
  if (nv < 4 || nf < 4 || nv > kMaxShapeElements || nf > kMaxShapeElements ||
      nv + nf > file_bytes / 8)
    p.fail(
        fmt::format("counts NV = {}, NF = {}: need 4 to {} each, and no more entries than "
                    "the file has room for",
                    nv, nf, kMaxShapeElements));
  p.reserve(nv, nf);
  size_t i = first_line + 1;
  const auto next_entry = [&](long long ordinal, const char* what) {
    while (i < lines.size() && split_words(lines[i]).empty())
      ++i;
    if (i >= lines.size()) {
      p.set_line(static_cast<long long>(lines.size()));
      p.fail(fmt::format("file ends before {} {} of the count line", what, ordinal));
    }
    p.set_line(static_cast<long long>(i) + 1);
    auto w = split_words(lines[i++]);
    if (w.size() != 4)
      p.fail(fmt::format("a {} line needs 'index a b c' (got {} values)", what, w.size()));
    if (p.integer(w[0]) != ordinal)
      p.fail(fmt::format("{} index {} out of order (expected {})", what, w[0], ordinal));
    return w;
  };
  for (long long k = 1; k <= nv; ++k) {
    const auto w = next_entry(k, "vertex");
    p.add_vertex(w[1], w[2], w[3]);
  }
  for (long long k = 1; k <= nf; ++k) {
    const auto w = next_entry(k, "facet");
    p.add_facet({p.vertex_index(p.integer(w[1]), false), p.vertex_index(p.integer(w[2]), false),
                 p.vertex_index(p.integer(w[3]), false)});
  }
  for (; i < lines.size(); ++i)
    if (!split_words(lines[i]).empty()) {
      p.set_line(static_cast<long long>(i) + 1);
      p.fail(fmt::format("text after the {} facets the count line announced", nf));
    }
}

}  // namespace

ShapeMesh read_shape_file(const std::string& path, ShapeUnits units) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool obj = ext == ".obj" || ext == ".OBJ";
  if (!obj && ext != ".tab" && ext != ".TAB")
    throw InputError(
        fmt::format("{}: unknown shape format '{}': expected .obj or .tab", path, ext));
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec)
    throw InputError(fmt::format("cannot open shape file '{}': {}", path, ec.message()));
  if (static_cast<long long>(bytes) > kMaxShapeFileBytes)
    throw InputError(fmt::format("{}: shape file is {} bytes, more than the {} MiB limit", path,
                                 bytes, kMaxShapeFileBytes >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot open shape file '{}'", path));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::vector<std::string_view> lines;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    lines.emplace_back(text.data() + start, end - start);
    start = end + 1;
  }
  ShapeParser p(path, units == ShapeUnits::kKilometre ? 1000.0 : 1.0);
  size_t first = 0;
  while (first < lines.size() &&
         (split_words(lines[first]).empty() || split_words(lines[first])[0][0] == '#'))
    ++first;
  if (first == lines.size())
    throw InputError(fmt::format("{}: empty shape file", path));
  const auto head = split_words(lines[first]);
  if (!obj && head.size() == 2 && head[0][0] != 'v' && head[0][0] != 'f') {
    parse_tab_blocks(p, lines, first, static_cast<long long>(bytes));
  } else {
    for (size_t i = first; i < lines.size(); ++i) {
      const auto w = split_words(lines[i]);
      if (w.empty() || w[0][0] == '#')
        continue;
      p.set_line(static_cast<long long>(i) + 1);
      parse_keyword_line(p, w, obj);
    }
  }
  return p.take();
}

}  // namespace eglider
