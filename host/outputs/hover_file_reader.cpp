#include "host/outputs/hover_file_reader.h"

#include <cmath>
#include <limits>

#include "analysis/hover_curve.h"
#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

constexpr hsize_t kMostPoints = 1000000;
constexpr hsize_t kMostValues = 10000;

struct SweepKind {
  const char* name;
  const char* group;
  const char* values;
};
const SweepKind kSweeps[] = {{"radius", "hover/sweep_radius", "radius_m"},
                             {"distance_au", "hover/sweep_distance_au", "distance_au"}};

std::vector<int> codes(const std::vector<double>& values) {
  std::vector<int> out;
  out.reserve(values.size());
  for (double v : values) {
    out.push_back(std::isfinite(v) && std::abs(v) < 1e6 ? static_cast<int>(v) : -1);
  }
  return out;
}

// Row `row` of a [values][points] dataset.
std::vector<double> row_of(const std::vector<double>& table, std::size_t row, std::size_t points) {
  return {table.begin() + static_cast<std::ptrdiff_t>(row * points),
          table.begin() + static_cast<std::ptrdiff_t>((row + 1) * points)};
}

HoverSweepData read_sweep(hid_t file, const SweepKind& kind, hsize_t points) {
  h5::Handle group = h5::open_group(file, kind.group);
  HoverSweepData s;
  s.name = kind.name;
  s.unit = h5::read_string_attribute(group, "campaign_value_units");
  s.campaign_value = h5::read_double_attribute(group, "campaign_value");
  s.held_fixed = h5::read_string_attribute(group, "held_fixed");
  const std::vector<hsize_t> shape = shape_of(group, kind.values);
  if (shape.size() != 1 || shape[0] > kMostValues) {
    throw InputError(std::string("dataset '") + kind.group + "/" + kind.values +
                     "' is not a list of swept values");
  }
  const hsize_t n = shape[0];
  s.values = read_doubles(group, kind.values, {n});
  s.mean_motion_rad_s = read_doubles(group, "mean_motion_rad_s", {n});
  s.srp_acceleration_m_s2 = read_doubles(group, "srp_acceleration_m_s2", {n});
  const std::vector<double> qm = read_doubles(group, "qm", {n, points});
  const std::vector<double> normalized = read_doubles(group, "qm_normalized", {n, points});
  const std::vector<double> d2u = read_doubles(group, "d2U_dx2_s2", {n, points});
  const std::vector<double> stable_1d = read_doubles(group, "stable_1d", {n, points});
  const std::vector<double> stability = read_doubles(group, "class", {n, points});
  for (hsize_t v = 0; v < n; ++v) {
    s.curves.push_back({row_of(qm, v, points), row_of(d2u, v, points),
                        codes(row_of(stable_1d, v, points)), codes(row_of(stability, v, points))});
    s.qm_normalized.push_back(row_of(normalized, v, points));
  }
  return s;
}

}  // namespace

bool has_hover_sweeps(hid_t file) {
  for (const SweepKind& kind : kSweeps) {
    if (h5::is_group(file, kind.group)) {
      return true;
    }
  }
  return false;
}

namespace {

HoverFile read_hover_contents(const std::string& path) {
  OpenAnalysisFile open = open_analysis_file(path);
  HoverFile f;
  f.info = open.info;
  f.potential_convention = h5::read_string_attribute(open.file, "potential_convention");
  f.body_radius_m = std::numeric_limits<double>::quiet_NaN();
  f.campaign_name = "unknown";
  if (h5::is_group(open.file, "campaign")) {
    h5::Handle campaign = h5::open_group(open.file, "campaign");
    if (h5::has_attribute(campaign, "resolved_json")) {
      const nlohmann::json resolved = read_json_attribute(campaign, "resolved_json");
      f.body_radius_m = resolved_number(resolved, "body", "radius");
      f.campaign_name = resolved_text(resolved, "campaign", "name", "unknown");
    }
  }
  h5::Handle hover = h5::open_group(open.file, "hover");
  f.hover_condition = h5::read_string_attribute(hover, "hover_condition");
  const std::vector<hsize_t> shape = shape_of(hover, "x_m");
  if (shape.size() != 1 || shape[0] < 1 || shape[0] > kMostPoints) {
    throw InputError("dataset 'hover/x_m' is not a list of positions");
  }
  const hsize_t n = shape[0];
  f.x_m = read_doubles(hover, "x_m", {n});
  f.curve.qm_C_kg = read_doubles(hover, "charge_to_mass_C_kg", {n});
  f.curve.d2U_dx2_s2 = read_doubles(hover, "d2U_dx2_s2", {n});
  f.curve.stable_1d = codes(read_doubles(hover, "stable_1d", {n}));
  f.curve.stability = codes(read_doubles(hover, "class", {n}));
  for (const SweepKind& kind : kSweeps) {
    if (h5::is_group(open.file, kind.group)) {
      f.sweeps.push_back(read_sweep(open.file, kind, n));
    }
  }
  return f;
}

}  // namespace

HoverFile read_hover_file(const std::string& path) {
  HoverFile f;
  read_hdf5_input(path, [&] { f = read_hover_contents(path); });
  return f;
}

std::vector<std::array<double, 2>> stable_ranges(const std::vector<double>& x_m,
                                                 const HoverCurveData& curve, bool three_d) {
  // Rebuilt as hover rows so the ranges are exactly those eglider hover prints.
  std::vector<HoverRow> rows;
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    HoverRow row{x_m[i], 0.0, 0.0, true, std::nullopt};
    if (curve.stability[i] >= 0) {
      HoverPoint point{};
      point.charge_to_mass_C_kg = curve.qm_C_kg[i];
      point.d2U_dx2_s2 = curve.d2U_dx2_s2[i];
      point.stable_1d = curve.stable_1d[i] == 1;
      point.stability.stability = static_cast<StabilityClass>(curve.stability[i]);
      row.hover = point;
    }
    rows.push_back(row);
  }
  return stable_ranges_m(rows, three_d);
}

nlohmann::ordered_json stable_ranges_json(const std::vector<std::array<double, 2>>& ranges) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& r : ranges)
    out.push_back({r[0], r[1]});
  return out;
}

}  // namespace eglider
