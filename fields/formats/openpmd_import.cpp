#include "fields/formats/openpmd_import.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "fields/formats/stored_values.h"
#include "host/base/did_you_mean.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

// Messages raised in this file name the HDF5 object; import_openpmd_field prefixes the file.
[[noreturn]] void fail(const std::string& message) {
  throw InputError(message);
}

// Node positions closer than this many cells coincide (rounding in gridGlobalOffset * gridUnitSI).
constexpr double kPlacementTolerance = 1e-9;
constexpr const char* kAxisNames[3] = {"x", "y", "z"};
constexpr std::array<double, 7> kElectricFieldDimension = {1, 1, -3, -1, 0, 0, 0};  // V/m
constexpr std::array<double, 7> kPotentialDimension = {2, 1, -3, -1, 0, 0, 0};      // V

template <class T>
std::string join(const std::vector<T>& items, std::size_t max_items = 12) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) {
    out += fmt::format("{}{}", i > 0 ? ", " : "", items[i]);
  }
  if (items.size() > max_items)
    out += fmt::format(", ... ({} in all)", items.size());
  return out;
}

template <class T, std::size_t N>
std::string join(const std::array<T, N>& items) {
  return join(std::vector<T>(items.begin(), items.end()));
}

// HDF5 paths without a trailing slash: H5Lexists does not accept "group/".
std::string strip_trailing_slashes(std::string path) {
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path;
}

std::optional<std::string> optional_string(hid_t object, const char* name) {
  if (!h5::has_attribute(object, name))
    return std::nullopt;
  try {
    return h5::read_string_attribute(object, name);
  } catch (const InputError&) {
    return std::nullopt;  // provenance extras never block an import
  }
}

