#pragma once
// What every output says about the field it used; synthetic fields are always labelled so.
#include <string>

#include <nlohmann/json.hpp>

#include "fields/field_data.h"
#include "host/model/campaign_settings.h"

namespace eglider {

// `data` is null for analytic sources (none, uniform).
nlohmann::ordered_json describe_field(const FieldSection& field, const FieldData* data);
std::string field_summary_line(const FieldSection& field, const FieldData* data);

// What a run says about samples that reached the edge of a gridded field's domain, from the field
// description (describe_field's JSON: `outside` is there only for gridded fields) and the run's
// left_field count. Empty when there is nothing to say: an analytic field, or no sample left
// the domain under outside = "error". Under outside = "zero" crossings are not detected, and the
// text says so.
std::string field_domain_exits_text(const nlohmann::ordered_json& field_description,
                                    long long left_field_samples, long long samples);

}  // namespace eglider
