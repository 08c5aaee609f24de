#include "analysis/report/analysis_hover.h"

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

// A log axis for |d2U/dx2| once its finite magnitudes spread over more than this factor: the
// sheath's curvature is 1e4 times the far field's.
constexpr double kLogSpread = 100.0;

plot::Figure qm_figure(const HoverFile& f) {
  plot::Figure figure;
  figure.title = "Charge-to-mass ratio that hovers on the sub-solar line";
  figure.x.label = "x [m] (y = z = 0)";
  figure.y.label = "Q/M [C/kg]";
  figure.x.min = f.x_m.front();
  figure.x.max = f.x_m.back();
  figure.width_px = 860;
  figure.height_px = 400;
  figure.legend = plot::LegendPosition::kOutsideRight;
  std::vector<double> x = f.x_m;
  std::vector<double> y = f.curve.qm_C_kg;
  break_across_body(&x, &y);
  plot::LineMark line;
  line.x = x;
  line.y = y;
  line.color = plot::kGrey;
  line.width_px = 1.0;
  line.label = "Q/M (gap: none hovers)";
  figure.marks.push_back(line);
  std::vector<double> px, py;
  std::vector<int> classes;
  for (std::size_t i = 0; i < f.x_m.size(); ++i) {
    if (std::isfinite(f.curve.qm_C_kg[i])) {
      px.push_back(f.x_m[i]);
      py.push_back(f.curve.qm_C_kg[i]);
      classes.push_back(f.curve.stability[i]);
    }
  }
  for (plot::MarkerMark& m : equilibrium_markers(px, py, classes)) {
    m.size_px = 5.0;
    // Hundreds of points along a curve: outlined triangles would read as a black line.
    if (m.shape == plot::MarkerShape::kTriangleUp) {
      m.shape = plot::MarkerShape::kCross;
    }
    figure.marks.push_back(std::move(m));
  }
  if (px.empty()) {
    plot::TextMark none;
    none.x = (f.x_m.front() + f.x_m.back()) / 2;
    none.y = 0.0;
    none.anchor = plot::TextAnchor::kMiddle;
    none.text = "no Q/M hovers anywhere on this range (E_x = 0 or outside the field)";
    figure.marks.push_back(none);
  }
  return figure;
}

struct CurvatureFigure {
  plot::Figure figure;
  bool log;
};

CurvatureFigure curvature_figure(const HoverFile& f) {
  double lo = INFINITY, hi = 0.0;
  for (double v : f.curve.d2U_dx2_s2) {
    if (std::isfinite(v) && v != 0.0) {
      lo = std::min(lo, std::abs(v));
      hi = std::max(hi, std::abs(v));
    }
  }
  CurvatureFigure out;
  out.log = hi > 0.0 && hi / lo > kLogSpread;
  plot::Figure& figure = out.figure;
  figure.title = out.log ? "Curvature along x at the hover Q/M, |d²U/dx²|"
                         : "Curvature along x at the hover Q/M, d²U/dx²";
  figure.x.label = "x [m] (y = z = 0)";
  figure.y.label = out.log ? "|d²U/dx²| [s⁻²]" : "d²U/dx² [s⁻²]";
  figure.y.scale = out.log ? plot::ScaleKind::kLog : plot::ScaleKind::kLinear;
  figure.x.min = f.x_m.front();
  figure.x.max = f.x_m.back();
  figure.width_px = 860;
  figure.height_px = 360;
  figure.legend = plot::LegendPosition::kOutsideRight;
  std::vector<double> x = f.x_m;
  std::vector<double> y = f.curve.d2U_dx2_s2;
  if (out.log) {
    std::transform(y.begin(), y.end(), y.begin(), [](double v) { return std::abs(v); });
  }
  break_across_body(&x, &y);
  plot::LineMark line;
  line.x = x;
  line.y = y;
  line.color = plot::kGrey;
  line.width_px = 1.0;
  figure.marks.push_back(line);
  if (!out.log) {
    plot::LineMark zero;
    zero.x = {f.x_m.front(), f.x_m.back()};
    zero.y = {0.0, 0.0};
    zero.color = plot::kBlack;
    zero.width_px = 0.8;
    zero.dash = plot::Dash::kDashed;
    figure.marks.push_back(zero);
  }
  plot::MarkerMark stable, unstable;
  stable.shape = plot::MarkerShape::kCircle;
  stable.color = plot::okabe_ito(2);
  stable.size_px = 5.0;
  unstable.shape = plot::MarkerShape::kCross;
  unstable.color = plot::okabe_ito(3);
  unstable.size_px = 5.0;
  for (std::size_t i = 0; i < f.x_m.size(); ++i) {
    const double v = f.curve.d2U_dx2_s2[i];
    if (!std::isfinite(v)) {
      continue;
    }
    plot::MarkerMark& m = f.curve.stable_1d[i] == 1 ? stable : unstable;
    m.x.push_back(f.x_m[i]);
    m.y.push_back(out.log ? std::abs(v) : v);
  }
  stable.label = "d²U/dx² > 0: stable in 1-D (" + std::to_string(stable.x.size()) + ")";
  unstable.label = "d²U/dx² ≤ 0: unstable in 1-D (" + std::to_string(unstable.x.size()) + ")";
  figure.marks.push_back(stable);
  figure.marks.push_back(unstable);
  return out;
}

