#include "host/cli/hover_command.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include <fmt/format.h>

#include "host/base/did_you_mean.h"
#include "host/base/errors.h"
#include "host/base/memory_limit.h"
#include "host/cli/cli.h"
#include "host/cli/option_values.h"
#include "host/model/campaign_choices.h"
#include "host/model/campaign_loader.h"
#include "host/model/model_factory.h"
#include "host/model/field_interpolation.h"
#include "host/outputs/hover_file.h"

namespace eglider {
namespace {

double parse_number(const std::string& text, const std::string& option) {
  const std::optional<double> value = finite_number(text);
  if (!value)
    throw InputError(fmt::format("{}: '{}' is not a finite number", option, text));
  return *value;
}

// "radius=R1,R2,..." -> the sweep's parameter and its values, each > 0.
std::pair<HoverSweepParameter, std::vector<double>> parse_sweep(const std::string& text) {
  const size_t equals = text.find('=');
  const std::string name = text.substr(0, equals);
  const std::optional<HoverSweepParameter> parameter = find_choice(kHoverSweepNames, name);
  if (!parameter) {
    throw InputError(fmt::format("--sweep {}: unknown sweep '{}'; {}", text, name,
                                 suggest_name(name, choice_names(kHoverSweepNames), "sweeps")));
  }
  const std::string option = "--sweep " + name;
  if (equals == std::string::npos || equals + 1 == text.size())
    throw InputError(fmt::format("{}: expected {}=V1,V2,... (got '{}')", option, name, text));
  std::vector<double> values;
  size_t start = equals + 1;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const double value = parse_number(text.substr(start, comma - start), option);
    if (!(value > 0.0))
      throw InputError(fmt::format("{}: every value must be > 0 (got {})", option, value));
    values.push_back(value);
    start = comma + 1;
  }
  return {*parameter, values};
}

HoverCurveSettings range_of(const HoverOptions& o, const AnalysisModel& model) {
  HoverCurveSettings range = default_hover_settings(model, o.points);
  if (o.from_m)
    range.from_m = *o.from_m;
  if (o.to_m)
    range.to_m = *o.to_m;
  if (!std::isfinite(range.from_m) || !std::isfinite(range.to_m))
    throw InputError("--from/--to: must be finite numbers (m)");
  if (!(range.from_m < range.to_m)) {
    throw InputError(
        fmt::format("--from {} --to {}: --from must be below --to (m)", range.from_m, range.to_m));
  }
  return range;
}

// The campaign's curve and one per swept value, each --points rows (and a normalised Q/M per
// row), are held at once: --points 1000000 with a thousand sweep values is about 10^11 bytes.
void require_curves_memory(
    int points, const std::vector<std::pair<HoverSweepParameter, std::vector<double>>>& requests) {
  std::size_t sweep_values = 0;
  for (const auto& request : requests)
    sweep_values += request.second.size();
  const double bytes = static_cast<double>(points) * static_cast<double>(1 + sweep_values) *
                       static_cast<double>(sizeof(HoverRow) + sizeof(std::optional<double>));
  require_memory(fmt::format("--points {} for the campaign's curve and {} --sweep values", points,
                             sweep_values),
                 bytes);
}

// --plasma-scaling overrides the campaign's key, with the loader's checks: only a synthetic model
// can be generated again at another distance.
void apply_plasma_scaling_option(const std::string& option, CampaignSettings& settings) {
  if (option.empty())
    return;
  settings.field.plasma_scaling = *find_choice(kPlasmaScalingChoices, option);
  if (settings.field.plasma_scaling == PlasmaScalingChoice::kSolarWind &&
      settings.field.source != FieldSourceChoice::kSynthetic) {
    throw InputError(fmt::format(
        "--plasma-scaling solar-wind: {}: field.source = \"{}\"; only a synthetic model can be "
        "generated again at another distance (a field file holds one PIC run's plasma)",
        settings.source_path, choice_name(kFieldSourceChoices, settings.field.source)));
  }
}

}  // namespace

