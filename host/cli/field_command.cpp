#include "host/cli/field_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fields/field_loader.h"
#include "fields/formats/native_field_file.h"
#include "fields/formats/vti_export.h"
#include "fields/synthetic/synthetic_grid.h"
#include "fields/synthetic/synthetic_registry.h"
#include "host/base/errors.h"
#include "host/base/output_paths.h"
#include "host/cli/cli.h"
#include "host/cli/option_values.h"
#include "host/model/campaign_choices.h"

namespace eglider {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "name=value": the value as JSON when it parses (numbers, arrays, true/false), else a string.
nlohmann::json parse_parameters(const std::vector<std::string>& assignments) {
  nlohmann::json parameters = nlohmann::json::object();
  for (const std::string& assignment : assignments) {
    const size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--param '" + assignment + "': expected name=value");
    }
    const std::string name = assignment.substr(0, equals);
    const std::string text = assignment.substr(equals + 1);
    const nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    parameters[name] = value.is_discarded() ? nlohmann::json(text) : value;
  }
  return parameters;
}

FieldPlacement placement_of(const FieldOptions& o) {
  FieldPlacement placement{o.symmetry, std::nullopt};
  if (!o.body_center.empty()) {
    placement.body_center_grid_m =
        std::array<double, 3>{o.body_center[0], o.body_center[1], o.body_center[2]};
  }
  return placement;
}

void write_field(const FieldData& field, const std::string& path) {
  if (ends_with(path, ".vti")) {
    export_vti(field, path);
  } else if (ends_with(path, ".h5")) {
    write_native_field(field, path);
  } else {
    throw InputError("output '" + path + "': use .h5 (eglider field file) or .vti (ParaView)");
  }
}

int generate(const FieldOptions& o) {
  const auto model = make_synthetic_model(o.model, parse_parameters(o.parameters), o.body_radius_m);
  GridGeometry grid = study_grid();
  if (find_choice(kSyntheticGridChoices, o.grid) == SyntheticGridChoice::kFull) {
    if (o.extent.size() != 6 || !(o.spacing_m > 0.0)) {
      throw InputError("--grid full needs --extent x0,x1,y0,y1,z0,z1 and --spacing S (m)");
    }
    grid = full_domain_grid(
        {o.extent[0], o.extent[1], o.extent[2], o.extent[3], o.extent[4], o.extent[5]},
        o.spacing_m);
  }
  const FieldData field = generate_synthetic_field(*model, grid);
  write_field(field, o.output);
  if (!o.vti_output.empty())
    export_vti(field, o.vti_output);
  std::cout << fmt::format("wrote SYNTHETIC field '{}' ({} x {} x {} nodes) to {}\n", model->name(),
                           grid.nodes[0], grid.nodes[1], grid.nodes[2], o.output);
  return kExitSuccess;
}

struct Range {
  double min = INFINITY, max = -INFINITY;
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
};

