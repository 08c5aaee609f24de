#include "host/cli/zvc_command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/analysis_model.h"
#include "analysis/zero_velocity_map.h"
#include "host/base/errors.h"
#include "host/base/memory_limit.h"
#include "host/cli/cli.h"
#include "host/cli/option_values.h"
#include "host/model/campaign_choices.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/model/field_interpolation.h"
#include "host/outputs/zvc_file.h"

namespace eglider {
namespace {

std::array<double, 4> parse_extent(const std::string& text) {
  const std::vector<std::string> parts = split_list(text);
  std::array<double, 4> extent{};
  bool ok = parts.size() == 4;
  for (size_t k = 0; ok && k < 4; ++k) {
    const std::optional<double> value = finite_number(parts[k]);
    ok = value.has_value();
    extent[k] = value.value_or(0.0);
  }
  if (!ok || !(extent[0] < extent[1]) || !(extent[2] < extent[3]))
    throw InputError(fmt::format(
        "--extent '{}': expected 4 numbers X0,X1,Y0,Y1 (RIC metres along the plane's two axes) "
        "with X0 < X1 and Y0 < Y1",
        text));
  return extent;
}

std::array<int, 2> parse_resolution(const std::string& text) {
  const std::vector<std::string> parts = split_list(text);
  std::array<int, 2> pixels{};
  bool ok = parts.size() == 2;
  for (size_t k = 0; ok && k < 2; ++k) {
    const std::optional<double> value = finite_number(parts[k]);
    ok = value && *value == std::floor(*value) && *value >= kMinMapResolution &&
         *value <= kMaxMapResolution;
    pixels[k] = ok ? static_cast<int>(*value) : 0;
  }
  if (!ok)
    throw InputError(
        fmt::format("--resolution '{}': expected NX,NY, two whole numbers from {} to {}", text,
                    kMinMapResolution, kMaxMapResolution));
  return pixels;
}

// Q/M from exactly one of --charge (C, divided by the spacecraft mass) and --qm (C/kg).
double charge_to_mass_of(const ZvcOptions& o, const CampaignSettings& settings) {
  if (o.charge.empty() == o.qm.empty())
    throw InputError(
        "give exactly one of --charge Q (coulomb; Q/M = Q / spacecraft.mass) and --qm Q/M (C/kg)");
  if (!o.charge.empty()) {
    const std::optional<double> charge_C = finite_number(o.charge);
    if (!charge_C)
      throw InputError("--charge '" + o.charge + "': expected a finite number of coulomb");
    return *charge_C / settings.spacecraft.mass_kg;
  }
  const std::optional<double> qm = finite_number(o.qm);
  if (!qm)
    throw InputError("--qm '" + o.qm + "': expected a finite charge-to-mass ratio in C/kg");
  return *qm;
}

// JSON has no NaN: a map entirely inside the body has no range.
nlohmann::ordered_json number_or_null(double value) {
  return std::isnan(value) ? nlohmann::ordered_json() : nlohmann::ordered_json(value);
}

nlohmann::ordered_json equilibrium_json(const MapEquilibrium& m) {
  const Equilibrium& q = m.equilibrium;
  const auto& h = q.stability.hessian_eigenvalues_s2;
  return {{"position_m", {q.position_m.x, q.position_m.y, q.position_m.z}},
          {"altitude_m", q.altitude_m},
          {"class", stability_class_name(q.stability.stability)},
          {"mode_type", q.stability.mode_type},
          {"stable_1d", q.stable_1d},
          {"U_m2_s2", q.potential_m2_s2},
          {"jacobi_C_m2_s2", m.jacobi_C_m2_s2},
          {"hessian_eigenvalues_s2", {h[0], h[1], h[2]}}};
}

long long count_flag(const ZeroVelocityMap& map, unsigned char flag) {
  return std::count(map.flags.begin(), map.flags.end(), flag);
}

nlohmann::ordered_json summary_json(const CampaignSettings& settings, const ZeroVelocityMap& map,
                                    const nlohmann::ordered_json& field, const std::string& out) {
  nlohmann::ordered_json equilibria = nlohmann::ordered_json::array();
  for (const MapEquilibrium& m : map.equilibria)
    equilibria.push_back(equilibrium_json(m));
  nlohmann::ordered_json json;
  json["campaign_file"] = settings.source_path;
  json["plane"] = map_plane_name(map.plane);
  json["axes"] = {ric_axis_name(map.axes.axis0), ric_axis_name(map.axes.axis1)};
  json["normal_axis"] = ric_axis_name(map.axes.normal_axis);
  json["offset_m"] = map.axes.offset_m;
  json["extent_m"] = map.extent_m;
  json["resolution"] = {map.columns(), map.rows()};
  json["charge_to_mass_C_kg"] = map.charge_to_mass_C_kg;
  json["backend"] = map.backend;
  json["device"] = map.device;
  if (map.backend == "gpu")
    json["gpu_kernel_ms"] = map.gpu_kernel_ms;
  json["U_min_m2_s2"] = number_or_null(map.min_potential_m2_s2);
  json["U_max_m2_s2"] = number_or_null(map.max_potential_m2_s2);
  json["pixels_inside_body"] = count_flag(map, kMapPixelInsideBody);
  json["pixels_outside_field"] = count_flag(map, kMapPixelOutsideField);
  json["runtime_s"] = map.runtime_s;
  json["equilibria_runtime_s"] = map.equilibria_runtime_s;
  json["equilibria"] = equilibria;
  json["field"] = field;
  json["convention"] = kPotentialConvention;
  json["units"] = {{"U", "m2 s-2"},
                   {"jacobi_C", "m2 s-2"},
                   {"position", "m (RIC)"},
                   {"charge_to_mass", "C kg-1"},
                   {"hessian_eigenvalues", "s-2"}};
  json["output"] = out.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(out);
  return json;
}

void print_summary(const CampaignSettings& settings, const FieldData* field,
                   const ZeroVelocityMap& map, const std::string& out) {
  const auto& e = map.extent_m;
  const char* a = ric_axis_name(map.axes.axis0);
  const char* b = ric_axis_name(map.axes.axis1);
  std::cout
      << fmt::format("campaign    {} ({})\n", settings.campaign.name, settings.source_path)
      << fmt::format("field       {}\n", field_summary_line(settings.field, field))
      << fmt::format(
             "map         {} plane at {} = {} m: {} [{}, {}] m x {} [{}, {}] m, "
             "{} x {} pixels\n",
             map_plane_name(map.plane), ric_axis_name(map.axes.normal_axis), map.axes.offset_m, a,
             e[0], e[1], b, e[2], e[3], map.columns(), map.rows())
      << fmt::format("Q/M         {:.6g} C/kg\n", map.charge_to_mass_C_kg)
      << (std::isnan(map.min_potential_m2_s2)
              ? std::string("U           none: every pixel lies inside the body\n")
              : fmt::format("U           [{:.9g}, {:.9g}] m^2/s^2 ({})\n", map.min_potential_m2_s2,
                            map.max_potential_m2_s2, kPotentialConvention))
      << fmt::format("masked      {} pixels inside the body, {} outside the field domain\n",
                     count_flag(map, kMapPixelInsideBody), count_flag(map, kMapPixelOutsideField))
      << fmt::format("backend     {} on {}: {:.3f} s\n", map.backend, map.device, map.runtime_s)
      << fmt::format("equilibria  {} in the plane\n", map.equilibria.size());
  for (const MapEquilibrium& m : map.equilibria) {
    const Equilibrium& q = m.equilibrium;
    std::cout << fmt::format("  [{:.6g}, {:.6g}, {:.6g}] m  {} ({})  C = {:.9g} m^2/s^2\n",
                             q.position_m.x, q.position_m.y, q.position_m.z,
                             stability_class_name(q.stability.stability), q.stability.mode_type,
                             m.jacobi_C_m2_s2);
  }
  if (!out.empty())
    std::cout << fmt::format("output      {}\n", out);
}

}  // namespace

void add_zvc_command(CLI::App& app, ZvcOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "zvc", "Zero-velocity map: the effective potential U on a plane, equilibria marked");
  cmd->add_option("campaign", o.campaign_path, "Campaign file (TOML)")->required();
  cmd->add_option("--charge", o.charge, "Spacecraft charge Q, C (Q/M = Q / spacecraft.mass)");
  cmd->add_option("--qm", o.qm, "Charge-to-mass ratio Q/M, C/kg");
  cmd->add_option("--plane", o.plane, "xy (z = offset), xz (y = offset) or yz (x = offset)");
  cmd->add_option("--offset", o.offset_m, "The third RIC coordinate of the plane, m (default 0)")
      ->check(finite_number_check());
  cmd->add_option("--extent", o.extent,
                  "X0,X1,Y0,Y1: RIC metres along the plane's two axes (default: the field "
                  "domain, or +-300 m without a gridded field)");
  cmd->add_option("--resolution", o.resolution, "NX,NY pixels (default 512,512; 2 to 16384)");
  cmd->add_option("--backend", o.backend, "auto (GPU when present), gpu or cpu")
      ->check(CLI::IsMember(choice_list_strings(kBackendChoices)));
  cmd->add_option("--threads", o.threads, "CPU threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--out", o.out, "Write the map as HDF5 (FILE.h5)");
  cmd->add_flag("--json", o.json, "Print the summary as one JSON object");
  add_interpolation_option(cmd, &o.interpolation);
}