struct HoverOutput {
  std::string html;
  nlohmann::ordered_json numbers;
};

HoverOutput hover_output(const std::string& path) {
  HoverFile f;
  try {
    f = read_hover_file(path);
  } catch (const InputError& e) {
    throw InputError("'" + path + "': " + e.what());
  }
  long long defined = 0;
  long long by_class[kEquilibriumClassCount] = {0, 0, 0};
  for (std::size_t i = 0; i < f.x_m.size(); ++i) {
    defined += std::isfinite(f.curve.qm_C_kg[i]);
    if (f.curve.stability[i] >= 0 && f.curve.stability[i] < kEquilibriumClassCount) {
      ++by_class[f.curve.stability[i]];
    }
  }
  const auto ranges_1d = stable_ranges(f.x_m, f.curve, false);
  const auto ranges_3d = stable_ranges(f.x_m, f.curve, true);
  const CurvatureFigure curvature = curvature_figure(f);

  const std::string range_text = "x from " + report::number(f.x_m.front()) + " to " +
                                 report::number(f.x_m.back()) + " m, " +
                                 std::to_string(f.x_m.size()) + " points";
  HoverOutput out;
  out.html =
      provenance_html(f.info) +
      report::paragraph("Campaign " + f.campaign_name + ", " + range_text +
                        ". Hover condition: " + f.hover_condition + ".") +
      report::paragraph(
          "Stable ranges (consecutive stable points, never across the body): in "
          "1-D (d²U/dx² > 0) " +
              ranges_text(ranges_1d) + "; in 3-D (class stable) " + ranges_text(ranges_3d) + ".",
          "ranges") +
      report::figure(qm_figure(f),
                     "Q/M = -(3 N² x + a_g,x + a_p,x) / E_x at each x of the sub-solar line (study "
                     "eq. 43/47), " +
                         std::to_string(defined) + " of " + std::to_string(f.x_m.size()) +
                         " points defined; gaps where no Q/M hovers (E_x = 0 or outside the "
                         "field's domain) and across the body. Markers: the 3-D class of the "
                         "point at that Q/M (Hessian with Coriolis): white discs stable, orange "
                         "diamonds gyroscopically stable, vermillion crosses unstable.") +
      report::figure(
          curvature.figure,
          std::string(curvature.log ? "|d²U/dx²| on a log axis (its values span more than a "
                                      "factor 100), "
                                    : "d²U/dx², ") +
              "the Hessian's xx entry at the hover Q/M (eq. 46): the study's 1-D test "
              "is d²U/dx² > 0 (green discs); crosses fail it. The 3-D class can "
              "still be unstable where the 1-D test passes (lateral curvatures).");
  out.numbers = {{"file", path},
                 {"campaign", f.campaign_name},
                 {"x_from_m", f.x_m.front()},
                 {"x_to_m", f.x_m.back()},
                 {"points", f.x_m.size()},
                 {"points_defined", defined},
                 {"points_stable", by_class[0]},
                 {"points_gyroscopically_stable", by_class[1]},
                 {"points_unstable", by_class[2]},
                 {"stable_ranges_1d_m", stable_ranges_json(ranges_1d)},
                 {"stable_ranges_3d_m", stable_ranges_json(ranges_3d)},
                 {"curvature_axis", curvature.log ? "log |d2U/dx2|" : "linear"},
                 {"hover_condition", f.hover_condition},
                 {"potential_convention", f.potential_convention},
                 {"field_synthetic", f.info.field_synthetic}};
  return out;
}

}  // namespace

ReportSection hover_section(const std::vector<std::string>& paths) {
  ReportSection section;
  section.id = "hover";
  section.title = "Hovering on the sub-solar line";
  section.numbers = {{"curves", nlohmann::ordered_json::array()}};
  for (const std::string& path : paths) {
    HoverOutput out = hover_output(path);
    section.html += out.html;
    section.numbers["curves"].push_back(std::move(out.numbers));
  }
  return section;
}

}  // namespace eglider
