#include "fields/synthetic/pic_like_model.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fields/synthetic/body_interior.h"
#include "fields/synthetic/debye_sphere_model.h"
#include "fields/synthetic/model_parameters.h"
#include "fields/synthetic/small_linear_solve.h"
#include "fields/synthetic/surface_profiles.h"

namespace eglider {

struct PicLikeModel::Parts {
  nlohmann::ordered_json resolved, plasma;
  double dayside_V;
  ScreenedSphere global;
  SunlitSheath sheath;
  PlasmaWake wake;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

std::vector<double> combine(double day_V, const std::vector<double>& day, double night_V,
                            const std::vector<double>& night) {
  std::vector<double> a(day.size());
  for (std::size_t l = 0; l < a.size(); ++l)
    a[l] = day_V * day[l] + night_V * night[l];
  return a;
}

}  // namespace

PicLikeModel::Parts PicLikeModel::build(const nlohmann::json& parameters, double body_radius_m) {
  check_body_radius("pic-like", body_radius_m);
  const double R = body_radius_m;
  ModelParameters p(
      "pic-like", parameters,
      {"sunlit_surface_potential_V", "shadowed_surface_potential_V", "terminator_width_mu", "l_max",
       "solar_wind_debye_length_m", "photoelectron_debye_length_m", "sheath_minimum_height_m",
       "sheath_minimum_potential_V", "sheath_terminator_blend_mu", "wake_depth_V",
       "wake_mach_cone_half_angle_deg", "wake_length_m"});
  const double sunlit = p.number("sunlit_surface_potential_V", 9.0, {-kInf, kInf});
  const double shadowed = p.number("shadowed_surface_potential_V", -43.0, {-kInf, kInf});
  const double width = p.number("terminator_width_mu", 0.05, {0.005, 1.0});
  const int l_max = p.integer("l_max", 160, 1, 2000);
  const double lambda_sw = p.number("solar_wind_debye_length_m", 12.17, {0.0, kInf, true});
  const double lambda_pe = p.number("photoelectron_debye_length_m", 1.38, {0.0, kInf, true});
  const double h_min = p.number("sheath_minimum_height_m", 2.0, {0.0, kInf, true});
  // A minimum followed by a monotonic rise to the ambient 0 V has to be negative.
  const double phi_min =
      p.number("sheath_minimum_potential_V", -3.0, {-kInf, std::fmin(0.0, sunlit), false, true});
  const double blend = p.number("sheath_terminator_blend_mu", 0.1, {0.0, 1.0, true});
  const double depth = p.number("wake_depth_V", 2.0, {0.0, kInf});
  const double alpha_deg = p.number("wake_mach_cone_half_angle_deg", 6.5, {0.0, 45.0, true});
  const double length = p.number("wake_length_m", 150.0, {0.0, kInf, true});
  if (length <= R) {
    p.fail("wake_length_m", fmt::format("must exceed the body radius ({} m; got {} m)", R, length));
  }

  // Sub-solar profile phi(h) = V_d D_day(h) + V_n D_night(h) + c1 e1(h) + c2 e2(h), linear
  // in (V_d, c1, c2); require phi(0) = sunlit, phi(h_min) = phi_min, phi'(h_min) = 0.
  const std::vector<double> day = tanh_coefficients(1.0, 0.0, width, l_max);
  const std::vector<double> night = tanh_coefficients(0.0, 1.0, width, l_max);
  const ScreenedSphere day_part(day, R, lambda_sw), night_part(night, R, lambda_sw);
  const RadialValue d0 = day_part.subsolar(R), n0 = night_part.subsolar(R);
  const RadialValue dm = day_part.subsolar(R + h_min), nm = night_part.subsolar(R + h_min);
  const double e1 = std::exp(-h_min / lambda_pe), e2 = e1 * e1;
  const double m[3][3] = {{d0.potential_V, 1.0, 1.0},
                          {dm.potential_V, e1, e2},
                          {dm.d_potential_dr_V_m, -e1 / lambda_pe, -2.0 * e2 / lambda_pe}};
  const double b[3] = {sunlit - shadowed * n0.potential_V, phi_min - shadowed * nm.potential_V,
                       -shadowed * nm.d_potential_dr_V_m};
  double x[3];
  const std::string context =
      fmt::format("with sheath_minimum_height_m = {} m and photoelectron_debye_length_m = {} m",
                  h_min, lambda_pe);
  if (!solve3(m, b, x)) {
    p.fail("sheath_minimum_potential_V", context + " the sheath cannot be solved for");
  }
  const SheathProfile sheath{x[1], x[2], lambda_pe};
  ScreenedSphere global(combine(x[0], day, shadowed, night), R, lambda_sw);

  // The solve fixes the value and slope at h_min only; refuse parameter sets whose
  // sub-solar profile has any other stationary point within 10 solar-wind Debye lengths.
  const auto slope = [&](double h) {
    return global.subsolar(R + h).d_potential_dr_V_m + sheath.at(h).d_potential_dr_V_m;
  };
  constexpr int kSteps = 2000;
  for (int k = 1; k < kSteps; ++k) {
    const double below = h_min * k / kSteps;
    const double above = h_min + 10.0 * lambda_sw * k / kSteps;
    if (!(slope(below) < 0.0) || !(slope(above) > 0.0)) {
      p.fail("sheath_minimum_potential_V",
             fmt::format("{} the sub-solar profile is not single-welled (its slope has the "
                         "wrong sign at {:.3g} m altitude); no sheath of this form fits, try "
                         "another minimum height or potential",
                         context, slope(below) < 0.0 ? above : below));
    }
  }

  nlohmann::ordered_json plasma = {
      {"solar_wind_debye_length_m", lambda_sw},
      {"photoelectron_debye_length_m", lambda_pe},
      {"wake_mach_cone_half_angle_deg", alpha_deg},
      {"screening",
       "global part Debye-Hueckel with solar_wind_debye_length_m; the sheath "
       "and wake terms stand for space charge"}};
  return Parts{p.resolved(),
               std::move(plasma),
               x[0],
               std::move(global),
               SunlitSheath(sheath, R, blend),
               PlasmaWake({depth, alpha_deg * kPi / 180.0, length, R, lambda_sw})};
}

PicLikeModel::PicLikeModel(const nlohmann::json& parameters, double body_radius_m)
    : PicLikeModel(build(parameters, body_radius_m)) {}

PicLikeModel::PicLikeModel(Parts parts)
    : resolved_(std::move(parts.resolved)),
      plasma_(std::move(parts.plasma)),
      dayside_V_(parts.dayside_V),
      global_(std::move(parts.global)),
      sheath_(parts.sheath),
      wake_(parts.wake) {}

FieldPointValue PicLikeModel::outside(Vec3 r_ric_m) const {
  const FieldPointValue g = global_.evaluate(r_ric_m);
  const FieldPointValue s = sheath_.evaluate(r_ric_m);
  const FieldPointValue w = wake_.evaluate(r_ric_m);
  return {g.e_field_V_m + s.e_field_V_m + w.e_field_V_m,
          g.potential_V + s.potential_V + w.potential_V};
}

FieldPointValue PicLikeModel::evaluate(Vec3 r_ric_m) const {
  return with_body_interior(r_ric_m, global_.body_radius_m(),
                            [this](Vec3 r) { return outside(r); });
}

}  // namespace eglider
