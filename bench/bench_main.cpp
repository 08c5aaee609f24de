// eglider_bench: the benchmark suite of issue 7 (docs/performance.md). One JSON line per
// (workload, variant, backend, N) on stdout or --out; progress on stderr. Workloads:
//   W1      RK4, uniform analytic field (pure compute)
//   W2      RK4 through the gridded pic-like field: hw-linear texture, precise texture, FP64
//           global memory; the study grid and a 256^3 grid (beyond L2); clustered and dispersed
//   W3      dopri5 with impact / left-field events, per-sample Q/M (hover, divergent, sorted)
//   W4      W2(b) storing every k-th state (k = 1, 10, 100; none for reference)
//   engine  the product campaign engines (GpuEngine, run_samples_cpu) on an RK4 default campaign
//   gravity the same engines on the shipped irregular-body campaigns (polyhedron, harmonics)
//   cpu     eglider's CPU loop body on all host threads, W1 and W2 (FP64 grid)
//   odeint  the Boost.Odeint + Thrust peer (bench/peers/), W1 and W2(b)
// run-all.sh adds the end-to-end `eglider run` timing, the ncu counters and the summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/bench_fields.h"
#include "bench/cpu_workloads.h"
#include "bench/flop_counts.h"
#include "bench/gpu_workloads.h"
#include "bench/peers/odeint_thrust.h"
#include "build_info.h"
#include "host/model/campaign_loader.h"
#include "host/model/model_factory.h"
#include "host/model/shape_store.h"

#ifndef EGLIDER_BENCH_BUILD_TYPE
#define EGLIDER_BENCH_BUILD_TYPE "unknown"
#endif

