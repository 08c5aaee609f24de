#include "host/outputs/hover_file.h"

#include <fmt/format.h>

#include <limits>
#include <optional>

#include "analysis/analysis_model.h"
#include "build_info.h"
#include "host/base/atomic_file.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/model/spacecraft_charge.h"

namespace eglider {
namespace {

constexpr const char* kHoverCondition =
    "on y = z = 0: Q/M = -(3 N^2 x + a_g,x + a_p,x) / E_x (study eq. 43/47); stable_1d: d2U/dx2 "
    "> 0 at that Q/M (eq. 45-46); class: the 3-D classification of grad grad U with Coriolis "
    "(docs/analysis.md)";
constexpr const char* kClassNames = "stable,gyroscopically_stable,unstable";

// The sweeps' plasma: held (the study's assumption) or regenerated at each swept distance.
bool plasma_rescaled(const HoverReport& r) {
  return r.settings.field.plasma_scaling == PlasmaScalingChoice::kSolarWind;
}

std::string held_fixed(HoverSweepParameter parameter, const HoverReport& r) {
  if (parameter == HoverSweepParameter::kRadius) {
    return "spacecraft mass, optical coefficients and charge (a point at the centre of mass); "
           "the body, its orbit and the plasma field. Only the SRP area pi R^2 changes: a_p ~ "
           "R^2 (the study's Table 3 sweep)";
  }
  const std::string orbit =
      "The SRP flux scales as 1/d^2 and N follows Kepler's third law from the campaign's N: N(d) "
      "= N (a/d)^(3/2) (the study's Table 4 sweep)";
  if (!plasma_rescaled(r)) {
    return "the plasma field (E and phi unchanged: the study's assumption; how the solar wind "
           "and the photoelectron sheath change with distance is not modelled), the spacecraft "
           "and the body. " +
           orbit;
  }
  return fmt::format(
      "the spacecraft and the body. The plasma field is NOT held: the synthetic model is "
      "generated again at each distance from its parameters taken as the plasma at 1 AU and "
      "scaled by solar-wind laws (plasma_scaling = \"solar-wind\": densities ~ d^-2, T_e ~ "
      "d^-{}, T_pe constant; each curve's plasma_scaling lists the factors). {}",
      r.settings.field.electron_temperature_exponent, orbit);
}

// The sweep's plasma choice, in every output.
nlohmann::ordered_json plasma_scaling_json(const HoverReport& r) {
  if (!plasma_rescaled(r)) {
    return {{"law", "none"},
            {"note",
             "the plasma field is the campaign's at every swept distance (the study's "
             "assumption)"}};
  }
  return {{"law", "solar-wind"},
          {"electron_temperature_exponent", r.settings.field.electron_temperature_exponent},
          {"note",
           "the synthetic model is generated again at each swept distance; the "
           "campaign's own curve uses the campaign's distance"}};
}

const char* sweep_unit(HoverSweepParameter parameter) {
  return parameter == HoverSweepParameter::kRadius ? "m" : "AU";
}

const char* undefined_note(const HoverRow& row) {
  return row.inside_field_domain ? "E_x = 0: no charge hovers here"
                                 : "outside the field's domain: no Q/M defined";
}

nlohmann::ordered_json row_json(const HoverRow& row) {
  nlohmann::ordered_json j;
  j["x"] = row.x_m;
  const auto& h = row.hover;
  j["qm"] = h ? nlohmann::ordered_json(h->charge_to_mass_C_kg) : nullptr;
  j["E_x"] = row.inside_field_domain ? nlohmann::ordered_json(row.e_x_V_m) : nullptr;
  j["qm_E_x_needed"] = row.needed_electric_acceleration_m_s2;
  j["d2U_dx2"] = h ? nlohmann::ordered_json(h->d2U_dx2_s2) : nullptr;
  j["stable_1d"] = h ? nlohmann::ordered_json(h->stable_1d) : nullptr;
  j["class"] = h ? nlohmann::ordered_json(stability_class_name(h->stability.stability)) : nullptr;
  j["mode_type"] = h ? nlohmann::ordered_json(h->stability.mode_type) : nullptr;
  j["hessian_eigenvalues"] =
      h ? nlohmann::ordered_json(h->stability.hessian_eigenvalues_s2) : nullptr;
  j["inside_field_domain"] = row.inside_field_domain;
  if (!h)
    j["note"] = undefined_note(row);
  return j;
}

nlohmann::ordered_json ranges_json(const std::vector<HoverRow>& rows) {
  return {{"stable_1d", stable_ranges_m(rows, false)}, {"stable_3d", stable_ranges_m(rows, true)}};
}

nlohmann::ordered_json sweep_json(const HoverSweepResult& sweep) {
  const bool distance = sweep.parameter == HoverSweepParameter::kDistance;
  const char* name = hover_sweep_name(sweep.parameter);
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (const HoverSweepCurve& curve : sweep.curves) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (size_t i = 0; i < curve.rows.size(); ++i) {
      nlohmann::ordered_json row = row_json(curve.rows[i]);
      row[name] = curve.value;
      const auto& normalized = curve.qm_normalized[i];
      row["qm_normalized"] = normalized ? nlohmann::ordered_json(*normalized) : nullptr;
      rows.push_back(row);
    }
    nlohmann::ordered_json entry{{name, curve.value},
                                 {"mean_motion_rad_s", curve.mean_motion_rad_s},
                                 {"srp_acceleration_m_s2", curve.srp_acceleration_m_s2}};
    if (distance) {
      entry["plasma_scaling"] =
          curve.plasma_scaling.is_null() ? nlohmann::ordered_json("none") : curve.plasma_scaling;
    }
    entry["stable_ranges"] = ranges_json(curve.rows);
    entry["rows"] = rows;
    curves.push_back(entry);
  }
  return {{"campaign_value", sweep.campaign_value}, {"curves", curves}};
}

}  // namespace