void add_hover_command(CLI::App& app, HoverOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "hover", "Q/M that hovers on the sub-solar line, its stability, and its sensitivity");
  cmd->add_option("campaign", o.campaign_path, "Campaign file (TOML)")->required();
  cmd->add_option_function<double>(
         "--from", [&o](const double& x) { o.from_m = x; },
         "First x, m (default: the field's domain, or -300 without a field)")
      ->check(finite_number_check());
  cmd->add_option_function<double>(
         "--to", [&o](const double& x) { o.to_m = x; },
         "Last x, m (default: the field's domain, or 300 without a field)")
      ->check(finite_number_check());
  cmd->add_option("--points", o.points, "Points from --from to --to (default 241)")
      ->check(CLI::Range(2, 1000000));
  cmd->add_option("--sweep", o.sweeps,
                  "radius=R1,R2,... (m) or distance_au=D1,D2,... (AU); repeatable");
  cmd->add_option("--plasma-scaling", o.plasma_scaling,
                  "none or solar-wind: hold the synthetic field, or regenerate it at each swept "
                  "distance from solar-wind laws (default: the campaign's field.plasma_scaling)")
      ->check(CLI::IsMember(choice_list_strings(kPlasmaScalingChoices)));
  cmd->add_flag("--json", o.json, "Print one JSON object");
  cmd->add_option("--out", o.out, "Also write the curves to this HDF5 file");
  add_interpolation_option(cmd, &o.interpolation);
}

int run_hover_command(const HoverOptions& o) {
  std::vector<std::pair<HoverSweepParameter, std::vector<double>>> requests;
  for (const std::string& text : o.sweeps) {
    requests.push_back(parse_sweep(text));
    for (size_t i = 0; i + 1 < requests.size(); ++i) {
      if (requests[i].first == requests.back().first)
        throw InputError(fmt::format("--sweep {}: given twice; list every value in one --sweep",
                                     hover_sweep_name(requests.back().first)));
    }
  }
  require_curves_memory(o.points, requests);
  CampaignSettings settings = with_analysis_interpolation(load_campaign_file(o.campaign_path),
                                                          interpolation_option(o.interpolation));
  apply_plasma_scaling_option(o.plasma_scaling, settings);
  if (!o.out.empty())
    check_hdf5_output("--out", o.out, settings);
  HoverReport report{settings, make_analysis_model(settings), {}, {}, {}};
  report.range = range_of(o, report.model);
  report.rows = hover_curve(report.model, report.range);
  if (report.rows.empty()) {
    throw InputError(
        fmt::format("--from {} --to {}: every point lies inside the body (radius {} m)",
                    report.range.from_m, report.range.to_m, report.model.body_radius_m));
  }
  for (const auto& [parameter, values] : requests) {
    if (parameter == HoverSweepParameter::kRadius && !report.model.dynamics.srp.enabled) {
      throw InputError(
          "--sweep radius: the campaign has spacecraft.srp = \"none\", and the radius acts only "
          "through SRP");
    }
    const double campaign_value = parameter == HoverSweepParameter::kRadius
                                      ? settings.spacecraft.radius_m
                                      : settings.orbit.semi_major_axis_au;
    // With the plasma scaling the campaign's synthetic model is generated again at each distance.
    const FieldAtDistance field_at_distance =
        settings.field.plasma_scaling == PlasmaScalingChoice::kSolarWind
            ? FieldAtDistance([&settings](double distance_au) {
                CampaignSettings at = settings;
                at.orbit.semi_major_axis_au = distance_au;
                return make_campaign_field(at);
              })
            : FieldAtDistance();
    report.sweeps.push_back({parameter, campaign_value,
                             sweep_hover(report.model, settings.spacecraft.radius_m, parameter,
                                         values, report.range, report.rows, field_at_distance)});
  }
  if (!o.out.empty())
    write_hover_file(o.out, report);
  if (o.json)
    std::cout << hover_json(report).dump(2) << '\n';
  else
    print_hover_tables(std::cout, report);
  return kExitSuccess;
}

}  // namespace eglider