namespace eglider::bench {
namespace {

using json = nlohmann::ordered_json;

struct Options {
  std::vector<double> sizes_raw{1e3, 1e4, 1e5, 1e6, 1e7};
  std::vector<long long> sizes;
  std::vector<std::string> only;      // workloads; empty: all
  std::vector<std::string> variants;  // exact variant names; empty: all
  int warmup = 1;
  int repeats = 5;
  double target_s = 0.6;   // the largest N's run should take about this long
  double max_run_s = 3.0;  // sizes predicted to take longer per run are skipped
  long long steps = 0;     // fixed RK4 steps per trajectory (0: calibrate per variant)
  long long min_steps = 40;
  long long max_steps = 4000;
  int block = 128;
  long long cpu_n = 100000;
  double cpu_target_s = 1.0;
  int cpu_repeats = 3;
  int threads = 0;
  int big_nodes = 256;
  long long w4_steps = 200;
  std::vector<long long> w4_every{0, 1, 10, 100};
  double memory_fraction = 0.8;  // of free device memory one run may take
  long long engine_steps = 1000;
  std::string campaign_dir = "campaigns";  // where the gravity workload finds its campaigns
  long long gravity_gpu_n = 65536;
  long long check_n = 10000;
  std::string out_path;
};

struct Context {
  Options o;
  bool have_device = false;
  DeviceInfo device;
  CpuInfo cpu;
  CampaignSettings campaign;
  DynamicsModel model{};
  std::string date;
  std::ofstream file;
  std::ostream* out = &std::cout;
  std::shared_ptr<const FieldData> study;
  std::shared_ptr<const FieldData> big;
  std::vector<TranslationalState> clustered;  // shared by every clustered workload
};

const char* kOutcomeNames[7] = {"completed",      "impact",     "escape",    "non_finite",
                                "step_underflow", "step_limit", "left_field"};

double median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

bool workload_selected(const Context& c, const std::string& workload) {
  return c.o.only.empty() ||
         std::find(c.o.only.begin(), c.o.only.end(), workload) != c.o.only.end();
}

bool variant_selected(const Context& c, const std::string& variant) {
  return c.o.variants.empty() ||
         std::find(c.o.variants.begin(), c.o.variants.end(), variant) != c.o.variants.end();
}

long long round_steps(double s, long long lo, long long hi) {
  long long steps = static_cast<long long>(std::llround(s / 10.0)) * 10;
  return std::clamp(steps, lo, hi);
}

// Traj-steps per second of `run(steps)` (which returns {traj_steps, seconds}), from a probe
// long enough to time: the step count grows 4x until a run takes at least min_seconds.
template <class Run>
double probe_rate(Run&& run, long long steps, long long max_steps, double min_seconds) {
  for (;;) {
    const auto [traj_steps, seconds] = run(steps);
    if (seconds >= min_seconds || steps >= max_steps)
      return traj_steps / std::max(1e-9, seconds);
    steps = std::min(max_steps, 4 * steps);
  }
}

json record(const std::string& workload, const std::string& variant, const std::string& backend,
            long long n) {
  json j;
  j["workload"] = workload;
  j["variant"] = variant;
  j["backend"] = backend;
  j["n"] = n;
  return j;
}

void emit(Context& c, json j) {
  j["card"] = c.have_device ? c.device.name : "none";
  if (c.have_device) {
    j["sm_count"] = c.device.sm_count;
    j["sm_clock_mhz"] = c.device.clock_khz / 1000;
    j["cc"] = fmt::format("{}.{}", c.device.cc_major, c.device.cc_minor);
    j["cuda_driver"] = c.device.driver_version;
    j["cuda_runtime"] = c.device.runtime_version;
    j["fp64_peak_flops"] = c.device.fp64_peak_flops;
    j["memory_bandwidth_bytes_s"] = c.device.memory_bandwidth_bytes_s;
    j["l2_bytes"] = c.device.l2_bytes;
  }
  j["host_cpu"] = c.cpu.model;
  j["host_logical_cpus"] = c.cpu.logical_cpus;
  j["host_physical_cores"] = c.cpu.physical_cores;
  j["git_sha"] = build_info::kGitSha;
  j["build_type"] = EGLIDER_BENCH_BUILD_TYPE;
  j["date"] = c.date;
  *c.out << j.dump() << std::endl;
  if (j.contains("skipped")) {
    std::cerr << fmt::format("  {:<7} {:<36} {:<20} N={:<9} skipped: {}\n",
                             j["workload"].get<std::string>(), j["variant"].get<std::string>(),
                             j["backend"].get<std::string>(), j["n"].get<long long>(),
                             j["skipped"].get<std::string>());
  } else if (j.contains("traj_steps_per_s")) {
    std::cerr << fmt::format("  {:<7} {:<36} {:<20} N={:<9} {:.3e} traj-steps/s  {:.4f} s\n",
                             j["workload"].get<std::string>(), j["variant"].get<std::string>(),
                             j["backend"].get<std::string>(), j["n"].get<long long>(),
                             j["traj_steps_per_s"].get<double>(), j["time_s"].get<double>());
  }
}

void emit_skipped(Context& c, const std::string& workload, const std::string& variant,
                  const std::string& backend, long long n, const std::string& why) {
  json j = record(workload, variant, backend, n);
  j["skipped"] = why;
  emit(c, j);
}

// Timing and rates: traj_steps counts accepted steps actually taken (samples ending early at an
// event count only their own), trials adds dopri5's rejected steps (what the flops are spent on).
void add_measurement(const Context& c, json& j, const std::vector<double>& times, double traj_steps,
                     double trials, double rhs, double flops_per_trial) {
  const double t = median(times);
  j["warmup"] = c.o.warmup;
  j["repeats"] = times.size();
  j["time_s"] = t;
  j["time_s_min"] = times.empty() ? 0.0 : *std::min_element(times.begin(), times.end());
  j["time_s_max"] = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  j["times_s"] = times;
  j["traj_steps"] = traj_steps;
  j["rhs_evals"] = rhs;
  j["traj_steps_per_s"] = t > 0 ? traj_steps / t : 0.0;
  j["rhs_evals_per_s"] = t > 0 ? rhs / t : 0.0;
  if (flops_per_trial > 0.0) {
    const double flops = t > 0 ? trials * flops_per_trial / t : 0.0;
    j["flops_per_step_est"] = flops_per_trial;
    j["flops_source"] = "hand count, bench/flop_counts.h";
    j["fp64_flops_per_s_est"] = flops;
    if (c.have_device && c.device.fp64_peak_flops > 0)
      j["fp64_peak_fraction_est"] = flops / c.device.fp64_peak_flops;
  }
}

void add_gpu_stats(json& j, const GpuRunStats& s) {
  j["registers"] = s.kernel.registers;
  j["local_bytes"] = s.kernel.local_bytes;
  j["block"] = s.kernel.block;
  j["blocks_per_sm"] = s.kernel.blocks_per_sm;
  j["occupancy"] = s.kernel.occupancy;
  j["device_bytes_per_sample"] = s.device_bytes_per_sample;
  json outcomes;
  for (int k = 0; k < 7; ++k)
    if (s.outcome_counts[k])
      outcomes[kOutcomeNames[k]] = s.outcome_counts[k];
  j["outcomes"] = outcomes;
  j["rejected_steps"] = s.rejected_steps;
  j["active_lane_fraction"] = s.active_lane_fraction;
  j["inside_domain_fraction"] = s.inside_domain_fraction;
}

PropagationSettings rk4_settings(const Context& c, double dt, long long steps,
                                 bool boundary_terminal) {
  PropagationSettings ps = make_propagation_settings(c.campaign);
  ps.integrator = IntegratorKind::kRk4;
  ps.step_s = dt;
  ps.duration_s = dt * static_cast<double>(steps);
  ps.max_steps = steps + 10;
  ps.events.field_boundary_terminal = boundary_terminal;
  return ps;
}

// ---------------------------------------------------------------------------------------------
// GPU sweeps (W1, W2, W3, W4)

struct GpuVariant {
  std::string workload, variant;
  const BenchField* field = nullptr;
  const std::vector<TranslationalState>* states = nullptr;
  const std::vector<double>* qm = nullptr;
  IntegratorKind integrator = IntegratorKind::kRk4;
  double dt = 1.0;
  bool boundary_terminal = false;
  bool rk4_only = false;
  long long trajectory_every = 0;
  long long fixed_steps = 0;  // 0: --steps, else calibrated
  double flops_per_trial = 0.0;
  json extra = json::object();
};

long long max_size(const Context& c, long long available) {
  long long n = 0;
  for (long long s : c.o.sizes)
    if (s <= available)
      n = std::max(n, s);
  return n;
}

// Returns the RK4 steps per trajectory used (0 when nothing ran).
long long sweep_gpu_unguarded(Context& c, const GpuVariant& v) {
  if (!variant_selected(c, v.variant))
    return 0;
  const std::string backend = "eglider-gpu";
  const long long n_max = max_size(c, static_cast<long long>(v.states->size()));
  if (n_max == 0)
    return 0;
  GpuRunOptions options;
  options.block = c.o.block;
  options.rk4_only = v.rk4_only;
  options.trajectory_every = v.trajectory_every;
  const double* qm = v.qm ? v.qm->data() : nullptr;
  const long long n_cal = std::min<long long>(n_max, 1000000);

  PropagationSettings settings;
  long long steps = 0;
  double seconds_per_sample = 0.0;  // predicted kernel time per sample, for skipping sizes
  if (v.integrator == IntegratorKind::kRk4) {
    steps = v.fixed_steps > 0 ? v.fixed_steps : c.o.steps;
    if (steps <= 0) {
      GpuRunOptions cal = options;
      cal.warmup = 1;
      cal.repeats = 1;
      const double rate = probe_rate(
          [&](long long s_cal) {
            const GpuRunStats s = run_gpu_propagation(
                c.model, *v.field, rk4_settings(c, v.dt, s_cal, v.boundary_terminal),
                v.states->data(), n_cal, qm, cal);
            return std::pair<double, double>(s.accepted_steps, median(s.times_s));
          },
          50, c.o.max_steps, 0.02);
      steps = round_steps(c.o.target_s * rate / static_cast<double>(n_max), c.o.min_steps,
                          c.o.max_steps);
      seconds_per_sample = static_cast<double>(steps) / std::max(1.0, rate);
      std::cerr << fmt::format("  {} {}: calibrated {:.3e} traj-steps/s at N={} -> {} steps\n",
                               v.workload, v.variant, rate, n_cal, steps);
    }
    settings = rk4_settings(c, v.dt, steps, v.boundary_terminal);
  } else {
    // dopri5: the campaign's settings (one simulated day); shortened only if the largest N
    // would take more than twice the target.
    settings = make_propagation_settings(c.campaign);
    settings.integrator = IntegratorKind::kDopri5;
    settings.events.field_boundary_terminal = v.boundary_terminal;
    // The probe takes every k-th sample so that it is representative of the whole set (the
    // sorted variant's first samples all impact early).
    const long long n_probe = std::min<long long>(n_max, 100000);
    const long long stride = std::max<long long>(1, n_max / n_probe);
    std::vector<TranslationalState> probe_states;
    std::vector<double> probe_qm;
    for (long long i = 0; i < n_probe; ++i) {
      probe_states.push_back((*v.states)[i * stride]);
      if (qm)
        probe_qm.push_back(qm[i * stride]);
    }
    GpuRunOptions cal = options;
    cal.warmup = 1;
    cal.repeats = 1;
    const GpuRunStats s = run_gpu_propagation(c.model, *v.field, settings, probe_states.data(),
                                              n_probe, qm ? probe_qm.data() : nullptr, cal);
    seconds_per_sample = median(s.times_s) / static_cast<double>(n_probe);
    const double predicted = seconds_per_sample * static_cast<double>(n_max);
    if (predicted > 2.0 * c.o.target_s) {
      const double scale = 2.0 * c.o.target_s / predicted;
      settings.duration_s =
          std::max(3600.0, std::floor(settings.duration_s * scale / 600.0) * 600.0);
      seconds_per_sample *= scale;
    }
    std::cerr << fmt::format("  {} {}: {:.3e} s per sample at N={} -> duration {} s\n", v.workload,
                             v.variant, seconds_per_sample, n_probe, settings.duration_s);
  }

  const long long free_bytes = device_free_bytes();
  for (long long n : c.o.sizes) {
    if (n > static_cast<long long>(v.states->size()))
      continue;
    const long long bytes = n * gpu_bytes_per_sample(qm != nullptr, v.trajectory_every, steps);
    if (bytes > c.o.memory_fraction * static_cast<double>(free_bytes)) {
      emit_skipped(c, v.workload, v.variant, backend, n,
                   fmt::format("needs {:.1f} GB of device memory, {:.1f} GB free", bytes * 1e-9,
                               free_bytes * 1e-9));
      continue;
    }
    if (seconds_per_sample > 0 && seconds_per_sample * n > c.o.max_run_s) {
      emit_skipped(
          c, v.workload, v.variant, backend, n,
          fmt::format("predicted {:.1f} s per run > --max-run-seconds", seconds_per_sample * n));
      continue;
    }
    options.warmup = c.o.warmup;
    options.repeats = c.o.repeats;
    const GpuRunStats s =
        run_gpu_propagation(c.model, *v.field, settings, v.states->data(), n, qm, options);
    json j = record(v.workload, v.variant, backend, n);
    j["integrator"] = v.integrator == IntegratorKind::kRk4 ? "rk4" : "dopri5";
    j["field_path"] = field_path_name(v.field->path());
    if (v.integrator == IntegratorKind::kRk4) {
      j["steps_per_traj"] = steps;
      j["dt_s"] = v.dt;
    } else {
      j["duration_s"] = settings.duration_s;
      j["mean_accepted_steps"] = s.accepted_steps / static_cast<double>(n);
      j["rtol"] = settings.rtol;
      j["atol"] = settings.atol;
      j["max_step_s"] = settings.max_step_s;
    }
    if (v.trajectory_every > 0) {
      j["trajectory_every"] = v.trajectory_every;
      j["trajectory_bytes"] = s.trajectory_bytes;
      const double t = median(s.times_s);
      j["trajectory_bytes_per_s"] = t > 0 ? s.trajectory_bytes / t : 0.0;
    }
    add_measurement(c, j, s.times_s, s.accepted_steps, s.accepted_steps + s.rejected_steps,
                    s.rhs_evaluations, v.flops_per_trial);
    add_gpu_stats(j, s);
    j["device_bytes_field"] = v.field->device_bytes();
    j["device_bytes_total"] = n * s.device_bytes_per_sample + v.field->device_bytes();
    for (const auto& [key, value] : v.extra.items())
      j[key] = value;
    emit(c, j);
  }
  return steps;
}

// A failing variant (a CUDA error, memory) is reported as skipped and the next one runs; the
// lines of its sizes already done stay.
long long sweep_gpu(Context& c, const GpuVariant& v) {
  try {
    return sweep_gpu_unguarded(c, v);
  } catch (const std::exception& e) {
    emit_skipped(c, v.workload, v.variant, "eglider-gpu", 0, std::string("error: ") + e.what());
    return 0;
  }
}

// The product entry point propagate_batch_gpu at one N (<= 1e6), same settings as the sweep.
void product_call(Context& c, const std::string& workload, const std::string& variant,
                  const UniformField* uniform, const GridField* grid, double dt, long long steps) {
  if (steps <= 0 || !c.o.variants.empty())
    return;
  const long long n = max_size(c, std::min<long long>(1000000, c.clustered.size()));
  if (n == 0)
    return;
  const std::vector<TranslationalState> states(c.clustered.begin(), c.clustered.begin() + n);
  std::vector<double> times;
  try {
    times = time_product_propagate_gpu(c.model, uniform, grid, rk4_settings(c, dt, steps, false),
                                       states, 1, 3);
  } catch (const std::exception& e) {
    emit_skipped(c, workload, variant + "/product-call", "eglider-gpu-product-call", n,
                 std::string("error: ") + e.what());
    return;
  }
  json j = record(workload, variant + "/product-call", "eglider-gpu-product-call", n);
  j["integrator"] = "rk4";
  j["steps_per_traj"] = steps;
  j["dt_s"] = dt;
  j["timing"] = "wall clock around propagate_batch_gpu: allocation, copies in and out, kernel";
  const double traj_steps = static_cast<double>(n) * steps;
  add_measurement(c, j, times, traj_steps, traj_steps, 4.0 * traj_steps, 0.0);
  emit(c, j);
}

// W1's right-hand side as plain numbers, for peers outside C++ (bench/peers/jax_ensemble.py):
// CW frame, point-mass gravity, cannonball SRP at the CW distance (constant), Q/M E uniform.
json peer_problem(const DynamicsModel& model, const UniformField& uniform) {
  const Vec3 srp =
      srp_acceleration(model.srp, Vec3{1.0, 0.0, 0.0}, sun_distance_m(model.frame, 0.0));
  const Vec3 p0 = hover_point_m();
  return {{"frame", "cw"},
          {"mean_motion_rad_s", model.frame.orbit.mean_motion_rad_s},
          {"mu_m3_s2", model.gravity.mu_m3_s2},
          {"srp_acceleration_m_s2", {srp.x, srp.y, srp.z}},
          {"charge_to_mass_C_kg", model.charge_to_mass_C_kg},
          {"e_field_V_m", {uniform.e_field_V_m.x, uniform.e_field_V_m.y, uniform.e_field_V_m.z}},
          {"initial_position_mean_m", {p0.x, p0.y, p0.z}},
          {"initial_position_sigma_m", 0.5},
          {"initial_velocity_sigma_m_s", 1e-4}};
}

void run_w1(Context& c) {
  const UniformField uniform = balanced_uniform_field(c.model);
  const BenchField field(uniform);
  GpuVariant v;
  v.workload = "W1";
  v.field = &field;
  v.states = &c.clustered;
  v.dt = 1.0;
  v.flops_per_trial = kFlopsRk4Uniform;
  v.extra["uniform_field_V_m"] = {uniform.e_field_V_m.x, uniform.e_field_V_m.y,
                                  uniform.e_field_V_m.z};
  v.extra["peer_problem"] = peer_problem(c.model, uniform);
  v.variant = "uniform/clustered";
  const long long steps = sweep_gpu(c, v);
  product_call(c, "W1", v.variant, &uniform, nullptr, v.dt, steps);
  v.variant = "uniform/clustered/rk4-only";
  v.rk4_only = true;
  sweep_gpu(c, v);
  // The adaptive twin of W1, for the diffrax peer: the campaign's dopri5 settings (one day,
  // rtol 1e-9, atol 1e-12, max step 600 s) over the same right-hand side.
  v.variant = "uniform/clustered/dopri5";
  v.rk4_only = false;
  v.integrator = IntegratorKind::kDopri5;
  v.flops_per_trial = 0.0;
  sweep_gpu(c, v);
}

void run_w2(Context& c) {
  struct GridCase {
    std::string name;
    std::shared_ptr<const FieldData> data;
  };
  std::vector<GridCase> grids{{"study", c.study}};
  const bool want_big =
      c.o.variants.empty() ||
      std::any_of(c.o.variants.begin(), c.o.variants.end(),
                  [](const std::string& v) { return v.find("/big") != std::string::npos; });
  if (want_big) {
    const auto start = std::chrono::steady_clock::now();
    c.big = big_field(c.o.big_nodes);
    std::cerr << fmt::format(
        "  W2: {}^3 grid generated in {:.1f} s ({:.0f} MB FP64, {:.0f} MB float4)\n", c.o.big_nodes,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
        c.big->nodes.size() * 8e-6, c.big->node_count() * 16e-6);
    grids.push_back({"big", c.big});
  }
  const FieldPath paths[4] = {FieldPath::kHardwareLinear, FieldPath::kPrecise,
                              FieldPath::kGlobalFp64, FieldPath::kCellCached};
  for (const GridCase& g : grids) {
    const GridField host = g.data->view();
    const Box box = domain_box_ric(g.data->geometry);
    const long long n_dispersed =
        std::max<long long>(1, max_size(c, static_cast<long long>(c.clustered.size())));
    const std::vector<TranslationalState> dispersed =
        dispersed_states(n_dispersed, box, 0.5 * g.data->geometry.spacing_m.x, 16.0,
                         g.name == "study" ? 1001 : 1002);
    const double spacing = g.data->geometry.spacing_m.x;
    const std::vector<TranslationalState> moving =
        g.name == "big"
            ? dispersed_states(n_dispersed, box, 0.5 * spacing, 16.0, 1003, 0.25 * spacing / 1.0)
            : std::vector<TranslationalState>{};
    for (FieldPath path : paths) {
      const std::string prefix = fmt::format("{}/{}", field_path_name(path), g.name);
      bool any = false;
      for (const char* dist : {"clustered", "dispersed", "moving"})
        any = any || variant_selected(c, prefix + "/" + dist) ||
              (path == FieldPath::kPrecise && g.name == "study" &&
               variant_selected(c, prefix + "/clustered/rk4-only"));
      if (!any)
        continue;
      const BenchField field(host, path);
      GpuVariant v;
      v.workload = "W2";
      v.field = &field;
      v.flops_per_trial =
          path == FieldPath::kHardwareLinear ? kFlopsRk4HardwareLinear : kFlopsRk4Trilinear;
      v.extra["grid_nodes"] = {g.data->geometry.nodes[0], g.data->geometry.nodes[1],
                               g.data->geometry.nodes[2]};
      v.extra["grid_spacing_m"] = g.data->geometry.spacing_m.x;
      // Clustered samples hover (dt 1 s); dispersed ones are spread over the whole domain and
      // stepped at 0.05 s so that they stay where they were put (the field near the surface
      // would sweep them out of the grid in minutes): the cost per step does not depend on dt.
      v.variant = prefix + "/clustered";
      v.states = &c.clustered;
      v.dt = 1.0;
      const long long steps = sweep_gpu(c, v);
      if (path == FieldPath::kPrecise && g.name == "study") {
        product_call(c, "W2", v.variant, nullptr, &host, v.dt, steps);
        GpuVariant r = v;
        r.variant = prefix + "/clustered/rk4-only";
        r.rk4_only = true;
        sweep_gpu(c, r);
      }
      v.variant = prefix + "/dispersed";
      v.states = &dispersed;
      v.dt = 0.05;
      sweep_gpu(c, v);
      // "moving" (big grid only): dispersed samples crossing a cell every 4 steps (0.25 cell of
      // 0.5 m per 1 s step) for 100 steps, so that they keep fetching new cells of a grid that
      // does not fit in L2; the dispersed samples above stay in their cells and reuse them.
      if (g.name == "big") {
        v.variant = prefix + "/moving";
        v.states = &moving;
        v.dt = 1.0;
        v.fixed_steps = 100;
        v.extra["cells_per_step"] = 0.25;
        sweep_gpu(c, v);
      }
    }
  }
}

void run_w3(Context& c) {
  const GridField host = c.study->view();
  const BenchField field(host, FieldPath::kPrecise);
  const long long n = max_size(c, static_cast<long long>(c.clustered.size()));
  if (n == 0)
    return;
  const double nominal = c.model.charge_to_mass_C_kg;
  // "hover": the default campaign's 1.3e-6 C/kg (2 %) Q/M error; "divergent": Q/M from 0.5 to
  // 1.5 x nominal, so samples impact (too little charge), leave the field through the grid's
  // sunlit face (too much) or hold, at times spread over the day.
  const std::vector<double> hover_qm = normal_qm(n, nominal, 1.3e-6 / std::fabs(nominal), 2001);
  const std::vector<double> divergent_qm = uniform_qm(n, nominal, 0.5, 1.5, 2002);
  // "divergent-sorted": the same samples ordered by Q/M, so each warp holds similar end times.
  std::vector<size_t> order(static_cast<size_t>(n));
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return divergent_qm[a] < divergent_qm[b]; });
  std::vector<double> sorted_qm(order.size());
  std::vector<TranslationalState> sorted_states(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    sorted_qm[i] = divergent_qm[order[i]];
    sorted_states[i] = c.clustered[order[i]];
  }
  // The precise texture and the product's cell-cached path over the same samples.
  const BenchField cached(host, FieldPath::kCellCached);
  for (const BenchField* f : {&field, &cached}) {
    const std::string path = field_path_name(f->path());
    GpuVariant v;
    v.workload = "W3";
    v.field = f;
    v.integrator = IntegratorKind::kDopri5;
    v.boundary_terminal = true;  // the default campaign's outside = "error"
    v.flops_per_trial = kFlopsDopri5TrialTrilinear;
    v.variant = path + "/study/hover";
    v.states = &c.clustered;
    v.qm = &hover_qm;
    sweep_gpu(c, v);
    v.variant = path + "/study/divergent";
    v.qm = &divergent_qm;
    sweep_gpu(c, v);
    v.variant = path + "/study/divergent-sorted";
    v.states = &sorted_states;
    v.qm = &sorted_qm;
    sweep_gpu(c, v);
  }
}