const char* hover_sweep_name(HoverSweepParameter parameter) {
  return choice_name(kHoverSweepNames, parameter).data();
}

nlohmann::ordered_json hover_json(const HoverReport& r) {
  const DynamicsModel& d = r.model.dynamics;
  nlohmann::ordered_json json;
  json["eglider_version"] = build_info::kVersion;
  json["git_sha"] = build_info::kGitSha;
  json["campaign"] = {{"name", r.settings.campaign.name}, {"file", r.settings.source_path}};
  json["field"] = describe_field(r.settings.field, r.model.field.data.get());
  json["frame"] = "RIC (+x radial away from the Sun, +y along-track, +z orbit normal)";
  json["potential_convention"] = kPotentialConvention;
  json["gravity"] = r.model.gravity;
  json["hover_condition"] = kHoverCondition;
  json["model"] = {{"mean_motion_rad_s", d.frame.orbit.mean_motion_rad_s},
                   {"srp_acceleration_m_s2", srp_at_body_m_s2(d)},
                   {"mu_m3_s2", d.gravity.mu_m3_s2},
                   {"body_radius_m", r.model.body_radius_m},
                   {"spacecraft_radius_m", r.settings.spacecraft.radius_m},
                   {"spacecraft_mass_kg", r.settings.spacecraft.mass_kg},
                   {"semi_major_axis_au", r.settings.orbit.semi_major_axis_au}};
  json["spacecraft_potential_note"] = kSpacecraftPotentialNote;
  json["units"] = {{"x", "m"},
                   {"qm", "C kg-1"},
                   {"spacecraft_potential_V", "V"},
                   {"E_x", "V m-1"},
                   {"qm_E_x_needed", "m s-2"},
                   {"d2U_dx2", "s-2"},
                   {"stable_1d", "1"},
                   {"class", "1"},
                   {"mode_type", "1"},
                   {"hessian_eigenvalues", "s-2"},
                   {"radius", "m"},
                   {"distance_au", "AU"},
                   {"qm_normalized", "1"},
                   {"mean_motion_rad_s", "rad s-1"},
                   {"srp_acceleration_m_s2", "m s-2"},
                   {"stable_ranges", "m"}};
  nlohmann::ordered_json fixed = nlohmann::ordered_json::object();
  for (const HoverSweepResult& sweep : r.sweeps)
    fixed[hover_sweep_name(sweep.parameter)] = held_fixed(sweep.parameter, r);
  json["held_fixed"] = fixed;
  json["plasma_scaling"] = plasma_scaling_json(r);
  json["range"] = {{"from", r.range.from_m}, {"to", r.range.to_m}, {"points", r.range.points}};
  json["stable_ranges"] = ranges_json(r.rows);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const HoverRow& row : r.rows) {
    nlohmann::ordered_json j = row_json(row);
    j["spacecraft_potential_V"] = row.hover
                                      ? nlohmann::ordered_json(spacecraft_potential_V(
                                            r.settings.spacecraft, row.hover->charge_to_mass_C_kg))
                                      : nullptr;
    rows.push_back(j);
  }
  json["rows"] = rows;
  nlohmann::ordered_json sweeps = nlohmann::ordered_json::object();
  for (const HoverSweepResult& sweep : r.sweeps)
    sweeps[hover_sweep_name(sweep.parameter)] = sweep_json(sweep);
  json["sweeps"] = sweeps;
  return json;
}

