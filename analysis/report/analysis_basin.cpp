#include "analysis/report/analysis_basin.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/report/analysis_html.h"
#include "analysis/report/analysis_styles.h"
#include "analysis/report/plot/plot.h"
#include "analysis/report/report_html.h"
#include "host/base/errors.h"
#include "host/outputs/basin_group_reader.h"

namespace eglider {
namespace {

constexpr hsize_t kMostDisplayNodes = 1024;  // per axis: beyond, every k-th pixel is shown

// Okabe-Ito by meaning, matching the campaign sections' outcome colours (report_html.h):
// held blue, impact vermillion, escape reddish purple; captured bluish green, other orange (it
// left the hold, like lost_hold), failed black (like nonfinite); the body grey.
plot::Color class_color(const std::string& name, std::size_t index) {
  struct Named {
    const char* name;
    plot::Color color;
  };
  static const Named kColors[] = {
      {"held", plot::okabe_ito(0)},   {"impact", plot::okabe_ito(3)},
      {"escape", plot::okabe_ito(4)}, {"captured", plot::okabe_ito(2)},
      {"other", plot::okabe_ito(1)},  {"failed", plot::okabe_ito(7)},
      {"inside_body", plot::kGrey},
  };
  for (const Named& named : kColors) {
    if (name == named.name) {
      return named.color;
    }
  }
  return plot::okabe_ito(index);
}

std::string display_name(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// The map's axes: exactly the cells of the pixels shown, so that circles reaching outside do not
// shrink the map; the height follows once the marks (and so the legend) are in.
void set_axes(const BasinFile& b, plot::Figure* figure) {
  figure->x.min = b.extent_m[0];
  figure->x.max = b.extent_m[1];
  figure->y.min = b.extent_m[2];
  figure->y.max = b.extent_m[3];
  figure->x.label = b.axis_names[0] + " [m]";
  figure->y.label = b.axis_names[1] + " [m]";
  figure->equal_aspect = true;
  figure->width_px = 760;
  figure->legend = plot::LegendPosition::kOutsideRight;
}

void fit_height(plot::Figure* figure) {
  fit_height_to_aspect(figure, *figure->x.max - *figure->x.min, *figure->y.max - *figure->y.min);
}

// How far the asteroid's section by the map's plane stays outside the map (m; <= 0: it reaches
// into the map); NaN when the plane misses the body or its radius is unknown.
double body_gap_m(const BasinFile& b) {
  const double offset = b.center_m[static_cast<std::size_t>(b.normal)];
  const double section = b.body_radius_m * b.body_radius_m - offset * offset;
  if (!(std::isfinite(section) && section > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // The map rectangle's nearest point to the body's centre, the origin of the plane's axes.
  const double u = std::clamp(0.0, b.extent_m[0], b.extent_m[1]);
  const double v = std::clamp(0.0, b.extent_m[2], b.extent_m[3]);
  return std::hypot(u, v) - std::sqrt(section);
}

// The hold sphere's and the asteroid's sections by the map's plane, to scale.
void add_outlines(const BasinFile& b, plot::Figure* figure) {
  const double offset = b.center_m[static_cast<std::size_t>(b.normal)];
  if (b.hold_center_m.size() == 3 && std::isfinite(b.hold_radius_m)) {
    const double d = b.hold_center_m[static_cast<std::size_t>(b.normal)] - offset;
    const double section = b.hold_radius_m * b.hold_radius_m - d * d;
    if (section > 0.0) {
      plot::CircleMark hold;
      hold.cx = b.hold_center_m[static_cast<std::size_t>(b.axes[0])];
      hold.cy = b.hold_center_m[static_cast<std::size_t>(b.axes[1])];
      hold.radius = std::sqrt(section);
      hold.dash = plot::Dash::kDashed;
      hold.width_px = 1.6;
      hold.label = "hold sphere (r = " + plot::format_number(b.hold_radius_m) + " m)";
      figure->marks.push_back(hold);
    }
  }
  const double gap = body_gap_m(b);
  if (std::isfinite(gap) && gap <= 0.0) {
    const double offset_body = b.center_m[static_cast<std::size_t>(b.normal)];
    plot::CircleMark body;
    body.radius = std::sqrt(b.body_radius_m * b.body_radius_m - offset_body * offset_body);
    body.width_px = 1.6;
    body.label = "asteroid (R = " + plot::format_number(b.body_radius_m) + " m)";
    figure->marks.push_back(body);
  }
}

// How many of the model's other equilibria the map shows: inside its extent and within the
// capture radius of its plane (the distance that makes a sample "captured").
struct ShownEquilibria {
  std::vector<double> x, y;
  std::vector<int> classes;
};

ShownEquilibria shown_equilibria(const BasinFile& b) {
  ShownEquilibria shown;
  const double offset = b.center_m[static_cast<std::size_t>(b.normal)];
  const double near = std::isfinite(b.capture_radius_m) ? b.capture_radius_m : 0.0;
  for (std::size_t k = 0; k < b.equilibria.size(); ++k) {
    const auto& p = b.equilibria[k];
    const double u = p[static_cast<std::size_t>(b.axes[0])];
    const double v = p[static_cast<std::size_t>(b.axes[1])];
    const bool in_extent =
        u >= b.classes.x_first - b.pixel_m[0] / 2 && u <= b.classes.x_last + b.pixel_m[0] / 2 &&
        v >= b.classes.y_first - b.pixel_m[1] / 2 && v <= b.classes.y_last + b.pixel_m[1] / 2;
    if (in_extent && std::abs(p[static_cast<std::size_t>(b.normal)] - offset) <= near) {
      shown.x.push_back(u);
      shown.y.push_back(v);
      shown.classes.push_back(b.equilibrium_classes[k]);
    }
  }
  return shown;
}

plot::Figure class_figure(const BasinFile& b, const ShownEquilibria& shown) {
  plot::Figure figure;
  figure.title = "Basin classes, " + b.axis_names[0] + "-" + b.axis_names[1] + " plane";
  set_axes(b, &figure);
  plot::CategoryMapMark map;
  map.grid = grid_samples(b.classes);
  map.category_colors.clear();
  for (std::size_t k = 0; k < b.class_names.size(); ++k) {
    map.category_colors.push_back(class_color(b.class_names[k], k));
    map.category_labels.push_back(display_name(b.class_names[k]) + " (" +
                                  std::to_string(b.counts[k]) + ")");
  }
  figure.marks.push_back(map);
  add_outlines(b, &figure);
  if (b.hold_center_m.size() == 3) {
    plot::MarkerMark target;
    target.x = {b.hold_center_m[static_cast<std::size_t>(b.axes[0])]};
    target.y = {b.hold_center_m[static_cast<std::size_t>(b.axes[1])]};
    target.shape = plot::MarkerShape::kPlus;
    target.color = plot::kBlack;
    target.size_px = 12.0;
    target.label = "hold centre";
    figure.marks.push_back(target);
  }
  // Only the classes present: most maps show none of the model's other equilibria.
  for (plot::MarkerMark& m : equilibrium_markers(shown.x, shown.y, shown.classes)) {
    if (!m.x.empty()) {
      m.label = "other equilibrium: " + m.label;
      figure.marks.push_back(std::move(m));
    }
  }
  fit_height(&figure);
  return figure;
}

plot::Figure hold_time_figure(const BasinFile& b) {
  plot::Figure figure;
  figure.title = "Hold time, " + b.axis_names[0] + "-" + b.axis_names[1] + " plane";
  set_axes(b, &figure);
  plot::HeatMapMark map;
  map.grid = grid_samples(b.hold_time_h);
  map.value_min = 0.0;
  if (std::isfinite(b.duration_s) && b.duration_s > 0.0) {
    map.value_max = b.duration_s / 3600.0;
  }
  map.nan_color = plot::kGrey;
  map.colorbar_label = "hold time [h]";
  figure.marks.push_back(map);
  add_outlines(b, &figure);
  fit_height(&figure);
  return figure;
}

struct BasinOutput {
  std::string html;
  nlohmann::ordered_json numbers;
};

BasinOutput basin_output(const std::string& path) {
  BasinFile b;
  try {
    b = read_basin(path, kMostDisplayNodes);
  } catch (const InputError& e) {
    throw InputError("'" + path + "': " + e.what());
  }
  const ShownEquilibria shown = shown_equilibria(b);
  const long long total = static_cast<long long>(b.rows * b.columns);
  std::vector<std::vector<std::string>> rows;
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  nlohmann::ordered_json fractions = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < b.class_names.size(); ++k) {
    const double fraction = static_cast<double>(b.counts[k]) / static_cast<double>(total);
    rows.push_back(
        {display_name(b.class_names[k]), std::to_string(b.counts[k]), report::percent(fraction)});
    counts[b.class_names[k]] = b.counts[k];
    fractions[b.class_names[k]] = fraction;
  }
  rows.push_back({"total", std::to_string(total), "100 %"});

  const std::string duration_h =
      std::isfinite(b.duration_s) ? plot::format_number(b.duration_s / 3600.0) : "n/a";
  std::string class_caption =
      "Each pixel is one start at rest at its centre (" + std::to_string(b.columns) + " x " +
      std::to_string(b.rows) + " pixels of " + plot::format_number(b.pixel_m[0]) + " x " +
      plot::format_number(b.pixel_m[1]) + " m), propagated for " + duration_h +
      " h and classified: held (inside the hold sphere for the whole duration), impact, escape, "
      "captured (ended within " +
      report::number(b.capture_radius_m) +
      " m of another equilibrium), other (left the hold and ended elsewhere), failed (a "
      "numerical end), inside body. Dashed circle: the hold sphere, to scale. Markers: the hold "
      "centre and the model's other equilibria within the capture radius of the plane (" +
      std::to_string(shown.x.size()) + " of " + std::to_string(b.equilibria.size()) + ").";
  const double gap = body_gap_m(b);
  if (gap <= 0.0) {
    class_caption += " Solid circle: the asteroid, to scale.";
  } else if (gap > 0.0) {
    class_caption += " The asteroid (R = " + report::number(b.body_radius_m) +
                     " m, centred at the origin) lies outside the map, " + report::number(gap, 3) +
                     " m beyond its nearest edge.";
  }
  if (!b.note.empty()) {
    class_caption += " From the file: " + b.note + ".";
  }
  if (b.stride > 1) {
    class_caption += " Shown at one pixel in " + std::to_string(b.stride) + " along each axis.";
  }
  const std::string hold_caption =
      "Time to the first exit from the hold sphere, in hours, censored at the duration (" +
      duration_h +
      " h: the brightest colour means held throughout). Grey: inside "
      "the body.";

  BasinOutput out;
  const auto held = std::find(b.class_names.begin(), b.class_names.end(), "held");
  const long long held_count =
      held == b.class_names.end()
          ? 0
          : b.counts[static_cast<std::size_t>(held - b.class_names.begin())];
  out.html =
      provenance_html(b.info) +
      report::paragraph(
          "Campaign " + b.campaign + ": " + std::to_string(held_count) + " of " +
          std::to_string(total) + " starts held (" +
          report::percent(static_cast<double>(held_count) / static_cast<double>(total)) + ").") +
      report::figure(class_figure(b, shown), class_caption) +
      report::figure(hold_time_figure(b), hold_caption) +
      report::render_table({"Basin classes of " + b.campaign,
                            {"class", "pixels", "fraction"},
                            rows,
                            {false, true, true}});
  out.numbers = {{"file", path},
                 {"campaign", b.campaign},
                 {"plane", b.plane},
                 {"center_m", b.center_m},
                 {"resolution", {b.columns, b.rows}},
                 {"pixel_m", {b.pixel_m[0], b.pixel_m[1]}},
                 {"display_stride", b.stride},
                 {"duration_s", b.duration_s},
                 {"hold_center_m", b.hold_center_m},
                 {"hold_radius_m", b.hold_radius_m},
                 {"body_radius_m", b.body_radius_m},
                 {"capture_radius_m", b.capture_radius_m},
                 {"pixels", total},
                 {"class_counts", counts},
                 {"class_fractions", fractions},
                 {"equilibria_shown", shown.x.size()},
                 {"equilibria_total", b.equilibria.size()},
                 {"field_synthetic", b.info.field_synthetic}};
  return out;
}

}  // namespace

ReportSection basin_section(const std::vector<std::string>& paths) {
  ReportSection section;
  section.id = "basin";
  section.title = "Equilibrium basins";
  section.numbers = {{"maps", nlohmann::ordered_json::array()}};
  for (const std::string& path : paths) {
    BasinOutput out = basin_output(path);
    section.html += out.html;
    section.numbers["maps"].push_back(std::move(out.numbers));
  }
  return section;
}

}  // namespace eglider