void run_w4(Context& c) {
  const GridField host = c.study->view();
  const BenchField field(host, FieldPath::kPrecise);
  for (long long k : c.o.w4_every) {
    GpuVariant v;
    v.workload = "W4";
    v.field = &field;
    v.states = &c.clustered;
    v.dt = 1.0;
    v.fixed_steps = c.o.w4_steps;
    v.trajectory_every = k;
    v.flops_per_trial = kFlopsRk4Trilinear;
    v.variant = k > 0 ? fmt::format("precise/study/clustered/every-{}", k)
                      : std::string("precise/study/clustered/no-output");
    v.extra["trajectory_layout"] = "record-major, component-major, sample fastest (coalesced)";
    sweep_gpu(c, v);
  }
}

// ---------------------------------------------------------------------------------------------
// Product engines (GPU and CPU) on an RK4 version of the default campaign.

// The default campaign itself (dopri5, one simulated day, the cell-cached study field) through
// GpuEngine at each register budget: the kernel eglider run launches, in samples per second.
void run_engine_budgets(Context& c) {
  const long long n = max_size(c, 1LL << 20);
  const GpuEngineTuning tunings[4] = {{0, false}, {3, false}, {4, false}, {0, true}};
  for (const GpuEngineTuning& tuning : tunings) {
    const int min_blocks = tuning.min_blocks_per_sm;
    const std::string variant =
        fmt::format("engine/cell-cached/study/default-campaign/min-blocks-{}{}", min_blocks,
                    tuning.refill_lanes ? "/refill" : "");
    if (n == 0 || !variant_selected(c, variant))
      continue;
    EngineRunStats s;
    try {
      s = run_engine_gpu(c.campaign, n, c.o.warmup, c.o.repeats, tuning);
    } catch (const std::exception& e) {
      emit_skipped(c, "E1", variant, "eglider-engine-gpu", n, std::string("error: ") + e.what());
      continue;
    }
    json j = record("E1", variant, "eglider-engine-gpu", n);
    j["integrator"] = "dopri5";
    j["duration_s"] = c.campaign.propagation.duration_s;
    j["min_blocks_per_sm"] = min_blocks;
    j["refill_lanes"] = tuning.refill_lanes;
    j["timing"] =
        "wall clock around one GpuEngine::run_batch: draws, propagation, classification, outcome "
        "counts, results and draws copied out";
    const double t = median(s.times_s);
    j["warmup"] = c.o.warmup;
    j["repeats"] = s.times_s.size();
    j["time_s"] = t;
    j["times_s"] = s.times_s;
    j["samples_per_s"] = t > 0 ? static_cast<double>(n) / t : 0.0;
    json outcomes;
    for (int k = 0; k < kSampleOutcomeCount; ++k)
      if (s.outcomes[k])
        outcomes[std::to_string(k)] = s.outcomes[k];
    j["outcome_counts_by_code"] = outcomes;
    emit(c, j);
    std::cerr << fmt::format("  E1 {}: {:.3e} samples/s ({:.3f} s for N={})\n", variant,
                             j["samples_per_s"].get<double>(), t, n);
  }
}

