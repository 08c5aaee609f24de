// eglider's native field file: round trip, and every malformed file refused with one line naming
// the file. Malformed files are written with the raw HDF5 C API, independent of the writer.
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "fields/formats/native_field_file.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("eglider_native_" + name)).string();
}

FieldData sample_field() {
  FieldData field;
  field.geometry.nodes[0] = 5;
  field.geometry.nodes[1] = 4;
  field.geometry.nodes[2] = 3;
  field.geometry.spacing_m = {1.4, 1.4, 1.4};
  field.geometry.grid_origin_m = {0.0, 0.0, 0.0};
  field.geometry.body_center_grid_m = {2.8, 0.0, 0.0};
  field.geometry.symmetry = FieldSymmetry::kQuarterYZ;
  field.nodes.resize(4 * 5 * 4 * 3);
  for (size_t n = 0; n < field.nodes.size(); ++n)
    field.nodes[n] = std::sin(0.3 * n) * 10.0;
  field.metadata.source = "synthetic:test";
  field.metadata.synthetic = true;
  field.metadata.model_parameters = {{"amplitude_V", 10.0}};
  field.metadata.plasma_parameters = {{"debye_length_m", 12.17}};
  field.metadata.provenance = "unit test";
  return field;
}

TEST_CASE("Native field files round-trip every value and attribute", "[fields][native]") {
  const FieldData field = sample_field();
  const std::string path = temp_path("roundtrip.h5");
  write_native_field(field, path);
  REQUIRE(is_native_field_file(path));
  const FieldData back = read_native_field(path);
  CHECK(back.nodes == field.nodes);  // FP64 stored: bit-exact
  for (int a = 0; a < 3; ++a)
    CHECK(back.geometry.nodes[a] == field.geometry.nodes[a]);
  CHECK(back.geometry.spacing_m.x == Approx(1.4).epsilon(1e-15));
  CHECK(back.geometry.body_center_grid_m.x == 2.8);
  CHECK(back.geometry.symmetry == FieldSymmetry::kQuarterYZ);
  CHECK(back.metadata.synthetic);
  CHECK(back.metadata.source == "synthetic:test");
  CHECK(back.metadata.model_parameters["amplitude_V"] == 10.0);
  CHECK(back.metadata.plasma_parameters["debye_length_m"] == 12.17);
  std::remove(path.c_str());
}

// Writes a minimal native-looking file by hand; `mutate` breaks one thing.
struct RawFile {
  hid_t file;
  explicit RawFile(const std::string& path)
      : file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)) {}
  ~RawFile() { H5Fclose(file); }
  void string_attribute(const char* name, const char* value) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::string(value).size() + 1);
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, type, value);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
  }
  void double_attribute(const char* name, std::vector<double> values) {
    hsize_t n = values.size();
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t attr = H5Acreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, values.data());
    H5Aclose(attr);
    H5Sclose(space);
  }
  void dataset(const char* name, std::vector<hsize_t> dims, const std::vector<double>& values,
               const char* units) {
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (values.empty()) {  // huge claimed extent, nothing stored
      std::vector<hsize_t> chunk(dims.size(), 1);
      H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
      H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_INCR);
    }
    hid_t d = H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    if (!values.empty())
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::string(units).size() + 1);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(d, "units", type, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, units);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(type);
    H5Pclose(dcpl);
    H5Dclose(d);
    H5Sclose(space);
  }
};

enum class Defect {
  kNone,
  kWrongUnits,
  kNonUniformSpacing,
  kMissingPhi,
  kNaN,
  kHugeAxis,
  kShape,
  kNaNBodyCenter,
  kUnwrittenAxis,
  kUnwrittenComponent
};

