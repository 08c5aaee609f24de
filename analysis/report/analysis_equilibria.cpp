#include "analysis/report/analysis_equilibria.h"

#include <cmath>

#include "analysis/report/analysis_html.h"
#include "analysis/report/analysis_styles.h"
#include "analysis/report/plot/plot.h"
#include "analysis/report/report_html.h"
#include "host/base/errors.h"
#include "host/outputs/output_reader.h"

namespace eglider {
namespace {

constexpr hsize_t kMostEquilibria = 100000;

struct EquilibriumRow {
  double position_m[3];
  double altitude_m, charge_to_mass_C_kg, potential_m2_s2;
  double eigenvalues_s2[3];
  int equilibrium_class;
  bool stable_1d;
  std::string mode_type;
};

struct EquilibriaFile {
  AnalysisFileInfo info;
  std::string campaign, convention;
  std::vector<double> region_m, searched_qm;
  double body_radius_m;
  std::vector<EquilibriumRow> rows;
};

EquilibriaFile read_equilibria(const std::string& path) {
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
