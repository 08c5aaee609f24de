#include "host/model/field_description.h"

#include <fmt/format.h>

#include "fields/formats/native_field_file.h"
#include "host/model/field_interpolation.h"

namespace eglider {

nlohmann::ordered_json describe_field(const FieldSection& field, const FieldData* data) {
  nlohmann::ordered_json json;
  if (!data) {
    const bool uniform = field.source == FieldSourceChoice::kUniform;
    json["source"] = uniform ? "uniform" : "none";
    json["synthetic"] = uniform;  // an analytic what-if field is not measured data either
    if (uniform)
      json["uniform_V_m"] = field.uniform_V_m;
    json["scale"] = field.scale;
    return json;
  }
  const GridGeometry& g = data->geometry;
  json["source"] = data->metadata.source;
  json["synthetic"] = data->metadata.synthetic;
  if (data->metadata.synthetic) {
    json["note"] = "SYNTHETIC FIELD: made up by a model, not PIC data";
  }
  json["provenance"] = data->metadata.provenance;
  json["model_parameters"] = data->metadata.model_parameters;
  json["nodes"] = {g.nodes[0], g.nodes[1], g.nodes[2]};
  json["spacing_m"] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  json["body_center_grid_m"] = {g.body_center_grid_m.x, g.body_center_grid_m.y,
                                g.body_center_grid_m.z};
  json["symmetry"] = symmetry_name(g.symmetry);
  json["outside"] = field.outside == OutsidePolicyChoice::kError ? "error" : "zero";
  json["interpolation"] = interpolation_name(field.interpolation);
  // model_parameters above are those generated; at 1 AU they are in plasma_scaling.
  json["plasma_scaling"] = data->metadata.plasma_scaling.is_null() ? nlohmann::ordered_json("none")
                                                                   : data->metadata.plasma_scaling;
  json["scale"] = field.scale;
  return json;
}

std::string field_summary_line(const FieldSection& field, const FieldData* data) {
  if (!data) {
    if (field.source == FieldSourceChoice::kUniform) {
      return fmt::format("uniform what-if field E = [{}, {}, {}] V/m x {} (analytic, not PIC data)",
                         field.uniform_V_m[0], field.uniform_V_m[1], field.uniform_V_m[2],
                         field.scale);
    }
    return "none";
  }
  const GridGeometry& g = data->geometry;
  const nlohmann::ordered_json& scaling = data->metadata.plasma_scaling;
  return fmt::format(
      "{}{} on {} x {} x {} nodes, symmetry {}, interpolation {}, scale {}{}",
      data->metadata.synthetic ? "SYNTHETIC (not PIC data) " : "", data->metadata.source,
      g.nodes[0], g.nodes[1], g.nodes[2], symmetry_name(g.symmetry),
      interpolation_name(field.interpolation), field.scale,
      scaling.is_null() ? ""
                        : fmt::format(", plasma scaled from 1 AU to {} AU "
                                      "(solar-wind, T_e ~ d^-{})",
                                      scaling.value("distance_au", 0.0),
                                      scaling.value("electron_temperature_exponent", 0.0)));
}

std::string field_domain_exits_text(const nlohmann::ordered_json& field_description,
                                    long long left_field_samples, long long samples) {
  const auto outside = field_description.find("outside");
  if (outside == field_description.end() || !outside->is_string())
    return "";
  if (outside->get<std::string>() == "zero") {
    return "field.outside = \"zero\": a sample that crosses the grid's face feels no electric "
           "force beyond it (a step in force at the face); such crossings are not detected or "
           "counted. Use field.outside = \"error\" to end them with outcome left_field";
  }
  if (left_field_samples == 0)
    return "";
  return fmt::format(
      "{} of {} samples left the field's domain and ended there (outcome left_field, "
      "field.outside = \"error\"): the grid does not cover their motion",
      left_field_samples, samples);
}

}  // namespace eglider