void run_engine(Context& c) {
  CampaignSettings campaign = c.campaign;
  campaign.propagation.integrator = IntegratorChoice::kRk4;
  campaign.propagation.duration_s = campaign.propagation.step_s * c.o.engine_steps;
  campaign.propagation.max_steps = c.o.engine_steps + 10;
  const std::string variant = "engine/precise/study/default-campaign-rk4";
  if (!variant_selected(c, variant))
    return;
  const auto describe = [&](json& j) {
    j["integrator"] = "rk4";
    j["steps_per_traj"] = c.o.engine_steps;
    j["dt_s"] = campaign.propagation.step_s;
    j["timing"] =
        "wall clock around one batch: draws, propagation with the hold tracker, "
        "classification, outcome counts, results and draws copied out";
  };
  if (c.have_device) {
    for (long long n : c.o.sizes) {
      if (n > (1LL << 20)) {
        emit_skipped(c, "W2", variant, "eglider-engine-gpu", n,
                     "above the product's batch size of 2^20 samples");
        continue;
      }
      EngineRunStats s;
      try {
        s = run_engine_gpu(campaign, n, c.o.warmup, c.o.repeats);
      } catch (const std::exception& e) {
        emit_skipped(c, "W2", variant, "eglider-engine-gpu", n, std::string("error: ") + e.what());
        continue;
      }
      json j = record("W2", variant, "eglider-engine-gpu", n);
      describe(j);
      add_measurement(c, j, s.times_s, s.traj_steps, s.traj_steps, 4.0 * s.traj_steps,
                      kFlopsRk4Trilinear);
      j["device_bytes_per_sample"] = s.device_bytes_per_sample;
      emit(c, j);
    }
  }
  if (c.have_device)
    run_engine_budgets(c);
  const int threads = c.o.threads > 0 ? c.o.threads : c.cpu.logical_cpus;
  const long long n_probe = 256LL * threads;
  const EngineRunStats probe = run_engine_cpu(campaign, n_probe, threads, 1, 1);
  const double rate = probe.traj_steps / std::max(1e-9, median(probe.times_s));
  const long long n_cpu = std::clamp<long long>(
      static_cast<long long>(c.o.cpu_target_s * rate / c.o.engine_steps), n_probe, 1000000);
  const EngineRunStats s = run_engine_cpu(campaign, n_cpu, threads, 0, c.o.cpu_repeats);
  json j = record("W2", variant, "eglider-engine-cpu", n_cpu);
  describe(j);
  add_measurement(c, j, s.times_s, s.traj_steps, s.traj_steps, 4.0 * s.traj_steps, 0.0);
  j["warmup"] = 0;  // the calibration probe ran just before
  j["threads"] = s.threads;
  j["traj_steps_per_s_per_thread"] = j["traj_steps_per_s"].get<double>() / s.threads;
  if (c.cpu.physical_cores > 0)
    j["traj_steps_per_s_per_core"] = j["traj_steps_per_s"].get<double>() / c.cpu.physical_cores;
  emit(c, j);
}

