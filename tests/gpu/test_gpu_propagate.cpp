// The CUDA kernel runs the same loop body as the CPU: outcomes must agree exactly and states to
// FMA-contraction rounding (1e-9 relative over ~1e4 steps).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/gpu/gpu_propagate.h"

namespace eglider {
namespace {

DynamicsModel reference_model() {
  DynamicsModel model{};
  const double n = 2.0 * constants::kPi / (365.25 * constants::kSecondsPerDay);
  model.frame = {FrameModelKind::kClohessyWiltshire,
                 {constants::kAstronomicalUnit_m, 0.0, n,
                  n * n * std::pow(constants::kAstronomicalUnit_m, 3), 0.0}};
  model.gravity = {GravityModelKind::kPointMass, 0.0017};
  model.srp = {true, 5.4e-8, ShadowModelKind::kCylindrical, 14.0};
  model.charge_to_mass_C_kg = -1e-5;
  return model;
}

std::vector<TranslationalState> initial_states(int count) {
  std::vector<TranslationalState> states;
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * constants::kPi * i / count;
    const double radius = 20.0 + 0.05 * i;
    states.push_back(make_translational_state(
        {radius * std::cos(angle), radius * std::sin(angle), 0.1 * (i % 7)},
        {1e-4 * std::sin(3.0 * angle), -1e-4 * std::cos(angle), 0.0}));
  }
  return states;
}

void check_backends_agree(IntegratorKind integrator) {
  const DynamicsModel model = reference_model();
  const UniformField field{{0.1, 0.02, -0.01}};
  PropagationSettings settings{integrator, 5.0, 20000.0, 1e-10, 1e-12, 1e-6,
                               2000.0,     100000000LL, {14.0, 200.0, 1e-6}};
  const auto states = initial_states(1000);
  const auto gpu = propagate_batch_gpu(model, field, settings, states);
  const TranslationalRhs<UniformField> rhs{model, field};
  int impacts = 0, completed = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    NullObserver observer;
    const auto cpu = propagate(rhs, settings, states[i], observer);
    INFO("sample " << i);
    REQUIRE(static_cast<int>(gpu[i].outcome) == static_cast<int>(cpu.outcome));
    REQUIRE(gpu[i].t_final_s == Approx(cpu.t_final_s).epsilon(1e-9).margin(1e-6));
    for (int j = 0; j < 3; ++j)
      REQUIRE(gpu[i].final_state.y[j] == Approx(cpu.final_state.y[j]).epsilon(1e-9).margin(1e-9));
    impacts += cpu.outcome == Outcome::kImpact;
    completed += cpu.outcome == Outcome::kCompleted;
  }
  // The batch must exercise both the event path and full-duration runs.
  CHECK(impacts > 0);
  CHECK(completed > 0);
}

TEST_CASE("GPU RK4 batch matches the CPU loop body", "[gpu]") {
  check_backends_agree(IntegratorKind::kRk4);
}

TEST_CASE("GPU dopri5 batch with impact events matches the CPU loop body", "[gpu]") {
  check_backends_agree(IntegratorKind::kDopri5);
}

}  // namespace
}  // namespace eglider