std::string write_raw(const std::string& name, Defect defect) {
  const std::string path = temp_path(name);
  RawFile f(path);
  f.string_attribute("format", "eglider-field");
  f.double_attribute("format_version", {1.0});
  f.double_attribute("synthetic", {0.0});
  f.string_attribute("source", "hand-written");
  f.string_attribute("provenance", "test");
  f.string_attribute("model_parameters", "{}");
  f.string_attribute("plasma_parameters", "{}");
  f.string_attribute("symmetry", "none");
  if (defect == Defect::kNaNBodyCenter)
    f.double_attribute("body_center_grid_m", {std::nan(""), 0.0, 0.0});
  else
    f.double_attribute("body_center_grid_m", {1.0, 1.0, 1.0});
  std::vector<double> x = {0.0, 1.0, 2.0};
  if (defect == Defect::kNonUniformSpacing)
    x = {0.0, 1.0, 2.5};
  if (defect == Defect::kHugeAxis) {
    f.dataset("x_m", {1000000000000ull}, {}, "m");
  } else {
    f.dataset("x_m", {3}, x, "m");
  }
  f.dataset(
      "y_m", {2},
      defect == Defect::kUnwrittenAxis ? std::vector<double>{} : std::vector<double>{0.0, 1.0},
      "m");
  f.dataset("z_m", {2}, {0.0, 1.0}, "m");
  std::vector<double> values(12, 0.5);
  if (defect == Defect::kNaN)
    values[7] = std::nan("");
  const char* names[4] = {"E_x", "E_y", "E_z", "phi"};
  for (int c = 0; c < 4; ++c) {
    if (c == 3 && defect == Defect::kMissingPhi)
      continue;
    const char* units = c < 3 ? "V m-1" : "V";
    if (c == 1 && defect == Defect::kWrongUnits)
      units = "V/cm";
    if (c == 2 && defect == Defect::kShape) {
      f.dataset(names[c], {2, 3, 2}, values, units);
    } else if (c == 1 && defect == Defect::kUnwrittenComponent) {
      f.dataset(names[c], {2, 2, 3}, {}, units);
    } else {
      f.dataset(names[c], {2, 2, 3}, values, units);
    }
  }
  return path;
}

TEST_CASE("A hand-written native file reads back", "[fields][native]") {
  const std::string path = write_raw("good.h5", Defect::kNone);
  const FieldData field = read_native_field(path);
  CHECK(field.geometry.nodes[0] == 3);
  CHECK(field.nodes[3] == 0.5);
  std::remove(path.c_str());
}

TEST_CASE("Malformed native files are refused with the file and the reason", "[fields][native]") {
  const std::pair<Defect, const char*> cases[] = {
      {Defect::kWrongUnits, "units 'V/cm' (expected 'V m-1')"},
      {Defect::kNonUniformSpacing, "non-uniform spacing in 'x_m'"},
      {Defect::kMissingPhi, "dataset 'phi' missing"},
      {Defect::kNaN, "non-finite E_x at node (1, 0, 1)"},
      {Defect::kHugeAxis, "refusing to allocate"},
      {Defect::kShape, "dataset 'E_z' is not [nz, ny, nx]"},
      // A NaN placement used to load as a field that lies nowhere (a silent zero field).
      {Defect::kNaNBodyCenter, "body_center_grid_m must be three finite numbers in m"},
      // Extents cost nothing to claim: a dataset never written would read as fill values, and
      // at 2^28 nodes allocate gigabytes for a file of a few KB.
      {Defect::kUnwrittenAxis, "dataset 'y_m' declares 2 values but the file holds at most 0"},
      {Defect::kUnwrittenComponent,
       "dataset 'E_y' declares 12 values but the file holds at most 0"},
  };
  int index = 0;
  for (const auto& [defect, phrase] : cases) {
    const std::string path = write_raw("bad" + std::to_string(index++) + ".h5", defect);
    INFO(phrase);
    CHECK_THROWS_WITH(read_native_field(path), Catch::Contains(path) && Catch::Contains(phrase));
    std::remove(path.c_str());
  }
}

TEST_CASE("Truncated and non-HDF5 files are refused", "[fields][native]") {
  const std::string good = temp_path("to_truncate.h5");
  write_native_field(sample_field(), good);
  const auto size = std::filesystem::file_size(good);
  std::filesystem::resize_file(good, size / 2);
  CHECK_THROWS_AS(read_native_field(good), InputError);
  std::remove(good.c_str());

  const std::string text = temp_path("not_hdf5.h5");
  {
    std::FILE* f = std::fopen(text.c_str(), "w");
    std::fputs("E,phi\n1,2\n", f);
    std::fclose(f);
  }
  CHECK_THROWS_WITH(read_native_field(text), Catch::Contains("is not an HDF5 file"));
  std::remove(text.c_str());
  CHECK_THROWS_WITH(read_native_field(temp_path("absent.h5")), Catch::Contains("cannot open"));
}

}  // namespace
}  // namespace eglider