// ---------------------------------------------------------------------------------------------
// Gravity models: the product engines on the shipped irregular-body campaigns, each made an RK4
// run of --engine-steps steps of 10 s, so traj-steps/s compares the models' cost per step with
// the point mass of the engine workload. The record names the facet count or the degree.

void run_gravity(Context& c) {
  struct Case {
    const char* variant;
    const char* file;
  };
  const Case cases[] = {
      {"gravity/polyhedron/contact-binary", "contact-binary-hover.toml"},
      {"gravity/harmonics-degree4/reference", "reference-harmonics.toml"},
      {"gravity/harmonics-degree12/contact-binary", "contact-binary-harmonics.toml"}};
  for (const Case& k : cases) {
    if (!variant_selected(c, k.variant))
      continue;
    CampaignSettings campaign = load_campaign_file(c.o.campaign_dir + "/" + k.file);
    campaign.propagation.integrator = IntegratorChoice::kRk4;
    campaign.propagation.step_s = 10.0;
    campaign.propagation.duration_s = campaign.propagation.step_s * c.o.engine_steps;
    campaign.propagation.max_steps = c.o.engine_steps + 10;
    const auto describe = [&](json& j) {
      j["campaign"] = k.file;
      j["integrator"] = "rk4";
      j["steps_per_traj"] = c.o.engine_steps;
      j["dt_s"] = campaign.propagation.step_s;
      if (campaign.body.gravity == GravityChoice::kPolyhedron)
        j["facets"] =
            load_polyhedron(campaign.body.shape_file, campaign.body.shape_units)->facets.size();
      if (campaign.body.gravity == GravityChoice::kSphericalHarmonics)
        j["degree"] = campaign.body.harmonics->degree;
    };
    if (c.have_device) {
      const long long n = c.o.gravity_gpu_n;
      EngineRunStats s;
      try {
        s = run_engine_gpu(campaign, n, c.o.warmup, c.o.repeats);
        json j = record("gravity", k.variant, "eglider-engine-gpu", n);
        describe(j);
        add_measurement(c, j, s.times_s, s.traj_steps, s.traj_steps, 4.0 * s.traj_steps, 0.0);
        emit(c, j);
      } catch (const std::exception& e) {
        emit_skipped(c, "gravity", k.variant, "eglider-engine-gpu", n,
                     std::string("error: ") + e.what());
      }
    }
    const int threads = c.o.threads > 0 ? c.o.threads : c.cpu.logical_cpus;
    const long long n_probe = 16LL * threads;
    const EngineRunStats probe = run_engine_cpu(campaign, n_probe, threads, 0, 1);
    const double rate = probe.traj_steps / std::max(1e-9, median(probe.times_s));
    const long long n_cpu = std::clamp<long long>(
        static_cast<long long>(c.o.cpu_target_s * rate / c.o.engine_steps), n_probe, 1000000);
    const EngineRunStats s = run_engine_cpu(campaign, n_cpu, threads, 0, c.o.cpu_repeats);
    json j = record("gravity", k.variant, "eglider-engine-cpu", n_cpu);
    describe(j);
    add_measurement(c, j, s.times_s, s.traj_steps, s.traj_steps, 4.0 * s.traj_steps, 0.0);
    j["warmup"] = 0;  // the calibration probe ran just before
    j["threads"] = s.threads;
    emit(c, j);
  }
}

