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

}  // namespace eglider
