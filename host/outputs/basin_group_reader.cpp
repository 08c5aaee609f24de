#include "host/outputs/basin_group_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

constexpr hsize_t kMostEquilibria = 100000;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BasinFile read_basin_contents(const std::string& path, hsize_t most_nodes_per_axis) {
  OpenAnalysisFile open = open_analysis_file(path);
  BasinFile b;
  b.info = open.info;
  h5::Handle campaign = h5::open_group(open.file, "campaign");
  const nlohmann::json resolved = read_json_attribute(campaign, "resolved_json");
  b.campaign = resolved_text(resolved, "campaign", "name", "unknown");
  b.body_radius_m = resolved_number(resolved, "body", "radius");
  b.hold_radius_m = resolved_number(resolved, "hold", "radius");
  b.duration_s = resolved_number(resolved, "propagation", "duration");
  b.capture_radius_m = resolved_number(resolved, "basin", "capture_radius");
  b.hold_center_m = resolved_numbers(resolved, "hold", "center");
  if (b.hold_center_m.size() != 3) {
    b.hold_center_m.clear();
  }

  h5::Handle group = h5::open_group(open.file, "basin");
  b.plane = h5::read_string_attribute(group, "plane");
  b.note = h5::has_attribute(group, "note") ? h5::read_string_attribute(group, "note") : "";
  b.center_m = h5::read_double_vector_attribute(group, "center_m");
  if (b.center_m.size() != 3) {
    throw InputError("attribute 'center_m' of '/basin' is not a position");
  }
  const std::vector<double> counts = h5::read_double_vector_attribute(group, "class_counts");
  const std::vector<hsize_t> shape = shape_of(group, "class");
  if (shape.size() != 2 || shape[0] < 2 || shape[1] < 2) {
    throw InputError("dataset 'basin/class' is not an image of at least 2 x 2 pixels");
  }
  b.rows = shape[0];
  b.columns = shape[1];
  {
    h5::Handle class_set = h5::open_dataset(group, "class");
    b.class_names = class_names(class_set);
  }
  if (counts.size() != b.class_names.size()) {
    throw InputError("attribute 'class_counts' of '/basin' does not have one count per class");
  }
  double total = 0.0;
  for (double c : counts) {
    total += c;
  }
  // Pixel counts are whole numbers below 2^53, so the sum is exact.
  if (!std::isfinite(total) || total != static_cast<double>(b.rows * b.columns) ||
      std::any_of(counts.begin(), counts.end(),
                  [](double c) { return c < 0 || c != std::floor(c); })) {
    throw InputError("attribute 'class_counts' of '/basin' does not add up to the pixel count");
  }
  for (double c : counts) {
    b.counts.push_back(static_cast<long long>(c));
  }
  std::vector<double> axis[2] = {read_doubles(group, "axis0_m", {b.columns}),
                                 read_doubles(group, "axis1_m", {b.rows})};
  for (int a = 0; a < 2; ++a) {
    h5::Handle scale = h5::open_dataset(group, a == 0 ? "axis0_m" : "axis1_m");
    b.axis_names[a] = h5::read_string_attribute(scale, "ric_axis");
    b.axes[a] = ric_axis_index(b.axis_names[a]);
    if (b.axes[a] < 0) {
      throw InputError("basin axis" + std::to_string(a) + "_m: ric_axis is not x, y or z");
    }
    b.pixel_m[a] = axis[a][1] - axis[a][0];
    if (!(std::isfinite(b.pixel_m[a]) && b.pixel_m[a] > 0.0)) {
      throw InputError("basin pixel centres are not finite and increasing");
    }
  }
  b.normal = 3 - b.axes[0] - b.axes[1];
  b.stride = image_stride(b.rows, b.columns, most_nodes_per_axis);
  const std::vector<double> classes =
      read_image_strided(group, "class", b.rows, b.columns, b.stride);
  const std::vector<double> hold =
      read_image_strided(group, "hold_time_s", b.rows, b.columns, b.stride);
  SampledImage grid;
  grid.columns = static_cast<int>((b.columns + b.stride - 1) / b.stride);
  grid.rows = static_cast<int>((b.rows + b.stride - 1) / b.stride);
  grid.x_first = axis[0].front();
  grid.x_last = axis[0][static_cast<std::size_t>(grid.columns - 1) * b.stride];
  grid.y_first = axis[1].front();
  grid.y_last = axis[1][static_cast<std::size_t>(grid.rows - 1) * b.stride];
  const double half_cell[2] = {b.pixel_m[0] * static_cast<double>(b.stride) / 2,
                               b.pixel_m[1] * static_cast<double>(b.stride) / 2};
  b.extent_m[0] = grid.x_first - half_cell[0];
  b.extent_m[1] = grid.x_last + half_cell[0];
  b.extent_m[2] = grid.y_first - half_cell[1];
  b.extent_m[3] = grid.y_last + half_cell[1];
  b.classes = grid;
  b.classes.values = classes;
  b.hold_time_h = grid;
  const auto inside = std::find(b.class_names.begin(), b.class_names.end(), "inside_body");
  const double inside_index =
      inside == b.class_names.end() ? -1.0 : static_cast<double>(inside - b.class_names.begin());
  for (std::size_t i = 0; i < hold.size(); ++i) {
    b.hold_time_h.values.push_back(classes[i] == inside_index ? kNaN : hold[i] / 3600.0);
  }

  h5::Handle eq = h5::open_group(group, "equilibria");
  const std::vector<hsize_t> eq_shape = shape_of(eq, "position_m");
  if (eq_shape.size() != 2 || eq_shape[1] != 3 || eq_shape[0] > kMostEquilibria) {
    throw InputError("dataset 'basin/equilibria/position_m' is not a list of positions");
  }
  const std::vector<double> positions = read_doubles(eq, "position_m", {eq_shape[0], 3});
  const std::vector<double> eq_classes = read_doubles(eq, "class", {eq_shape[0]});
  for (hsize_t k = 0; k < eq_shape[0]; ++k) {
    b.equilibria.push_back({positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]});
    b.equilibrium_classes.push_back(class_code(eq_classes[k]));
  }
  return b;
}

}  // namespace

BasinFile read_basin(const std::string& path, hsize_t most_nodes_per_axis) {
  BasinFile b;
  read_hdf5_input(path, [&] { b = read_basin_contents(path, most_nodes_per_axis); });
  return b;
}

}  // namespace eglider