// ---------------------------------------------------------------------------------------------
// CPU peer: the CPU backend's loop over the same propagate(), W1 and W2 (FP64 grid in memory).

void run_cpu(Context& c) {
  const UniformField uniform = balanced_uniform_field(c.model);
  const GridField grid = c.study->view();
  const int threads = c.o.threads > 0 ? c.o.threads : c.cpu.logical_cpus;
  const long long n = std::min<long long>(c.o.cpu_n, static_cast<long long>(c.clustered.size()));
  struct Case {
    std::string workload, variant;
    const UniformField* uniform;
    const GridField* grid;
  };
  const Case cases[2] = {{"W1", "uniform/clustered", &uniform, nullptr},
                         {"W2", "grid-fp64/study/clustered", nullptr, &grid}};
  for (const Case& k : cases) {
    if (!variant_selected(c, k.variant))
      continue;
    const long long n_probe = std::min<long long>(n, 1024LL * threads);
    const double rate = probe_rate(
        [&](long long s_probe) {
          const CpuRunStats p =
              run_cpu_propagation(c.model, k.uniform, k.grid, rk4_settings(c, 1.0, s_probe, false),
                                  c.clustered.data(), n_probe, threads, 0, 1);
          return std::pair<double, double>(p.accepted_steps, median(p.times_s));
        },
        20, c.o.max_steps, 0.1);
    const long long steps =
        round_steps(c.o.cpu_target_s * rate / static_cast<double>(n), 10, c.o.max_steps);
    const CpuRunStats s =
        run_cpu_propagation(c.model, k.uniform, k.grid, rk4_settings(c, 1.0, steps, false),
                            c.clustered.data(), n, threads, 0, c.o.cpu_repeats);
    json j = record(k.workload, k.variant, "eglider-cpu", n);
    j["integrator"] = "rk4";
    j["steps_per_traj"] = steps;
    j["dt_s"] = 1.0;
    j["field_path"] = k.uniform ? "uniform" : "grid-fp64 (host memory)";
    j["timing"] = "wall clock, std::chrono::steady_clock, all threads";
    add_measurement(c, j, s.times_s, s.accepted_steps, s.accepted_steps, s.rhs_evaluations,
                    k.uniform ? kFlopsRk4Uniform : kFlopsRk4Trilinear);
    j.erase("fp64_peak_fraction_est");  // the GPU's peak does not apply
    j["warmup"] = 0;  // the calibration probe ran just before, over the same states
    j["threads"] = s.threads;
    j["traj_steps_per_s_per_thread"] = j["traj_steps_per_s"].get<double>() / s.threads;
    if (c.cpu.physical_cores > 0)
      j["traj_steps_per_s_per_core"] = j["traj_steps_per_s"].get<double>() / c.cpu.physical_cores;
    emit(c, j);
  }
}

