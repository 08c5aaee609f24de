#include "fields/synthetic/synthetic_registry.h"

#include <string_view>

#include <fmt/format.h>

#include "fields/synthetic/debye_sphere_model.h"
#include "fields/synthetic/linear_model.h"
#include "fields/synthetic/pic_like_model.h"
#include "fields/synthetic/study_calibrated_model.h"
#include "fields/synthetic/uniform_model.h"
#include "host/base/did_you_mean.h"
#include "host/base/errors.h"

namespace eglider {

std::vector<std::string> synthetic_model_names() {
  return {"uniform", "linear", "debye-sphere", "pic-like", "study-calibrated"};
}

std::unique_ptr<SyntheticModel> make_synthetic_model(const std::string& model,
                                                     const nlohmann::json& parameters,
                                                     double body_radius_m) {
  if (model == "uniform")
    return std::make_unique<UniformModel>(parameters);
  if (model == "linear")
    return std::make_unique<LinearModel>(parameters);
  if (model == "debye-sphere")
    return std::make_unique<DebyeSphereModel>(parameters, body_radius_m);
  if (model == "pic-like")
    return std::make_unique<PicLikeModel>(parameters, body_radius_m);
  if (model == "study-calibrated")
    return std::make_unique<StudyCalibratedModel>(parameters, body_radius_m);
  const std::vector<std::string> names = synthetic_model_names();
  const std::vector<std::string_view> valid(names.begin(), names.end());
  throw InputError(fmt::format("unknown synthetic field model '{}'; {}", model,
                               suggest_name(model, valid, "models")));
}

}  // namespace eglider
