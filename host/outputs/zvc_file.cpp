#include "host/outputs/zvc_file.h"

#include "analysis/analysis_model.h"
#include "host/base/atomic_file.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"

namespace eglider {
namespace {

void write_map_group(hid_t file, const ZeroVelocityMap& map) {
  h5::Handle group = h5::create_group(file, "zvc");
  const MapPlaneAxes& axes = map.axes;
  h5::write_string_attribute(group, "plane", map_plane_name(map.plane));
  h5::write_string_attribute(group, "normal_axis", ric_axis_name(axes.normal_axis));
  h5::write_double_attribute(group, "offset_m", axes.offset_m);
  h5::write_double_vector_attribute(group, "extent_m", {map.extent_m.begin(), map.extent_m.end()});
  h5::write_double_attribute(group, "charge_to_mass_C_kg", map.charge_to_mass_C_kg);
  h5::write_string_attribute(group, "convention", kPotentialConvention);
  h5::write_string_attribute(group, "gravity", map.gravity);
  h5::write_string_attribute(group, "units",
                             "U_m2_s2 and jacobi_C_m2_s2: m2 s-2; positions and axes: m (RIC)");
  h5::write_string_attribute(group, "layout",
                             "images are [rows][columns]: row = axis1, column = axis0");
  h5::write_double_attribute(group, "U_min_m2_s2", map.min_potential_m2_s2);
  h5::write_double_attribute(group, "U_max_m2_s2", map.max_potential_m2_s2);

  std::vector<h5::Handle> scales;
  for (int a = 0; a < 2; ++a) {
    const std::vector<double>& values = a == 0 ? map.axis0_m : map.axis1_m;
    const int ric = a == 0 ? axes.axis0 : axes.axis1;
    h5::Handle axis = h5::write_double_dataset(group, a == 0 ? "axis0_m" : "axis1_m",
                                               {values.size()}, values.data());
    h5::write_string_attribute(axis, "units", "m");
    h5::write_string_attribute(axis, "ric_axis", ric_axis_name(ric));
    h5::write_string_attribute(axis, "long_name",
                               std::string("RIC ") + ric_axis_name(ric) + " of each pixel");
    scales.push_back(std::move(axis));
  }
  const auto attach = [&](hid_t dataset) {
    h5::attach_dimension_scale(dataset, scales[1], "axis1_m", 0);
    h5::attach_dimension_scale(dataset, scales[0], "axis0_m", 1);
  };
  const std::vector<hsize_t> image = {map.axis1_m.size(), map.axis0_m.size()};

  h5::Handle u = h5::write_double_dataset(group, "U_m2_s2", image, map.potential_m2_s2.data());
  h5::write_string_attribute(u, "units", "m2 s-2");
  h5::write_string_attribute(u, "long_name",
                             "effective potential U (study eq. 37); NaN inside the body");
  h5::write_string_attribute(u, "convention", kPotentialConvention);
  attach(u);

  const std::vector<int> flags(map.flags.begin(), map.flags.end());
  h5::Handle mask = h5::write_int_dataset(group, "mask", image, flags.data());
  h5::write_string_attribute(mask, "units", "1");
  h5::write_string_attribute(mask, "names", "ok,inside_body,outside_field_domain");
  h5::write_string_attribute(
      mask, "long_name",
      "0 ok; 1 inside the body (U is NaN); 2 outside the gridded field's domain (U uses the "
      "zero field there)");
  attach(mask);
}

void write_equilibria_group(hid_t file, const ZeroVelocityMap& map) {
  h5::Handle group = h5::create_group(file, "zvc/equilibria");
  const size_t n = map.equilibria.size();
  std::vector<double> position(3 * n), eigenvalues(3 * n), potential(n), jacobi(n), altitude(n);
  std::vector<int> classes(n), stable_1d(n);
  nlohmann::json mode_types = nlohmann::json::array();
  for (size_t k = 0; k < n; ++k) {
    const Equilibrium& q = map.equilibria[k].equilibrium;
    const double p[3] = {q.position_m.x, q.position_m.y, q.position_m.z};
    for (int c = 0; c < 3; ++c) {
      position[3 * k + c] = p[c];
      eigenvalues[3 * k + c] = q.stability.hessian_eigenvalues_s2[c];
    }
    potential[k] = q.potential_m2_s2;
    jacobi[k] = map.equilibria[k].jacobi_C_m2_s2;
    altitude[k] = q.altitude_m;
    classes[k] = static_cast<int>(q.stability.stability);
    stable_1d[k] = q.stable_1d ? 1 : 0;
    mode_types.push_back(q.stability.mode_type);
  }
  h5::write_string_attribute(group, "convention", kPotentialConvention);
  h5::write_string_attribute(group, "note",
                             "equilibria (grad U = 0) within half a pixel of the plane; the "
                             "zero-velocity curve through each is the contour 2U = jacobi_C");
  h5::write_string_attribute(group, "mode_types", mode_types.dump());

  h5::Handle d = h5::write_double_dataset(group, "position_m", {n, 3}, position.data());
  h5::write_string_attribute(d, "units", "m");
  h5::write_string_attribute(d, "frame", "RIC");
  h5::write_string_attribute(d, "columns", "x,y,z");
  d = h5::write_int_dataset(group, "class", {n}, classes.data());
  std::string names;
  for (StabilityClass s :
       {StabilityClass::kStable, StabilityClass::kGyroscopicallyStable, StabilityClass::kUnstable})
    names += (names.empty() ? "" : ",") + std::string(stability_class_name(s));
  h5::write_string_attribute(d, "names", names);
  h5::write_string_attribute(d, "units", "1");
  d = h5::write_double_dataset(group, "jacobi_C_m2_s2", {n}, jacobi.data());
  h5::write_string_attribute(d, "units", "m2 s-2");
  h5::write_string_attribute(d, "long_name", "C = 2U at the equilibrium");
  d = h5::write_double_dataset(group, "U_m2_s2", {n}, potential.data());
  h5::write_string_attribute(d, "units", "m2 s-2");
  d = h5::write_double_dataset(group, "altitude_m", {n}, altitude.data());
  h5::write_string_attribute(d, "units", "m");
  h5::write_string_attribute(d, "long_name", "above the body's sphere");
  d = h5::write_double_dataset(group, "hessian_eigenvalues_s2", {n, 3}, eigenvalues.data());
  h5::write_string_attribute(d, "units", "s-2");
  h5::write_string_attribute(d, "long_name", "eigenvalues of grad grad U, ascending");
  d = h5::write_int_dataset(group, "stable_1d", {n}, stable_1d.data());
  h5::write_string_attribute(d, "long_name", "the study's test d2U/dx2 > 0 (eq. 45-46): 1 true");
}

}  // namespace

void write_zero_velocity_map_file(const std::string& path, const ZeroVelocityMap& map,
                                  const std::string& campaign_path,
                                  const nlohmann::ordered_json& field) {
  write_via_partial(path, [&](const std::string& partial) {
    h5::Handle file = h5::create_file(partial);
    write_output_header(file, kZvcFormat, kZvcFormatVersion);
    h5::write_string_attribute(file, "campaign_file", campaign_path);
    h5::write_string_attribute(file, "backend", map.backend);
    h5::write_string_attribute(file, "device", map.device);
    h5::write_double_attribute(file, "field_synthetic", field.value("synthetic", false) ? 1 : 0);
    h5::write_string_attribute(file, "field", field.dump());
    write_map_group(file, map);
    write_equilibria_group(file, map);
  });
}

}  // namespace eglider
