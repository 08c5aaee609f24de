// The registry, the parameter diagnostics, and the two simple models (uniform, linear).
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/synthetic/synthetic_registry.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

constexpr double kRadius = 14.0;

std::string error_of(const std::string& model, const nlohmann::json& parameters) {
  try {
    make_synthetic_model(model, parameters, kRadius);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("synthetic models are listed and unknown ones get a suggestion", "[synthetic]") {
  CHECK(synthetic_model_names() == std::vector<std::string>{"uniform", "linear", "debye-sphere",
                                                            "pic-like", "study-calibrated"});
  CHECK(error_of("pic_like", {}) ==
        "unknown synthetic field model 'pic_like'; did you mean 'pic-like'?");
  CHECK(error_of("plasma", {}) ==
        "unknown synthetic field model 'plasma'; valid models: uniform, linear, debye-sphere, "
        "pic-like, study-calibrated");
}

TEST_CASE("unknown parameters name the model and the closest valid parameter", "[synthetic]") {
  CHECK(error_of("debye-sphere", {{"debye_lenght_m", 10.0}}) ==
        "parameter 'debye_lenght_m' of model 'debye-sphere': unknown; did you mean "
        "'debye_length_m'?");
  CHECK(error_of("pic-like", {{"wake_depth", 3.0}}) ==
        "parameter 'wake_depth' of model 'pic-like': unknown; did you mean 'wake_depth_V'?");
  CHECK(error_of("uniform", {{"colour", 1}}) ==
        "parameter 'colour' of model 'uniform': unknown; valid parameters: e_field_V_m");
  CHECK(error_of("linear", nlohmann::json::array()) ==
        "parameters of synthetic model 'linear' must be a JSON object (got [])");
}

TEST_CASE("bad values name the parameter and the valid range", "[synthetic]") {
  CHECK(error_of("debye-sphere", {{"debye_length_m", -1.0}}) ==
        "parameter 'debye_length_m' of model 'debye-sphere': must be a number > 0 (got -1)");
  CHECK(error_of("debye-sphere", {{"l_max", 2.5}}) ==
        "parameter 'l_max' of model 'debye-sphere': must be an integer in [1, 2000] (got 2.5)");
  CHECK(error_of("debye-sphere", {{"terminator_width_mu", 2.0}}) ==
        "parameter 'terminator_width_mu' of model 'debye-sphere': must be a number in "
        "[0.005, 1] (got 2)");
  CHECK(error_of("debye-sphere", {{"profile", "tan"}}) ==
        "parameter 'profile' of model 'debye-sphere': 'tan' is not valid; did you mean 'tanh'?");
  CHECK(error_of("debye-sphere", {{"profile", "two-term"}, {"l_max", 4}}) ==
        "parameter 'l_max' of model 'debye-sphere': not used with profile 'two-term' (its degree "
        "is 1)");
  CHECK(error_of("debye-sphere", {{"dayside_potential_V", "9 V"}}) ==
        "parameter 'dayside_potential_V' of model 'debye-sphere': must be a number (got \"9 V\")");
  CHECK(
      error_of("uniform", {{"e_field_V_m", {1.0, 2.0}}}) ==
      "parameter 'e_field_V_m' of model 'uniform': must be an array of 3 numbers (got [1.0,2.0])");
  CHECK(error_of("pic-like", {{"sheath_minimum_potential_V", 1.0}}) ==
        "parameter 'sheath_minimum_potential_V' of model 'pic-like': must be a number < 0 (got 1)");
  CHECK(error_of("pic-like", {{"wake_length_m", 10.0}}) ==
        "parameter 'wake_length_m' of model 'pic-like': must exceed the body radius (14 m; got "
        "10 m)");
  CHECK(error_of("pic-like", {{"wake_mach_cone_half_angle_deg", 0.0}}) ==
        "parameter 'wake_mach_cone_half_angle_deg' of model 'pic-like': must be a number in "
        "(0, 45] (got 0)");
  // A minimum this high cannot be reached by a single-welled profile with a 1.38 m layer.
  CHECK_THAT(error_of("pic-like", {{"sheath_minimum_height_m", 8.0}}),
             Catch::StartsWith("parameter 'sheath_minimum_potential_V' of model 'pic-like': with "
                               "sheath_minimum_height_m = 8 m") &&
                 Catch::Contains("not single-welled"));
  CHECK_THAT(error_of("debye-sphere", {}), Catch::Equals("no error"));
  CHECK_THAT(error_of("pic-like", {}), Catch::Equals("no error"));
}

TEST_CASE("resolved parameters rebuild the same model", "[synthetic]") {
  for (const std::string& name : synthetic_model_names()) {
    const auto model = make_synthetic_model(name, nlohmann::json::object(), kRadius);
    const nlohmann::ordered_json resolved = model->resolved_parameters();
    INFO(name << ": " << resolved.dump());
    const auto rebuilt =
        make_synthetic_model(name, nlohmann::json::parse(resolved.dump()), kRadius);
    CHECK(rebuilt->resolved_parameters() == resolved);
    const Vec3 r{-30.0, 12.0, 5.0};
    CHECK(rebuilt->evaluate(r).potential_V == model->evaluate(r).potential_V);
    CHECK(model->name() == name);
  }
  const auto pic = make_synthetic_model("pic-like", nlohmann::json::object(), kRadius);
  CHECK(pic->resolved_parameters().size() == 12);
}

TEST_CASE("uniform and linear models", "[synthetic]") {
  const auto uniform =
      make_synthetic_model("uniform", {{"e_field_V_m", {0.5, -0.25, 2.0}}}, kRadius);
  const FieldPointValue u = uniform->evaluate({2.0, 4.0, -1.0});
  CHECK(u.potential_V == Approx(-(1.0 - 1.0 - 2.0)));
  CHECK(u.e_field_V_m.z == 2.0);

  const nlohmann::json g = {{0.1, 0.02, -0.03}, {0.02, -0.05, 0.04}, {-0.03, 0.04, 0.07}};
  const auto linear =
      make_synthetic_model("linear", {{"e0_V_m", {0.3, 0.0, -0.1}}, {"gradient_V_m2", g}}, kRadius);
  for (Vec3 r : {Vec3{1.0, 2.0, 3.0}, Vec3{-20.0, 5.0, -7.5}}) {
    const FieldPointValue v = linear->evaluate(r);
    // phi is quadratic, so central differences are exact up to rounding.
    const double h = 0.5;
    const double fd_x = -(linear->evaluate(r + Vec3{h, 0, 0}).potential_V -
                          linear->evaluate(r - Vec3{h, 0, 0}).potential_V) /
                        (2 * h);
    const double fd_z = -(linear->evaluate(r + Vec3{0, 0, h}).potential_V -
                          linear->evaluate(r - Vec3{0, 0, h}).potential_V) /
                        (2 * h);
    CHECK(v.e_field_V_m.x == Approx(fd_x).epsilon(1e-12));
    CHECK(v.e_field_V_m.z == Approx(fd_z).epsilon(1e-12));
    CHECK(v.e_field_V_m.y == Approx(0.0 + 0.02 * r.x - 0.05 * r.y + 0.04 * r.z).epsilon(1e-12));
  }
  const nlohmann::json curl = {{0.0, 0.1, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  CHECK(error_of("linear", {{"gradient_V_m2", curl}}) ==
        "parameter 'gradient_V_m2' of model 'linear': must be symmetric for a curl-free field "
        "(entry [0][1] = 0.1 but [1][0] = 0)");
}

}  // namespace
}  // namespace eglider
