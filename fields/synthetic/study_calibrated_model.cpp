#include "fields/synthetic/study_calibrated_model.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fields/synthetic/body_interior.h"
#include "fields/synthetic/debye_sphere_model.h"
#include "fields/synthetic/model_parameters.h"
#include "fields/synthetic/small_linear_solve.h"
#include "fields/synthetic/surface_profiles.h"

namespace eglider {

struct StudyCalibratedModel::Parts {
  nlohmann::ordered_json resolved, plasma;
  double dayside_V, nightside_V, focus_center_x_m;
  ScreenedSphere global;
  SunlitSheath sheath;
  SunlitDoubleLayer layer;
  ExtendedField extended;
  PlasmaWake wake;
  IonFocus focus;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kName = "study-calibrated";

std::vector<double> combine(double day_V, const std::vector<double>& day, double night_V,
                            const std::vector<double>& night) {
  std::vector<double> a(day.size());
  for (std::size_t l = 0; l < a.size(); ++l)
    a[l] = day_V * day[l] + night_V * night[l];
  return a;
}

RadialValue operator+(RadialValue a, RadialValue b) {
  return {a.potential_V + b.potential_V, a.d_potential_dr_V_m + b.d_potential_dr_V_m};
}

// The root u in [-1, 1] of u exp(-u^2/2) = c, |c| < exp(-1/2); the left side rises monotonically
// there, so bisection to rounding is enough.
double gaussian_slope_root(double c) {
  double lo = -1.0, hi = 1.0;
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid * std::exp(-0.5 * mid * mid) < c ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The field of a sum of terms, each with evaluate(Vec3).
template <class... Terms>
FieldPointValue sum_at(Vec3 r, const Terms&... terms) {
  FieldPointValue sum{{0.0, 0.0, 0.0}, 0.0};
  const auto add = [&](const FieldPointValue& v) {
    sum = {sum.e_field_V_m + v.e_field_V_m, sum.potential_V + v.potential_V};
  };
  (add(terms.evaluate(r)), ...);
  return sum;
}

struct Levels {
  double night_V, day_V;
  SheathProfile sheath;
};

}  // namespace

StudyCalibratedModel::Parts StudyCalibratedModel::build(const nlohmann::json& parameters,
                                                        double body_radius_m) {
  check_body_radius(kName, body_radius_m);
  const double R = body_radius_m;
  ModelParameters p(kName, parameters,
                    {"sunlit_surface_potential_V",
                     "shadowed_surface_potential_V",
                     "terminator_width_mu",
                     "l_max",
                     "solar_wind_debye_length_m",
                     "photoelectron_debye_length_m",
                     "sheath_minimum_height_m",
                     "sheath_minimum_potential_V",
                     "sheath_terminator_blend_mu",
                     "extended_field_V_m",
                     "extended_field_radius_m",
                     "extended_field_falloff_m",
                     "double_layer_step_V",
                     "double_layer_height_m",
                     "double_layer_thickness_m",
                     "wake_depth_V",
                     "wake_mach_cone_half_angle_deg",
                     "wake_length_m",
                     "ion_focus_potential_V",
                     "ion_focus_length_m",
                     "ion_focus_radius_m",
                     "dark_field_reversal_x_m"});
  const double sunlit = p.number("sunlit_surface_potential_V", 9.0, {-kInf, kInf});
  const double shadowed = p.number("shadowed_surface_potential_V", -43.0, {-kInf, kInf});
  const double width = p.number("terminator_width_mu", 0.05, {0.005, 1.0});
  const int l_max = p.integer("l_max", 160, 1, 2000);
  const double lambda_sw = p.number("solar_wind_debye_length_m", 12.17, {0.0, kInf, true});
  const double lambda_pe = p.number("photoelectron_debye_length_m", 1.38, {0.0, kInf, true});
  const double h_min = p.number("sheath_minimum_height_m", 2.0, {0.0, kInf, true});
  const double phi_min =
      p.number("sheath_minimum_potential_V", -12.5, {-kInf, std::fmin(0.0, sunlit), false, true});
  const double blend = p.number("sheath_terminator_blend_mu", 0.1, {0.0, 1.0, true});
  const ExtendedFieldShape extended_shape{
      p.number("extended_field_V_m", 0.22, {0.0, kInf}),
      p.number("extended_field_radius_m", 64.0, {0.0, kInf, true}),
      p.number("extended_field_falloff_m", 4.0, {0.0, kInf, true})};
  const DoubleLayerShape layer_shape{p.number("double_layer_step_V", 0.3, {0.0, kInf}),
                                     p.number("double_layer_height_m", 30.0, {0.0, kInf, true}),
                                     p.number("double_layer_thickness_m", 3.0, {0.0, kInf, true})};
  const double depth = p.number("wake_depth_V", 2.0, {0.0, kInf});
  const double alpha_deg = p.number("wake_mach_cone_half_angle_deg", 6.5, {0.0, 45.0, true});
  const double length = p.number("wake_length_m", 150.0, {0.0, kInf, true});
  if (length <= R)
    p.fail("wake_length_m", fmt::format("must exceed the body radius ({} m; got {} m)", R, length));
  const double focus_V = p.number("ion_focus_potential_V", 0.2, {0.0, kInf, true});
  const double focus_length = p.number("ion_focus_length_m", 10.0, {0.0, kInf, true});
  const double focus_radius = p.number("ion_focus_radius_m", 10.0, {0.0, kInf, true});
  const double x_rev = p.number("dark_field_reversal_x_m", 105.35, {0.0, kInf, true});
  if (x_rev <= R) {
    p.fail("dark_field_reversal_x_m",
           fmt::format("must exceed the body radius ({} m; got {} m)", R, x_rev));
  }

  const std::vector<double> day = tanh_coefficients(1.0, 0.0, width, l_max);
  const std::vector<double> night = tanh_coefficients(0.0, 1.0, width, l_max);
  const ScreenedSphere day_part(day, R, lambda_sw), night_part(night, R, lambda_sw);
  const ExtendedField extended(extended_shape);
  const SunlitDoubleLayer layer(layer_shape, R, blend);
  const PlasmaWake wake({depth, alpha_deg * kPi / 180.0, length, R, lambda_sw});
  const std::string context =
      fmt::format("with sheath_minimum_height_m = {} m and photoelectron_debye_length_m = {} m",
                  h_min, lambda_pe);

  // The levels for a given hump: at the anti-solar point only the screened part's night level,
  // the extended field and the hump are nonzero (the sheath and the double layer are sunlit
  // only, the wake vanishes on the surface), which fixes the night level. On the sub-solar axis
  // the profile is then linear in (V_d, c1, c2): phi(0) = sunlit, phi(h_min) = phi_min,
  // phi'(h_min) = 0.
  const auto solve_levels = [&](const IonFocus& focus) {
    const double night_V =
        shadowed - extended.at(R).potential_V - focus.evaluate({R, 0.0, 0.0}).potential_V;
    const auto known = [&](double h) {
      const FieldPointValue f = focus.evaluate({-(R + h), 0.0, 0.0});
      // On the sub-solar axis r grows as x falls, so d phi/dr = -d phi/dx = E_x.
      const RadialValue n = night_part.subsolar(R + h);
      return RadialValue{night_V * n.potential_V, night_V * n.d_potential_dr_V_m} +
             extended.at(R + h) + layer.at(h) + RadialValue{f.potential_V, f.e_field_V_m.x};
    };
    const RadialValue d0 = day_part.subsolar(R), dm = day_part.subsolar(R + h_min);
    const RadialValue k0 = known(0.0), km = known(h_min);
    // The layer decays as exp(-2h/lambda_pe) and exp(-4h/lambda_pe): with lambda_pe itself (the
    // pic-like form) the drop to the minimum needs a negative tail whose field overshoots above
    // it and decays faster than 1/r^2, which would make the sunlit axis stable in 1-D at 3 to
    // 8 m altitude, where the study finds no stable point (docs/synthetic-fields.md).
    const double l = 0.5 * lambda_pe;
    const double e1 = std::exp(-h_min / l), e2 = e1 * e1;
    const double m[3][3] = {{d0.potential_V, 1.0, 1.0},
                            {dm.potential_V, e1, e2},
                            {dm.d_potential_dr_V_m, -e1 / l, -2.0 * e2 / l}};
    const double b[3] = {sunlit - k0.potential_V, phi_min - km.potential_V, -km.d_potential_dr_V_m};
    double x[3];
    if (!solve3(m, b, x))
      p.fail("sheath_minimum_potential_V", context + " the sheath cannot be solved for");
    return Levels{night_V, x[0], SheathProfile{x[1], x[2], 0.5 * lambda_pe}};
  };

  // The hump's centre x_f puts the maximum of the dark-axis potential at x_rev: with u =
  // (x_rev - x_f)/s_x, the hump's slope there, -A u exp(-u^2/2)/s_x, cancels the slope of the
  // rest. The levels depend on the hump only through its value on the surface, so a few
  // alternations converge.
  double x_f = x_rev - focus_length;
  Levels levels{0.0, 0.0, SheathProfile{0.0, 0.0, 0.5 * lambda_pe}};
  for (int iteration = 0;; ++iteration) {
    levels = solve_levels(IonFocus({focus_V, x_f, focus_length, focus_radius}));
    const ScreenedSphere global(combine(levels.day_V, day, levels.night_V, night), R, lambda_sw);
    const Vec3 at{x_rev, 0.0, 0.0};
    const double rest_slope =
        -(global.evaluate(at).e_field_V_m.x + extended.evaluate(at).e_field_V_m.x +
          wake.evaluate(at).e_field_V_m.x);
    const double c = rest_slope * focus_length / focus_V;
    if (!(std::fabs(c) < std::exp(-0.5))) {
      p.fail("ion_focus_potential_V",
             fmt::format("a hump of {} V and ion_focus_length_m = {} m is too weak to reverse "
                         "E_x on the dark axis at dark_field_reversal_x_m = {} m (the rest of "
                         "the field has a slope of {:.3g} V/m there; the hump needs more than "
                         "{:.3g} V)",
                         focus_V, focus_length, x_rev, rest_slope,
                         std::fabs(rest_slope) * focus_length / std::exp(-0.5)));
    }
    const double next = x_rev - focus_length * gaussian_slope_root(c);
    const bool converged = std::fabs(next - x_f) < 1e-9;
    x_f = next;
    if (converged)
      break;
    if (iteration == 50)
      p.fail("dark_field_reversal_x_m", "the ion-focusing hump's centre did not converge");
  }

  const IonFocus focus({focus_V, x_f, focus_length, focus_radius});
  levels = solve_levels(focus);
  ScreenedSphere global(combine(levels.day_V, day, levels.night_V, night), R, lambda_sw);
  const SunlitSheath sheath(levels.sheath, R, blend);

  // The solve fixes values and slopes at a few points only. Refuse parameter sets whose
  // sub-solar profile has another stationary point before the extended field has faded, or
  // whose dark-axis E_x changes sign anywhere but at x_rev (within one hump length beyond).
  const auto total = [&](Vec3 r) {
    return sum_at(r, global, sheath, layer, extended, wake, focus);
  };
  const double h_top =
      std::fmax(10.0 * lambda_sw, extended_shape.radius_m + 10.0 * extended_shape.falloff_m - R);
  constexpr int kSteps = 4000;
  for (int k = 1; k < kSteps; ++k) {
    const double below = h_min * k / kSteps;
    const double above = h_min + (h_top - h_min) * k / kSteps;
    // E_x = d phi/dr on the sub-solar axis.
    const double slope_below = total({-(R + below), 0.0, 0.0}).e_field_V_m.x;
    const double slope_above = total({-(R + above), 0.0, 0.0}).e_field_V_m.x;
    if (!(slope_below < 0.0) || !(slope_above > 0.0)) {
      p.fail("sheath_minimum_potential_V",
             fmt::format("{} the sub-solar profile is not single-welled (its slope has the "
                         "wrong sign at {:.3g} m altitude); no sheath of this form fits, try "
                         "another minimum height or potential, or a smaller double_layer_step_V",
                         context, slope_below < 0.0 ? above : below));
    }
    const double x_in = R + (x_rev - R) * k / kSteps;
    const double x_out = x_rev + focus_length * k / kSteps;
    const double e_in = total({x_in, 0.0, 0.0}).e_field_V_m.x;
    const double e_out = total({x_out, 0.0, 0.0}).e_field_V_m.x;
    if (!(e_in < 0.0) || !(e_out > 0.0)) {
      p.fail("dark_field_reversal_x_m",
             fmt::format("E_x on the dark axis must be negative from the surface to {} m and "
                         "positive for ion_focus_length_m = {} m beyond; it has the wrong sign "
                         "at x = {:.4g} m",
                         x_rev, focus_length, e_in < 0.0 ? x_out : x_in));
    }
  }

  nlohmann::ordered_json plasma = {
      {"solar_wind_debye_length_m", lambda_sw},
      {"photoelectron_debye_length_m", lambda_pe},
      {"wake_mach_cone_half_angle_deg", alpha_deg},
      {"screening",
       "global part Debye-Hueckel with solar_wind_debye_length_m; the sheath, extended-field, "
       "double-layer, wake and ion-focus terms are shape terms fitted to the study's results, "
       "not plasma solutions"}};
  return Parts{
      p.resolved(), std::move(plasma), levels.day_V, levels.night_V, x_f, std::move(global), sheath,
      layer,        extended,          wake,         focus};
}

StudyCalibratedModel::StudyCalibratedModel(const nlohmann::json& parameters, double body_radius_m)
    : StudyCalibratedModel(build(parameters, body_radius_m)) {}

StudyCalibratedModel::StudyCalibratedModel(Parts parts)
    : resolved_(std::move(parts.resolved)),
      plasma_(std::move(parts.plasma)),
      dayside_V_(parts.dayside_V),
      nightside_V_(parts.nightside_V),
      focus_center_x_m_(parts.focus_center_x_m),
      global_(std::move(parts.global)),
      sheath_(parts.sheath),
      layer_(parts.layer),
      extended_(parts.extended),
      wake_(parts.wake),
      focus_(parts.focus) {}

FieldPointValue StudyCalibratedModel::outside(Vec3 r_ric_m) const {
  return sum_at(r_ric_m, global_, sheath_, layer_, extended_, wake_, focus_);
}

FieldPointValue StudyCalibratedModel::evaluate(Vec3 r_ric_m) const {
  return with_body_interior(r_ric_m, global_.body_radius_m(),
                            [this](Vec3 r) { return outside(r); });
}

}  // namespace eglider