int run_zvc_command(const ZvcOptions& o) {
  ZeroVelocityMapSettings map_settings;
  if (!map_plane_of(o.plane, &map_settings.plane))
    throw InputError("--plane '" + o.plane + "': use xy, xz or yz");
  if (!std::isfinite(o.offset_m))
    throw InputError(fmt::format("--offset {}: must be a finite number of metres", o.offset_m));
  map_settings.offset_m = o.offset_m;
  if (!o.resolution.empty()) {
    const std::array<int, 2> pixels = parse_resolution(o.resolution);
    map_settings.columns = pixels[0];
    map_settings.rows = pixels[1];
    // The map holds U (a double) and a flag byte per pixel; 16384 x 16384 is 2.4 GiB.
    require_memory(fmt::format("--resolution {}", o.resolution),
                   (sizeof(double) + sizeof(unsigned char)) * static_cast<double>(pixels[0]) *
                       static_cast<double>(pixels[1]));
  }
  const bool extent_given = !o.extent.empty();
  if (extent_given)
    map_settings.extent_m = parse_extent(o.extent);

  const CampaignSettings settings = with_analysis_interpolation(
      load_campaign_file(o.campaign_path), interpolation_option(o.interpolation));
  if (!o.out.empty())
    check_hdf5_output("--out", o.out, settings);
  const double qm = charge_to_mass_of(o, settings);
  const AnalysisModel model = make_analysis_model(settings);
  if (!extent_given)
    map_settings.extent_m = default_map_extent_m(model, map_settings.plane);
  map_settings.backend = backend_option(o.backend, settings.campaign.backend);
  map_settings.threads = o.threads;

  ZeroVelocityMap map = compute_zero_velocity_map(model, qm, map_settings);
  mark_equilibria(model, o.threads, &map);
  const nlohmann::ordered_json field = describe_field(settings.field, model.field.data.get());
  if (!o.out.empty())
    write_zero_velocity_map_file(o.out, map, settings.source_path, field);
  if (o.json) {
    std::cout << summary_json(settings, map, field, o.out).dump(2) << '\n';
    return kExitSuccess;
  }
  print_summary(settings, model.field.data.get(), map, o.out);
  return kExitSuccess;
}

}  // namespace eglider