std::optional<double> optional_number(hid_t object, const char* name) {
  if (!h5::has_attribute(object, name))
    return std::nullopt;
  try {
    return h5::read_double_attribute(object, name);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// A per-axis attribute in dataset-dimension order (slowest first): dataOrder "F" stores it
// fastest first.
std::vector<double> per_dimension(hid_t object, const std::string& path, const char* name,
                                  bool fortran_order) {
  std::vector<double> values = h5::read_double_vector_attribute(object, name);
  if (values.size() != 3) {
    fail(fmt::format("'{}': attribute '{}' has {} values ({}); a 3-D mesh needs one per axis", path,
                     name, values.size(), join(values)));
  }
  for (double v : values) {
    if (!std::isfinite(v)) {
      fail(fmt::format("'{}': attribute '{}' ({}) must be finite", path, name, join(values)));
    }
  }
  if (fortran_order)
    std::reverse(values.begin(), values.end());
  return values;
}

// The attributes of a mesh record, mapped onto the physical axes x, y, z.
struct MeshLayout {
  std::string name;
  std::string path;
  bool fortran_order = false;
  std::array<int, 3> axis_of_dimension{};  // physical axis (0 = x) of each dataset dimension
  std::array<double, 3> spacing_m{};
  std::array<double, 3> offset_m{};  // gridGlobalOffset * gridUnitSI
};

MeshLayout read_layout(hid_t record, const std::string& name, const std::string& path,
                       const std::array<double, 7>& dimension, const char* quantity) {
  MeshLayout m;
  m.name = name;
  m.path = path;
  const std::string geometry = h5::read_string_attribute(record, "geometry");
  if (geometry != "cartesian") {
    fail(fmt::format(
        "mesh '{}' ('{}') has geometry '{}'; only 'cartesian' 3-D meshes are supported "
        "(resample thetaMode, cylindrical or spherical output onto a cartesian grid first)",
        name, path, geometry));
  }
  const std::string order = h5::read_string_attribute(record, "dataOrder");
  if (order != "C" && order != "F") {
    fail(fmt::format("'{}': unknown dataOrder '{}' (valid: C, F)", path, order));
  }
  m.fortran_order = order == "F";

  std::vector<std::string> labels = h5::read_string_list_attribute(record, "axisLabels");
  if (labels.size() != 3) {
    fail(
        fmt::format("'{}' is a {}-D mesh (axisLabels {}); eglider needs a 3-D cartesian mesh "
                    "with axes x, y, z",
                    path, labels.size(), join(labels)));
  }
  const std::vector<std::string> stored_labels = labels;
  if (m.fortran_order)
    std::reverse(labels.begin(), labels.end());
  std::array<bool, 3> seen{};
  for (int d = 0; d < 3; ++d) {
    const auto axis = std::find(std::begin(kAxisNames), std::end(kAxisNames), labels[d]);
    const int a = static_cast<int>(axis - std::begin(kAxisNames));
    if (axis == std::end(kAxisNames) || seen[a]) {
      fail(fmt::format("'{}': axisLabels ({}) are not a permutation of x, y, z", path,
                       join(stored_labels)));
    }
    seen[a] = true;
    m.axis_of_dimension[d] = a;
  }

  const std::vector<double> spacing = per_dimension(record, path, "gridSpacing", m.fortran_order);
  if (std::any_of(spacing.begin(), spacing.end(), [](double h) { return h <= 0.0; })) {
    fail(fmt::format("'{}': gridSpacing ({}) must be > 0 along every axis", path,
                     join(h5::read_double_vector_attribute(record, "gridSpacing"))));
  }
  const std::vector<double> offset =
      per_dimension(record, path, "gridGlobalOffset", m.fortran_order);
  const double unit = h5::read_double_attribute(record, "gridUnitSI");
  if (!(std::isfinite(unit) && unit > 0.0)) {
    fail(fmt::format("'{}': gridUnitSI ({}) must be finite and > 0", path, unit));
  }
  for (int d = 0; d < 3; ++d) {
    m.spacing_m[m.axis_of_dimension[d]] = spacing[d] * unit;
    m.offset_m[m.axis_of_dimension[d]] = offset[d] * unit;
  }

  const std::vector<double> units = h5::read_double_vector_attribute(record, "unitDimension");
  bool same = units.size() == dimension.size();
  for (std::size_t i = 0; same && i < units.size(); ++i) {
    same = std::fabs(units[i] - dimension[i]) < 1e-12;
  }
  if (!same) {
    fail(fmt::format("mesh '{}' ('{}') has wrong units: unitDimension ({}) but {} needs ({})", name,
                     path, join(units), quantity, join(dimension)));
  }
  return m;
}

// One record component (E/x, ..., or the scalar phi), sized and placed but not yet read.
struct Component {
  std::string path;
  const MeshLayout* layout = nullptr;
  std::optional<double> constant;  // stored value of a constant record component
  h5::Handle dataset;
  std::array<long long, 3> extents{};  // dataset dimensions, slowest first
  std::array<long long, 3> nodes{};    // along x, y, z
  double unit_si = 1.0;
  std::array<double, 3> origin_m{};  // physical coordinates of index (0, 0, 0) along x, y, z
};

// Dimensions past the node limit are all equally refused; clamping keeps them in long long.
long long clamp_extent(double extent) {
  return static_cast<long long>(std::min(extent, static_cast<double>(kMaxFieldNodes) + 1.0));
}

Component open_component(hid_t location, const std::string& name, const std::string& path,
                         const MeshLayout& layout) {
  Component c;
  c.path = path;
  c.layout = &layout;
  h5::Handle group;
  std::vector<double> extents;
  if (h5::is_group(location, name)) {
    group = h5::open_group(location, name);
    if (!h5::has_attribute(group, "value")) {
      fail(
          fmt::format("'{}' is a group without attribute 'value': expected a dataset or a "
                      "constant record component (a group with attributes 'value' and 'shape')",
                      path));
    }
    c.constant = h5::read_double_attribute(group, "value");
    if (!std::isfinite(*c.constant)) {
      fail(fmt::format("'{}': constant value {} must be finite", path, *c.constant));
    }
    extents = h5::read_double_vector_attribute(group, "shape");
    if (extents.size() != 3) {
      fail(
          fmt::format("'{}': constant component of shape ({}) is not 3-D; eglider needs 3-D "
                      "cartesian meshes",
                      path, join(extents)));
    }
    for (double e : extents) {
      if (!(e >= 0.0 && e == std::floor(e))) {
        fail(fmt::format("'{}': shape ({}) must hold non-negative integers", path, join(extents)));
      }
    }
    if (layout.fortran_order)
      std::reverse(extents.begin(), extents.end());
  } else {
    c.dataset = h5::open_dataset(location, name);
    const std::vector<hsize_t> dims = h5::dataset_dims(c.dataset);
    if (dims.size() != 3) {
      fail(fmt::format("'{}' is a {}-D dataset; eglider needs 3-D cartesian meshes", path,
                       dims.size()));
    }
    extents.assign(dims.begin(), dims.end());
  }
  const hid_t attributes = c.constant ? group.get() : c.dataset.get();

  c.unit_si = h5::read_double_attribute(attributes, "unitSI");
  if (!(std::isfinite(c.unit_si) && c.unit_si > 0.0)) {
    fail(fmt::format("'{}': unitSI ({}) must be finite and > 0", path, c.unit_si));
  }
  const std::vector<double> position =
      per_dimension(attributes, path, "position", layout.fortran_order);
  for (int d = 0; d < 3; ++d) {
    const int a = layout.axis_of_dimension[d];
    c.extents[d] = clamp_extent(extents[d]);
    c.nodes[a] = c.extents[d];
    c.origin_m[a] = layout.offset_m[a] + position[d] * layout.spacing_m[a];
  }
  // Before anything is read: a damaged or hostile file must not make us allocate its claim.
  check_claimed_node_count(c.nodes[0], c.nodes[1], c.nodes[2], "'" + path + "'");
  if (!c.constant)
    require_stored_values(c.dataset, path);
  return c;
}

// Stored values times unitSI, in dataset order.
std::vector<double> read_si_values(const Component& c) {
  std::vector<double> values = h5::read_double_dataset(c.dataset);
  const long long n1 = c.extents[1], n2 = c.extents[2];
  for (std::size_t n = 0; n < values.size(); ++n) {
    if (!std::isfinite(values[n])) {
      const long long index = static_cast<long long>(n);
      const MeshLayout& m = *c.layout;
      fail(fmt::format("'{}' holds a non-finite value ({}) at index [{}, {}, {}] (axes {}, {}, {})",
                       c.path, values[n], index / (n1 * n2), (index / n2) % n1, index % n2,
                       kAxisNames[m.axis_of_dimension[0]], kAxisNames[m.axis_of_dimension[1]],
                       kAxisNames[m.axis_of_dimension[2]]));
    }
    values[n] *= c.unit_si;
  }
  return values;
}

// Where target node t of an axis reads its source: linear between indices t + base and
// t + base + 1 with weight `fraction` on the second.
struct AxisSampling {
  long long base = 0;
  double fraction = 0.0;
};

void fill_component(const Component& c, const std::array<AxisSampling, 3>& sampling,
                    const std::array<long long, 3>& target_nodes, int slot,
                    std::vector<double>& nodes) {
  const long long count = target_nodes[0] * target_nodes[1] * target_nodes[2];
  if (c.constant) {
    for (long long n = 0; n < count; ++n)
      nodes[4 * n + slot] = *c.constant * c.unit_si;
    return;
  }
  const std::vector<double> values = read_si_values(c);
  const long long dimension_stride[3] = {c.extents[1] * c.extents[2], c.extents[2], 1};
  std::array<long long, 3> stride{};
  for (int d = 0; d < 3; ++d)
    stride[c.layout->axis_of_dimension[d]] = dimension_stride[d];
  long long n = 0;
  for (long long k = 0; k < target_nodes[2]; ++k)
    for (long long j = 0; j < target_nodes[1]; ++j)
      for (long long i = 0; i < target_nodes[0]; ++i, ++n) {
        const long long index[3] = {i, j, k};
        double sum = 0.0;
        for (int corner = 0; corner < 8; ++corner) {
          double weight = 1.0;
          long long offset = 0;
          for (int a = 0; a < 3; ++a) {
            const int step = (corner >> a) & 1;
            weight *= step ? sampling[a].fraction : 1.0 - sampling[a].fraction;
            offset += (index[a] + sampling[a].base + step) * stride[a];
          }
          // Unstaggered axes have weight 0 on their second index, which may lie outside.
          if (weight != 0.0)
            sum += weight * values[offset];
        }
        nodes[4 * n + slot] = sum;
      }
}

h5::Handle open_file(const std::string& path) {
  h5::silence_library_errors();
  if (!std::ifstream(path).good())
    fail("cannot open (no such file, or not readable)");
  if (!h5::is_hdf5_file(path)) {
    fail(
        "not an HDF5 file, so not an openPMD file (eglider reads openPMD output written to "
        "HDF5 .h5 files)");
  }
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    fail("cannot open the HDF5 file: truncated or damaged");
  return file;
}

struct Iteration {
  long long number = 0;
  std::string path;  // group of the iteration
  std::string note;  // how it was chosen, for the provenance
};

Iteration choose_iteration(hid_t file, const std::optional<long long>& wanted) {
  const std::string encoding = h5::read_string_attribute(file, "iterationEncoding");
  if (encoding != "groupBased" && encoding != "fileBased") {
    fail(
        fmt::format("root attribute iterationEncoding '{}' is not supported (valid: "
                    "groupBased, fileBased)",
                    encoding));
  }
  const std::string base = h5::read_string_attribute(file, "basePath");
  const std::size_t marker = base.find("%T");
  if (marker == std::string::npos || base.find("%T", marker + 1) != std::string::npos) {
    fail(fmt::format("root attribute basePath '{}' must contain %T once (openPMD 1.x: '/data/%T/')",
                     base));
  }
  const std::string prefix = strip_trailing_slashes(base.substr(0, marker));
  const std::string suffix = base.substr(marker + 2);
  if (!h5::is_group(file, prefix)) {
    fail(fmt::format("no group '{}' (from basePath '{}'): the file holds no iteration", prefix,
                     base));
  }
  std::vector<std::pair<long long, std::string>> found;
  for (const std::string& name : h5::child_names(h5::open_group(file, prefix))) {
    long long number = -1;
    const char* end = name.data() + name.size();
    const auto parsed = std::from_chars(name.data(), end, number);
    if (!name.empty() && parsed.ec == std::errc() && parsed.ptr == end && number >= 0) {
      found.emplace_back(number, name);
    }
  }
  if (found.empty()) {
    fail(fmt::format("no iteration group under '{}' (basePath '{}')", prefix, base));
  }
  std::sort(found.begin(), found.end());
  std::vector<long long> numbers;
  for (const auto& f : found)
    numbers.push_back(f.first);

  Iteration it;
  auto chosen = found.end() - 1;
  if (wanted) {
    chosen =
        std::find_if(found.begin(), found.end(), [&](const auto& f) { return f.first == *wanted; });
    if (chosen == found.end()) {
      fail(fmt::format("no iteration {} (iterations in the file: {})", *wanted, join(numbers)));
    }
    it.note = fmt::format("iteration {} (selected)", chosen->first);
  } else if (found.size() > 1) {
    it.note = fmt::format("iteration {}, the last of {} ({}); select another explicitly",
                          chosen->first, found.size(), join(numbers));
  } else {
    it.note = fmt::format("iteration {}", chosen->first);
  }
  it.number = chosen->first;
  it.path = strip_trailing_slashes(prefix + "/" + chosen->second + suffix);
  return it;
}

[[noreturn]] void fail_missing_mesh(hid_t meshes, const std::string& meshes_path,
                                    const std::string& name, const char* what) {
  const std::vector<std::string> names = h5::child_names(meshes);
  const std::vector<std::string_view> views(names.begin(), names.end());
  const std::string hint =
      names.empty() ? "the group is empty" : suggest_name(name, views, "meshes there");
  fail(fmt::format("no mesh '{}' ({}) in '{}'; {}", name, what, meshes_path, hint));
}

FieldData import_field(const std::string& path, const OpenPmdSelection& selection) {
  const h5::Handle file = open_file(path);
  if (!h5::has_attribute(file, "openPMD")) {
    fail("not an openPMD file (an HDF5 file without the root attribute 'openPMD')");
  }
  const std::string version = h5::read_string_attribute(file, "openPMD");
  if (version.rfind("1.", 0) != 0) {
    fail(fmt::format("openPMD version '{}' is not supported (eglider reads openPMD 1.x)", version));
  }
  const Iteration iteration = choose_iteration(file, selection.iteration);
  const std::string meshes_path =
      strip_trailing_slashes(iteration.path + "/" + h5::read_string_attribute(file, "meshesPath"));
  if (!h5::is_group(file, meshes_path)) {
    fail(fmt::format("no meshes group '{}' (basePath + meshesPath) in iteration {}", meshes_path,
                     iteration.number));
  }
  const h5::Handle meshes = h5::open_group(file, meshes_path);

  const std::string& e_name = selection.e_mesh;
  const std::string e_path = meshes_path + "/" + e_name;
  if (!h5::link_exists(meshes, e_name)) {
    fail_missing_mesh(meshes, meshes_path, e_name,
                      "the electric field: a vector record with components x, y, z in V/m");
  }
  if (!h5::is_group(meshes, e_name)) {
    fail(
        fmt::format("mesh '{}' ('{}') is a dataset; the electric field must be a vector record "
                    "(a group with components x, y, z)",
                    e_name, e_path));
  }
  const h5::Handle e_record = h5::open_group(meshes, e_name);
  const MeshLayout e_layout =
      read_layout(e_record, e_name, e_path, kElectricFieldDimension, "an electric field (V/m)");

  const std::string& phi_name = selection.phi_mesh;
  const std::string phi_path = meshes_path + "/" + phi_name;
  if (!h5::link_exists(meshes, phi_name)) {
    fail_missing_mesh(meshes, meshes_path, phi_name,
                      "the electrostatic potential: a scalar record in V");
  }
  if (h5::is_group(meshes, phi_name) &&
      !h5::has_attribute(h5::open_group(meshes, phi_name), "value")) {
    fail(
        fmt::format("mesh '{}' ('{}') is a group; the potential must be a scalar record (a "
                    "dataset, or a constant record with attributes 'value' and 'shape')",
                    phi_name, phi_path));
  }
  const h5::Handle phi_record(H5Oopen(meshes, phi_name.c_str(), H5P_DEFAULT), H5Oclose);
  if (!phi_record.valid())
    fail(fmt::format("cannot open '{}'", phi_path));
  const MeshLayout phi_layout =
      read_layout(phi_record, phi_name, phi_path, kPotentialDimension, "a potential (V)");

  std::vector<Component> components;
  for (const char* axis : kAxisNames) {
    if (!h5::link_exists(e_record, axis)) {
      std::vector<std::string> names = h5::child_names(e_record);
      fail(
          fmt::format("mesh '{}' ('{}') has no component '{}' (components there: {}); the "
                      "electric field needs x, y, z",
                      e_name, e_path, axis, names.empty() ? "none" : join(names)));
    }
    components.push_back(open_component(e_record, axis, e_path + "/" + axis, e_layout));
  }
  components.push_back(open_component(meshes, phi_name, phi_path, phi_layout));
  const Component& phi = components[3];

  auto extents = [](const std::array<long long, 3>& n) {
    return fmt::format("{} x {} x {}", n[0], n[1], n[2]);
  };
  for (const Component& c : components) {
    if (c.nodes != phi.nodes) {
      fail(
          fmt::format("'{}' has {} nodes (x, y, z) but '{}' has {}; all components of E and phi "
                      "must cover the same grid",
                      c.path, extents(c.nodes), phi.path, extents(phi.nodes)));
    }
  }
  const std::array<double, 3>& h = phi_layout.spacing_m;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(e_layout.spacing_m[a] - h[a]) > kPlacementTolerance * h[a]) {
      fail(
          fmt::format("mesh '{}' has grid spacing {} m along {} but mesh '{}' has {} m; both must "
                      "be on the same grid",
                      e_name, e_layout.spacing_m[a], kAxisNames[a], phi_name, h[a]));
    }
  }

  // Staggered components are interpolated onto phi's nodes; nodes that would need data beyond a
  // component's last sample are dropped.
  std::array<std::array<double, 3>, 4> shift{};  // source index of target index t is t + shift
  std::array<long long, 3> first{0, 0, 0};
  std::array<long long, 3> last{phi.nodes[0] - 1, phi.nodes[1] - 1, phi.nodes[2] - 1};
  bool staggered = false;
  for (std::size_t c = 0; c < components.size(); ++c) {
    for (int a = 0; a < 3; ++a) {
      double s = (phi.origin_m[a] - components[c].origin_m[a]) / h[a];
      // Finite attributes can still overflow in gridGlobalOffset * gridUnitSI + position *
      // gridSpacing; a NaN shift would otherwise pass the one-cell test below.
      if (!std::isfinite(s)) {
        fail(
            fmt::format("'{}' has no finite offset from '{}' along {} (origins {} m and {} m, "
                        "spacing {} m): gridGlobalOffset, gridUnitSI or position overflow",
                        components[c].path, phi.path, kAxisNames[a], components[c].origin_m[a],
                        phi.origin_m[a], h[a]));
      }
      if (std::fabs(s) < kPlacementTolerance)
        s = 0.0;
      if (std::fabs(s) >= 1.0) {
        fail(
            fmt::format("'{}' is offset by {} cells from '{}' along {} (gridGlobalOffset and "
                        "position); only staggering within one cell can be interpolated",
                        components[c].path, -s, phi.path, kAxisNames[a]));
      }
      staggered = staggered || s != 0.0;
      shift[c][a] = s;
      first[a] = std::max(first[a], static_cast<long long>(std::ceil(-s - kPlacementTolerance)));
      last[a] = std::min(
          last[a], phi.nodes[a] - 1 + static_cast<long long>(std::floor(-s + kPlacementTolerance)));
    }
  }
  const std::array<long long, 3> nodes{last[0] - first[0] + 1, last[1] - first[1] + 1,
                                       last[2] - first[2] + 1};
  if (nodes[0] < 2 || nodes[1] < 2 || nodes[2] < 2) {
    fail(
        fmt::format("interpolating the staggered components onto the nodes of '{}' leaves {} "
                    "nodes; at least 2 per axis are needed",
                    phi.path, extents(nodes)));
  }

  FieldData field;
  GridGeometry& g = field.geometry;
  for (int a = 0; a < 3; ++a)
    g.nodes[a] = static_cast<int>(nodes[a]);
  g.spacing_m = {h[0], h[1], h[2]};
  g.grid_origin_m = {phi.origin_m[0] + first[0] * h[0], phi.origin_m[1] + first[1] * h[1],
                     phi.origin_m[2] + first[2] * h[2]};
  g.body_center_grid_m = {0.0, 0.0, 0.0};
  g.symmetry = FieldSymmetry::kNone;
  field.nodes.resize(static_cast<std::size_t>(4 * nodes[0] * nodes[1] * nodes[2]));
  for (std::size_t c = 0; c < components.size(); ++c) {
    std::array<AxisSampling, 3> sampling{};
    for (int a = 0; a < 3; ++a) {
      const double t = static_cast<double>(first[a]) + shift[c][a];
      sampling[a].base = static_cast<long long>(std::floor(t + kPlacementTolerance));
      sampling[a].fraction = std::max(0.0, t - static_cast<double>(sampling[a].base));
    }
    fill_component(components[c], sampling, nodes, static_cast<int>(c), field.nodes);
  }

  FieldMetadata& meta = field.metadata;
  meta.source = "openPMD";
  meta.synthetic = false;
  meta.provenance = fmt::format("imported from {} (openPMD {}", path, version);
  if (const auto software = optional_string(file, "software")) {
    meta.provenance += ", software " + *software;
    if (const auto software_version = optional_string(file, "softwareVersion")) {
      meta.provenance += " " + *software_version;
    }
  }
  meta.provenance += ", " + iteration.note;
  const h5::Handle iteration_group = h5::open_group(file, iteration.path);
  const auto time = optional_number(iteration_group, "time");
  const auto time_unit = optional_number(iteration_group, "timeUnitSI");
  if (time && time_unit)
    meta.provenance += fmt::format(", t = {:.6g} s", *time * *time_unit);
  meta.provenance += fmt::format(", meshes '{}' and '{}'", e_name, phi_name);
  if (staggered) {
    meta.provenance += fmt::format(
        "; staggered components interpolated linearly onto the nodes of '{}', {} of its {} nodes "
        "kept",
        phi_name, extents(nodes), extents(phi.nodes));
  }
  meta.provenance += ")";
  return field;
}

}  // namespace

FieldData import_openpmd_field(const std::string& path, const OpenPmdSelection& selection) {
  FieldData field;
  read_hdf5_input(path, [&] {
    try {
      field = import_field(path, selection);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  });
  validate_field_data(field, path);
  return field;
}

bool is_openpmd_file(const std::string& path) {
  if (!h5::is_hdf5_file(path))
    return false;
  bool openpmd = false;
  read_hdf5_input(path, [&] {
    const h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    openpmd = file.valid() && h5::has_attribute(file, "openPMD");
  });
  return openpmd;
}

}  // namespace eglider
