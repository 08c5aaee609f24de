// VTI export, read back by plain string parsing: extents, RIC origin, spacing, every value in VTK
// order, the provenance and synthetic notes, the symmetry note, and no partial file on failure.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fields/formats/vti_export.h"
#include "host/base/errors.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

using testing::TempDir;

// 3 x 2 x 4 nodes; node n holds {n + 0.125, -n, 1e-7 * n, 100 + n / 3}.
FieldData small_field(bool synthetic) {
  FieldData f;
  f.geometry.nodes[0] = 3;
  f.geometry.nodes[1] = 2;
  f.geometry.nodes[2] = 4;
  f.geometry.spacing_m = {1.4, 0.7, 2.5};
  f.geometry.grid_origin_m = {0.0, 0.0, 0.0};
  f.geometry.body_center_grid_m = {56.0, 0.0, 0.0};
  f.geometry.symmetry = FieldSymmetry::kQuarterYZ;
  for (int n = 0; n < 24; ++n) {
    f.nodes.insert(f.nodes.end(), {n + 0.125, -1.0 * n, 1e-7 * n, 100.0 + n / 3.0});
  }
  f.metadata.source = synthetic ? "synthetic:pic-like" : "openPMD";
  f.metadata.synthetic = synthetic;
  f.metadata.provenance = "made by test --seed 7 <&> \xC3\xA9";
  return f;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string attribute(const std::string& xml, const std::string& element, const std::string& name) {
  const std::size_t at = xml.find("<" + element + " ");
  REQUIRE(at != std::string::npos);
  const std::size_t value = xml.find(" " + name + "=\"", at);
  REQUIRE(value < xml.find('>', at));
  const std::size_t begin = value + name.size() + 3;
  return xml.substr(begin, xml.find('"', begin) - begin);
}

// The text between the opening tag that contains `opening` and the next closing `tag`.
std::string content(const std::string& xml, const std::string& opening, const std::string& tag) {
  const std::size_t at = xml.find(opening);
  REQUIRE(at != std::string::npos);
  const std::size_t begin = xml.find('>', at) + 1;
  return xml.substr(begin, xml.find("</" + tag + ">", begin) - begin);
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double v; in >> v;)
    out.push_back(v);
  return out;
}

std::string decoded_string_array(const std::string& xml, const std::string& name) {
  std::string out;
  for (double code : numbers(content(xml, "Name=\"" + name + "\"", "Array"))) {
    if (code == 0)
      break;
    out += static_cast<char>(code);
  }
  return out;
}

TEST_CASE("VTI export writes ImageData with RIC origin and every value in VTK order", "[export]") {
  TempDir dir("eglider-vti");
  const FieldData field = small_field(true);
  const std::string path = dir.file("field.vti");
  export_vti(field, path);
  CHECK_FALSE(fs::exists(path + ".partial"));
  const std::string xml = read_all(path);

  CHECK(xml.rfind("<?xml version=\"1.0\"?>", 0) == 0);
  CHECK_THAT(xml, Contains("<VTKFile type=\"ImageData\" version=\"1.0\" "
                           "byte_order=\"LittleEndian\" header_type=\"UInt64\">"));
  CHECK(attribute(xml, "ImageData", "WholeExtent") == "0 2 0 1 0 3");
  CHECK(attribute(xml, "Piece", "Extent") == "0 2 0 1 0 3");
  CHECK(numbers(attribute(xml, "ImageData", "Origin")) == std::vector<double>{-56.0, 0.0, 0.0});
  CHECK(numbers(attribute(xml, "ImageData", "Spacing")) == std::vector<double>{1.4, 0.7, 2.5});
  CHECK(attribute(xml, "ImageData", "Direction") == "1 0 0 0 1 0 0 0 1");

  const std::vector<double> e = numbers(
      content(xml, "<DataArray type=\"Float64\" Name=\"E\" NumberOfComponents=\"3\"", "DataArray"));
  const std::vector<double> phi =
      numbers(content(xml, "<DataArray type=\"Float64\" Name=\"phi\"", "DataArray"));
  REQUIRE(e.size() == 3 * 24);
  REQUIRE(phi.size() == 24);
  // Node (i, j, k) = (2, 1, 3) is n = 2 + 3 * (1 + 2 * 3) = 23; the values round-trip exactly.
  CHECK(e[3 * 23 + 0] == 23.125);
  CHECK(e[3 * 23 + 1] == -23.0);
  CHECK(e[3 * 23 + 2] == 1e-7 * 23);
  CHECK(phi[23] == 100.0 + 23 / 3.0);
  CHECK(e[3 * 1 + 0] == 1.125);
  CHECK(phi[4] == 100.0 + 4 / 3.0);

  const std::size_t comment = xml.find("<!--") + 4;
  const std::string note = xml.substr(comment, xml.find("-->", comment) - comment);
  CHECK_THAT(note, Contains("SYNTHETIC FIELD"));
  CHECK_THAT(note, Contains("synthetic:pic-like"));
  CHECK_THAT(note, Contains("mirrored about y = 0 and z = 0"));
  CHECK_THAT(note, Contains("made by test - -seed 7"));
  CHECK(note.find("--") == std::string::npos);

  CHECK(decoded_string_array(xml, "provenance") == "made by test --seed 7 <&> ??");
  CHECK(decoded_string_array(xml, "source") == "synthetic:pic-like");
  CHECK_THAT(decoded_string_array(xml, "warning"), Contains("SYNTHETIC FIELD"));
  CHECK_THAT(decoded_string_array(xml, "symmetry"), Contains("y >= 0, z >= 0"));
  CHECK(numbers(content(xml, "Name=\"synthetic\"", "Array")) == std::vector<double>{1.0});
}

TEST_CASE("VTI export of an imported field has no synthetic note and bad paths are input errors",
          "[export]") {
  TempDir dir("eglider-vti");
  FieldData field = small_field(false);
  field.geometry.symmetry = FieldSymmetry::kNone;
  const std::string path = dir.file("imported.vti");
  export_vti(field, path);
  const std::string xml = read_all(path);
  CHECK(xml.find("SYNTHETIC") == std::string::npos);
  CHECK(xml.find("Name=\"warning\"") == std::string::npos);
  CHECK(numbers(content(xml, "Name=\"synthetic\"", "Array")) == std::vector<double>{0.0});
  CHECK_THAT(xml, Contains("symmetry: none"));

  const std::string unwritable = dir.file("no/such/folder/field.vti");
  CHECK_THROWS_AS(export_vti(field, unwritable), InputError);
  CHECK_FALSE(fs::exists(dir.file("no")));
}

}  // namespace
}  // namespace eglider
