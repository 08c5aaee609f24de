#pragma once
// Equilibrium basins: a basin campaign's samples (one per pixel of a plane grid around the hold
// target) classified into an image: held near the target for the whole duration, impact,
// escape, captured near another equilibrium of the model, other; stored in the results file.
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/equilibria.h"
#include "host/base/choice_table.h"
#include "host/engine/sample_batch.h"
#include "host/model/basin_grid.h"

namespace eglider {

enum class BasinClass : std::uint8_t {
  kHeld = 0,  // inside the hold sphere at every step of the duration
  kImpact = 1,
  kEscape = 2,
  kCaptured = 3,    // ended the duration within capture_radius of another equilibrium
  kOther = 4,       // left the hold (or the field's domain) and ended elsewhere
  kFailed = 5,      // non-finite state or integrator failure: a numerical, not physical, end
  kInsideBody = 6,  // the pixel lies inside the body: not a state
};
constexpr int kBasinClassCount = 7;
// In code order: index k is class code k (the /basin/class `names` attribute).
inline constexpr ChoiceTable<BasinClass, kBasinClassCount> kBasinClassNames{
    {{"held", BasinClass::kHeld},
     {"impact", BasinClass::kImpact},
     {"escape", BasinClass::kEscape},
     {"captured", BasinClass::kCaptured},
     {"other", BasinClass::kOther},
     {"failed", BasinClass::kFailed},
     {"inside_body", BasinClass::kInsideBody}}};
inline const char* basin_class_name(BasinClass c) {
  return choice_name(kBasinClassNames, c).data();
}

struct BasinMap {
  BasinGrid grid;
  std::vector<std::uint8_t> classes;  // rows x columns, first axis fastest
  std::vector<double> hold_time_s;
  std::vector<int> captured_by;         // index into `equilibria`, -1 when not captured
  std::vector<Equilibrium> equilibria;  // the model's equilibria other than the target
  std::array<long long, kBasinClassCount> counts{};
  bool equilibria_searched;  // false for an eccentric orbit: no U, no capture class
};

// `equilibria` are candidates for capture; those within capture_radius of the hold centre are
// the target itself and are dropped.
BasinClass classify_basin_pixel(const SampleResult& result, Vec3 initial_m, double impact_radius_m,
                                const std::vector<Equilibrium>& equilibria, double capture_radius_m,
                                int* captured_by);

// Classifies a finished basin campaign; searches the model's equilibria (default region, the
// campaign's charge-to-mass ratio) to tell captures. `field` is the campaign's, reused.
BasinMap make_basin_map(const CampaignSettings& settings, const CampaignField& field,
                        const SampleOutputs& outputs);

}  // namespace eglider
