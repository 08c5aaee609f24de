#pragma once
// Hovering on the sub-solar line y = z = 0 (study Sec. IV.B): the charge-to-mass ratio that makes
// each point an equilibrium (eq. 43/47), its stability along x (eq. 45-46) and in 3-D
// (analysis/stability.h), and the study's sensitivity sweeps over the spacecraft radius (Table 3)
// and the heliocentric distance (Table 4).
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/analysis_model.h"
#include "analysis/stability.h"
#include "host/base/choice_table.h"

namespace eglider {

struct HoverCurveSettings {
  double from_m;
  double to_m;
  int points;  // evenly spaced from from_m to to_m; those with |x| <= the body radius are skipped
};

// The field's domain along x (default_analysis_region_m), or -300..300 m without a field.
HoverCurveSettings default_hover_settings(const AnalysisModel& model, int points);

// What hovering at a point takes, where some Q/M does.
struct HoverPoint {
  double charge_to_mass_C_kg;  // Q/M = -(3 N^2 x + a_g,x + a_p,x) / E_x
  double d2U_dx2_s2;           // H_xx at that Q/M (eq. 46)
  bool stable_1d;              // d2U/dx2 > 0
  StabilityResult stability;   // the full 3-D classification of H at that Q/M
};

struct HoverRow {
  double x_m;
  double e_x_V_m;
  // The electric acceleration (Q/M) E_x the point needs: -(3 N^2 x + a_g,x + a_p,x).
  double needed_electric_acceleration_m_s2;
  bool inside_field_domain;
  // Empty where no Q/M hovers: E_x = 0 there, or the point is outside the field's domain.
  std::optional<HoverPoint> hover;
};

std::vector<HoverRow> hover_curve(const AnalysisModel& model, const HoverCurveSettings& settings);

// Runs of consecutive rows that hover stably ({first x, last x}); a run never spans the body.
// three_d: the 3-D class "stable"; otherwise the study's 1-D test.
std::vector<std::array<double, 2>> stable_ranges_m(const std::vector<HoverRow>& rows, bool three_d);

// The campaign model with the spacecraft radius changed: only the SRP area pi R^2 depends on it
// (mass, optical coefficients and the point charge stay), as in the study's Table 3 sweep.
AnalysisModel with_spacecraft_radius(AnalysisModel model, double campaign_radius_m,
                                     double radius_m);

// The body moved to a circular orbit of radius d: the SRP flux scales as 1/d^2 and N follows
// Kepler's third law from the campaign's own N, N(d) = N (a / d)^(3/2), so d = a reproduces the
// campaign exactly. The plasma field is held unchanged (the study's assumption, Table 4) unless
// the sweep gives a field for each distance (FieldAtDistance).
AnalysisModel at_heliocentric_distance(AnalysisModel model, double distance_au);

// The campaign's field regenerated at a distance (AU): the heliocentric plasma scaling. Empty:
// the field is held.
using FieldAtDistance = std::function<CampaignField(double distance_au)>;

// |a_p| in sunlight at the body's distance (the CW frame's semi-major axis), m/s^2.
double srp_at_body_m_s2(const DynamicsModel& dynamics);

enum class HoverSweepParameter { kRadius, kDistance };
// The sweeps' names on the command line, in JSON rows and in the hover file.
inline constexpr ChoiceTable<HoverSweepParameter, 2> kHoverSweepNames{
    {{"radius", HoverSweepParameter::kRadius}, {"distance_au", HoverSweepParameter::kDistance}}};

struct HoverSweepCurve {
  double value;  // radius (m) or distance (AU)
  double mean_motion_rad_s;
  double srp_acceleration_m_s2;  // at the body's distance
  std::vector<HoverRow> rows;
  // |Q/M| / |Q/M of the campaign| at the same x; empty where either is undefined or the
  // campaign's is zero.
  std::vector<std::optional<double>> qm_normalized;
  // The curve's field scaling (FieldMetadata::plasma_scaling); null when the field is the
  // campaign's.
  nlohmann::ordered_json plasma_scaling;
};

// `campaign_rows` is hover_curve(campaign_model, settings): the normalisation's reference.
std::vector<HoverSweepCurve> sweep_hover(const AnalysisModel& campaign_model,
                                         double campaign_radius_m, HoverSweepParameter parameter,
                                         const std::vector<double>& values,
                                         const HoverCurveSettings& settings,
                                         const std::vector<HoverRow>& campaign_rows,
                                         const FieldAtDistance& field_at_distance = {});

}  // namespace eglider
