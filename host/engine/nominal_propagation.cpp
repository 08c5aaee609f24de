#include "host/engine/nominal_propagation.h"

#include <variant>

#include "host/model/model_factory.h"

namespace eglider {
namespace {

class DecimatingRecorder {
 public:
  DecimatingRecorder(long long every, std::vector<TrajectoryPoint>* points)
      : every_(every), points_(points) {}

  void operator()(double t_s, const TranslationalState& state) {
    if (every_ > 0 && calls_ % every_ == 0)
      points_->push_back({t_s, state});
    ++calls_;
  }

 private:
  long long every_;
  long long calls_ = 0;
  std::vector<TrajectoryPoint>* points_;
};

}  // namespace

NominalTrajectory propagate_nominal(const CampaignSettings& settings, long long record_every) {
  const DynamicsModel model = make_dynamics_model(settings);
  const PropagationSettings propagation = make_propagation_settings(settings);
  const TranslationalState initial = make_initial_state(settings);
  NominalTrajectory trajectory{};
  DecimatingRecorder recorder(record_every, &trajectory.points);
  const CampaignField field = make_campaign_field(settings);
  trajectory.field = field.data;
  trajectory.result = std::visit(
      [&](const auto& field) {
        using Field = std::decay_t<decltype(field)>;
        const TranslationalRhs<Field> rhs{model, field};
        return propagate(rhs, propagation, initial, recorder);
      },
      field.sampler);
  if (record_every > 0 &&
      (trajectory.points.empty() || trajectory.points.back().t_s != trajectory.result.t_final_s)) {
    trajectory.points.push_back({trajectory.result.t_final_s, trajectory.result.final_state});
  }
  return trajectory;
}

}  // namespace eglider
