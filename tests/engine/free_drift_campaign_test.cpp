// Campaign-level checks of the engine on the CPU backend: an analytic hold probability, results
// independent of the thread count and of how the sample range is split, Wilson intervals.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "host/engine/campaign_runner.h"
#include "host/engine/cpu_backend.h"
#include "host/engine/engine_factory.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

// Free drift: no SRP, no field, negligible gravity (mu = 1e-20) and frame terms (N ~ 7e-17
// rad/s), a 1 m body far from the hold sphere. Each sample starts at the hold centre with an
// isotropic normal velocity of sigma per axis, so it stays inside the sphere of radius R for the
// duration T exactly when |v| T < R. |v|/sigma has the chi distribution with 3 degrees of
// freedom: P = erf(a / sqrt 2) - sqrt(2 / pi) a exp(-a^2 / 2), a = R / (sigma T).
const std::string kFreeDrift =
    testing::CampaignToml::minimal()
        .set("campaign",
             {{"name", "free-drift"}, {"samples", 20000}, {"seed", 7}, {"backend", "cpu"}})
        .set("body", {{"mu", 1e-20}, {"radius", 1.0}})
        .set("orbit", "period_days", 1e12)
        .replace_section("spacecraft", {{"mass", 1.0}, {"radius", 0.1}, {"srp", "none"}})
        .set("initial", "position", {1000.0, 0.0, 0.0})
        .set("propagation", {{"integrator", "rk4"},
                             {"step", 100.0},
                             {"duration", 1000.0},
                             {"escape_distance", 1e6}})
        .set("hold", {{"center", {1000.0, 0.0, 0.0}}, {"radius", 1.0}})
        .add_dispersion("initial.velocity", "normal", {{"sigma", 1e-3}})
        .str();

TEST_CASE("Free drift: hold probability matches the chi-3 closed form", "[engine]") {
  const CampaignSettings settings = parse_campaign_toml(kFreeDrift, "free-drift.toml");
  RunRequest request;
  request.backend = BackendChoice::kCpu;
  request.samples = 20000;
  request.seed = 7;
  const CampaignRun run = run_campaign(settings, request, nullptr);
  const double a = 1.0 / (1e-3 * 1000.0);
  const double expected = std::erf(a / std::sqrt(2.0)) -
                          std::sqrt(2.0 / 3.14159265358979323846) * a * std::exp(-a * a / 2);
  const double p = run.summary.hold_probability.estimate;
  const double standard_error = std::sqrt(expected * (1.0 - expected) / request.samples);
  INFO("P = " << p << ", closed form " << expected << ", standard error " << standard_error);
  CHECK(std::fabs(p - expected) < 4.0 * standard_error);
  // Every sample that is not held left the sphere: nothing else can happen in free drift.
  CHECK(run.summary.counts[static_cast<int>(SampleOutcome::kHeld)] +
            run.summary.counts[static_cast<int>(SampleOutcome::kLostHold)] ==
        request.samples);
  // The 95% Wilson interval brackets the closed form here too.
  CHECK(run.summary.hold_probability.low < expected);
  CHECK(run.summary.hold_probability.high > expected);
}

TEST_CASE("Stored trajectories follow the samples they belong to", "[engine]") {
  const CampaignSettings settings = parse_campaign_toml(kFreeDrift, "free-drift.toml");
  RunRequest request;
  request.backend = BackendChoice::kCpu;
  request.samples = 50;
  request.trajectory_samples = 3;
  request.trajectory_every = 2;
  const CampaignRun run = run_campaign(settings, request, nullptr);
  REQUIRE(run.trajectories.size() == 3);
  for (const SampleTrajectory& t : run.trajectories) {
    const SampleResult& result = run.outputs.results[t.sample_index];
    // Same code, same draws on the CPU: the last point is the sample's final state exactly.
    CHECK(t.t_s.back() == result.t_final_s);
    CHECK(t.states.back().y[0] == result.final_position_m.x);
    // Free drift from the hold centre: every point lies on the line r0 + v t (RK4 is exact for
    // uniform motion up to rounding). 10 RK4 steps, every 2nd kept, plus the last: t = 0..1000.
    CHECK(t.t_s.size() == 6);
    const double* v = run.outputs.draws[t.sample_index].value[1];
    for (size_t k = 0; k < t.t_s.size(); ++k)
      CHECK(t.states[k].y[1] == Approx(v[1] * t.t_s[k]).margin(1e-12));
  }
}

TEST_CASE("Results are bit-identical across thread counts and sample splits", "[engine]") {
  const CampaignSettings settings = parse_campaign_toml(kFreeDrift, "free-drift.toml");
  const EngineSettings engine = make_engine_settings(settings);
  const CampaignField field = make_campaign_field(settings);
  const long long n = 3000;
  const DispersionPlan plan = make_dispersion_plan(settings, n, 99);
  SampleOutputs one, many, split;
  one.resize(n);
  many.resize(n);
  split.resize(n);
  run_samples_cpu(engine, field, plan, 0, n, 1, &one, nullptr);
  run_samples_cpu(engine, field, plan, 0, n, 4, &many, nullptr);
  SampleOutputs first_part, second_part;
  first_part.resize(1234);
  second_part.resize(n - 1234);
  run_samples_cpu(engine, field, plan, 0, 1234, 3, &first_part, nullptr);
  run_samples_cpu(engine, field, plan, 1234, n - 1234, 2, &second_part, nullptr);
  for (long long i = 0; i < n; ++i) {
    split.results[i] = i < 1234 ? first_part.results[i] : second_part.results[i - 1234];
    split.draws[i] = i < 1234 ? first_part.draws[i] : second_part.draws[i - 1234];
  }
  const auto same = [](const SampleOutputs& x, const SampleOutputs& y) {
    for (size_t i = 0; i < x.results.size(); ++i) {
      if (std::memcmp(&x.draws[i], &y.draws[i], sizeof(SampleDraws)) != 0)
        return false;
      const SampleResult& a = x.results[i];
      const SampleResult& b = y.results[i];
      if (a.outcome != b.outcome || a.hold_time_s != b.hold_time_s ||
          a.final_position_m.x != b.final_position_m.x ||
          a.final_velocity_m_s.z != b.final_velocity_m_s.z)
        return false;
    }
    return true;
  };
  CHECK(same(one, many));
  CHECK(same(one, split));
}

TEST_CASE("Wilson intervals match published values", "[engine]") {
  // Brown, Cai & DasGupta (2001) / Newcombe (1998) example: 81 of 263, 95% Wilson interval
  // [0.2553, 0.3662].
  const ProportionInterval i = wilson_interval(81, 263);
  CHECK(i.estimate == Approx(81.0 / 263.0));
  CHECK(i.low == Approx(0.2553).margin(5e-5));
  CHECK(i.high == Approx(0.3662).margin(5e-5));
  // k = 0 still gives a non-degenerate upper bound: z^2 / (n + z^2).
  const ProportionInterval zero = wilson_interval(0, 100);
  CHECK(zero.low == Approx(0.0).margin(1e-15));
  CHECK(zero.high == Approx(3.8415 / 103.8415).epsilon(1e-4));
}

}  // namespace
}  // namespace eglider
