#pragma once
// A gridded field in host memory with its provenance: what every importer and synthetic model
// produces and what the samplers (CPU GridField, GPU texture) are built from.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernels/fields/grid_field.h"
#include "kernels/fields/grid_geometry.h"

namespace eglider {

// Refuse grids beyond 2^28 nodes (8 GiB of FP64 node values) before allocating anything.
constexpr long long kMaxFieldNodes = 1LL << 28;

struct FieldMetadata {
  std::string source;      // e.g. "synthetic:pic-like", "openPMD", "csv", "eglider-native"
  bool synthetic = false;  // true for every field eglider made up; shown in every output
  nlohmann::ordered_json model_parameters = nlohmann::ordered_json::object();
  nlohmann::ordered_json plasma_parameters = nlohmann::ordered_json::object();
  std::string provenance;  // input file, tool and version that produced the grid
  // How a synthetic model's plasma was scaled to the body's heliocentric distance
  // (describe_plasma_scaling); null when it was not (the parameters as given).
  nlohmann::ordered_json plasma_scaling;
};

struct FieldData {
  GridGeometry geometry{};
  std::vector<double> nodes;  // {E_x, E_y, E_z, phi} per node, x fastest (see grid_field.h)
  FieldMetadata metadata;

  long long node_count() const {
    return static_cast<long long>(geometry.nodes[0]) * geometry.nodes[1] * geometry.nodes[2];
  }
  GridField view(double scale = 1.0) const { return {geometry, nodes.data(), scale}; }
};

// Checks what every field must satisfy (at least 2 nodes per axis, positive finite spacing, node
// count within kMaxFieldNodes and matching the data, finite values, mirrored axes starting on
// their mirror plane); throws InputError naming `source_name` and the first offence.
void validate_field_data(const FieldData& field, const std::string& source_name);

// Checks a claimed grid size before anything is allocated for it.
void check_claimed_node_count(long long nx, long long ny, long long nz,
                              const std::string& source_name);

}  // namespace eglider
