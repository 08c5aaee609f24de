#pragma once
// The nominal (undispersed) trajectory of a campaign on the CPU.
#include <memory>
#include <vector>

#include "fields/field_data.h"
#include "host/model/campaign_settings.h"
#include "kernels/propagate.h"

namespace eglider {

struct TrajectoryPoint {
  double t_s;
  TranslationalState state;
};

struct NominalTrajectory {
  PropagationResult<kTranslationalStateSize> result;
  // Every record_every-th accepted step from t = 0, and always the final state; empty when
  // record_every == 0.
  std::vector<TrajectoryPoint> points;
  std::shared_ptr<const FieldData> field;  // the gridded field used, null for analytic ones
};

NominalTrajectory propagate_nominal(const CampaignSettings& settings, long long record_every);

}  // namespace eglider
