// openPMD import against files written here with the raw HDF5 C API (not eglider's HDF5 layer):
// WarpX-style C order, legacy F order and an odd axis permutation give the same field; unit and
// grid conversions, constant components, Yee staggering, iterations and every refusal.
#include <hdf5.h>
#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

using testing::TempDir;

// Closes an HDF5 identifier.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) { REQUIRE(id_ >= 0); }
  Id(Id&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id& operator=(Id&&) = delete;
  ~Id() {
    if (id_ >= 0)
      close_(id_);
  }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// openPMD-api writes fixed-length NUL-terminated strings, h5py variable-length ones for str and
// fixed-length NUL-padded ones (no terminator) for numpy bytes.
enum class Strings { kNulTerminated, kNulPadded, kVariableLength };

void put_strings(hid_t object, const char* name, const std::vector<std::string>& values,
                 Strings style, bool scalar) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  const hsize_t count = values.size();
  Id space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (style == Strings::kVariableLength) {
    H5Tset_size(type, H5T_VARIABLE);
    std::vector<const char*> pointers;
    for (const std::string& v : values)
      pointers.push_back(v.c_str());
    Id attribute(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    REQUIRE(H5Awrite(attribute, type, pointers.data()) >= 0);
  } else {
    const std::size_t terminator = style == Strings::kNulTerminated ? 1 : 0;
    std::size_t width = 1;
    for (const std::string& v : values)
      width = std::max(width, v.size() + terminator);
    H5Tset_size(type, width);
    H5Tset_strpad(type, style == Strings::kNulTerminated ? H5T_STR_NULLTERM : H5T_STR_NULLPAD);
    std::vector<char> packed(width * values.size(), '\0');
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i].copy(&packed[i * width], width);
    Id attribute(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    REQUIRE(H5Awrite(attribute, type, packed.data()) >= 0);
  }
}

void put_string(hid_t object, const char* name, const std::string& value, Strings style) {
  put_strings(object, name, {value}, style, true);
}

void put_doubles(hid_t object, const char* name, const std::vector<double>& values) {
  const hsize_t count = values.size();
  Id space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
  Id attribute(H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  REQUIRE(H5Awrite(attribute, H5T_NATIVE_DOUBLE, values.data()) >= 0);
}

void put_uint64s(hid_t object, const char* name, const std::vector<std::uint64_t>& values) {
  const hsize_t count = values.size();
  Id space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Id attribute(H5Acreate2(object, name, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  REQUIRE(H5Awrite(attribute, H5T_NATIVE_UINT64, values.data()) >= 0);
}

Id create_group(hid_t location, const std::string& name) {
  return Id(H5Gcreate2(location, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
}

// An affine field in r (m): every component varies along every axis, so any mix-up of axes,
// components or staggering shows; the importer doesn't need E = -grad phi.
double analytic(int component, double x, double y, double z) {
  static const double k[4][4] = {{0.7, 0.11, -0.23, 0.05},
                                 {-1.3, 0.02, 0.31, -0.17},
                                 {2.1, -0.09, 0.13, 0.29},
                                 {5.0, -0.4, 0.25, 0.6}};
  return k[component][0] + k[component][1] * x + k[component][2] * y + k[component][3] * z;
}

double iteration_factor(long long iteration) {
  return 1.0 + 1e-3 * static_cast<double>(iteration);
}

struct ComponentSpec {
  std::array<double, 3> position{0.0, 0.0, 0.0};    // along x, y, z, in cells
  std::optional<double> constant_si;                // a constant record component of this value
  std::optional<std::vector<std::uint64_t>> shape;  // stored `shape`, replacing the right one
  std::optional<std::array<int, 3>> nodes;          // along x, y, z, replacing the mesh's
};

struct FileSpec {
  std::string data_order = "C";
  std::array<int, 3> dimension_axes = {2, 1, 0};  // axis of each dataset dimension: WarpX z, y, x
  std::array<int, 3> nodes = {6, 5, 4};           // along x, y, z
  std::array<double, 3> spacing = {40.0, 50.0, 60.0};  // along x, y, z, in grid units
  std::array<double, 3> offset = {-80.0, 30.0, 10.0};  // along x, y, z, in grid units
  double grid_unit_si = 0.01;                          // PIConGPU-like: not SI
  double e_unit_si = 2.5e3;
  double phi_unit_si = 1e2;
  std::array<ComponentSpec, 4> components;  // E_x, E_y, E_z, phi
  Strings strings = Strings::kNulTerminated;
  bool float32 = false;
  std::string geometry = "cartesian";
  std::optional<std::vector<std::string>> axis_labels;  // stored as given
  std::vector<double> e_unit_dimension = {1, 1, -3, -1, 0, 0, 0};
  bool write_phi = true;
  bool write_e_y = true;
  bool huge_e_y = false;       // E/y claims 10^12 points, none allocated
  bool unwritten_e_y = false;  // E/y has the mesh's extent, but none of its chunks was written
  bool nan_in_e_x = false;
  bool two_d_e_x = false;
  std::string encoding = "groupBased";
  std::vector<long long> iterations = {100};
};

// Per-axis values in the order the file stores them: dataset dimensions, reversed for "F".
template <class T>
std::vector<T> stored_order(const FileSpec& s, const std::array<T, 3>& along_xyz) {
  std::vector<T> out;
  for (int axis : s.dimension_axes)
    out.push_back(along_xyz[axis]);
  if (s.data_order == "F")
    std::reverse(out.begin(), out.end());
  return out;
}

void put_mesh_attributes(hid_t record, const FileSpec& s, const std::vector<double>& dimension) {
  put_string(record, "geometry", s.geometry, s.strings);
  put_string(record, "dataOrder", s.data_order, s.strings);
  const std::array<std::string, 3> names = {"x", "y", "z"};
  put_strings(record, "axisLabels", s.axis_labels ? *s.axis_labels : stored_order(s, names),
              s.strings, false);
  put_doubles(record, "gridSpacing", stored_order(s, s.spacing));
  put_doubles(record, "gridGlobalOffset", stored_order(s, s.offset));
  put_doubles(record, "gridUnitSI", {s.grid_unit_si});
  put_doubles(record, "unitDimension", dimension);
  put_doubles(record, "timeOffset", {0.0});
}

// Writes component c (0..2: E_x..E_z, 3: phi) of the analytic field; returns the object so the
// scalar phi can take its mesh attributes.
Id put_component(hid_t location, const std::string& name, const FileSpec& s, int c,
                 long long iteration) {
  const ComponentSpec& spec = s.components[c];
  const double unit_si = c == 3 ? s.phi_unit_si : s.e_unit_si;
  const std::array<int, 3> n = spec.nodes ? *spec.nodes : s.nodes;
  std::vector<hsize_t> dims;
  for (int axis : s.dimension_axes)
    dims.push_back(static_cast<hsize_t>(n[axis]));

  std::optional<Id> object;
  if (spec.constant_si) {
    object.emplace(create_group(location, name));
    put_doubles(*object, "value", {*spec.constant_si / unit_si});
    std::array<std::uint64_t, 3> extents{};
    for (int a = 0; a < 3; ++a)
      extents[a] = static_cast<std::uint64_t>(n[a]);
    put_uint64s(*object, "shape", spec.shape ? *spec.shape : stored_order(s, extents));
  } else if ((s.huge_e_y || s.unwritten_e_y) && c == 1) {
    const hsize_t huge[3] = {10000, 10000, 10000};
    const hsize_t chunk[3] = {2, 2, 2};
    Id space(H5Screate_simple(3, s.huge_e_y ? huge : dims.data(), nullptr), H5Sclose);
    Id plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(plist, 3, chunk);
    H5Pset_alloc_time(plist, H5D_ALLOC_TIME_INCR);
    H5Pset_fill_time(plist, H5D_FILL_TIME_NEVER);
    object.emplace(
        H5Dcreate2(location, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT),
        H5Dclose);
  } else {
    std::vector<double> values;
    hsize_t index[3];
    for (index[0] = 0; index[0] < dims[0]; ++index[0])
      for (index[1] = 0; index[1] < dims[1]; ++index[1])
        for (index[2] = 0; index[2] < dims[2]; ++index[2]) {
          double r[3];
          for (int d = 0; d < 3; ++d) {
            const int a = s.dimension_axes[d];
            r[a] =
                (s.offset[a] + (static_cast<double>(index[d]) + spec.position[a]) * s.spacing[a]) *
                s.grid_unit_si;
          }
          values.push_back(analytic(c, r[0], r[1], r[2]) * iteration_factor(iteration) / unit_si);
        }
    if (s.nan_in_e_x && c == 0)
      values[1 * dims[1] * dims[2] + 2 * dims[2] + 3] = std::nan("");
    const int rank = s.two_d_e_x && c == 0 ? 2 : 3;
    if (rank == 2)
      dims[1] *= dims[2];
    Id space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
    object.emplace(H5Dcreate2(location, name.c_str(), s.float32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE,
                              space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose);
    REQUIRE(H5Dwrite(*object, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >=
            0);
  }
  put_doubles(*object, "unitSI", {unit_si});
  put_doubles(*object, "position", stored_order(s, spec.position));
  return std::move(*object);
}

void write_openpmd(const std::string& path, const FileSpec& s) {
  Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  const Strings v = s.strings;
  put_string(file, "openPMD", "1.1.0", v);
  put_string(file, "basePath", "/data/%T/", v);
  put_string(file, "meshesPath", "meshes/", v);
  put_string(file, "particlesPath", "particles/", v);
  put_string(file, "iterationEncoding", s.encoding, v);
  put_string(file, "iterationFormat", s.encoding == "fileBased" ? "openpmd_%06T.h5" : "/data/%T/",
             v);
  put_string(file, "software", "WarpX", v);
  put_string(file, "softwareVersion", "23.05", v);
  Id data = create_group(file, "data");
  for (long long iteration : s.iterations) {
    Id group = create_group(data, std::to_string(iteration));
    put_doubles(group, "time", {0.5 * static_cast<double>(iteration)});
    put_doubles(group, "dt", {0.5});
    put_doubles(group, "timeUnitSI", {1e-9});
    Id meshes = create_group(group, "meshes");
    Id e = create_group(meshes, "E");
    put_mesh_attributes(e, s, s.e_unit_dimension);
    for (int c = 0; c < 3; ++c) {
      if (c == 1 && !s.write_e_y)
        continue;
      put_component(e, std::string(1, "xyz"[c]), s, c, iteration);
    }
    if (s.write_phi) {
      Id phi = put_component(meshes, "phi", s, 3, iteration);
      put_mesh_attributes(phi, s, {2, 1, -3, -1, 0, 0, 0});
    }
  }
}

// Physical position (m) of node `index` along `axis` of a component at `position` cells.
double coordinate(const FileSpec& s, int axis, double index, double position = 0.0) {
  return (s.offset[axis] + (index + position) * s.spacing[axis]) * s.grid_unit_si;
}

void check_against_analytic(const FieldData& field, double factor = 1.0) {
  const GridGeometry& g = field.geometry;
  for (int k = 0; k < g.nodes[2]; ++k)
    for (int j = 0; j < g.nodes[1]; ++j)
      for (int i = 0; i < g.nodes[0]; ++i) {
        const double x = g.grid_origin_m.x + i * g.spacing_m.x;
        const double y = g.grid_origin_m.y + j * g.spacing_m.y;
        const double z = g.grid_origin_m.z + k * g.spacing_m.z;
        const double* n = &field.nodes[4 * (i + g.nodes[0] * (j + g.nodes[1] * k))];
        for (int c = 0; c < 4; ++c) {
          INFO("node (" << i << ", " << j << ", " << k << ") component " << c);
          // Rounding only: the values pass through unitSI and back, and interpolation weights.
          CHECK(n[c] == Approx(analytic(c, x, y, z) * factor).margin(1e-12));
        }
      }
}

void require_refusal(const std::string& path, const std::vector<std::string>& phrases,
                     const OpenPmdSelection& selection = {}) {
  try {
    (void)import_openpmd_field(path, selection);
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

TEST_CASE("openPMD: WarpX C order, legacy F order and any axis permutation import alike",
          "[import]") {
  TempDir dir("eglider-openpmd");
  FileSpec warpx;  // dataOrder C, axisLabels (z, y, x), fixed-length strings
  FileSpec legacy = warpx;
  legacy.data_order = "F";  // axisLabels (x, y, z), everything stored fastest first
  legacy.strings = Strings::kVariableLength;
  FileSpec permuted = warpx;
  permuted.dimension_axes = {1, 2, 0};  // dataset [ny, nz, nx], axisLabels (y, z, x)
  permuted.strings = Strings::kNulPadded;
  write_openpmd(dir.file("warpx.h5"), warpx);
  write_openpmd(dir.file("legacy.h5"), legacy);
  write_openpmd(dir.file("permuted.h5"), permuted);

  const FieldData a = import_openpmd_field(dir.file("warpx.h5"));
  const FieldData b = import_openpmd_field(dir.file("legacy.h5"));
  const FieldData c = import_openpmd_field(dir.file("permuted.h5"));

  const GridGeometry& g = a.geometry;
  CHECK(g.nodes[0] == 6);
  CHECK(g.nodes[1] == 5);
  CHECK(g.nodes[2] == 4);
  CHECK(g.spacing_m.x == Approx(0.4));
  CHECK(g.spacing_m.y == Approx(0.5));
  CHECK(g.spacing_m.z == Approx(0.6));
  CHECK(g.grid_origin_m.x == Approx(-0.8));
  CHECK(g.grid_origin_m.y == Approx(0.3));
  CHECK(g.grid_origin_m.z == Approx(0.1));
  CHECK(g.body_center_grid_m.x == 0.0);
  CHECK(g.body_center_grid_m.y == 0.0);
  CHECK(g.body_center_grid_m.z == 0.0);
  CHECK(g.symmetry == FieldSymmetry::kNone);
  check_against_analytic(a, iteration_factor(100));

  // Node (4, 1, 3): x = -0.8 + 4 * 0.4, y = 0.3 + 0.5, z = 0.1 + 3 * 0.6.
  const double* n = &a.nodes[4 * (4 + 6 * (1 + 5 * 3))];
  CHECK(n[0] == Approx((0.7 + 0.11 * 0.8 - 0.23 * 0.8 + 0.05 * 1.9) * 1.1));
  CHECK(n[3] == Approx((5.0 - 0.4 * 0.8 + 0.25 * 0.8 + 0.6 * 1.9) * 1.1));

  for (const FieldData* other : {&b, &c}) {
    CHECK(other->geometry.nodes[0] == g.nodes[0]);
    CHECK(other->geometry.nodes[1] == g.nodes[1]);
    CHECK(other->geometry.nodes[2] == g.nodes[2]);
    CHECK(other->geometry.spacing_m.x == g.spacing_m.x);
    CHECK(other->geometry.spacing_m.y == g.spacing_m.y);
    CHECK(other->geometry.spacing_m.z == g.spacing_m.z);
    CHECK(other->geometry.grid_origin_m.x == g.grid_origin_m.x);
    CHECK(other->geometry.grid_origin_m.y == g.grid_origin_m.y);
    CHECK(other->geometry.grid_origin_m.z == g.grid_origin_m.z);
    CHECK(other->nodes == a.nodes);
  }

  CHECK(a.metadata.source == "openPMD");
  CHECK_FALSE(a.metadata.synthetic);
  CHECK_THAT(a.metadata.provenance, Contains("imported from " + dir.file("warpx.h5")));
  CHECK_THAT(a.metadata.provenance, Contains("openPMD 1.1.0"));
  CHECK_THAT(a.metadata.provenance, Contains("WarpX 23.05"));
  CHECK_THAT(a.metadata.provenance, Contains("iteration 100"));
  CHECK_THAT(a.metadata.provenance, Contains("t = 5e-08 s"));
  CHECK(is_openpmd_file(dir.file("warpx.h5")));
}

TEST_CASE("openPMD: float32 datasets are converted", "[import]") {
  TempDir dir("eglider-openpmd");
  FileSpec s;
  s.float32 = true;
  s.e_unit_si = 1.0;
  s.phi_unit_si = 1.0;
  write_openpmd(dir.file("f32.h5"), s);
  const FieldData field = import_openpmd_field(dir.file("f32.h5"));
  const double* n = &field.nodes[4 * (1 + 6 * (2 + 5 * 3))];
  const double x = coordinate(s, 0, 1), y = coordinate(s, 1, 2), z = coordinate(s, 2, 3);
  for (int c = 0; c < 4; ++c)
    CHECK(n[c] == Approx(analytic(c, x, y, z) * 1.1).epsilon(1e-6));
}

TEST_CASE("openPMD: constant record components, with shape in dataOrder", "[import]") {
  TempDir dir("eglider-openpmd");
  for (const char* order : {"C", "F"}) {
    FileSpec s;
    s.data_order = order;
    s.components[2].constant_si = -3.5;
    const std::string path = dir.file(std::string("constant_") + order + ".h5");
    write_openpmd(path, s);
    const FieldData field = import_openpmd_field(path);
    REQUIRE(field.node_count() == 6 * 5 * 4);
    for (long long node = 0; node < field.node_count(); ++node) {
      REQUIRE(field.nodes[4 * node + 2] == Approx(-3.5));
    }
    const double* n = &field.nodes[4 * (5 + 6 * (4 + 5 * 2))];
    CHECK(n[0] ==
          Approx(analytic(0, coordinate(s, 0, 5), coordinate(s, 1, 4), coordinate(s, 2, 2)) * 1.1));
  }
}

TEST_CASE("openPMD: Yee-staggered components are interpolated onto phi's nodes", "[import]") {
  TempDir dir("eglider-openpmd");
  SECTION("Yee E, nodal phi: the first node along every axis goes") {
    // Positions are stored per dimension, so each layout stores them in another order.
    for (const auto& [order, axes] :
         {std::pair{"C", std::array<int, 3>{2, 1, 0}}, std::pair{"F", std::array<int, 3>{2, 1, 0}},
          std::pair{"F", std::array<int, 3>{1, 2, 0}}}) {
      FileSpec s;
      s.data_order = order;
      s.dimension_axes = axes;
      s.components[0].position = {0.5, 0.0, 0.0};
      s.components[1].position = {0.0, 0.5, 0.0};
      s.components[2].position = {0.0, 0.0, 0.5};
      const std::string path = dir.file("yee_" + std::string(order) + ".h5");
      write_openpmd(path, s);
      const FieldData field = import_openpmd_field(path);
      CHECK(field.geometry.nodes[0] == 5);
      CHECK(field.geometry.nodes[1] == 4);
      CHECK(field.geometry.nodes[2] == 3);
      // E_x samples x_0 + h/2 .. x_5 + h/2, which bracket phi's nodes x_1 .. x_5 only.
      CHECK(field.geometry.grid_origin_m.x == Approx(coordinate(s, 0, 1)));
      CHECK(field.geometry.grid_origin_m.y == Approx(coordinate(s, 1, 1)));
      CHECK(field.geometry.grid_origin_m.z == Approx(coordinate(s, 2, 1)));
      check_against_analytic(field, 1.1);
      CHECK_THAT(field.metadata.provenance,
                 Contains("interpolated linearly onto the nodes of 'phi'"));
    }
  }
  SECTION("nodal E, cell-centred phi: the last node along every axis goes") {
    FileSpec s;
    s.data_order = "F";
    s.components[3].position = {0.5, 0.5, 0.5};
    write_openpmd(dir.file("centred.h5"), s);
    const FieldData field = import_openpmd_field(dir.file("centred.h5"));
    CHECK(field.geometry.nodes[0] == 5);
    CHECK(field.geometry.nodes[1] == 4);
    CHECK(field.geometry.nodes[2] == 3);
    CHECK(field.geometry.grid_origin_m.x == Approx(coordinate(s, 0, 0, 0.5)));
    CHECK(field.geometry.grid_origin_m.y == Approx(coordinate(s, 1, 0, 0.5)));
    CHECK(field.geometry.grid_origin_m.z == Approx(coordinate(s, 2, 0, 0.5)));
    check_against_analytic(field, 1.1);
  }
  SECTION("phi staggered along x only: the grid shrinks along x only") {
    FileSpec s;
    s.data_order = "F";
    s.dimension_axes = {0, 2, 1};
    s.components[3].position = {0.5, 0.0, 0.0};
    write_openpmd(dir.file("x_only.h5"), s);
    const FieldData field = import_openpmd_field(dir.file("x_only.h5"));
    CHECK(field.geometry.nodes[0] == 5);
    CHECK(field.geometry.nodes[1] == 5);
    CHECK(field.geometry.nodes[2] == 4);
    CHECK(field.geometry.grid_origin_m.x == Approx(coordinate(s, 0, 0, 0.5)));
    CHECK(field.geometry.grid_origin_m.y == Approx(coordinate(s, 1, 0)));
    check_against_analytic(field, 1.1);
  }
}

TEST_CASE("openPMD: iteration choice, groupBased and fileBased", "[import]") {
  TempDir dir("eglider-openpmd");
  FileSpec s;
  s.iterations = {100, 200};
  write_openpmd(dir.file("series.h5"), s);

  const FieldData last = import_openpmd_field(dir.file("series.h5"));
  check_against_analytic(last, iteration_factor(200));
  CHECK_THAT(last.metadata.provenance, Contains("iteration 200, the last of 2 (100, 200)"));

  OpenPmdSelection first;
  first.iteration = 100;
  const FieldData chosen = import_openpmd_field(dir.file("series.h5"), first);
  check_against_analytic(chosen, iteration_factor(100));
  CHECK_THAT(chosen.metadata.provenance, Contains("iteration 100 (selected)"));

  OpenPmdSelection absent;
  absent.iteration = 150;
  require_refusal(dir.file("series.h5"), {"no iteration 150", "100, 200"}, absent);

  FileSpec file_based;
  file_based.encoding = "fileBased";
  file_based.iterations = {300};
  write_openpmd(dir.file("openpmd_000300.h5"), file_based);
  const FieldData one = import_openpmd_field(dir.file("openpmd_000300.h5"));
  check_against_analytic(one, iteration_factor(300));

  OpenPmdSelection renamed;
  renamed.phi_mesh = "Phi";
  require_refusal(dir.file("series.h5"), {"no mesh 'Phi'", "did you mean 'phi'?"}, renamed);
}

TEST_CASE("openPMD: malformed meshes are refused with the file and the object named", "[import]") {
  TempDir dir("eglider-openpmd");
  auto refused = [&](const std::string& name, const FileSpec& s,
                     const std::vector<std::string>& phrases) {
    write_openpmd(dir.file(name), s);
    require_refusal(dir.file(name), phrases);
  };
  FileSpec s;
  s.geometry = "thetaMode";
  refused("theta.h5", s, {"/data/100/meshes/E", "geometry 'thetaMode'", "only 'cartesian'"});

  s = FileSpec{};
  s.write_phi = false;
  refused("no_phi.h5", s, {"no mesh 'phi'", "'/data/100/meshes'", "scalar record in V"});

  s = FileSpec{};
  s.write_e_y = false;
  refused("no_ey.h5", s, {"no component 'y'", "components there: x, z"});

  s = FileSpec{};
  s.e_unit_dimension = {0, 1, -2, -1, 0, 0, 0};  // tesla: a B field passed as E
  refused("units.h5", s, {"wrong units", "0, 1, -2, -1, 0, 0, 0", "1, 1, -3, -1, 0, 0, 0"});

  s = FileSpec{};
  s.axis_labels = std::vector<std::string>{"x", "y", "r"};
  refused("labels.h5", s, {"axisLabels (x, y, r) are not a permutation of x, y, z"});

  s = FileSpec{};
  s.axis_labels = std::vector<std::string>{"z", "x"};
  refused("two_labels.h5", s, {"2-D mesh", "3-D cartesian"});

  s = FileSpec{};
  s.two_d_e_x = true;
  refused("two_d.h5", s, {"'/data/100/meshes/E/x' is a 2-D dataset"});

  s = FileSpec{};
  s.data_order = "K";
  refused("order.h5", s, {"unknown dataOrder 'K'", "valid: C, F"});

  s = FileSpec{};
  s.spacing[1] = 0.0;
  refused("spacing.h5", s, {"gridSpacing", "must be > 0"});

  s = FileSpec{};
  s.components[1].nodes = std::array<int, 3>{6, 4, 4};
  refused("dims.h5", s,
          {"'/data/100/meshes/E/y' has 6 x 4 x 4 nodes", "'/data/100/meshes/phi' has 6 x 5 x 4",
           "same grid"});

  s = FileSpec{};
  s.components[2].constant_si = 1.0;
  s.components[2].shape = std::vector<std::uint64_t>{4, 5, 7};
  refused("shape.h5", s, {"'/data/100/meshes/E/z' has 7 x 5 x 4 nodes", "same grid"});

  s = FileSpec{};
  s.nan_in_e_x = true;
  refused("nan.h5", s, {"'/data/100/meshes/E/x'", "non-finite value (nan)", "[1, 2, 3]"});

  s = FileSpec{};
  s.components[1].position = {0.0, 0.0, 1.5};
  refused("offset.h5", s, {"'/data/100/meshes/E/y' is offset by 1.5 cells", "along z"});

  // Finite attributes whose product overflows: the offset between components was NaN, which
  // passed the one-cell test and was converted to an integer (undefined behaviour).
  s = FileSpec{};
  s.grid_unit_si = 10.0;
  s.offset[0] = 1e308;
  refused("overflow.h5", s, {"'/data/100/meshes/E/x' has no finite offset from", "along x"});

  // Extents cost nothing to claim: a component whose chunks were never written.
  s = FileSpec{};
  s.unwritten_e_y = true;
  refused("unwritten.h5", s,
          {"dataset '/data/100/meshes/E/y' declares 120 values but the file holds at most 0"});
}

TEST_CASE("openPMD: a dataset claiming 10^12 points is refused before any allocation", "[import]") {
  TempDir dir("eglider-openpmd");
  FileSpec s;
  s.huge_e_y = true;
  write_openpmd(dir.file("huge.h5"), s);
  REQUIRE(fs::file_size(dir.file("huge.h5")) < 100000);
  require_refusal(dir.file("huge.h5"),
                  {"'/data/100/meshes/E/y'", "10000 x 10000 x 10000", "refusing to allocate"});
}

TEST_CASE("openPMD: files that are not openPMD, empty, truncated or missing", "[import]") {
  TempDir dir("eglider-openpmd");
  const std::string text = dir.file("field.csv");
  std::ofstream(text) << "x,y,z,Ex,Ey,Ez,phi\n";
  require_refusal(text, {"not an HDF5 file"});
  CHECK_FALSE(is_openpmd_file(text));

  const std::string empty = dir.file("empty.h5");
  { std::ofstream touch(empty); }
  require_refusal(empty, {"not an HDF5 file"});

  const std::string plain = dir.file("plain.h5");
  {
    Id file(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    create_group(file, "data");
  }
  require_refusal(plain, {"not an openPMD file", "root attribute 'openPMD'"});
  CHECK_FALSE(is_openpmd_file(plain));

  const std::string truncated = dir.file("truncated.h5");
  FileSpec big;
  big.nodes = {24, 20, 16};
  write_openpmd(truncated, big);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  require_refusal(truncated, {"truncated or damaged"});

  require_refusal(dir.file("absent.h5"), {"cannot open"});
  CHECK_FALSE(is_openpmd_file(dir.file("absent.h5")));
}

}  // namespace
}  // namespace eglider