// ---------------------------------------------------------------------------------------------
// Boost.Odeint + Thrust peer.

void run_odeint(Context& c) {
  const std::string backend = "odeint-thrust";
  if (!odeint_peer_built()) {
    emit_skipped(c, "W1", "uniform/clustered", backend, 0, "built without Boost.Odeint");
    return;
  }
  const UniformField uniform = balanced_uniform_field(c.model);
  const GridField grid = c.study->view();
  struct Case {
    std::string workload, variant;
    const UniformField* uniform;
    const GridField* grid;
  };
  const Case cases[2] = {{"W1", "uniform/clustered", &uniform, nullptr},
                         {"W2", "precise/study/clustered", nullptr, &grid}};
  const double dt = 1.0;
  const long long n_max = max_size(c, static_cast<long long>(c.clustered.size()));
  const auto run_case = [&](const Case& k) {
    long long steps = c.o.steps;
    const long long n_cal = std::min<long long>(n_max, 1000000);
    double seconds_per_traj_step = 0.0;
    if (steps <= 0) {
      const double rate = probe_rate(
          [&](long long s_cal) {
            const OdeintRunStats cal = run_odeint_rk4(
                c.model, k.uniform, k.grid, c.clustered.data(), n_cal, dt, s_cal, 1, 1, false);
            return std::pair<double, double>(static_cast<double>(s_cal) * n_cal,
                                             median(cal.times_s));
          },
          10, c.o.max_steps, 0.02);
      steps = round_steps(c.o.target_s * rate / static_cast<double>(n_max), 10, c.o.max_steps);
      seconds_per_traj_step = 1.0 / rate;
      std::cerr << fmt::format("  odeint {}: calibrated {:.3e} traj-steps/s -> {} steps\n",
                               k.variant, rate, steps);
    }
    const long long free_bytes = device_free_bytes();
    for (long long n : c.o.sizes) {
      if (n > n_max)
        continue;
      if (7LL * 48 * n > c.o.memory_fraction * static_cast<double>(free_bytes)) {
        emit_skipped(c, k.workload, k.variant, backend, n, "device memory");
        continue;
      }
      if (seconds_per_traj_step * n * steps > c.o.max_run_s) {
        emit_skipped(c, k.workload, k.variant, backend, n, "predicted run > --max-run-seconds");
        continue;
      }
      const OdeintRunStats s = run_odeint_rk4(c.model, k.uniform, k.grid, c.clustered.data(), n, dt,
                                              steps, c.o.warmup, c.o.repeats, false);
      json j = record(k.workload, k.variant, backend, n);
      j["integrator"] = "rk4 (boost::numeric::odeint::runge_kutta4, thrust_algebra)";
      j["field_path"] = k.uniform ? "uniform" : "precise (eglider TextureField in the functor)";
      j["steps_per_traj"] = steps;
      j["dt_s"] = dt;
      const double traj_steps = static_cast<double>(n) * steps;
      add_measurement(c, j, s.times_s, traj_steps, traj_steps, 4.0 * traj_steps,
                      k.uniform ? kFlopsRk4Uniform : kFlopsRk4Trilinear);
      j["device_bytes_per_sample"] = s.device_bytes_per_sample;
      emit(c, j);
    }
    // Same method, same RHS: final positions must agree with eglider's kernel to rounding.
    const long long n_check = std::min(c.o.check_n, n_max);
    const long long check_steps = 100;
    const OdeintRunStats peer = run_odeint_rk4(c.model, k.uniform, k.grid, c.clustered.data(),
                                               n_check, dt, check_steps, 0, 0, true);
    const std::unique_ptr<BenchField> field =
        k.uniform ? std::make_unique<BenchField>(*k.uniform)
                  : std::make_unique<BenchField>(*k.grid, FieldPath::kPrecise);
    GpuRunOptions options;
    options.warmup = 0;
    options.repeats = 1;
    options.keep_final_states = true;
    const GpuRunStats ours =
        run_gpu_propagation(c.model, *field, rk4_settings(c, dt, check_steps, false),
                            c.clustered.data(), n_check, nullptr, options);
    std::vector<double> diffs;
    for (long long i = 0; i < n_check; ++i) {
      const Vec3 a = position_m(peer.final_states[i]), b = position_m(ours.final_states[i]);
      diffs.push_back(norm(a - b) / std::max(1e-300, norm(b)));
    }
    json j = record(k.workload, "check/" + k.variant, backend, n_check);
    j["steps_per_traj"] = check_steps;
    j["max_rel_pos_diff_vs_eglider"] = *std::max_element(diffs.begin(), diffs.end());
    j["median_rel_pos_diff_vs_eglider"] = median(diffs);
    emit(c, j);
  };
  for (const Case& k : cases) {
    if (!variant_selected(c, k.variant) || n_max == 0)
      continue;
    try {
      run_case(k);
    } catch (const std::exception& e) {
      emit_skipped(c, k.workload, k.variant, backend, 0, std::string("error: ") + e.what());
    }
  }
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty())
      parts.push_back(item);
  return parts;
}

