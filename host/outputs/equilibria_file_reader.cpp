#include "host/outputs/equilibria_file_reader.h"

#include <cmath>

#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

constexpr hsize_t kMostEquilibria = 100000;

EquilibriaFile read_equilibria_contents(const std::string& path) {
  OpenAnalysisFile open = open_analysis_file(path);
  EquilibriaFile f;
  f.info = open.info;
  f.campaign = h5::has_attribute(open.file, "campaign")
                   ? h5::read_string_attribute(open.file, "campaign")
                   : std::string("unknown");
  f.body_radius_m = h5::has_attribute(open.file, "campaign_resolved_json")
                        ? resolved_number(read_json_attribute(open.file, "campaign_resolved_json"),
                                          "body", "radius")
                        : NAN;
  h5::Handle group = h5::open_group(open.file, "equilibria");
  f.convention = h5::read_string_attribute(group, "convention");
  f.region_m = h5::read_double_vector_attribute(group, "region_m");
  f.searched_qm = h5::read_double_vector_attribute(group, "searched_charge_to_mass_C_kg");
  const std::vector<hsize_t> shape = shape_of(group, "position_m");
  if (shape.size() != 2 || shape[1] != 3 || shape[0] > kMostEquilibria) {
    throw InputError("dataset 'equilibria/position_m' is not a list of positions");
  }
  const hsize_t n = shape[0];
  const std::vector<double> positions = read_doubles(group, "position_m", {n, 3});
  const std::vector<double> altitude = read_doubles(group, "altitude_m", {n});
  const std::vector<double> qm = read_doubles(group, "charge_to_mass_C_kg", {n});
  const std::vector<double> potential = read_doubles(group, "potential_m2_s2", {n});
  const std::vector<double> eigenvalues = read_doubles(group, "hessian_eigenvalues_s2", {n, 3});
  const std::vector<double> classes = read_doubles(group, "class", {n});
  const std::vector<double> stable_1d = read_doubles(group, "stable_1d", {n});
  const std::vector<std::string> modes =
      n ? read_strings(group, "mode_type") : std::vector<std::string>();
  if (modes.size() != n) {
    throw InputError("dataset 'equilibria/mode_type' is not one entry per equilibrium");
  }
  for (hsize_t k = 0; k < n; ++k) {
    f.rows.push_back({{positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]},
                      altitude[k],
                      qm[k],
                      potential[k],
                      {eigenvalues[3 * k], eigenvalues[3 * k + 1], eigenvalues[3 * k + 2]},
                      class_code(classes[k]),
                      stable_1d[k] == 1.0,
                      modes[k]});
  }
  return f;
}

}  // namespace

EquilibriaFile read_equilibria(const std::string& path) {
  EquilibriaFile f;
  read_hdf5_input(path, [&] { f = read_equilibria_contents(path); });
  return f;
}

}  // namespace eglider