namespace {

std::string ranges_text(const std::vector<std::array<double, 2>>& ranges) {
  if (ranges.empty())
    return "none";
  std::string text;
  for (const auto& range : ranges)
    text += fmt::format("{}[{:.4g}, {:.4g}]", text.empty() ? "" : ", ", range[0], range[1]);
  return text + " m";
}

void print_ranges(std::ostream& out, const std::vector<HoverRow>& rows) {
  out << fmt::format("stable    1-D (d2U/dx2 > 0) x in {}\n",
                     ranges_text(stable_ranges_m(rows, false)))
      << fmt::format("          3-D (class stable) x in {}\n",
                     ranges_text(stable_ranges_m(rows, true)));
}

}  // namespace

void print_hover_tables(std::ostream& out, const HoverReport& r) {
  const DynamicsModel& d = r.model.dynamics;
  out << fmt::format("campaign  {} ({})\n", r.settings.campaign.name, r.settings.source_path)
      << fmt::format("field     {}\n",
                     field_summary_line(r.settings.field, r.model.field.data.get()))
      << fmt::format("model     N = {:.6g} rad/s, a_p = {:.6g} m/s^2, mu = {:.6g} m^3/s^2\n",
                     d.frame.orbit.mean_motion_rad_s, srp_at_body_m_s2(d), d.gravity.mu_m3_s2)
      << "hover     " << kHoverCondition << '\n'
      << "U         " << kPotentialConvention << '\n'
      << fmt::format("plasma    sweeps: {}\n", plasma_scaling_json(r)["note"].get<std::string>())
      << "gravity   " << r.model.gravity << '\n'
      << "V_sc      " << kSpacecraftPotentialNote << '\n';
  print_ranges(out, r.rows);
  out << fmt::format("{:>10} {:>13} {:>12} {:>12} {:>13} {:>8}  {:<22} {}\n", "x [m]", "Q/M [C/kg]",
                     "V_sc [V]", "E_x [V/m]", "d2U/dx2 [s-2]", "1-D", "3-D class", "modes");
  for (const HoverRow& row : r.rows) {
    if (!row.hover) {
      out << fmt::format("{:>10.4f} {:>13} {:>12} {:>12} {:>13} {:>8}  ({})\n", row.x_m, "none",
                         "-", row.inside_field_domain ? fmt::format("{:.5e}", row.e_x_V_m) : "-",
                         "-", "-", undefined_note(row));
      continue;
    }
    const HoverPoint& h = *row.hover;
    out << fmt::format("{:>10.4f} {:>13.5e} {:>12.5e} {:>12.5e} {:>13.5e} {:>8}  {:<22} {}\n",
                       row.x_m, h.charge_to_mass_C_kg,
                       spacecraft_potential_V(r.settings.spacecraft, h.charge_to_mass_C_kg),
                       row.e_x_V_m, h.d2U_dx2_s2, h.stable_1d ? "stable" : "unstable",
                       stability_class_name(h.stability.stability), h.stability.mode_type);
  }
  for (const HoverSweepResult& sweep : r.sweeps) {
    const char* name = hover_sweep_name(sweep.parameter);
    out << fmt::format("\nsweep     {} (campaign: {} {}); held fixed: {}\n", name,
                       sweep.campaign_value, sweep_unit(sweep.parameter),
                       held_fixed(sweep.parameter, r));
    for (const HoverSweepCurve& curve : sweep.curves) {
      out << fmt::format("\n{} = {} {}: N = {:.6g} rad/s, a_p = {:.6g} m/s^2\n", name, curve.value,
                         sweep_unit(sweep.parameter), curve.mean_motion_rad_s,
                         curve.srp_acceleration_m_s2);
      if (!curve.plasma_scaling.is_null()) {
        out << fmt::format(
            "plasma    solar-wind from 1 AU: lambda_pe x {:.6g}, lambda_De x {:.6g}, T_e x {:.6g}, "
            "sunlit potential {:+.4g} V\n",
            curve.plasma_scaling.value("photoelectron_debye_length_factor", 0.0),
            curve.plasma_scaling.value("solar_wind_debye_length_factor", 0.0),
            curve.plasma_scaling.value("electron_temperature_factor", 0.0),
            curve.plasma_scaling.value("sunlit_potential_shift_V", 0.0));
      }
      print_ranges(out, curve.rows);
      out << fmt::format("{:>10} {:>13} {:>13} {:>8}  {}\n", "x [m]", "Q/M [C/kg]", "|Q/M|/|ref|",
                         "1-D", "3-D class");
      for (size_t i = 0; i < curve.rows.size(); ++i) {
        const HoverRow& row = curve.rows[i];
        const auto& normalized = curve.qm_normalized[i];
        const std::string ratio = normalized ? fmt::format("{:.6g}", *normalized) : "-";
        if (!row.hover) {
          out << fmt::format("{:>10.4f} {:>13} {:>13} {:>8}  ({})\n", row.x_m, "none", ratio, "-",
                             undefined_note(row));
          continue;
        }
        out << fmt::format("{:>10.4f} {:>13.5e} {:>13} {:>8}  {}\n", row.x_m,
                           row.hover->charge_to_mass_C_kg, ratio,
                           row.hover->stable_1d ? "stable" : "unstable",
                           stability_class_name(row.hover->stability.stability));
      }
    }
  }
}

