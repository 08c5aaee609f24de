#include "analysis/basin_map.h"

#include <string>

#include "analysis/analysis_model.h"
#include "host/model/model_factory.h"

namespace eglider {

BasinClass classify_basin_pixel(const SampleResult& result, Vec3 initial_m, double impact_radius_m,
                                const std::vector<Equilibrium>& equilibria, double capture_radius_m,
                                int* captured_by) {
  *captured_by = -1;
  if (norm(initial_m) <= impact_radius_m)
    return BasinClass::kInsideBody;
  switch (result.outcome) {
    case SampleOutcome::kHeld:
      return BasinClass::kHeld;
    case SampleOutcome::kImpact:
      return BasinClass::kImpact;
    case SampleOutcome::kEscape:
      return BasinClass::kEscape;
    case SampleOutcome::kNonFinite:
    case SampleOutcome::kIntegratorFailure:
      return BasinClass::kFailed;
    case SampleOutcome::kLostHold:
    case SampleOutcome::kLeftField:
    default:
      break;
  }
  if (result.outcome == SampleOutcome::kLostHold) {
    double nearest_m = capture_radius_m;
    for (std::size_t k = 0; k < equilibria.size(); ++k) {
      const double d = norm(result.final_position_m - equilibria[k].position_m);
      if (d <= nearest_m) {
        nearest_m = d;
        *captured_by = static_cast<int>(k);
      }
    }
    if (*captured_by >= 0)
      return BasinClass::kCaptured;
  }
  return BasinClass::kOther;
}

BasinMap make_basin_map(const CampaignSettings& settings, const CampaignField& field,
                        const SampleOutputs& outputs) {
  const BasinSection& basin = *settings.basin;
  BasinMap map;
  map.grid = make_basin_grid(basin);
  map.equilibria_searched = settings.orbit.eccentricity == 0.0;
  if (map.equilibria_searched) {
    const AnalysisModel model = make_analysis_model(settings, field);
    EquilibriumSearchSettings search;
    search.region_m = default_analysis_region_m(model);
    const Vec3 target{settings.hold.center_m[0], settings.hold.center_m[1],
                      settings.hold.center_m[2]};
    for (const Equilibrium& e :
         find_equilibria(model, settings.spacecraft.charge_to_mass_C_kg, search)) {
      if (norm(e.position_m - target) > basin.capture_radius_m)
        map.equilibria.push_back(e);
    }
  }
  const std::size_t pixels = outputs.results.size();
  map.classes.resize(pixels);
  map.hold_time_s.resize(pixels);
  map.captured_by.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    const SampleResult& r = outputs.results[i];
    const BasinClass c =
        classify_basin_pixel(r, basin_pixel_position(map.grid, static_cast<long long>(i)),
                             settings.body.radius_m + settings.spacecraft.radius_m, map.equilibria,
                             basin.capture_radius_m, &map.captured_by[i]);
    map.classes[i] = static_cast<std::uint8_t>(c);
    map.hold_time_s[i] = c == BasinClass::kInsideBody ? 0.0 : r.hold_time_s;
    ++map.counts[static_cast<int>(c)];
  }
  return map;
}

}  // namespace eglider
