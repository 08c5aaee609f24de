#pragma once
// Names -> synthetic field models.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fields/synthetic/synthetic_model.h"

namespace eglider {

// Throws InputError for an unknown model (with a suggestion), an unknown parameter
// ("parameter 'X' of model 'M': unknown; did you mean 'Y'?") or a value out of range (naming the
// parameter and the valid range). body_radius_m is used by the models with a body.
std::unique_ptr<SyntheticModel> make_synthetic_model(const std::string& model,
                                                     const nlohmann::json& parameters,
                                                     double body_radius_m);

// "uniform", "linear", "debye-sphere", "pic-like", "study-calibrated".
std::vector<std::string> synthetic_model_names();

}  // namespace eglider
