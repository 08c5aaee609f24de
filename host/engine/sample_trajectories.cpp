#include "host/engine/sample_trajectories.h"

#include <algorithm>
#include <variant>

#include "kernels/engine/run_sample.h"

namespace eglider {
namespace {

struct Recorder {
  long long every;
  SampleTrajectory* out;
  long long calls = 0;
  void operator()(double t_s, const TranslationalState& state) {
    if (calls++ % every == 0) {
      out->t_s.push_back(t_s);
      out->states.push_back(state);
    }
  }
};

}  // namespace

std::vector<SampleTrajectory> record_trajectories(const EngineSettings& settings,
                                                  const CampaignField& field,
                                                  const SampleOutputs& outputs, long long count,
                                                  long long every) {
  std::vector<SampleTrajectory> trajectories;
  const long long n = std::min<long long>(count, static_cast<long long>(outputs.draws.size()));
  for (long long i = 0; i < n; ++i) {
    SampleTrajectory trajectory{i, {}, {}};
    const SampleSetup setup = make_sample_setup(settings, outputs.draws[i]);
    Recorder recorder{every, &trajectory};
    const auto run = std::visit(
        [&](const auto& sampler) {
          using Field = std::decay_t<decltype(sampler)>;
          const TranslationalRhs<Field> rhs{setup.model, scaled(sampler, setup.field_scale)};
          return propagate(rhs, sample_propagation(settings, setup.spacecraft_radius_m),
                           setup.initial, recorder);
        },
        field.sampler);
    if (trajectory.t_s.empty() || trajectory.t_s.back() != run.t_final_s) {
      trajectory.t_s.push_back(run.t_final_s);
      trajectory.states.push_back(run.final_state);
    }
    trajectories.push_back(std::move(trajectory));
  }
  return trajectories;
}

}  // namespace eglider
