#include "host/cli/equilibria_command.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "analysis/analysis_model.h"
#include "analysis/equilibria.h"
#include "host/base/errors.h"
#include "host/cli/cli.h"
#include "host/cli/option_values.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/model/field_interpolation.h"
#include "host/model/spacecraft_charge.h"
#include "host/outputs/equilibria_file.h"

namespace eglider {
namespace {

// A finite number, or an InputError naming the option and what it expects.
double parse_number(const std::string& text, const std::string& option, const std::string& what) {
  const std::optional<double> value = finite_number(text);
  if (!value)
    throw InputError(fmt::format("{}: {} (got '{}')", option, what, text));
  return *value;
}

std::vector<double> charge_to_mass_values(const EquilibriaOptions& o) {
  if (o.qm.empty() == o.qm_list.empty())
    throw InputError("give exactly one of --qm QM or --qm-list A,B,... (charge-to-mass, C/kg)");
  if (!o.qm.empty())
    return {parse_number(o.qm, "--qm", "must be a finite number in C/kg")};
  std::vector<double> values;
  for (const std::string& part : split_list(o.qm_list))
    values.push_back(
        parse_number(part, "--qm-list", "must be comma-separated finite numbers in C/kg"));
  return values;
}

// The --region box, checked before the campaign's field is loaded or generated.
std::optional<std::array<double, 6>> region_option(const EquilibriaOptions& o) {
  if (o.region.empty())
    return std::nullopt;
  const std::vector<std::string> parts = split_list(o.region);
  const std::string expected = "expected 6 finite numbers X0,X1,Y0,Y1,Z0,Z1 in RIC metres";
  if (parts.size() != 6)
    throw InputError(fmt::format("--region: {} (got '{}')", expected, o.region));
  std::array<double, 6> region{};
  for (int i = 0; i < 6; ++i)
    region[i] = parse_number(parts[i], "--region", expected);
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a) {
    if (!(region[2 * a] < region[2 * a + 1]))
      throw InputError(fmt::format("--region: needs {0}0 < {0}1 (got {0}0 = {1}, {0}1 = {2})",
                                   axes[a], region[2 * a], region[2 * a + 1]));
  }
  return region;
}

void print_table(const EquilibriaReport& report) {
  const CampaignSettings& settings = report.settings;
  const std::array<double, 6>& region = report.region_m;
  std::cout << fmt::format("campaign    {} ({})\n", settings.campaign.name, settings.source_path)
            << fmt::format("field       {}\n",
                           field_summary_line(settings.field, report.model.field.data.get()))
            << fmt::format("convention  {}\n", kPotentialConvention)
            << fmt::format("V_sc        {}\n", kSpacecraftPotentialNote)
            << fmt::format("region      x [{}, {}] y [{}, {}] z [{}, {}] m (RIC)\n", region[0],
                           region[1], region[2], region[3], region[4], region[5]);
  for (double ratio : report.charge_to_mass_C_kg) {
    std::vector<const Equilibrium*> rows;
    for (const Equilibrium& e : report.equilibria)
      if (e.charge_to_mass_C_kg == ratio)
        rows.push_back(&e);
    std::cout << fmt::format("\nQ/M = {} C/kg (spacecraft potential {:.6g} V): {} equilibri{}\n",
                             ratio, spacecraft_potential_V(settings.spacecraft, ratio), rows.size(),
                             rows.size() == 1 ? "um" : "a");
    if (rows.empty())
      continue;
    std::cout << fmt::format("{:>12} {:>12} {:>12} {:>10} {:>14}  {:<22} {:<26} {}\n", "x [m]",
                             "y [m]", "z [m]", "alt [m]", "U [m2/s2]", "class", "modes",
                             "stable_1d");
    for (const Equilibrium* e : rows) {
      std::cout << fmt::format(
          "{:>12.6f} {:>12.6f} {:>12.6f} {:>10.4f} {:>14.6e}  {:<22} {:<26} {}\n", e->position_m.x,
          e->position_m.y, e->position_m.z, e->altitude_m, e->potential_m2_s2,
          stability_class_name(e->stability.stability), e->stability.mode_type,
          e->stable_1d ? "yes" : "no");
    }
  }
}

}  // namespace

void add_equilibria_command(CLI::App& app, EquilibriaOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "equilibria", "Find and classify every equilibrium (grad U = 0) of a campaign's model");
  cmd->add_option("campaign", o.campaign_path, "Campaign file (TOML)")->required();
  cmd->add_option("--qm", o.qm, "Charge-to-mass ratio, C/kg");
  cmd->add_option("--qm-list", o.qm_list, "Several charge-to-mass ratios A,B,... in C/kg");
  cmd->add_option("--region", o.region,
                  "Search box X0,X1,Y0,Y1,Z0,Z1 in RIC metres (default: the field's domain, or "
                  "300 m around the body without a gridded field)");
  cmd->add_option("--out", o.out, "Also write the equilibria to an HDF5 file (.h5)");
  cmd->add_flag("--json", o.json, "Print one JSON document");
  add_interpolation_option(cmd, &o.interpolation);
}

int run_equilibria_command(const EquilibriaOptions& o) {
  const std::vector<double> qm = charge_to_mass_values(o);
  const std::optional<std::array<double, 6>> region = region_option(o);
  const CampaignSettings settings = with_analysis_interpolation(
      load_campaign_file(o.campaign_path), interpolation_option(o.interpolation));
  if (!o.out.empty())
    check_hdf5_output("--out", o.out, settings);
  EquilibriaReport report{settings, make_analysis_model(settings), {}, qm, {}};
  EquilibriumSearchSettings search;
  const std::array<double, 6> default_region_m = default_analysis_region_m(report.model);
  search.region_m = region ? *region : default_region_m;
  search.seeds_per_axis =
      seeds_per_axis_for(search.region_m, default_region_m, search.seeds_per_axis);
  const double spacing_m = seed_spacing_m(search.region_m, search.seeds_per_axis);
  const double default_spacing_m =
      seed_spacing_m(default_region_m, EquilibriumSearchSettings{}.seeds_per_axis);
  if (spacing_m > default_spacing_m * (1.0 + 1e-9)) {
    std::cerr << fmt::format(
        "eglider: warning: --region: {} seeds per axis lie {:.4g} m apart, coarser than the "
        "default region's {:.4g} m: equilibria closer together than that may be missed; narrow "
        "the region\n",
        search.seeds_per_axis, spacing_m, default_spacing_m);
  }
  report.region_m = search.region_m;
  report.equilibria = find_equilibria(report.model, qm, search);
  if (!o.out.empty())
    write_equilibria_file(o.out, report);
  if (o.json)
    std::cout << equilibria_json(report).dump(2) << '\n';
  else
    print_table(report);
  if (!o.out.empty() && !o.json)
    std::cout << fmt::format("\nwrote {}\n", o.out);
  return kExitSuccess;
}

}  // namespace eglider
