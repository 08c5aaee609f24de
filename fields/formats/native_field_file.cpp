#include "fields/formats/native_field_file.h"

#include <cmath>

#include <fmt/format.h>

#include "fields/formats/stored_values.h"
#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/hdf5_probe.h"
#include "host/base/output_header.h"

namespace eglider {
namespace {

constexpr const char* kAxisScales[3] = {"x_m", "y_m", "z_m"};
constexpr const char* kComponents[4] = {"E_x", "E_y", "E_z", "phi"};

long long axis_length(hid_t file, int axis) {
  const std::string name = kAxisScales[axis];
  h5::Handle scale = h5::open_dataset(file, name);
  const auto dims = h5::dataset_dims(scale);
  if (dims.size() != 1)
    throw InputError("dataset '" + name + "' must be one-dimensional");
  return static_cast<long long>(dims[0]);
}

// Reads one axis scale (its length already checked), verifies uniform spacing, returns
// (origin, spacing).
std::pair<double, double> read_axis(hid_t file, int axis) {
  const std::string name = kAxisScales[axis];
  const h5::Handle scale = h5::open_dataset(file, name);
  require_stored_values(scale, name);
  const std::vector<double> values = h5::read_double_dataset(scale);
  const double spacing = (values.back() - values.front()) / static_cast<double>(values.size() - 1);
  for (size_t i = 1; i < values.size(); ++i) {
    const double step = values[i] - values[i - 1];
    if (!(std::fabs(step - spacing) <= 1e-9 * std::fabs(spacing))) {
      throw InputError(fmt::format("non-uniform spacing in '{}' at index {}: {} m vs {} m", name, i,
                                   step, spacing));
    }
  }
  return {values.front(), spacing};
}

void check_units(hid_t dataset, const std::string& name, const std::string& expected) {
  const std::string units = h5::read_string_attribute(dataset, "units");
  if (units != expected) {
    throw InputError(
        fmt::format("dataset '{}' has units '{}' (expected '{}')", name, units, expected));
  }
}

FieldData read_native(const std::string& path) {
  h5::Handle file = h5::open_file_read(path);
  const std::string format =
      h5::has_attribute(file, "format") ? h5::read_string_attribute(file, "format") : "";
  if (format != kNativeFieldFormat)
    throw InputError("not an eglider field file");
  const double version = h5::read_double_attribute(file, "format_version");
  if (version != kNativeFieldFormatVersion) {
    throw InputError(fmt::format("format_version {} is not supported (this build reads {})",
                                 version, kNativeFieldFormatVersion));
  }
  FieldData field;
  GridGeometry& g = field.geometry;
  long long counts[3];
  for (int a = 0; a < 3; ++a)
    counts[a] = axis_length(file, a);
  check_claimed_node_count(counts[0], counts[1], counts[2], "axis scales");  // before allocating
  double origin[3], spacing[3];
  for (int a = 0; a < 3; ++a)
    std::tie(origin[a], spacing[a]) = read_axis(file, a);
  for (int a = 0; a < 3; ++a)
    g.nodes[a] = static_cast<int>(counts[a]);
  g.grid_origin_m = {origin[0], origin[1], origin[2]};
  g.spacing_m = {spacing[0], spacing[1], spacing[2]};
  const auto center = h5::read_double_vector_attribute(file, "body_center_grid_m");
  if (center.size() != 3)
    throw InputError("attribute 'body_center_grid_m' needs 3 values");
  g.body_center_grid_m = {center[0], center[1], center[2]};
  g.symmetry = parse_symmetry(h5::read_string_attribute(file, "symmetry"), "attribute 'symmetry'");

  const std::vector<hsize_t> expected = {static_cast<hsize_t>(counts[2]),
                                         static_cast<hsize_t>(counts[1]),
                                         static_cast<hsize_t>(counts[0])};
  // Every component is checked against what the file holds before the grid is allocated.
  h5::Handle datasets[4];
  for (int c = 0; c < 4; ++c) {
    datasets[c] = h5::open_dataset(file, kComponents[c]);
    if (h5::dataset_dims(datasets[c]) != expected) {
      throw InputError(fmt::format("dataset '{}' is not [nz, ny, nx] = [{}, {}, {}]",
                                   kComponents[c], counts[2], counts[1], counts[0]));
    }
    check_units(datasets[c], kComponents[c], c < 3 ? "V m-1" : "V");
    require_stored_values(datasets[c], kComponents[c]);
  }
  field.nodes.assign(4 * static_cast<size_t>(field.node_count()), 0.0);
  for (int c = 0; c < 4; ++c) {
    const std::vector<double> values = h5::read_double_dataset(datasets[c]);
    for (size_t n = 0; n < values.size(); ++n)
      field.nodes[4 * n + c] = values[n];
  }
  FieldMetadata& m = field.metadata;
  m.source = h5::read_string_attribute(file, "source");
  m.synthetic = h5::read_double_attribute(file, "synthetic") != 0.0;
  m.provenance = h5::read_string_attribute(file, "provenance");
  try {
    m.model_parameters =
        nlohmann::ordered_json::parse(h5::read_string_attribute(file, "model_parameters"));
    m.plasma_parameters =
        nlohmann::ordered_json::parse(h5::read_string_attribute(file, "plasma_parameters"));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(std::string("model_parameters/plasma_parameters are not JSON: ") + e.what());
  }
  return field;
}

void write_native(const FieldData& field, const std::string& path) {
  const GridGeometry& g = field.geometry;
  h5::Handle file = h5::create_file(path);
  write_output_header(file, kNativeFieldFormat, kNativeFieldFormatVersion);
  h5::write_double_attribute(file, "synthetic", field.metadata.synthetic ? 1.0 : 0.0);
  h5::write_string_attribute(file, "source", field.metadata.source);
  h5::write_string_attribute(file, "provenance", field.metadata.provenance);
  h5::write_string_attribute(file, "model_parameters", field.metadata.model_parameters.dump());
  h5::write_string_attribute(file, "plasma_parameters", field.metadata.plasma_parameters.dump());
  h5::write_string_attribute(file, "symmetry", symmetry_name(g.symmetry));
  h5::write_double_vector_attribute(
      file, "body_center_grid_m",
      {g.body_center_grid_m.x, g.body_center_grid_m.y, g.body_center_grid_m.z});
  h5::write_string_attribute(file, "frame",
                             "grid coordinates; RIC = grid - body_center_grid_m (+x away from "
                             "the Sun, +y along-track, +z orbit normal)");

  const double origin[3] = {g.grid_origin_m.x, g.grid_origin_m.y, g.grid_origin_m.z};
  const double spacing[3] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  h5::Handle scales[3];
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values(static_cast<size_t>(g.nodes[a]));
    for (int i = 0; i < g.nodes[a]; ++i)
      values[i] = origin[a] + i * spacing[a];
    scales[a] = h5::write_double_dataset(file, kAxisScales[a], {values.size()}, values.data());
    h5::write_string_attribute(scales[a], "units", "m");
    h5::write_string_attribute(scales[a], "long_name", std::string("grid coordinate ") + "xyz"[a]);
  }
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(g.nodes[2]),
                                     static_cast<hsize_t>(g.nodes[1]),
                                     static_cast<hsize_t>(g.nodes[0])};
  const char* long_names[4] = {"electric field, x component", "electric field, y component",
                               "electric field, z component", "electrostatic potential"};
  std::vector<double> component(static_cast<size_t>(field.node_count()));
  for (int c = 0; c < 4; ++c) {
    for (size_t n = 0; n < component.size(); ++n)
      component[n] = field.nodes[4 * n + c];
    h5::Handle dataset = h5::write_double_dataset(file, kComponents[c], dims, component.data());
    h5::write_string_attribute(dataset, "units", c < 3 ? "V m-1" : "V");
    h5::write_string_attribute(dataset, "long_name", long_names[c]);
    for (unsigned axis = 0; axis < 3; ++axis)
      h5::attach_dimension_scale(dataset, scales[2 - axis], kAxisScales[2 - axis], axis);
  }
}

}  // namespace

bool is_native_field_file(const std::string& path) {
  if (!h5::is_hdf5_file(path))
    return false;
  bool native = false;
  read_hdf5_input(path, [&] {
    h5::Handle file = h5::open_file_read(path);
    native = h5::has_attribute(file, "format") &&
             h5::read_string_attribute(file, "format") == kNativeFieldFormat;
  });
  return native;
}

FieldData read_native_field(const std::string& path) {
  FieldData field;
  read_hdf5_input(path, [&] {
    try {
      field = read_native(path);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  });
  validate_field_data(field, path);
  return field;
}

void write_native_field(const FieldData& field, const std::string& path) {
  write_via_partial(path, [&](const std::string& partial) { write_native(field, partial); });
}

}  // namespace eglider
