#include "fields/synthetic/debye_sphere_model.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fields/synthetic/body_interior.h"
#include "fields/synthetic/model_parameters.h"
#include "fields/synthetic/surface_profiles.h"
#include "host/base/errors.h"

namespace eglider {

void check_body_radius(const std::string& model, double body_radius_m) {
  if (!(std::isfinite(body_radius_m) && body_radius_m > 0.0)) {
    throw InputError(
        fmt::format("synthetic model '{}': body radius must be finite and > 0 m "
                    "(got {})",
                    model, body_radius_m));
  }
}

ScreenedSphere DebyeSphereModel::build(const nlohmann::json& parameters, double body_radius_m,
                                       nlohmann::ordered_json& resolved) {
  check_body_radius("debye-sphere", body_radius_m);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ModelParameters p("debye-sphere", parameters,
                    {"profile", "dayside_potential_V", "nightside_potential_V",
                     "terminator_width_mu", "l_max", "debye_length_m"});
  const std::string profile = p.choice("profile", "tanh", {"tanh", "two-term", "step"});
  const double day = p.number("dayside_potential_V", 9.0, {-kInf, kInf});
  const double night = p.number("nightside_potential_V", -43.0, {-kInf, kInf});
  std::vector<double> a;
  if (profile == "two-term") {
    p.refuse_if_given("terminator_width_mu", "only used with profile 'tanh'");
    p.refuse_if_given("l_max", "not used with profile 'two-term' (its degree is 1)");
    a = two_term_coefficients(day, night);
  } else if (profile == "step") {
    p.refuse_if_given("terminator_width_mu", "only used with profile 'tanh'");
    a = step_coefficients(day, night, p.integer("l_max", 160, 1, 2000));
  } else {
    const double width = p.number("terminator_width_mu", 0.05, {0.005, 1.0});
    a = tanh_coefficients(day, night, width, p.integer("l_max", 160, 1, 2000));
  }
  const double lambda = p.number("debye_length_m", 12.17, {0.0, kInf, true});
  resolved = p.resolved();
  return ScreenedSphere(std::move(a), body_radius_m, lambda);
}

DebyeSphereModel::DebyeSphereModel(const nlohmann::json& parameters, double body_radius_m)
    : sphere_(build(parameters, body_radius_m, resolved_)) {}

FieldPointValue DebyeSphereModel::evaluate(Vec3 r_ric_m) const {
  return with_body_interior(r_ric_m, sphere_.body_radius_m(),
                            [this](Vec3 r) { return sphere_.evaluate(r); });
}

nlohmann::ordered_json DebyeSphereModel::plasma_parameters() const {
  return {{"debye_length_m", sphere_.debye_length_m()},
          {"screening", "Debye-Hueckel, lap(phi) = phi / debye_length^2 outside the body"}};
}

}  // namespace eglider
