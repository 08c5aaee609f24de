#include "analysis/report/analysis_sweeps.h"

#include <algorithm>
#include <cmath>

#include "analysis/report/analysis_html.h"
#include "analysis/report/analysis_styles.h"
#include "analysis/report/plot/plot.h"
#include "analysis/report/report_html.h"
#include "host/base/errors.h"
#include "host/outputs/hover_file_reader.h"

namespace eglider {
namespace {

// A log y axis once the normalised ratios spread over more than this factor (the radius sweep
// grows as R^2: 1256 at 10 m).
constexpr double kLogSpread = 20.0;

std::string symbol_of(const HoverSweepData& sweep) {
  return sweep.name == "radius" ? "R" : "d";
}

std::string value_text(const HoverSweepData& sweep, double value) {
  return symbol_of(sweep) + " = " + plot::format_number(value, 4) + " " + sweep.unit;
}

bool is_campaign_value(const HoverSweepData& sweep, double value) {
  return std::abs(value - sweep.campaign_value) <= 1e-12 * std::abs(sweep.campaign_value);
}

struct SweepFigure {
  plot::Figure figure;
  bool log;
};

SweepFigure sweep_figure(const HoverFile& f, const HoverSweepData& sweep) {
  double lo = INFINITY, hi = 0.0;
  for (const std::vector<double>& row : sweep.qm_normalized) {
    for (double v : row) {
      if (std::isfinite(v) && v > 0.0) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  SweepFigure out;
  out.log = hi > 0.0 && hi / lo > kLogSpread;
  plot::Figure& figure = out.figure;
  figure.title = sweep.name == "radius"
                     ? "Hover |Q/M| against spacecraft radius (study Fig. 12)"
                     : "Hover |Q/M| against heliocentric distance (study Fig. 15)";
  figure.x.label = "x [m] (y = z = 0)";
  figure.y.label = "|Q/M| / |Q/M(" + value_text(sweep, sweep.campaign_value) + ")|";
  figure.y.scale = out.log ? plot::ScaleKind::kLog : plot::ScaleKind::kLinear;
  figure.x.min = f.x_m.front();
  figure.x.max = f.x_m.back();
  figure.width_px = 860;
  figure.height_px = 400;
  figure.legend = plot::LegendPosition::kOutsideRight;
  const plot::Dash dashes[] = {plot::Dash::kSolid, plot::Dash::kDashed, plot::Dash::kDotted};
  for (std::size_t v = 0; v < sweep.values.size(); ++v) {
    plot::LineMark line;
    line.x = f.x_m;
    line.y = sweep.qm_normalized[v];
    break_across_body(&line.x, &line.y);
    line.color = plot::okabe_ito(v);
    line.dash = dashes[(v / plot::kOkabeItoCount) % 3];
    line.width_px = 1.6;
    line.label = value_text(sweep, sweep.values[v]) +
                 (is_campaign_value(sweep, sweep.values[v]) ? " (campaign)" : "");
    figure.marks.push_back(line);
  }
  return out;
}

struct SweepOutput {
  std::string html;
  nlohmann::ordered_json numbers;
};

SweepOutput sweep_output(const HoverFile& f, const HoverSweepData& sweep) {
  const SweepFigure figure = sweep_figure(f, sweep);
  std::vector<std::vector<std::string>> model_rows, range_rows;
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (std::size_t v = 0; v < sweep.values.size(); ++v) {
    double lo = NAN, hi = NAN;
    for (double r : sweep.qm_normalized[v]) {
      if (std::isfinite(r)) {
        lo = std::isnan(lo) ? r : std::min(lo, r);
        hi = std::isnan(hi) ? r : std::max(hi, r);
      }
    }
    const auto ranges_1d = stable_ranges(f.x_m, sweep.curves[v], false);
    const auto ranges_3d = stable_ranges(f.x_m, sweep.curves[v], true);
    const std::string value = plot::format_number(sweep.values[v], 4) +
                              (is_campaign_value(sweep, sweep.values[v]) ? " (campaign)" : "");
    model_rows.push_back({value, report::number(sweep.mean_motion_rad_s[v], 6),
                          report::number(sweep.srp_acceleration_m_s2[v], 6), report::number(lo, 4),
                          report::number(hi, 4)});
    range_rows.push_back({value, ranges_text(ranges_1d), ranges_text(ranges_3d)});
    curves.push_back({{"value", sweep.values[v]},
                      {"mean_motion_rad_s", sweep.mean_motion_rad_s[v]},
                      {"srp_acceleration_m_s2", sweep.srp_acceleration_m_s2[v]},
                      {"qm_normalized_min", lo},
                      {"qm_normalized_max", hi},
                      {"stable_ranges_1d_m", stable_ranges_json(ranges_1d)},
                      {"stable_ranges_3d_m", stable_ranges_json(ranges_3d)}});
  }
  const std::string what = sweep.name == "radius" ? "spacecraft radius" : "heliocentric distance";
  const std::string column = symbol_of(sweep) + " [" + sweep.unit + "]";
  SweepOutput out;
  out.html = report::figure(
                 figure.figure,
                 "|Q/M| that hovers at each x for each " + what + ", divided by the campaign's (" +
                     value_text(sweep, sweep.campaign_value) + ") at the same x" +
                     (figure.log ? " (log axis: the ratios span more than a factor 20)" : "") +
                     "; gaps where either is undefined. Held fixed: " + sweep.held_fixed + ".") +
             report::render_table({"Sweep over the " + what +
                                       ": the model at each value and the range "
                                       "of the normalised |Q/M|",
                                   {column, "N [rad/s]", "a_p [m/s²]", "min ratio", "max ratio"},
                                   model_rows,
                                   {true, true, true, true, true}}) +
             report::render_table({"Stable ranges on the sub-solar line at each " + what,
                                   {column, "stable in 1-D (d²U/dx² > 0)", "stable in 3-D"},
                                   range_rows,
                                   {true, false, false}});
  out.numbers = {{"parameter", sweep.name},
                 {"unit", sweep.unit},
                 {"campaign_value", sweep.campaign_value},
                 {"held_fixed", sweep.held_fixed},
                 {"log_axis", figure.log},
                 {"curves", curves}};
  return out;
}

}  // namespace

ReportSection sweeps_section(const std::vector<std::string>& paths) {
  ReportSection section;
  section.id = "sweeps";
  section.title = "Hover sensitivity sweeps";
  section.numbers = {{"files", nlohmann::ordered_json::array()}};
  for (const std::string& path : paths) {
    HoverFile f;
    try {
      f = read_hover_file(path);
    } catch (const InputError& e) {
      throw InputError("'" + path + "': " + e.what());
    }
    section.html += provenance_html(f.info);
    nlohmann::ordered_json sweeps = nlohmann::ordered_json::array();
    for (const HoverSweepData& sweep : f.sweeps) {
      SweepOutput out = sweep_output(f, sweep);
      section.html += out.html;
      sweeps.push_back(std::move(out.numbers));
    }
    section.numbers["files"].push_back({{"file", path}, {"sweeps", sweeps}});
  }
  return section;
}

}  // namespace eglider