int info(const FieldOptions& o) {
  const FieldData field = load_field_file(o.input, placement_of(o));
  const GridGeometry& g = field.geometry;
  Range components[4], magnitude;
  for (long long n = 0; n < field.node_count(); ++n) {
    const double* v = &field.nodes[4 * n];
    for (int c = 0; c < 4; ++c)
      components[c].add(v[c]);
    magnitude.add(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  const Vec3 lo = g.grid_origin_m - g.body_center_grid_m;
  const Vec3 hi = lo + Vec3{(g.nodes[0] - 1) * g.spacing_m.x, (g.nodes[1] - 1) * g.spacing_m.y,
                            (g.nodes[2] - 1) * g.spacing_m.z};
  nlohmann::ordered_json json;
  json["file"] = o.input;
  json["synthetic"] = field.metadata.synthetic;
  json["source"] = field.metadata.source;
  json["provenance"] = field.metadata.provenance;
  json["nodes"] = {g.nodes[0], g.nodes[1], g.nodes[2]};
  json["spacing_m"] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  json["stored_extent_ric_m"] = {{lo.x, hi.x}, {lo.y, hi.y}, {lo.z, hi.z}};
  json["body_center_grid_m"] = {g.body_center_grid_m.x, g.body_center_grid_m.y,
                                g.body_center_grid_m.z};
  json["symmetry"] = symmetry_name(g.symmetry);
  const char* names[4] = {"E_x_V_m", "E_y_V_m", "E_z_V_m", "phi_V"};
  for (int c = 0; c < 4; ++c)
    json["range"][names[c]] = {components[c].min, components[c].max};
  json["range"]["abs_E_V_m"] = {magnitude.min, magnitude.max};
  json["model_parameters"] = field.metadata.model_parameters;
  json["plasma_parameters"] = field.metadata.plasma_parameters;
  if (o.json) {
    std::cout << json.dump(2) << '\n';
    return kExitSuccess;
  }
  std::cout << fmt::format("field file  {}\n", o.input)
            << fmt::format("data        {}\n", field.metadata.synthetic
                                                   ? "SYNTHETIC (made up by a model, not PIC data)"
                                                   : "imported")
            << fmt::format("source      {}\n", field.metadata.source)
            << fmt::format("provenance  {}\n", field.metadata.provenance)
            << fmt::format("grid        {} x {} x {} nodes, spacing [{}, {}, {}] m\n", g.nodes[0],
                           g.nodes[1], g.nodes[2], g.spacing_m.x, g.spacing_m.y, g.spacing_m.z)
            << fmt::format("stored RIC  x [{}, {}] y [{}, {}] z [{}, {}] m, symmetry {}\n", lo.x,
                           hi.x, lo.y, hi.y, lo.z, hi.z, symmetry_name(g.symmetry));
  for (int c = 0; c < 4; ++c) {
    std::cout << fmt::format("{:<11} [{:.6g}, {:.6g}]\n", names[c], components[c].min,
                             components[c].max);
  }
  std::cout << fmt::format("{:<11} [{:.6g}, {:.6g}]\n", "abs_E_V_m", magnitude.min, magnitude.max);
  if (!field.metadata.model_parameters.empty())
    std::cout << "parameters  " << field.metadata.model_parameters.dump() << '\n';
  return kExitSuccess;
}

int sample(const FieldOptions& o) {
  const FieldData field = load_field_file(o.input, placement_of(o));
  const Vec3 r{o.at[0], o.at[1], o.at[2]};
  const FieldGradientSample s = field.view().sample_with_gradient(r);
  const Vec3 e = s.value.e_field_V_m;
  nlohmann::ordered_json grad = nlohmann::ordered_json::array();
  for (const auto& row : s.grad_e_V_m2.m)
    grad.push_back({row[0], row[1], row[2]});
  if (o.json) {
    nlohmann::ordered_json json;
    json["position"] = {r.x, r.y, r.z};
    json["E"] = {e.x, e.y, e.z};
    json["phi"] = s.value.potential_V;
    json["grad_E"] = grad;
    json["inside"] = s.value.inside_domain;
    json["synthetic"] = field.metadata.synthetic;
    json["units"] = {{"position", "m"}, {"E", "V m-1"}, {"phi", "V"}, {"grad_E", "V m-2"}};
    std::cout << json.dump(2) << '\n';
    return kExitSuccess;
  }
  std::cout << fmt::format("position  [{}, {}, {}] m (RIC){}\n", r.x, r.y, r.z,
                           s.value.inside_domain ? "" : "  OUTSIDE the field domain: zero field")
            << fmt::format("E         [{:.9g}, {:.9g}, {:.9g}] V/m\n", e.x, e.y, e.z)
            << fmt::format("phi       {:.9g} V\n", s.value.potential_V);
  for (int i = 0; i < 3; ++i) {
    const auto& row = s.grad_e_V_m2.m[i];
    std::cout << fmt::format("{}[{:.6g}, {:.6g}, {:.6g}] V/m^2\n",
                             i == 0 ? "grad_E    " : "          ", row[0], row[1], row[2]);
  }
  if (field.metadata.synthetic)
    std::cout << "note      SYNTHETIC field (not PIC data)\n";
  return kExitSuccess;
}

int convert(const FieldOptions& o) {
  refuse_output_over_inputs("output", o.output, {{"input field file", o.input}});
  const FieldData field = load_field_file(o.input, placement_of(o));
  write_field(field, o.output);
  std::cout << fmt::format("wrote {}{}\n", o.output,
                           field.metadata.synthetic ? " (SYNTHETIC field)" : "");
  return kExitSuccess;
}

void add_placement_options(CLI::App* cmd, FieldOptions& o) {
  cmd->add_option("--symmetry", o.symmetry,
                  "Override the symmetry: none, mirror-y, mirror-z, quarter-yz");
  cmd->add_option("--body-center", o.body_center,
                  "Body centre in the file's grid coordinates, m (X,Y,Z)")
      ->delimiter(',')
      ->expected(3)
      ->check(finite_number_check());
}

}  // namespace

void add_field_command(CLI::App& app, FieldOptions& o) {
  CLI::App* field = app.add_subcommand("field", "Generate, inspect, sample and convert fields");
  field->require_subcommand(1);

  CLI::App* gen = field->add_subcommand("generate", "Write a SYNTHETIC field model on a grid");
  gen->add_option("--model", o.model, "uniform, linear, debye-sphere, pic-like or study-calibrated")
      ->required();
  gen->add_option("--param", o.parameters, "Model parameter name=value (repeatable)");
  gen->add_option("--grid", o.grid, "study (the paper's quarter grid) or full")
      ->check(CLI::IsMember(choice_list_strings(kSyntheticGridChoices)));
  gen->add_option("--extent", o.extent, "With --grid full: x0,x1,y0,y1,z0,z1 in RIC, m")
      ->delimiter(',')
      ->expected(6)
      ->check(finite_number_check());
  gen->add_option("--spacing", o.spacing_m, "With --grid full: node spacing, m")
      ->check(finite_number_check());
  gen->add_option("--body-radius", o.body_radius_m, "Body radius, m (default 14)")
      ->check(finite_number_check());
  gen->add_option("--out", o.output, "Output file (.h5 or .vti)")->required();
  gen->add_option("--vti", o.vti_output, "Also write a ParaView .vti file");

  CLI::App* info_cmd = field->add_subcommand("info", "Grid, extents, symmetry, ranges, provenance");
  info_cmd->add_option("file", o.input, "Field file (eglider HDF5, openPMD HDF5 or CSV)")
      ->required();
  info_cmd->add_flag("--json", o.json, "Print one JSON object");
  add_placement_options(info_cmd, o);

  CLI::App* sample_cmd = field->add_subcommand("sample", "E, phi and grad E at a RIC point");
  sample_cmd->add_option("file", o.input, "Field file")->required();
  sample_cmd->add_option("--at", o.at, "RIC position X,Y,Z in m")
      ->delimiter(',')
      ->expected(3)
      ->required()
      ->check(finite_number_check());
  sample_cmd->add_flag("--json", o.json, "Print one JSON object");
  add_placement_options(sample_cmd, o);

  CLI::App* convert_cmd =
      field->add_subcommand("convert", "Convert a field file (.h5 or .vti out)");
  convert_cmd->add_option("input", o.input, "Field file to read")->required();
  convert_cmd->add_option("output", o.output, "Output: .h5 (eglider) or .vti (ParaView)")
      ->required();
  add_placement_options(convert_cmd, o);
}

int run_field_command(const CLI::App& app, const FieldOptions& o) {
  const CLI::App* field = app.get_subcommand("field");
  if (field->got_subcommand("generate"))
    return generate(o);
  if (field->got_subcommand("info"))
    return info(o);
  if (field->got_subcommand("sample"))
    return sample(o);
  return convert(o);
}

}  // namespace eglider
