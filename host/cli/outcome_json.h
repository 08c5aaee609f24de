#pragma once
// The outcome counts of a summary as the JSON object every command's --json prints.
#include <nlohmann/json.hpp>

#include "host/engine/outcome_statistics.h"

namespace eglider {

nlohmann::ordered_json outcome_counts_json(const OutcomeSummary& summary);

}  // namespace eglider
