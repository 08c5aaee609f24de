#include "host/outputs/basin_group.h"

#include <string>
#include <vector>

#include "host/base/hdf5.h"

namespace eglider {

void write_basin_group(hid_t file, const BasinMap& map) {
  const BasinGrid& g = map.grid;
  h5::Handle group = h5::create_group(file, "basin");
  const std::string axes = std::string(basin_axis_name(g.axis[0])) + basin_axis_name(g.axis[1]);
  h5::write_string_attribute(group, "plane", axes);
  h5::write_double_vector_attribute(group, "center_m", {g.center_m.x, g.center_m.y, g.center_m.z});
  h5::write_string_attribute(group, "layout",
                             "images are [rows][columns]: row = axis1, column = axis0");
  h5::write_string_attribute(
      group, "note",
      map.equilibria_searched
          ? "captured: the sample left the hold and ended the duration within capture_radius_m "
            "of another equilibrium of the nominal model (listed in /basin/equilibria)"
          : "eccentric orbit: no effective potential, so no equilibria and no captured class");
  std::vector<long long> counts(map.counts.begin(), map.counts.end());
  h5::write_int_vector_attribute(group, "class_counts", counts);

  const std::vector<hsize_t> image = {static_cast<hsize_t>(g.rows),
                                      static_cast<hsize_t>(g.columns)};
  std::vector<h5::Handle> scales;
  for (int a = 0; a < 2; ++a) {
    const int n = a == 0 ? g.columns : g.rows;
    std::vector<double> centres(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
      centres[static_cast<std::size_t>(k)] = g.first_m[a] + k * g.step_m[a];
    h5::Handle axis = h5::write_double_dataset(group, a == 0 ? "axis0_m" : "axis1_m",
                                               {centres.size()}, centres.data());
    h5::write_string_attribute(axis, "units", "m");
    h5::write_string_attribute(axis, "ric_axis", basin_axis_name(g.axis[a]));
    h5::write_string_attribute(axis, "long_name", "pixel centres");
    scales.push_back(std::move(axis));
  }
  const auto attach = [&](hid_t dataset) {
    h5::attach_dimension_scale(dataset, scales[1], "axis1_m", 0);
    h5::attach_dimension_scale(dataset, scales[0], "axis0_m", 1);
  };

  std::vector<int> classes(map.classes.begin(), map.classes.end());
  h5::Handle class_set = h5::write_int_dataset(group, "class", image, classes.data());
  std::string names;
  for (int k = 0; k < kBasinClassCount; ++k)
    names += (k ? "," : "") + std::string(basin_class_name(static_cast<BasinClass>(k)));
  h5::write_string_attribute(class_set, "names", names);
  h5::write_string_attribute(class_set, "units", "1");
  attach(class_set);
  h5::Handle hold = h5::write_double_dataset(group, "hold_time_s", image, map.hold_time_s.data());
  h5::write_string_attribute(hold, "units", "s");
  h5::write_string_attribute(hold, "long_name", "first exit from the hold sphere (censored)");
  attach(hold);
  h5::Handle captured = h5::write_int_dataset(group, "captured_by", image, map.captured_by.data());
  h5::write_string_attribute(captured, "long_name", "row of /basin/equilibria, -1 when none");
  attach(captured);

  h5::Handle eq = h5::create_group(group, "equilibria");
  const std::size_t n = map.equilibria.size();
  std::vector<double> positions(3 * n);
  std::vector<int> stability(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 p = map.equilibria[k].position_m;
    positions[3 * k] = p.x, positions[3 * k + 1] = p.y, positions[3 * k + 2] = p.z;
    stability[k] = static_cast<int>(map.equilibria[k].stability.stability);
  }
  h5::Handle pos = h5::write_double_dataset(eq, "position_m", {n, 3}, positions.data());
  h5::write_string_attribute(pos, "units", "m");
  h5::write_string_attribute(pos, "frame", "RIC");
  h5::Handle cls = h5::write_int_dataset(eq, "class", {n}, stability.data());
  h5::write_string_attribute(cls, "names", "stable,gyroscopically_stable,unstable");
}

}  // namespace eglider
