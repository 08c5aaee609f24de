#include "fields/formats/vti_export.h"

#include <iterator>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "host/base/atomic_file.h"

namespace eglider {
namespace {

// XML 1.0 forbids most control characters, and the provenance is free text (paths, tool
// output); plain ASCII also keeps VTK's char-code string arrays unambiguous.
std::string printable_ascii(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c < 0x20 || c > 0x7e)
      c = '?';
  }
  return out;
}

// A comment may not contain "--" nor end with '-'.
std::string comment_safe(std::string_view text) {
  std::string out = printable_ascii(text);
  for (std::size_t at = out.find("--"); at != std::string::npos; at = out.find("--", at)) {
    out.insert(at + 1, " ");
  }
  if (!out.empty() && out.back() == '-')
    out += ' ';
  return out;
}

std::string symmetry_note(FieldSymmetry symmetry) {
  switch (symmetry) {
    case FieldSymmetry::kNone:
      return "none: the file holds the whole field domain";
    case FieldSymmetry::kMirrorY:
      return "mirrored about y = 0: only the stored half y >= 0 is exported; the field at y < 0 is "
             "its mirror image with E_y negated";
    case FieldSymmetry::kMirrorZ:
      return "mirrored about z = 0: only the stored half z >= 0 is exported; the field at z < 0 is "
             "its mirror image with E_z negated";
    case FieldSymmetry::kQuarterYZ:
      return "mirrored about y = 0 and z = 0: only the stored quarter y >= 0, z >= 0 is exported; "
             "mirror images negate E_y across y = 0 and E_z across z = 0";
  }
  return "unknown";
}

// VTK's ASCII string arrays: each character as its code, the string ended by 0.
void write_string_array(fmt::memory_buffer& out, const char* name, std::string_view value) {
  fmt::format_to(std::back_inserter(out),
                 "      <Array type=\"String\" Name=\"{}\" NumberOfTuples=\"1\" format=\"ascii\">\n"
                 "       ",
                 name);
  for (char c : printable_ascii(value))
    fmt::format_to(std::back_inserter(out), " {}", int{c});
  fmt::format_to(std::back_inserter(out), " 0\n      </Array>\n");
}

}  // namespace

void export_vti(const FieldData& field, const std::string& path) {
  const GridGeometry& g = field.geometry;
  const long long count = field.node_count();
  if (static_cast<long long>(field.nodes.size()) != 4 * count) {
    throw std::invalid_argument(fmt::format("export_vti: {} node values for a {} x {} x {} grid",
                                            field.nodes.size(), g.nodes[0], g.nodes[1],
                                            g.nodes[2]));
  }
  const FieldMetadata& meta = field.metadata;
  const Vec3 origin = g.grid_origin_m - g.body_center_grid_m;
  const std::string extent =
      fmt::format("0 {} 0 {} 0 {}", g.nodes[0] - 1, g.nodes[1] - 1, g.nodes[2] - 1);
  const std::string synthetic_note = fmt::format(
      "SYNTHETIC FIELD: made up by eglider ({}), not measured or simulated data", meta.source);

  AtomicFile file(path);
  std::ostream& stream = file.stream();
  fmt::memory_buffer out;
  auto flush = [&] {
    stream.write(out.data(), static_cast<std::streamsize>(out.size()));
    out.clear();
  };
  auto put = std::back_inserter(out);

  fmt::format_to(put,
                 "<?xml version=\"1.0\"?>\n<!--\n  eglider field export: E (V/m) and phi (V) "
                 "on the grid nodes, coordinates in RIC metres (body centre at the origin)\n");
  if (meta.synthetic)
    fmt::format_to(put, "  {}\n", comment_safe(synthetic_note));
  fmt::format_to(put, "  source: {}\n  provenance: {}\n  symmetry: {}\n-->\n",
                 comment_safe(meta.source), comment_safe(meta.provenance),
                 comment_safe(symmetry_note(g.symmetry)));
  fmt::format_to(put,
                 "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
                 "header_type=\"UInt64\">\n"
                 "  <ImageData WholeExtent=\"{}\" Origin=\"{} {} {}\" Spacing=\"{} {} {}\" "
                 "Direction=\"1 0 0 0 1 0 0 0 1\">\n"
                 "    <FieldData>\n",
                 extent, origin.x, origin.y, origin.z, g.spacing_m.x, g.spacing_m.y, g.spacing_m.z);
  write_string_array(out, "source", meta.source);
  write_string_array(out, "provenance", meta.provenance);
  write_string_array(out, "symmetry", symmetry_note(g.symmetry));
  if (meta.synthetic)
    write_string_array(out, "warning", synthetic_note);
  fmt::format_to(put,
                 "      <Array type=\"Int32\" Name=\"synthetic\" NumberOfTuples=\"1\" "
                 "format=\"ascii\">\n        {}\n      </Array>\n"
                 "    </FieldData>\n"
                 "    <Piece Extent=\"{}\">\n"
                 "      <PointData Scalars=\"phi\" Vectors=\"E\">\n"
                 "        <DataArray type=\"Float64\" Name=\"E\" NumberOfComponents=\"3\" "
                 "format=\"ascii\">\n",
                 meta.synthetic ? 1 : 0, extent);
  // Node order is VTK's: x fastest, as stored. "{}" is the shortest exact round trip.
  for (long long n = 0; n < count; ++n) {
    const double* v = &field.nodes[static_cast<std::size_t>(4 * n)];
    fmt::format_to(put, "          {} {} {}\n", v[0], v[1], v[2]);
    if (out.size() > (1u << 20))
      flush();
  }
  fmt::format_to(put,
                 "        </DataArray>\n"
                 "        <DataArray type=\"Float64\" Name=\"phi\" format=\"ascii\">\n");
  for (long long n = 0; n < count; ++n) {
    fmt::format_to(put, "          {}\n", field.nodes[static_cast<std::size_t>(4 * n + 3)]);
    if (out.size() > (1u << 20))
      flush();
  }
  fmt::format_to(put,
                 "        </DataArray>\n"
                 "      </PointData>\n"
                 "      <CellData>\n"
                 "      </CellData>\n"
                 "    </Piece>\n"
                 "  </ImageData>\n"
                 "</VTKFile>\n");
  flush();
  file.commit();
}

}  // namespace eglider