namespace {

// Undefined entries: NaN in doubles, -1 in the integer codes (the datasets' "missing" says so).
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kMissingNote =
    "NaN (codes: -1) where no Q/M hovers: E_x = 0 or outside the field's domain";

struct CurveColumns {
  std::vector<double> qm, e_x, needed, d2u, eigenvalues, normalized;
  std::vector<int> stable_1d, stability;
};

CurveColumns columns_of(const std::vector<HoverRow>& rows,
                        const std::vector<std::optional<double>>* normalized) {
  CurveColumns c;
  for (size_t i = 0; i < rows.size(); ++i) {
    const HoverRow& row = rows[i];
    const auto& h = row.hover;
    c.qm.push_back(h ? h->charge_to_mass_C_kg : kMissing);
    c.e_x.push_back(row.inside_field_domain ? row.e_x_V_m : kMissing);
    c.needed.push_back(row.needed_electric_acceleration_m_s2);
    c.d2u.push_back(h ? h->d2U_dx2_s2 : kMissing);
    for (int k = 0; k < 3; ++k)
      c.eigenvalues.push_back(h ? h->stability.hessian_eigenvalues_s2[k] : kMissing);
    c.stable_1d.push_back(h ? (h->stable_1d ? 1 : 0) : -1);
    c.stability.push_back(h ? static_cast<int>(h->stability.stability) : -1);
    if (normalized)
      c.normalized.push_back((*normalized)[i] ? *(*normalized)[i] : kMissing);
  }
  return c;
}

void describe(hid_t dataset, const char* units, const std::string& long_name) {
  h5::write_string_attribute(dataset, "units", units);
  h5::write_string_attribute(dataset, "long_name", long_name);
}

void write_doubles(hid_t group, const char* name, const std::vector<hsize_t>& dims,
                   const std::vector<double>& values, const char* units,
                   const std::string& long_name) {
  h5::Handle d = h5::write_double_dataset(group, name, dims, values.data());
  describe(d, units, long_name);
  h5::write_string_attribute(d, "missing", kMissingNote);
}

void write_codes(hid_t group, const std::vector<hsize_t>& dims, const std::vector<int>& stable_1d,
                 const std::vector<int>& stability) {
  h5::Handle s = h5::write_int_dataset(group, "stable_1d", dims, stable_1d.data());
  describe(s, "1", "d2U/dx2 > 0 at the hover Q/M (study eq. 45-46): 1 stable, 0 unstable");
  h5::write_string_attribute(s, "missing", kMissingNote);
  h5::Handle c = h5::write_int_dataset(group, "class", dims, stability.data());
  describe(c, "1", "3-D stability class at the hover Q/M, index into names");
  h5::write_string_attribute(c, "names", kClassNames);
  h5::write_string_attribute(c, "missing", kMissingNote);
}

void write_sweep(hid_t hover, hid_t x_scale, const HoverSweepResult& sweep, const HoverReport& r) {
  const char* name = hover_sweep_name(sweep.parameter);
  h5::Handle group = h5::create_group(hover, std::string("sweep_") + name);
  h5::write_string_attribute(group, "held_fixed", held_fixed(sweep.parameter, r));
  if (sweep.parameter == HoverSweepParameter::kDistance) {
    h5::write_string_attribute(group, "plasma_scaling", plasma_scaling_json(r).dump());
    nlohmann::ordered_json per_curve = nlohmann::ordered_json::array();
    for (const HoverSweepCurve& curve : sweep.curves)
      per_curve.push_back(curve.plasma_scaling.is_null() ? nlohmann::ordered_json("none")
                                                         : curve.plasma_scaling);
    h5::write_string_attribute(group, "plasma_scaling_per_value", per_curve.dump());
  }
  h5::write_double_attribute(group, "campaign_value", sweep.campaign_value);
  h5::write_string_attribute(group, "campaign_value_units", sweep_unit(sweep.parameter));

  const hsize_t n_values = sweep.curves.size();
  const hsize_t n_points = sweep.curves.empty() ? 0 : sweep.curves[0].rows.size();
  std::vector<double> values, n, srp;
  CurveColumns all;
  for (const HoverSweepCurve& curve : sweep.curves) {
    values.push_back(curve.value);
    n.push_back(curve.mean_motion_rad_s);
    srp.push_back(curve.srp_acceleration_m_s2);
    CurveColumns c = columns_of(curve.rows, &curve.qm_normalized);
    all.qm.insert(all.qm.end(), c.qm.begin(), c.qm.end());
    all.normalized.insert(all.normalized.end(), c.normalized.begin(), c.normalized.end());
    all.d2u.insert(all.d2u.end(), c.d2u.begin(), c.d2u.end());
    all.stable_1d.insert(all.stable_1d.end(), c.stable_1d.begin(), c.stable_1d.end());
    all.stability.insert(all.stability.end(), c.stability.begin(), c.stability.end());
  }
  const std::string value_name =
      sweep.parameter == HoverSweepParameter::kRadius ? "radius_m" : "distance_au";
  h5::Handle value_scale = h5::write_double_dataset(group, value_name, {n_values}, values.data());
  describe(value_scale, sweep_unit(sweep.parameter),
           sweep.parameter == HoverSweepParameter::kRadius ? "spacecraft radius"
                                                           : "heliocentric distance of the body");
  write_doubles(group, "mean_motion_rad_s", {n_values}, n, "rad s-1", "N at each value");
  write_doubles(group, "srp_acceleration_m_s2", {n_values}, srp, "m s-2", "a_p at each value");
  const std::vector<hsize_t> dims = {n_values, n_points};
  write_doubles(group, "qm", dims, all.qm, "C kg-1", "hover charge-to-mass ratio [value][point]");
  write_doubles(group, "qm_normalized", dims, all.normalized, "1",
                "|Q/M| / |Q/M at the same x for the campaign's value|");
  write_doubles(group, "d2U_dx2_s2", dims, all.d2u, "s-2", "d2U/dx2 at the hover Q/M");
  write_codes(group, dims, all.stable_1d, all.stability);
  for (const char* dataset : {"qm", "qm_normalized", "d2U_dx2_s2", "stable_1d", "class"}) {
    h5::Handle d = h5::open_dataset(group, dataset);
    h5::attach_dimension_scale(d, value_scale, value_name, 0);
    h5::attach_dimension_scale(d, x_scale, "x_m", 1);
  }
}

void write_file(const std::string& path, const HoverReport& r) {
  h5::Handle file = h5::create_file(path);
  write_output_header(file, kHoverFormat, kHoverFormatVersion);
  const nlohmann::ordered_json field_json =
      describe_field(r.settings.field, r.model.field.data.get());
  h5::write_double_attribute(file, "field_synthetic", field_json.value("synthetic", false));
  h5::write_string_attribute(file, "field", field_json.dump());
  h5::write_string_attribute(file, "potential_convention", kPotentialConvention);
  h5::write_string_attribute(file, "gravity", r.model.gravity);
  h5::write_string_attribute(file, "frame", "RIC");
  h5::write_string_attribute(file, "plasma_scaling", plasma_scaling_json(r).dump());

  h5::Handle campaign = h5::create_group(file, "campaign");
  h5::write_string_attribute(campaign, "resolved_json", campaign_to_json(r.settings).dump(2));
  h5::write_string_attribute(campaign, "source_path", r.settings.source_path);

  h5::Handle hover = h5::create_group(file, "hover");
  h5::write_string_attribute(hover, "hover_condition", kHoverCondition);
  h5::write_double_attribute(hover, "mean_motion_rad_s",
                             r.model.dynamics.frame.orbit.mean_motion_rad_s);
  h5::write_double_attribute(hover, "srp_acceleration_m_s2", srp_at_body_m_s2(r.model.dynamics));
  std::vector<double> x;
  for (const HoverRow& row : r.rows)
    x.push_back(row.x_m);
  const hsize_t points = x.size();
  h5::Handle x_scale = h5::write_double_dataset(hover, "x_m", {points}, x.data());
  describe(x_scale, "m", "RIC x on the sub-solar line y = z = 0");
  const CurveColumns c = columns_of(r.rows, nullptr);
  write_doubles(hover, "charge_to_mass_C_kg", {points}, c.qm, "C kg-1",
                "hover charge-to-mass ratio (study eq. 43/47)");
  std::vector<double> potential;
  for (double qm : c.qm)
    potential.push_back(spacecraft_potential_V(r.settings.spacecraft, qm));  // NaN stays NaN
  write_doubles(hover, "spacecraft_potential_V", {points}, potential, "V",
                std::string("potential of the hover charge: ") + kSpacecraftPotentialNote);
  write_doubles(hover, "e_x_V_m", {points}, c.e_x, "V m-1", "E_x of the field");
  write_doubles(hover, "qm_E_x_needed_m_s2", {points}, c.needed, "m s-2",
                "-(3 N^2 x + a_g,x + a_p,x): the (Q/M) E_x that hovers");
  write_doubles(hover, "d2U_dx2_s2", {points}, c.d2u, "s-2", "d2U/dx2 at the hover Q/M (eq. 46)");
  write_doubles(hover, "hessian_eigenvalues_s2", {points, 3}, c.eigenvalues, "s-2",
                "eigenvalues of grad grad U at the hover Q/M, ascending");
  write_codes(hover, {points}, c.stable_1d, c.stability);
  for (const char* dataset :
       {"charge_to_mass_C_kg", "spacecraft_potential_V", "e_x_V_m", "qm_E_x_needed_m_s2",
        "d2U_dx2_s2", "hessian_eigenvalues_s2", "stable_1d", "class"}) {
    h5::Handle d = h5::open_dataset(hover, dataset);
    h5::attach_dimension_scale(d, x_scale, "x_m", 0);
  }
  for (const HoverSweepResult& sweep : r.sweeps)
    write_sweep(hover, x_scale, sweep, r);
}

}  // namespace

void write_hover_file(const std::string& path, const HoverReport& report) {
  write_via_partial(path, [&](const std::string& partial) { write_file(partial, report); });
}

}  // namespace eglider
