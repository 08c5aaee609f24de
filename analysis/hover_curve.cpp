#include "analysis/hover_curve.h"

#include <cmath>

#include "kernels/physics/constants.h"

namespace eglider {

HoverCurveSettings default_hover_settings(const AnalysisModel& model, int points) {
  const std::array<double, 6> region = default_analysis_region_m(model);
  return {region[0], region[1], points};
}

std::vector<HoverRow> hover_curve(const AnalysisModel& model, const HoverCurveSettings& settings) {
  std::vector<HoverRow> rows;
  const double span_m = settings.to_m - settings.from_m;
  for (int i = 0; i < settings.points; ++i) {
    // (span i) / (n - 1) rather than i steps: round values (-42 m) come out exact, and the last
    // point is to_m itself.
    const double x = i == settings.points - 1
                         ? settings.to_m
                         : settings.from_m + span_m * i / (settings.points - 1);
    if (std::fabs(x) <= impact_radius_m(model))
      continue;
    const Vec3 r{x, 0.0, 0.0};
    // With Q = 0 the electric term vanishes, so grad U is minus everything Q E must balance.
    const PotentialPoint uncharged = evaluate_potential(model, 0.0, r);
    HoverRow row{x, uncharged.e_field_V_m.x, uncharged.gradient_m_s2.x,
                 uncharged.inside_field_domain, std::nullopt};
    const double qm = row.needed_electric_acceleration_m_s2 / row.e_x_V_m;
    // A denormal E_x overflows Q/M: no finite charge hovers there either.
    if (row.inside_field_domain && row.e_x_V_m != 0.0 && std::isfinite(qm)) {
      const Mat3 h = evaluate_potential(model, qm, r).hessian_s2;
      row.hover = HoverPoint{qm, h.m[0][0], stable_along_x(h),
                             classify_equilibrium(h, model.dynamics.frame.orbit.mean_motion_rad_s)};
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::array<double, 2>> stable_ranges_m(const std::vector<HoverRow>& rows,
                                                   bool three_d) {
  std::vector<std::array<double, 2>> ranges;
  bool open = false;
  for (const HoverRow& row : rows) {
    const bool stable =
        row.hover && (three_d ? row.hover->stability.stability == StabilityClass::kStable
                              : row.hover->stable_1d);
    const bool same_side = open && (ranges.back()[1] < 0.0) == (row.x_m < 0.0);
    if (stable && same_side)
      ranges.back()[1] = row.x_m;
    else if (stable)
      ranges.push_back({row.x_m, row.x_m});
    open = stable;
  }
  return ranges;
}

AnalysisModel with_spacecraft_radius(AnalysisModel model, double campaign_radius_m,
                                     double radius_m) {
  const double ratio = radius_m / campaign_radius_m;
  model.dynamics.srp.acceleration_1au_m_s2 *= ratio * ratio;
  return model;
}

AnalysisModel at_heliocentric_distance(AnalysisModel model, double distance_au) {
  HeliocentricOrbit& orbit = model.dynamics.frame.orbit;
  const double distance_m = distance_au * constants::kAstronomicalUnit_m;
  // The CW frame's SRP flux is set by the semi-major axis (kernels/physics/orbit.h).
  orbit.mean_motion_rad_s *= std::pow(orbit.semi_major_axis_m / distance_m, 1.5);
  orbit.semi_major_axis_m = distance_m;
  return model;
}

double srp_at_body_m_s2(const DynamicsModel& dynamics) {
  if (!dynamics.srp.enabled)
    return 0.0;
  const double au_over_d = constants::kAstronomicalUnit_m / dynamics.frame.orbit.semi_major_axis_m;
  return dynamics.srp.acceleration_1au_m_s2 * au_over_d * au_over_d;
}

std::vector<HoverSweepCurve> sweep_hover(const AnalysisModel& campaign_model,
                                         double campaign_radius_m, HoverSweepParameter parameter,
                                         const std::vector<double>& values,
                                         const HoverCurveSettings& settings,
                                         const std::vector<HoverRow>& campaign_rows,
                                         const FieldAtDistance& field_at_distance) {
  std::vector<HoverSweepCurve> curves;
  for (double value : values) {
    AnalysisModel model = parameter == HoverSweepParameter::kRadius
                              ? with_spacecraft_radius(campaign_model, campaign_radius_m, value)
                              : at_heliocentric_distance(campaign_model, value);
    const bool rescaled = parameter == HoverSweepParameter::kDistance && field_at_distance;
    if (rescaled)
      model.field = field_at_distance(value);
    HoverSweepCurve curve{value,
                          model.dynamics.frame.orbit.mean_motion_rad_s,
                          srp_at_body_m_s2(model.dynamics),
                          hover_curve(model, settings),
                          {},
                          rescaled && model.field.data ? model.field.data->metadata.plasma_scaling
                                                       : nlohmann::ordered_json()};
    // Same settings, same model geometry: row i is at the same x in every curve.
    for (size_t i = 0; i < curve.rows.size(); ++i) {
      const auto& swept = curve.rows[i].hover;
      const auto& reference = campaign_rows[i].hover;
      const bool defined = swept && reference && reference->charge_to_mass_C_kg != 0.0;
      curve.qm_normalized.push_back(
          defined ? std::optional<double>(std::fabs(swept->charge_to_mass_C_kg) /
                                          std::fabs(reference->charge_to_mass_C_kg))
                  : std::nullopt);
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace eglider
