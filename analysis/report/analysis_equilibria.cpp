#include "analysis/report/analysis_equilibria.h"

#include <cmath>

#include "analysis/report/analysis_html.h"
#include "analysis/report/analysis_styles.h"
#include "analysis/report/plot/plot.h"
#include "analysis/report/report_html.h"
#include "host/base/errors.h"
#include "host/outputs/equilibria_file_reader.h"

namespace eglider {
namespace {

// The equilibria projected on a plane of RIC axes a0, a1, with the asteroid's outline.
plot::Figure projection(const EquilibriaFile& f, int a0, int a1) {
  static const char* kAxis[3] = {"x", "y", "z"};
  plot::Figure figure;
  figure.title =
      std::string("Equilibria projected on the ") + kAxis[a0] + "-" + kAxis[a1] + " plane";
  figure.x.label = std::string(kAxis[a0]) + " [m]";
  figure.y.label = std::string(kAxis[a1]) + " [m]";
  figure.equal_aspect = true;
  figure.width_px = a0 == 0 ? 760 : 560;
  figure.legend = plot::LegendPosition::kOutsideRight;
  if (std::isfinite(f.body_radius_m) && f.body_radius_m > 0.0) {
    plot::CircleMark body;
    body.radius = f.body_radius_m;
    body.fill = plot::kGrey;
    body.label = "asteroid (R = " + plot::format_number(f.body_radius_m) + " m)";
    figure.marks.push_back(body);
  }
  std::vector<double> x, y;
  std::vector<int> classes;
  for (const EquilibriumRow& r : f.rows) {
    x.push_back(r.position_m[a0]);
    y.push_back(r.position_m[a1]);
    classes.push_back(r.equilibrium_class);
  }
  for (plot::MarkerMark& m : equilibrium_markers(x, y, classes)) {
    figure.marks.push_back(std::move(m));
  }
  if (f.region_m.size() == 6) {
    figure.x.min = f.region_m[2 * a0];
    figure.x.max = f.region_m[2 * a0 + 1];
    figure.y.min = f.region_m[2 * a1];
    figure.y.max = f.region_m[2 * a1 + 1];
    fit_height_to_aspect(&figure, *figure.x.max - *figure.x.min, *figure.y.max - *figure.y.min);
  } else {
    figure.height_px = 400;
  }
  return figure;
}

struct EquilibriaOutput {
  std::string html;
  nlohmann::ordered_json numbers;
};

EquilibriaOutput equilibria_output(const std::string& path) {
  EquilibriaFile f;
  try {
    f = read_equilibria(path);
  } catch (const InputError& e) {
    throw InputError("'" + path + "': " + e.what());
  }
  long long counts[kEquilibriumClassCount] = {0, 0, 0};
  // A Q/M column only when the table holds several; otherwise the summary states it.
  const bool qm_column = f.searched_qm.size() > 1;
  std::vector<std::vector<std::string>> rows;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const EquilibriumRow& r : f.rows) {
    if (r.equilibrium_class >= 0 && r.equilibrium_class < kEquilibriumClassCount) {
      ++counts[r.equilibrium_class];
    }
    std::vector<std::string> row = {report::number(r.position_m[0], 7),
                                    report::number(r.position_m[1], 7),
                                    report::number(r.position_m[2], 7),
                                    report::number(r.altitude_m, 5),
                                    report::number(r.potential_m2_s2, 6),
                                    class_display_name(r.equilibrium_class),
                                    r.mode_type,
                                    r.stable_1d ? "yes" : "no",
                                    report::number(r.eigenvalues_s2[0], 4) + ", " +
                                        report::number(r.eigenvalues_s2[1], 4) + ", " +
                                        report::number(r.eigenvalues_s2[2], 4)};
    if (qm_column) {
      row.insert(row.begin() + 4, report::number(r.charge_to_mass_C_kg, 6));
    }
    rows.push_back(std::move(row));
    list.push_back({{"position_m", {r.position_m[0], r.position_m[1], r.position_m[2]}},
                    {"altitude_m", r.altitude_m},
                    {"charge_to_mass_C_kg", r.charge_to_mass_C_kg},
                    {"U_m2_s2", r.potential_m2_s2},
                    {"class", class_display_name(r.equilibrium_class)},
                    {"mode_type", r.mode_type},
                    {"stable_1d", r.stable_1d},
                    {"hessian_eigenvalues_s2",
                     {r.eigenvalues_s2[0], r.eigenvalues_s2[1], r.eigenvalues_s2[2]}}});
  }
  std::string qm_text;
  for (double qm : f.searched_qm) {
    qm_text += (qm_text.empty() ? "" : ", ") + plot::format_number(qm, 6);
  }
  std::string region_text;
  if (f.region_m.size() == 6) {
    region_text = "x [" + report::number(f.region_m[0]) + ", " + report::number(f.region_m[1]) +
                  "], y [" + report::number(f.region_m[2]) + ", " + report::number(f.region_m[3]) +
                  "], z [" + report::number(f.region_m[4]) + ", " + report::number(f.region_m[5]) +
                  "] m";
  }
  const std::string summary =
      "Campaign " + f.campaign + ", Q/M = " + qm_text + " C/kg, searched in " + region_text + ": " +
      std::to_string(f.rows.size()) + " equilibria, " + std::to_string(counts[0]) + " stable, " +
      std::to_string(counts[1]) + " gyroscopically stable, " + std::to_string(counts[2]) +
      " unstable. Convention: " + f.convention + ".";
  const std::string caption_end =
      " Markers by class: stable (H positive definite), gyroscopically stable (held by "
      "Coriolis, linearly only), unstable. Grey disc: the asteroid to scale.";
  std::vector<std::string> header = {"x [m]",        "y [m]",      "z [m]",
                                     "altitude [m]", "U [m²/s²]",  "class",
                                     "mode type",    "1-D stable", "Hessian eigenvalues [s⁻²]"};
  std::vector<bool> numeric = {true, true, true, true, true, false, false, false, false};
  if (qm_column) {
    header.insert(header.begin() + 4, "Q/M [C/kg]");
    numeric.insert(numeric.begin() + 4, true);
  }
  EquilibriaOutput out;
  // The table can run to a hundred rows: smaller type, one line per row.
  out.html =
      provenance_html(f.info) + report::paragraph(summary) + "<div class=\"figure-row\">" +
      report::figure(projection(f, 0, 1),
                     "Equilibria (grad U = 0) of the search box, projected on the x-y "
                     "plane." +
                         std::string(caption_end)) +
      report::figure(projection(f, 1, 2),
                     "The same equilibria projected on the y-z plane, seen from the Sun." +
                         std::string(caption_end)) +
      "</div>\n<div style=\"font-size: 0.85em; white-space: nowrap; overflow-x: auto\">" +
      (rows.empty() ? report::paragraph("No equilibrium in the searched box.")
                    : report::render_table({"Equilibria of " + f.campaign + " (" +
                                                std::to_string(f.rows.size()) +
                                                "); 1-D stable: the study's test d²U/dx² > 0; "
                                                "Hessian eigenvalues of grad grad U, ascending",
                                            header, rows, numeric})) +
      "</div>\n";
  out.numbers = {{"file", path},
                 {"campaign", f.campaign},
                 {"searched_charge_to_mass_C_kg", f.searched_qm},
                 {"region_m", f.region_m},
                 {"convention", f.convention},
                 {"field_synthetic", f.info.field_synthetic},
                 {"count", f.rows.size()},
                 {"count_stable", counts[0]},
                 {"count_gyroscopically_stable", counts[1]},
                 {"count_unstable", counts[2]},
                 {"equilibria", list}};
  return out;
}

}  // namespace

ReportSection equilibria_section(const std::vector<std::string>& paths) {
  ReportSection section;
  section.id = "equilibria";
  section.title = "Equilibria";
  section.numbers = {{"tables", nlohmann::ordered_json::array()}};
  for (const std::string& path : paths) {
    EquilibriaOutput out = equilibria_output(path);
    section.html += out.html;
    section.numbers["tables"].push_back(std::move(out.numbers));
  }
  return section;
}

}  // namespace eglider