int run(int argc, char** argv) {
  Context c;
  Options& o = c.o;
  std::string only, variants, sizes, every;
  CLI::App app{"eglider_bench: issue 7's benchmark suite (docs/performance.md)"};
  app.add_option("--sizes", sizes, "Comma list of N (default 1e3,1e4,1e5,1e6,1e7)");
  app.add_option("--only", only, "Comma list of workloads: W1,W2,W3,W4,engine,gravity,cpu,odeint");
  app.add_option("--variant", variants, "Comma list of exact variant names (default: all)");
  app.add_option("--warmup", o.warmup, "Untimed runs before the timed ones")
      ->check(CLI::Range(0, 100));
  app.add_option("--repeats", o.repeats, "Timed runs (median reported)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--target-seconds", o.target_s, "Run time aimed at for the largest N");
  app.add_option("--max-run-seconds", o.max_run_s, "Skip sizes predicted to take longer");
  app.add_option("--steps", o.steps, "Fixed RK4 steps per trajectory (no calibration)");
  app.add_option("--min-steps", o.min_steps, "Calibration floor");
  app.add_option("--max-steps", o.max_steps, "Calibration ceiling");
  app.add_option("--block", o.block, "Threads per block (the product uses 128)");
  app.add_option("--cpu-n", o.cpu_n, "Samples for the CPU peer");
  app.add_option("--cpu-target-seconds", o.cpu_target_s, "CPU run time aimed at");
  app.add_option("--cpu-repeats", o.cpu_repeats, "Timed CPU runs");
  app.add_option("--threads", o.threads, "CPU threads (default: all, as eglider's backend)");
  app.add_option("--big-grid-nodes", o.big_nodes, "Nodes per axis of the large W2 grid");
  app.add_option("--w4-steps", o.w4_steps, "RK4 steps per trajectory in W4");
  app.add_option("--w4-every", every, "Comma list of k for W4 (0: no output), default 0,1,10,100");
  app.add_option("--engine-steps", o.engine_steps, "RK4 steps of the engine campaign");
  app.add_option("--campaigns", o.campaign_dir, "Folder of the shipped campaigns (gravity)");
  app.add_option("--gravity-gpu-n", o.gravity_gpu_n, "Samples of each gravity GPU run");
  app.add_option("--check-n", o.check_n, "Samples of the odeint-vs-eglider check");
  app.add_option("--out", o.out_path, "Append JSON lines to this file (default: stdout)");
  CLI11_PARSE(app, argc, argv);
  if (!sizes.empty()) {
    o.sizes_raw.clear();
    for (const std::string& s : split(sizes))
      o.sizes_raw.push_back(std::stod(s));
  }
  for (double s : o.sizes_raw)
    o.sizes.push_back(static_cast<long long>(std::llround(s)));
  std::sort(o.sizes.begin(), o.sizes.end());
  o.only = split(only);
  o.variants = split(variants);
  if (!every.empty()) {
    o.w4_every.clear();
    for (const std::string& s : split(every))
      o.w4_every.push_back(std::stoll(s));
  }
  if (!o.out_path.empty()) {
    c.file.open(o.out_path, std::ios::app);
    if (!c.file)
      throw std::runtime_error("cannot open " + o.out_path);
    c.out = &c.file;
  }

  c.date = utc_now();
  c.cpu = cpu_info();
  c.have_device = find_device(&c.device);
  c.campaign = default_campaign();
  c.model = make_dynamics_model(c.campaign);
  std::cerr << fmt::format(
      "eglider_bench {} on {} ({} SMs, {} MHz, FP64 peak {:.1f} TFLOP/s), "
      "host {} ({} threads)\n",
      build_info::kGitSha, c.have_device ? c.device.name : "no GPU", c.device.sm_count,
      c.device.clock_khz / 1000, c.device.fp64_peak_flops * 1e-12, c.cpu.model, c.cpu.logical_cpus);
  const long long n_max = o.sizes.empty() ? 0 : o.sizes.back();
  c.clustered = clustered_states(std::max(n_max, std::max(o.cpu_n, o.check_n)), 1000);
  c.study = study_field();

  const bool gpu = c.have_device;
  const auto stage = [&](const std::string& name, bool needs_gpu, auto&& body) {
    if (!workload_selected(c, name))
      return;
    if (needs_gpu && !gpu) {
      emit_skipped(c, name, "*", name == "odeint" ? "odeint-thrust" : "eglider-gpu", 0,
                   "no CUDA device");
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    std::cerr << name << ":\n";
    try {
      body();
    } catch (const std::exception& e) {
      emit_skipped(c, name, "*", "eglider-bench", 0, std::string("error: ") + e.what());
    }
    std::cerr << fmt::format(
        "{}: {:.1f} s\n", name,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  };
  stage("W1", true, [&] { run_w1(c); });
  stage("W2", true, [&] { run_w2(c); });
  stage("W3", true, [&] { run_w3(c); });
  stage("W4", true, [&] { run_w4(c); });
  stage("engine", false, [&] { run_engine(c); });
  stage("gravity", false, [&] { run_gravity(c); });
  stage("cpu", false, [&] { run_cpu(c); });
  stage("odeint", true, [&] { run_odeint(c); });
  return 0;
}

}  // namespace
}  // namespace eglider::bench

int main(int argc, char** argv) {
  try {
    return eglider::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "eglider_bench: " << e.what() << '\n';
    return 1;
  }
}
