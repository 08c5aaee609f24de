#include "host/cli/compare_command.h"

#include <algorithm>
#include <iostream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/output_header.h"
#include "host/base/shell_quote.h"
#include "host/cli/cli.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/comparison_group.h"
#include "host/outputs/results_file.h"

namespace eglider {
namespace {

// Agreement the two backends must reach. Precise mode: the same FP64 arithmetic apart from FMA
// contraction and libm ulps, but a gridded field is read from float4 texels on the GPU, a 2^-24
// relative rounding of every node (measured on an H200, default campaign, 1e5 samples: median
// 2.3e-8 relative, 0.007 % of outcomes differing; analytic fields agree to 1e-16). Hardware
// filtering: 8-bit texture weights perturb the force at the 1e-3 level (median 2.9e-5).
struct Tolerance {
  double median_relative_position;
  double outcome_mismatch_fraction;
};

Tolerance tolerance_for(TextureMode mode) {
  return mode == TextureMode::kPrecise ? Tolerance{1e-6, 0.005} : Tolerance{1e-3, 0.05};
}

double median(std::vector<double> values) {
  if (values.empty())
    return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

void add_compare_command(CLI::App& app, CompareOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("compare", "Run the same samples on the CPU and the GPU and compare");
  cmd->add_option("campaign", o.campaign_path, "Campaign file (default: the built-in default)");
  cmd->add_option("--samples", o.samples, "Number of samples (default: the campaign's)")
      ->check(CLI::Range(1LL, 100'000'000LL));
  cmd->add_option("--texture", o.texture, "GPU field sampling: precise or hardware-linear")
      ->check(CLI::IsMember({"precise", "hardware-linear"}));
  cmd->add_flag("--json", o.json, "Print one JSON object");
  cmd->add_option("--out", o.out,
                  "Also write the GPU run's results file with the comparison (/comparison)");
}

int run_compare_command(const CompareOptions& o) {
  const CampaignSettings settings = load_campaign_or_default(o.campaign_path);
  std::string device;
  if (!gpu_backend_available(&device)) {
    throw InputError("compare needs a CUDA device and a build with the CUDA backend");
  }
  if (!o.out.empty())
    require_writable(o.out);
  RunRequest request;
  request.samples = o.samples > 0 ? o.samples : settings.campaign.samples;
  request.seed = settings.campaign.seed;
  request.texture_mode =
      o.texture == "hardware-linear" ? TextureMode::kHardwareLinear : TextureMode::kPrecise;
  request.backend = BackendChoice::kCpu;
  const CampaignRun cpu = run_campaign(settings, request, nullptr);
  request.backend = BackendChoice::kGpu;
  const CampaignRun gpu = run_campaign(settings, request, nullptr);

  std::vector<double> position, velocity;
  std::vector<int> cpu_outcome;
  long long outcome_mismatches = 0;
  for (size_t i = 0; i < cpu.outputs.results.size(); ++i) {
    const SampleResult& a = cpu.outputs.results[i];
    const SampleResult& b = gpu.outputs.results[i];
    outcome_mismatches += a.outcome != b.outcome;
    cpu_outcome.push_back(static_cast<int>(a.outcome));
    position.push_back(norm(a.final_position_m - b.final_position_m) /
                       std::max(norm(a.final_position_m), 1e-30));
    velocity.push_back(norm(a.final_velocity_m_s - b.final_velocity_m_s));
  }
  const Tolerance tol = tolerance_for(request.texture_mode);
  const double median_position = median(position);
  const double mismatch_fraction =
      static_cast<double>(outcome_mismatches) / std::max<long long>(1, request.samples);
  const bool agree = median_position <= tol.median_relative_position &&
                     mismatch_fraction <= tol.outcome_mismatch_fraction;
  nlohmann::ordered_json json;
  json["samples"] = request.samples;
  json["texture_mode"] = texture_mode_name(request.texture_mode);
  json["device"] = gpu.info.device;
  json["position_relative_difference"] = {
      {"median", median_position}, {"max", *std::max_element(position.begin(), position.end())}};
  json["velocity_difference_m_s"] = {{"median", median(velocity)},
                                     {"max", *std::max_element(velocity.begin(), velocity.end())}};
  json["outcome_mismatches"] = outcome_mismatches;
  json["cpu"] = {{"runtime_s", cpu.info.runtime_s},
                 {"samples_per_s", request.samples / cpu.info.runtime_s},
                 {"device", cpu.info.device}};
  json["gpu"] = {{"runtime_s", gpu.info.runtime_s},
                 {"samples_per_s", request.samples / gpu.info.runtime_s}};
  json["tolerance"] = {{"median_relative_position", tol.median_relative_position},
                       {"outcome_mismatch_fraction", tol.outcome_mismatch_fraction}};
  json["agree"] = agree;
  if (!o.out.empty()) {
    ComparisonRecord record;
    record.texture_mode = texture_mode_name(request.texture_mode);
    record.cpu_device = cpu.info.device;
    record.gpu_device = gpu.info.device;
    record.cpu_runtime_s = cpu.info.runtime_s;
    record.gpu_runtime_s = gpu.info.runtime_s;
    record.position_relative_difference = position;
    record.velocity_difference_m_s = velocity;
    record.cpu_outcome = cpu_outcome;
    record.median_relative_position = median_position;
    record.max_relative_position = json["position_relative_difference"]["max"].get<double>();
    record.median_velocity_difference_m_s = median(velocity);
    record.max_velocity_difference_m_s = json["velocity_difference_m_s"]["max"].get<double>();
    record.outcome_mismatches = outcome_mismatches;
    record.tolerance_median_relative_position = tol.median_relative_position;
    record.tolerance_outcome_mismatch_fraction = tol.outcome_mismatch_fraction;
    record.agree = agree;
    write_via_partial(o.out, [&](const std::string& partial) {
      write_results_file(partial, settings, gpu.field.data.get(), gpu.outputs, gpu.summary,
                         gpu.info);
      const h5::Handle file = h5::open_file_update(partial);
      record_command_line(file, o.command_line);
      write_comparison_group(file, record);
    });
  }
  if (o.json) {
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << fmt::format("samples {} on {} ({} texture mode)\n", request.samples, device,
                             texture_mode_name(request.texture_mode))
              << fmt::format("final position, relative difference: median {:.3g}, max {:.3g}\n",
                             median_position,
                             json["position_relative_difference"]["max"].get<double>())
              << fmt::format("final velocity difference: median {:.3g} m/s, max {:.3g} m/s\n",
                             median(velocity), json["velocity_difference_m_s"]["max"].get<double>())
              << fmt::format("outcomes differing: {} ({:.3g} %)\n", outcome_mismatches,
                             100.0 * mismatch_fraction)
              << fmt::format("speed: CPU {:.4g} samples/s ({}), GPU {:.4g} samples/s\n",
                             request.samples / cpu.info.runtime_s, cpu.info.device,
                             request.samples / gpu.info.runtime_s)
              << (agree ? "backends agree within the documented tolerance\n"
                        : "backends DISAGREE beyond the documented tolerance\n");
  }
  return agree ? kExitSuccess : kExitRuntimeFailure;
}

}  // namespace eglider
