// The CUDA kernel runs the same loop body as the CPU. Results differ only by rounding: nvcc
// contracts a*b+c into FMAs and CUDA's sin/cos/pow differ from glibc's by an ulp or so. Those
// 1e-16 differences grow along each trajectory at its own Lyapunov rate (close fly-bys amplify
// them most), so the checks are: identical outcomes, the median sample at rounding level (1e-13),
// 99% within 1e-8, every sample within 1e-6, and an independent closed-form reference for the
// GPU alone. Measured on an H100 (RK4): median 1.8e-16, 99th percentile 6.4e-10, max 8.1e-10.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  model.gravity = {GravityModelKind::kPointMass, 0.0017, {}};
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
  PropagationSettings settings{integrator, 5.0,         20000.0,
                               1e-10,      1e-12,       1e-6,
                               2000.0,     100000000LL, {14.0, 200.0, 1e-6, false}};
  const auto states = initial_states(1000);
  const auto gpu = propagate_batch_gpu(model, field, settings, states);
  const TranslationalRhs<UniformField> rhs{model, field};
  int impacts = 0, completed = 0;
  std::vector<double> differences;
  for (size_t i = 0; i < states.size(); ++i) {
    NullObserver observer;
    const auto cpu = propagate(rhs, settings, states[i], observer);
    INFO("sample " << i);
    REQUIRE(static_cast<int>(gpu[i].outcome) == static_cast<int>(cpu.outcome));
    REQUIRE(gpu[i].t_final_s == Approx(cpu.t_final_s).epsilon(1e-6).margin(1e-6));
    const Vec3 delta = position_m(gpu[i].final_state) - position_m(cpu.final_state);
    differences.push_back(norm(delta) / norm(position_m(cpu.final_state)));
    REQUIRE(differences.back() < 1e-6);
    impacts += cpu.outcome == Outcome::kImpact;
    completed += cpu.outcome == Outcome::kCompleted;
  }
  std::sort(differences.begin(), differences.end());
  const double p99 = differences[differences.size() * 99 / 100];
  std::printf(
      "%s: %d impacts, %d completed; relative position difference GPU-CPU: median %.2e, "
      "99th percentile %.2e, max %.2e\n",
      integrator == IntegratorKind::kRk4 ? "rk4" : "dopri5", impacts, completed,
      differences[differences.size() / 2], p99, differences.back());
  CHECK(differences[differences.size() / 2] < 1e-13);
  CHECK(p99 < 1e-8);
  // The batch must exercise both the event path and full-duration runs.
  CHECK(impacts > 0);
  CHECK(completed > 0);
}

// Clohessy-Wiltshire closed form (physics_refs.md section 5), t = 864000 s from (10, -5, 3) m,
// (1e-4, -2e-5, 5e-5) m/s with N = 1.990983674588946e-7 rad/s.
TEST_CASE("GPU dopri5 reproduces the Clohessy-Wiltshire closed form", "[gpu]") {
  DynamicsModel model{};
  const double n = 1.990983674588946e-7;
  model.frame = {FrameModelKind::kClohessyWiltshire,
                 {constants::kAstronomicalUnit_m, 0.0, n,
                  n * n * std::pow(constants::kAstronomicalUnit_m, 3), 0.0}};
  model.gravity = {GravityModelKind::kPointMass, 0.0, {}};
  const PropagationSettings settings{
      IntegratorKind::kDopri5, 60.0, 864000.0, 1e-12, 1e-15, 1e-6, 1e6, 100000000LL,
      {0.0, 1e9, 1e-6, false}};
  const std::vector<TranslationalState> states(
      256, make_translational_state({10.0, -5.0, 3.0}, {1e-4, -2e-5, 5e-5}));
  const auto gpu = propagate_batch_gpu(model, UniformField{{0.0, 0.0, 0.0}}, settings, states);
  for (const auto& result : gpu) {
    REQUIRE(result.outcome == Outcome::kCompleted);
    // dopri5 at rtol 1e-12 reaches the closed form to ~1e-13 relative on the CPU.
    CHECK(result.final_state.y[0] == Approx(93.45209140148611).epsilon(1e-11));
    CHECK(result.final_state.y[1] == Approx(-36.816440382779575).epsilon(1e-11));
    CHECK(result.final_state.y[2] == Approx(45.942980734495734).epsilon(1e-11));
  }
}

TEST_CASE("GPU RK4 batch matches the CPU loop body", "[gpu]") {
  check_backends_agree(IntegratorKind::kRk4);
}

TEST_CASE("GPU dopri5 batch with impact events matches the CPU loop body", "[gpu]") {
  check_backends_agree(IntegratorKind::kDopri5);
}

}  // namespace
}  // namespace eglider
