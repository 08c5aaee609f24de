#include "bench/cpu_workloads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <thread>
#include <utility>

#include "host/engine/cpu_backend.h"
#include "host/engine/engine_factory.h"
#include "host/engine/sample_batch.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#include "kernels/gpu/gpu_engine.h"
#include "kernels/gpu/gpu_propagate.h"

namespace eglider::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

using Result = PropagationResult<kTranslationalStateSize>;

// cpu_backend.cpp's scheme: chunks of 64 samples from a shared counter, every thread writing its
// samples' own slots.
template <class Field>
void propagate_all(const TranslationalRhs<Field, PointMassGravity>& rhs,
                   const PropagationSettings& settings, const TranslationalState* initial,
                   long long n, int threads, std::vector<Result>* results) {
  constexpr long long kChunk = 64;
  std::atomic<long long> next{0};
  const auto work = [&] {
    for (long long begin = next.fetch_add(kChunk); begin < n; begin = next.fetch_add(kChunk)) {
      const long long end = std::min(n, begin + kChunk);
      for (long long i = begin; i < end; ++i) {
        NullObserver observer;
        (*results)[static_cast<size_t>(i)] = propagate(rhs, settings, initial[i], observer);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& th : pool)
    th.join();
}

template <class Field>
CpuRunStats run_field(const DynamicsModel& model, const Field& field,
                      const PropagationSettings& settings, const TranslationalState* initial,
                      long long n, int threads, int warmup, int repeats) {
  CpuRunStats stats;
  stats.threads = threads > 0 ? threads : default_cpu_threads();
  const TranslationalRhs<Field, PointMassGravity> rhs{model, field};
  std::vector<Result> results(static_cast<size_t>(n));
  for (int w = 0; w < warmup; ++w)
    propagate_all(rhs, settings, initial, n, stats.threads, &results);
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    propagate_all(rhs, settings, initial, n, stats.threads, &results);
    stats.times_s.push_back(seconds_since(start));
  }
  for (const Result& r : results) {
    stats.accepted_steps += static_cast<double>(r.accepted_steps);
    stats.rhs_evaluations += static_cast<double>(r.rhs_evaluations);
    ++stats.outcome_counts[static_cast<int>(r.outcome)];
  }
  return stats;
}

double rk4_traj_steps(const std::vector<SampleResult>& results, double step_s) {
  double steps = 0.0;
  for (const SampleResult& r : results)
    steps += std::ceil(r.t_final_s / step_s - 1e-9);
  return steps;
}

}  // namespace

CpuInfo cpu_info() {
  CpuInfo info;
  info.logical_cpus = default_cpu_threads();
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  std::set<std::pair<std::string, std::string>> cores;
  std::string physical_id;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "model name" && info.model.empty())
      info.model = value;
    if (key == "physical id")
      physical_id = value;
    if (key == "core id")
      cores.insert({physical_id, value});
  }
  info.physical_cores = static_cast<int>(cores.size());
  return info;
}

CpuRunStats run_cpu_propagation(const DynamicsModel& model, const UniformField* uniform,
                                const GridField* grid, const PropagationSettings& settings,
                                const TranslationalState* initial, long long n, int threads,
                                int warmup, int repeats) {
  if (uniform)
    return run_field(model, *uniform, settings, initial, n, threads, warmup, repeats);
  return run_field(model, *grid, settings, initial, n, threads, warmup, repeats);
}

EngineRunStats run_engine_gpu(const CampaignSettings& campaign, long long n, int warmup,
                              int repeats, GpuEngineTuning tuning) {
  const EngineSettings engine = make_engine_settings(campaign);
  const CampaignField field = make_campaign_field(campaign);
  const DispersionPlan plan = make_dispersion_plan(campaign, n, campaign.campaign.seed);
  GpuEngine gpu(engine, field.sampler, TextureMode::kPrecise, plan, tuning);
  SampleOutputs outputs;
  outputs.resize(n);
  EngineRunStats stats;
  const auto run = [&] {
    std::array<long long, kSampleOutcomeCount> counts{};
    gpu.run_batch(0, n, outputs.results.data(), outputs.draws.data(), &counts);
    stats.outcomes = counts;
  };
  for (int w = 0; w < warmup; ++w)
    run();
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    run();  // run_batch synchronises and copies results and draws back before it returns
    stats.times_s.push_back(seconds_since(start));
  }
  stats.traj_steps = rk4_traj_steps(outputs.results, campaign.propagation.step_s);
  stats.device_bytes_per_sample = static_cast<long long>(GpuEngine::bytes_per_sample());
  return stats;
}

EngineRunStats run_engine_cpu(const CampaignSettings& campaign, long long n, int threads,
                              int warmup, int repeats) {
  const EngineSettings engine = make_engine_settings(campaign);
  const CampaignField field = make_campaign_field(campaign);
  const DispersionPlan plan = make_dispersion_plan(campaign, n, campaign.campaign.seed);
  SampleOutputs outputs;
  outputs.resize(n);
  EngineRunStats stats;
  stats.threads = threads > 0 ? threads : default_cpu_threads();
  for (int w = 0; w < warmup; ++w)
    run_samples_cpu(engine, field, plan, 0, n, stats.threads, &outputs, nullptr);
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    run_samples_cpu(engine, field, plan, 0, n, stats.threads, &outputs, nullptr);
    stats.times_s.push_back(seconds_since(start));
  }
  stats.traj_steps = rk4_traj_steps(outputs.results, campaign.propagation.step_s);
  for (const SampleResult& r : outputs.results)
    ++stats.outcomes[static_cast<int>(r.outcome)];
  return stats;
}

std::vector<double> time_product_propagate_gpu(const DynamicsModel& model,
                                               const UniformField* uniform, const GridField* grid,
                                               const PropagationSettings& settings,
                                               const std::vector<TranslationalState>& initial,
                                               int warmup, int repeats) {
  const auto call = [&] {
    if (uniform)
      return propagate_batch_gpu(model, *uniform, settings, initial);
    return propagate_batch_gpu(model, *grid, TextureMode::kPrecise, settings, initial);
  };
  for (int w = 0; w < warmup; ++w)
    call();
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    const auto results = call();
    times.push_back(seconds_since(start));
  }
  return times;
}

}  // namespace eglider::bench
